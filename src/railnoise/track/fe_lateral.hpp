// SPDX-License-Identifier: GPL-3.0-or-later
// Finite element lateral-torsional rail (issue 10, the time domain): the energy of the analytic
// model of analytic_lateral.hpp discretised on the vertical track's rail mesh, so that the FE
// converges to it. Per rail node four degrees of freedom (v, psi, phi, phi'): the lateral
// displacement v of the shear centre and the bending rotation psi (a Timoshenko element in lateral
// bending, E I_z and kappa_y G A, as timoshenko_element.hpp), the roll phi about the shear centre
// and its derivative phi' (Vlasov torsion with warping, G J phi'^2 + E I_w phi''^2, Hermite cubic
// phi). The kinetic energy couples v and phi through the centroid offset d:
//   T = 1/2 m v.^2 + m d v. phi. + 1/2 rho I_p phi.^2 + 1/2 rho I_z psi.^2   (I_p about the shear centre).
// Each support: a lateral pad (spring + dashpot) from the rail foot, v - h_f phi, to a sleeper
// lateral mass on a lateral ballast spring + dashpot (or to the ground: a rigid sleeper, and on slab
// track, where the slab is taken as laterally rigid), and a roll pad (spring + dashpot) on phi
// against a sleeper rigid in roll. At a joint gap the rail ends are free laterally (the
// fishplates' lateral bending is not modelled). docs/models.md, "FE lateral-torsional rail".
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "railnoise/core/band_matrix.hpp"
#include "railnoise/track/analytic_lateral.hpp"
#include "railnoise/track/fe_track.hpp"
#include "railnoise/track/material_damping.hpp"

namespace railnoise::track {

struct LateralRailProperties {
  double EIz = 0, kGAy = 0, GJ = 0, EIw = 0;  // bending, lateral shear, St Venant, warping stiffness
  double mass_per_m = 0;                      // m = rho A
  double rhoIz = 0, rhoIp = 0;                // rotary inertia of bending, roll inertia about the shear centre
  double centroid_offset_m = 0;               // d: centroid above the shear centre
  double foot_offset_m = 0;                   // h_f: pad (foot underside) below the shear centre
};

struct LateralSupportSpec {
  double pad_stiffness_N_per_m = 0, pad_damping_N_s_per_m = 0;
  double rotational_stiffness_N_m_per_rad = 0, rotational_damping_N_m_s_per_rad = 0;
  bool rigid_sleeper = false;  // pad to the ground (also on slab track: the slab laterally rigid)
  double sleeper_mass_kg = 0, ballast_stiffness_N_per_m = 0, ballast_damping_N_s_per_m = 0;
};

struct LateralLayout {
  LateralRailProperties rail;
  LateralSupportSpec support;  // the same at every support of the vertical track
  // The rail's material damping (the vertical rail's fit of its loss factor) on the whole
  // lateral-torsional rail stiffness; absent: undamped rail.
  std::optional<ViscoelasticFit> rail_damping;
  // Non-reflecting ends as the vertical track's (TrackLayout::absorbing_*): dashpots c'(s) on v
  // and c'(s) I_p / A on phi (the same decay time for the roll as for the lateral motion).
  double absorbing_length_m = 0.0, absorbing_damping_N_s_per_m2 = 0.0;
  bool lumped_mass = false;
};

// The FE properties of the analytic model's beam (its loss factor goes to LateralLayout::rail_damping
// as a fit) and support (lateral pad and ballast loss factors are not modelled: InputError if given).
LateralRailProperties lateral_rail_properties(const analytic::LateralBeamProperties& b);
LateralSupportSpec lateral_support_spec(const analytic::LateralSupportProperties& s);

// A point on the lateral rail: the element's 8 DOFs and the interpolation of v and phi there.
struct LateralPoint {
  int element = -1;
  std::array<int, 8> dofs{};
  Eigen::Matrix<double, 8, 1> v, phi;  // v(x) = v . u_e, phi(x) = phi . u_e
};

class FeLateralTrack {
 public:
  FeLateralTrack(const FeTrack& vertical, LateralLayout layout);

  const LateralLayout& layout() const { return layout_; }
  int dof_count() const { return n_dof_; }
  const SymmetricBandMatrix& stiffness() const { return K_; }  // rail part at its relaxed fraction
  const SymmetricBandMatrix& mass() const { return M_; }
  const SymmetricBandMatrix& damping() const { return C_; }
  const std::vector<DampedStiffness>& damped_parts() const { return damped_; }
  LateralPoint point(double x_m) const;  // throws InputError if x is not on a rail
  int sleeper_dof(int support) const { return sleeper_dofs_[support]; }  // -1: rigid sleeper
  // DOF of a rail node: component 0 v, 1 psi, 2 phi, 3 phi'.
  int node_dof(int rail_node, int component) const { return node_base_[rail_node] + component; }
  int node_count() const { return static_cast<int>(node_base_.size()); }
  // Rail node DOFs (v, psi, phi, phi') at an outer end (right = false: x_min).
  std::vector<int> outer_end_dofs(bool right) const;

  // Element matrices (DOFs v1, psi1, phi1, phi'1, v2, psi2, phi2, phi'2) of an element of length L.
  static Eigen::Matrix<double, 8, 8> element_stiffness(const LateralRailProperties& p, double L);
  static Eigen::Matrix<double, 8, 8> element_mass(const LateralRailProperties& p, double L, bool lumped);
  // Hermite cubic shape functions of phi (phi1, phi'1, phi2, phi'2) and their derivatives.
  static Eigen::Vector4d hermite(double a, double L, int derivative = 0);

 private:
  void assemble(const FeTrack& T);
  void assemble_supports(const FeTrack& T);
  void assemble_absorbing_ends(const FeTrack& T);

  LateralLayout layout_;
  const FeTrack* vertical_;
  int n_dof_ = 0;
  std::vector<int> node_base_;      // rail node i's DOFs are node_base_[i] + 0..3
  std::vector<TimoshenkoElement> bending_;  // lateral bending of each rail element
  std::vector<int> sleeper_dofs_;
  std::vector<double> element_length_;
  SymmetricBandMatrix K_, M_, C_, K_rail_;
  std::vector<DampedStiffness> damped_;
};

}  // namespace railnoise::track
