// SPDX-License-Identifier: GPL-3.0-or-later
// The lateral-torsional rail in the time loop (issue 10): its own band system (track/fe_lateral.hpp)
// coupled to the vertical track only at the contacts (InteractionModel::lateral). Per wheel i the
// generalised loads on the lateral rail are F_z,i t_i + F_y,i q_i, with the torque shape
// t_i = e phi(x_i) (the vertical force at the lateral offset e) and the head shape
// q_i = v(x_i) + h_c phi(x_i) (the lateral force at the railhead); the vertical contact displacement
// gains t_i . u_lat, the lateral contact spring stretches by y_wheel,i - q_i . u_lat.
//  - Newmark: u_lat(n+1) = u* + Keff^{-1} sum_j (F_z,j t_j + F_y,j q_j); with P_ij = t_i' Keff^{-1} t_j,
//    R_ij = t_i' Keff^{-1} q_j, Q_ij = q_i' Keff^{-1} q_j the contact equations of step n+1 are
//      delta_i = d*_i - sum_j (A_ij + P_ij) F_z,j - sum_j R_ij F_y,j            (Hertz: F_z = C_H delta^1.5)
//      F_y,i (1/k_y + g_i + Q_ii) = y*_i - sum_{j != i} Q_ij F_y,j - sum_j R_ji F_z,j   (g_i = dt^2 / 4 m_i)
//    solved per wheel exactly (F_y,i is linear in F_z,i, which leaves one scalar Hertz equation) and
//    over the wheels by Gauss-Seidel (coupled_contact).
//  - Central difference: explicit, F_y = k_y (y_wheel - q . u_lat) at the new displacements; the
//    (block-diagonal) lumped mass solved by its band factor.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "railnoise/core/band_matrix.hpp"
#include "railnoise/dynamics/interaction.hpp"
#include "railnoise/dynamics/newmark.hpp"
#include "railnoise/dynamics/viscoelastic.hpp"

namespace railnoise::dynamics {

struct LateralContactPoint {
  track::LateralPoint p;
  Eigen::Matrix<double, 8, 1> torque, head;  // t and q on the element's DOFs
  double torque_dot(const double* u) const;
  double head_dot(const double* u) const;
};
LateralContactPoint lateral_contact_point(const LateralContact& c, double x_m);

// The lateral state: rail u, v, a; wheel lateral y, y., y..; lateral contact forces.
struct LateralState {
  Eigen::VectorXd u, v, a, yw, ywv, ywa, Fy;
  std::vector<LateralContactPoint> pts;
  const Eigen::VectorXd* v_base = nullptr;  // velocity = *v_base + v_c a (as State in simulate.cpp)
  double v_c = 0.0;
};
// At rest at the static displacement u0, each wheel laterally where its spring is unstretched.
LateralState lateral_initial_state(const LateralContact& c, const Eigen::VectorXd& u0,
                                   const std::vector<double>& contact_x);

// The coupled contact of one implicit step (see above). Inputs per wheel: d* (vertical free gap
// with e phi* in it), y* (lateral free stretch y_w* - q . u*), c_i = 1/k_y + g_i + Q_ii (ignored
// when free); A the vertical compliances (track, wheel, local). F (F_z) and Fy are the start
// values and the result; delta_prev the Newton starts of the Hertz solves.
struct CoupledContactTerms {
  Eigen::VectorXd dstar, ystar, c;
  Eigen::MatrixXd A, P, R, Q;
  bool lateral_spring = false;
};
void coupled_contact(const CoupledContactTerms& t, double C_H, Eigen::VectorXd& F, Eigen::VectorXd& Fy,
                     std::vector<double>& delta_prev, double t_s);

class LateralNewmark {
 public:
  LateralNewmark(const LateralContact& c, double dt, LateralState& x);
  void predict();                                       // u*, y_w*
  void points(const std::vector<double>& contact_x);    // contact points of step n+1, columns, y*
  // Adds the lateral terms to the contact equations (dstar, P, R, Q, ystar, c).
  void add_terms(CoupledContactTerms& t) const;
  void correct(const Eigen::VectorXd& F);               // with x.Fy: u(n+1), y_w(n+1)

 private:
  double product(int i, const Eigen::Matrix<double, 8, 1>& left, int j, const Eigen::Matrix<double, 8, 1>& right) const;
  const LateralContact& c_;
  LateralState& x_;
  double dt_;
  NewmarkIntegrator rail_;
  Eigen::VectorXd* rhs_ = nullptr;
  std::vector<Eigen::MatrixXd> H_;  // per wheel: Keff^{-1} columns of its element's 8 DOFs
  std::vector<int> H_element_;
  Eigen::VectorXd ystar_wheel_, col_;
};

class LateralExplicit {
 public:
  LateralExplicit(const LateralContact& c, double dt, LateralState& x);
  void predict();                                       // v_{n+1/2}, u_{n+1}; wheels likewise
  void points(const std::vector<double>& contact_x);    // contact points, F_y from the new displacements
  double vertical_offset(int wheel) const { return x_.pts[wheel].torque_dot(x_.u.data()); }  // e phi
  void accelerations(const Eigen::VectorXd& F);         // a_{n+1}, wheel accelerations, velocities

 private:
  const LateralContact& c_;
  LateralState& x_;
  double dt_;
  DiagonalBandOperator K_, C_;
  BandLdlt mass_;
  std::vector<ViscoelasticForces> damping_;
  Eigen::VectorXd vh_, ywvh_, force_, u_prev_;
};

// Highest natural frequency (rad/s) of the lateral rail with its lumped mass, its unrelaxed
// stiffness, the lateral contact spring (to the wheel's mass) and e^2 k_H on the roll at the
// contact added by Weyl's bound, for the explicit stable step.
double highest_lateral_frequency(const LateralContact& c, double hertz_stiffness);

// ViscoelasticForces of each damped part (with branches).
std::vector<ViscoelasticForces> viscoelastic_forces(const std::vector<track::DampedStiffness>& parts, double dt);

}  // namespace railnoise::dynamics
