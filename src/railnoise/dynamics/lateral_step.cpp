// SPDX-License-Identifier: GPL-3.0-or-later
// The lateral-torsional rail in the time loop (lateral_step.hpp).
#include "railnoise/dynamics/lateral_step.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "railnoise/core/error.hpp"

namespace railnoise::dynamics {

using Eigen::VectorXd;

std::vector<ViscoelasticForces> viscoelastic_forces(const std::vector<track::DampedStiffness>& parts, double dt) {
  std::vector<ViscoelasticForces> v;
  for (const auto& p : parts)
    if (!p.fit.branches.empty()) v.emplace_back(p, dt);
  return v;
}

double LateralContactPoint::torque_dot(const double* u) const {
  double s = 0.0;
  for (int q = 0; q < 8; ++q) s += torque(q) * u[p.dofs[q]];
  return s;
}

double LateralContactPoint::head_dot(const double* u) const {
  double s = 0.0;
  for (int q = 0; q < 8; ++q) s += head(q) * u[p.dofs[q]];
  return s;
}

LateralContactPoint lateral_contact_point(const LateralContact& c, double x) {
  LateralContactPoint cp;
  cp.p = c.track->point(x);
  cp.torque = c.offset_m * cp.p.phi;
  cp.head = cp.p.v + c.height_m * cp.p.phi;
  return cp;
}

LateralState lateral_initial_state(const LateralContact& c, const VectorXd& u0, const std::vector<double>& cx) {
  const int n = c.track->dof_count(), nw = static_cast<int>(cx.size());
  LateralState x;
  x.u = u0;
  x.v = x.a = VectorXd::Zero(n);
  x.yw = x.ywv = x.ywa = x.Fy = VectorXd::Zero(nw);
  for (int w = 0; w < nw; ++w) {
    x.pts.push_back(lateral_contact_point(c, cx[w]));
    x.yw(w) = x.pts[w].head_dot(u0.data());  // the spring unstretched: F_y = 0 at rest
  }
  x.v_base = &x.v;
  return x;
}

// Per wheel: F_y,i = (s_i - R_ii F_z,i) / c_i turns the vertical equation into one scalar Hertz
// equation with the compliance (A + P)_ii - R_ii^2 / c_i.
void coupled_contact(const CoupledContactTerms& t, double C_H, VectorXd& F, VectorXd& Fy,
                     std::vector<double>& delta_prev, double t_s) {
  const int nw = static_cast<int>(F.size());
  for (int sweep = 0; sweep < 200; ++sweep) {
    double change = 0.0;
    for (int i = 0; i < nw; ++i) {
      double d0 = t.dstar(i), si = t.ystar(i);
      for (int j = 0; j < nw; ++j) {
        if (j == i) continue;
        d0 -= (t.A(i, j) + t.P(i, j)) * F(j) + t.R(i, j) * Fy(j);
        si -= t.Q(i, j) * Fy(j) + t.R(j, i) * F(j);
      }
      double a = t.A(i, i) + t.P(i, i);
      if (t.lateral_spring) {
        d0 -= t.R(i, i) * si / t.c(i);
        a -= t.R(i, i) * t.R(i, i) / t.c(i);
      }
      const double Fi = solve_hertz_scalar(C_H, d0, std::max(a, 0.0), delta_prev[i]);
      const double Fyi = t.lateral_spring ? (si - t.R(i, i) * Fi) / t.c(i) : 0.0;
      change = std::max({change, std::abs(Fi - F(i)), std::abs(Fyi - Fy(i))});
      F(i) = Fi;
      Fy(i) = Fyi;
      delta_prev[i] = Fi > 0 ? std::cbrt((Fi / C_H) * (Fi / C_H)) : 0.0;
    }
    if (nw == 1 || change <= 1e-9 * (1.0 + std::max(F.cwiseAbs().maxCoeff(), Fy.cwiseAbs().maxCoeff()))) return;
  }
  throw NumericalError(fmt::format("coupled vertical-lateral contact forces did not converge at t = {:.6f} s", t_s));
}

LateralNewmark::LateralNewmark(const LateralContact& c, double dt, LateralState& x)
    : c_(c), x_(x), dt_(dt),
      rail_(c.track->stiffness(), c.track->mass(), c.track->damping(), VectorXd::Zero(c.track->dof_count()), dt,
            viscoelastic_forces(c.track->damped_parts(), dt)) {
  rail_.attach(x.u, x.v, x.a);
  const int nw = static_cast<int>(x.yw.size());
  H_.assign(nw, Eigen::MatrixXd::Zero(c.track->dof_count(), 8));
  H_element_.assign(nw, -1);
  ystar_wheel_ = VectorXd::Zero(nw);
  col_ = VectorXd::Zero(c.track->dof_count());
  x.v_base = &x.v;
  x.v_c = 0.0;
}

void LateralNewmark::predict() {
  rhs_ = &rail_.predict();
  // A free mass under -F_y: y(n+1) = y + dt y. + dt^2/4 (y.. + y..(n+1)), y..(n+1) = -F_y / m.
  ystar_wheel_ = x_.yw + dt_ * x_.ywv + 0.25 * dt_ * dt_ * x_.ywa;
}

void LateralNewmark::points(const std::vector<double>& cx) {
  for (std::size_t w = 0; w < cx.size(); ++w) {
    x_.pts[w] = lateral_contact_point(c_, cx[w]);
    const auto& p = x_.pts[w].p;
    if (p.element == H_element_[w]) continue;
    for (int q = 0; q < 8; ++q) {
      col_.setZero();
      col_(p.dofs[q]) = 1.0;
      rail_.solve_in_place(col_);
      H_[w].col(q) = col_;
    }
    H_element_[w] = p.element;
  }
}

// left_i' Keff^{-1} right_j from wheel j's columns at wheel i's DOFs.
double LateralNewmark::product(int i, const Eigen::Matrix<double, 8, 1>& left, int j,
                               const Eigen::Matrix<double, 8, 1>& right) const {
  double s = 0.0;
  for (int q = 0; q < 8; ++q) s += left(q) * H_[j].row(x_.pts[i].p.dofs[q]).dot(right);
  return s;
}

void LateralNewmark::add_terms(CoupledContactTerms& t) const {
  const int nw = static_cast<int>(x_.pts.size());
  t.P.setZero(nw, nw);
  t.R.setZero(nw, nw);
  t.Q.setZero(nw, nw);
  t.ystar.setZero(nw);
  t.c.setZero(nw);
  t.lateral_spring = c_.stiffness_N_per_m.has_value();
  for (int i = 0; i < nw; ++i) {
    const auto& pi = x_.pts[i];
    t.dstar(i) -= pi.torque_dot(rhs_->data());
    for (int j = 0; j < nw; ++j) {
      t.P(i, j) = product(i, pi.torque, j, x_.pts[j].torque);
      t.R(i, j) = product(i, pi.torque, j, x_.pts[j].head);
      t.Q(i, j) = product(i, pi.head, j, x_.pts[j].head);
    }
    if (!t.lateral_spring) continue;
    const double g = 0.25 * dt_ * dt_ / c_.wheel_mass_kg[i];
    t.ystar(i) = ystar_wheel_(i) - pi.head_dot(rhs_->data());
    t.c(i) = 1.0 / *c_.stiffness_N_per_m + g + t.Q(i, i);
  }
}

void LateralNewmark::correct(const VectorXd& F) {
  const int nw = static_cast<int>(x_.pts.size());
  for (int w = 0; w < nw; ++w) {
    const Eigen::Matrix<double, 8, 1> load = F(w) * x_.pts[w].torque + x_.Fy(w) * x_.pts[w].head;
    if (load.isZero(0.0)) continue;
    rhs_->noalias() += H_[w] * load;
  }
  rail_.correct(*rhs_);
  for (int w = 0; w < nw; ++w) {
    const double a_next = -x_.Fy(w) / c_.wheel_mass_kg[w];
    x_.yw(w) = ystar_wheel_(w) + 0.25 * dt_ * dt_ * a_next;
    x_.ywv(w) += 0.5 * dt_ * (x_.ywa(w) + a_next);
    x_.ywa(w) = a_next;
  }
}

LateralExplicit::LateralExplicit(const LateralContact& c, double dt, LateralState& x)
    : c_(c), x_(x), dt_(dt), K_(c.track->stiffness()), C_(c.track->damping()), mass_(c.track->mass()),
      damping_(viscoelastic_forces(c.track->damped_parts(), dt)) {
  for (auto& d : damping_) d.start(x.u.data());
  vh_ = VectorXd::Zero(x.u.size());
  ywvh_ = VectorXd::Zero(x.yw.size());
  force_ = VectorXd::Zero(x.u.size());
  x.v_base = &vh_;
  x.v_c = 0.5 * dt;
}

void LateralExplicit::predict() {
  if (!damping_.empty()) u_prev_ = x_.u;
  vh_ += dt_ * x_.a;
  x_.u += dt_ * vh_;
  for (auto& d : damping_) d.advance(u_prev_.data(), x_.u.data());
  ywvh_ += dt_ * x_.ywa;
  x_.yw += dt_ * ywvh_;
}

void LateralExplicit::points(const std::vector<double>& cx) {
  for (std::size_t w = 0; w < cx.size(); ++w) {
    x_.pts[w] = lateral_contact_point(c_, cx[w]);
    x_.Fy(w) = c_.stiffness_N_per_m ? *c_.stiffness_N_per_m * (x_.yw(w) - x_.pts[w].head_dot(x_.u.data())) : 0.0;
  }
}

void LateralExplicit::accelerations(const VectorXd& F) {
  K_.apply(x_.u, force_, -1.0, 0.0);
  C_.apply(vh_, force_, -1.0, 1.0);
  for (const auto& d : damping_) d.add_branch_force(force_, -1.0);
  for (std::size_t w = 0; w < x_.pts.size(); ++w) {
    const auto& p = x_.pts[w];
    for (int q = 0; q < 8; ++q) force_(p.p.dofs[q]) += F(static_cast<int>(w)) * p.torque(q) + x_.Fy(w) * p.head(q);
    x_.ywa(w) = -x_.Fy(w) / c_.wheel_mass_kg[w];
    x_.ywv(w) = ywvh_(w) + 0.5 * dt_ * x_.ywa(w);
  }
  x_.a = force_;
  mass_.solve_in_place(x_.a.data());
}

double highest_lateral_frequency(const LateralContact& c, double kH) {
  const auto& T = *c.track;
  SymmetricBandMatrix Ku = T.stiffness();
  for (const auto& d : T.damped_parts()) Ku.add_scaled(d.fit.unrelaxed_fraction() - d.fit.relaxed_fraction, d.nominal);
  const DiagonalBandOperator K(Ku);
  const BandLdlt M(T.mass());
  const int n = T.dof_count();
  // Power iteration on M^{-1} K; Rayleigh quotient x'Kx / x'Mx.
  VectorXd x(n), y(n), Mx(n);
  for (int i = 0; i < n; ++i) x(i) = (i % 2 ? 1.0 : -1.0) * (1.0 + 0.1 * std::sin(i));
  double lambda = 0;
  for (int it = 0; it < 3000; ++it) {
    K.apply(x, y);
    const double xKx = x.dot(y);
    T.mass().multiply(x.data(), Mx.data());
    const double l = xKx / x.dot(Mx);
    M.solve_in_place(y.data());
    x = y.normalized();
    if (it > 50 && std::abs(l - lambda) <= 1e-10 * l) {
      lambda = l;
      break;
    }
    lambda = l;
  }
  // Weyl: a spring k b b^T raises the top eigenvalue by at most k b' M^{-1} b; the largest over the
  // rail nodes for the head shape (lateral spring) and the roll (e^2 k_H).
  // rail nodes for the head shape (lateral spring) and the roll (e^2 k_H); the lumped mass couples
  // only each node's v and phi.
  double head = 0.0, roll = 0.0;
  const double h = c.height_m;
  for (int node = 0; node < T.node_count(); ++node) {
    const int v = T.node_dof(node, 0), p = T.node_dof(node, 2);
    const double a = T.mass()(v, v), bb = T.mass()(v, p), d = T.mass()(p, p), det = a * d - bb * bb;
    head = std::max(head, (d - 2 * h * bb + h * h * a) / det);
    roll = std::max(roll, a / det);
  }
  const double m_min = *std::min_element(c.wheel_mass_kg.begin(), c.wheel_mass_kg.end());
  const double ky = c.stiffness_N_per_m.value_or(0.0);
  return std::sqrt(lambda * 1.0001 + ky * (head + 1.0 / m_min) + c.offset_m * c.offset_m * kH * roll);
}

}  // namespace railnoise::dynamics
