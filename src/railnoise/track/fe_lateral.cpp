// SPDX-License-Identifier: GPL-3.0-or-later
// FE lateral-torsional rail (fe_lateral.hpp; docs/models.md, "FE lateral-torsional rail"). The
// element energies are those of analytic_lateral.cpp's model:
//   U_e = 1/2 int [E I_z psi'^2 + kappa_y G A (v' - psi)^2 + G J phi'^2 + E I_w phi''^2] dx,
//   T_e = 1/2 int [m v.^2 + 2 m d v. phi. + rho I_p phi.^2 + rho I_z psi.^2] dx,
// (v, psi) by the Timoshenko element of timoshenko_element.hpp (its exact stiffness and consistent
// mass), phi by Hermite cubics (Przemieniecki 1968: the St Venant term is the geometric-stiffness
// integral, the warping term the Euler-Bernoulli bending stiffness), the v-phi mass coupling by
// 4-point Gauss quadrature of the degree-6 integrand (exact).
#include "railnoise/track/fe_lateral.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "railnoise/core/error.hpp"

namespace railnoise::track {

namespace {

constexpr std::array<double, 4> kGaussX = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                           0.8611363115940526};
constexpr std::array<double, 4> kGaussW = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                           0.3478548451374538};
// Element DOF positions of the bending (v1, psi1, v2, psi2) and roll (phi1, phi'1, phi2, phi'2) parts.
constexpr std::array<int, 4> kBend = {0, 1, 4, 5};
constexpr std::array<int, 4> kRoll = {2, 3, 6, 7};

BeamElementProperties bending_properties(const LateralRailProperties& p) {
  return BeamElementProperties{p.EIz, p.kGAy, p.mass_per_m, p.rhoIz};
}

void require_positive(const char* key, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) throw_input_error(key, fmt::format("{}", v), "must be a finite value > 0");
}

void check(const LateralLayout& L) {
  const auto& r = L.rail;
  require_positive("track.rail.lateral_second_moment", r.EIz);
  require_positive("track.rail.lateral_shear_coefficient", r.kGAy);
  require_positive("track.rail.torsion_constant", r.GJ);
  require_positive("track.rail.polar_moment", r.rhoIp);
  if (r.rhoIp <= r.mass_per_m * r.centroid_offset_m * r.centroid_offset_m)
    throw_input_error("track.rail.polar_moment", fmt::format("{}", r.rhoIp),
                      "must exceed area * (centroid_height - shear_centre_height)^2 (the FE roll inertia "
                      "about the centroid must be positive)");
  require_positive("track.support.lateral_pad_stiffness", L.support.pad_stiffness_N_per_m);
  if (!L.support.rigid_sleeper) require_positive("track.support.lateral_ballast_stiffness", L.support.ballast_stiffness_N_per_m);
}

}  // namespace

LateralRailProperties lateral_rail_properties(const analytic::LateralBeamProperties& b) {
  LateralRailProperties p;
  const double E = b.youngs_modulus_Pa, G = b.shear_modulus_Pa, rho = b.density_kg_per_m3;
  p.EIz = E * b.lateral_second_moment_m4;
  p.kGAy = b.lateral_shear_coefficient * G * b.area_m2;
  p.GJ = G * b.torsion_constant_m4;
  p.EIw = E * b.warping_constant_m6;
  p.mass_per_m = b.mass_per_length();
  p.rhoIz = rho * b.lateral_second_moment_m4;
  p.rhoIp = rho * b.polar_moment_m4;
  p.centroid_offset_m = b.centroid_offset_m;
  p.foot_offset_m = b.foot_offset_m;
  return p;
}

LateralSupportSpec lateral_support_spec(const analytic::LateralSupportProperties& s) {
  if (s.pad_loss_factor != 0.0 || s.ballast_loss_factor != 0.0)
    throw_input_error("track.support.pad_loss_factor", fmt::format("{}", s.pad_loss_factor),
                      "the FE lateral support has viscous pads and ballast only (no loss factor)");
  LateralSupportSpec p;
  p.pad_stiffness_N_per_m = s.lateral_pad_stiffness_N_per_m;
  p.pad_damping_N_s_per_m = s.lateral_pad_damping_N_s_per_m;
  p.rotational_stiffness_N_m_per_rad = s.rotational_pad_stiffness_N_m_per_rad;
  p.rotational_damping_N_m_s_per_rad = s.rotational_pad_damping_N_m_s_per_rad;
  p.rigid_sleeper = s.rigid_sleeper;
  p.sleeper_mass_kg = s.sleeper_mass_kg;
  p.ballast_stiffness_N_per_m = s.ballast_stiffness_N_per_m;
  p.ballast_damping_N_s_per_m = s.ballast_damping_N_s_per_m;
  return p;
}

Eigen::Vector4d FeLateralTrack::hermite(double a, double L, int derivative) {
  const double x = a / L;
  switch (derivative) {
    case 0: return {1 - 3 * x * x + 2 * x * x * x, L * (x - 2 * x * x + x * x * x), 3 * x * x - 2 * x * x * x,
                    L * (-x * x + x * x * x)};
    case 1: return Eigen::Vector4d(-6 * x + 6 * x * x, L * (1 - 4 * x + 3 * x * x), 6 * x - 6 * x * x,
                                   L * (-2 * x + 3 * x * x)) / L;
    default: return Eigen::Vector4d(-6 + 12 * x, L * (-4 + 6 * x), 6 - 12 * x, L * (-2 + 6 * x)) / (L * L);
  }
}

Eigen::Matrix<double, 8, 8> FeLateralTrack::element_stiffness(const LateralRailProperties& p, double L) {
  Eigen::Matrix<double, 8, 8> K = Eigen::Matrix<double, 8, 8>::Zero();
  const Eigen::Matrix4d kb = timoshenko_stiffness(bending_properties(p), L);
  Eigen::Matrix4d kr = Eigen::Matrix4d::Zero();
  for (int q = 0; q < 4; ++q) {
    const double a = 0.5 * L * (1.0 + kGaussX[q]), w = 0.5 * L * kGaussW[q];
    const Eigen::Vector4d d1 = hermite(a, L, 1), d2 = hermite(a, L, 2);
    kr += w * (p.GJ * d1 * d1.transpose() + p.EIw * d2 * d2.transpose());
  }
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      K(kBend[i], kBend[j]) = kb(i, j);
      K(kRoll[i], kRoll[j]) = kr(i, j);
    }
  return K;
}

// Consistent: the Timoshenko element's mass, rho I_p int N N^T and m d int N_v N_phi^T. Lumped
// (central difference): HRZ diagonals of the bending and roll parts and the coupling m d L/2 at
// each node, so that each node's (v, phi) block keeps the rigid-section inertia of its half element.
Eigen::Matrix<double, 8, 8> FeLateralTrack::element_mass(const LateralRailProperties& p, double L, bool lumped) {
  Eigen::Matrix<double, 8, 8> M = Eigen::Matrix<double, 8, 8>::Zero();
  const TimoshenkoElement beam(bending_properties(p), L);
  const Eigen::Matrix4d mb = lumped ? beam.lumped_mass() : beam.consistent_mass();
  Eigen::Matrix4d mr = Eigen::Matrix4d::Zero(), mc = Eigen::Matrix4d::Zero();
  for (int q = 0; q < 4; ++q) {
    const double a = 0.5 * L * (1.0 + kGaussX[q]), w = 0.5 * L * kGaussW[q];
    const Eigen::Vector4d h = hermite(a, L), nv = beam.deflection_shape(a);
    mr += w * p.rhoIp * h * h.transpose();
    mc += w * p.mass_per_m * p.centroid_offset_m * nv * h.transpose();
  }
  if (lumped) {
    const double scale = p.rhoIp * L / (mr(0, 0) + mr(2, 2));
    const Eigen::Vector4d diag = scale * mr.diagonal();
    mr = diag.asDiagonal();
    mc = Eigen::Matrix4d::Zero();
    mc(0, 0) = mc(2, 2) = 0.5 * p.mass_per_m * p.centroid_offset_m * L;
  }
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      M(kBend[i], kBend[j]) = mb(i, j);
      M(kRoll[i], kRoll[j]) = mr(i, j);
      M(kBend[i], kRoll[j]) = mc(i, j);
      M(kRoll[j], kBend[i]) = mc(i, j);
    }
  return M;
}

FeLateralTrack::FeLateralTrack(const FeTrack& T, LateralLayout layout) : layout_(std::move(layout)), vertical_(&T) {
  check(layout_);
  // Numbering along x: each rail node's (v, psi, phi, phi'), then the lateral sleeper on it.
  const int nn = static_cast<int>(T.rail_node_x().size()), ns = static_cast<int>(T.layout().supports.size());
  std::vector<int> support_at(nn, -1);
  for (int s = 0; s < ns; ++s) support_at[T.support_rail_node(s)] = s;
  node_base_.assign(nn, 0);
  sleeper_dofs_.assign(ns, -1);
  for (int i = 0; i < nn; ++i) {
    node_base_[i] = n_dof_;
    n_dof_ += 4;
    if (support_at[i] >= 0 && !layout_.support.rigid_sleeper) sleeper_dofs_[support_at[i]] = n_dof_++;
  }
  for (std::size_t e = 0; e < T.element_count(); ++e) {
    const auto [a, b] = T.rail_element_nodes(e);
    element_length_.push_back(T.rail_node_x()[b] - T.rail_node_x()[a]);
    bending_.emplace_back(bending_properties(layout_.rail), element_length_.back());
  }
  assemble(T);
}

void FeLateralTrack::assemble(const FeTrack& T) {
  int kd = 0;
  for (std::size_t e = 0; e < T.element_count(); ++e) kd = std::max(kd, node_base_[T.rail_element_nodes(e).second] + 3 - node_base_[T.rail_element_nodes(e).first]);
  for (std::size_t s = 0; s < sleeper_dofs_.size(); ++s)
    if (sleeper_dofs_[s] >= 0) kd = std::max(kd, sleeper_dofs_[s] - node_base_[T.support_rail_node(static_cast<int>(s))]);
  K_ = SymmetricBandMatrix(n_dof_, kd);
  M_ = K_rail_ = C_ = K_;
  const double relaxed = layout_.rail_damping ? layout_.rail_damping->relaxed_fraction : 1.0;
  for (std::size_t e = 0; e < T.element_count(); ++e) {
    const auto [a, b] = T.rail_element_nodes(e);
    const auto k = element_stiffness(layout_.rail, element_length_[e]);
    const auto m = element_mass(layout_.rail, element_length_[e], layout_.lumped_mass);
    std::array<int, 8> d{};
    for (int c = 0; c < 4; ++c) d[c] = node_base_[a] + c, d[4 + c] = node_base_[b] + c;
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j <= i; ++j) {  // add() fills both triangles
        K_.add(d[i], d[j], relaxed * k(i, j));
        K_rail_.add(d[i], d[j], k(i, j));
        if (m(i, j) != 0.0) M_.add(d[i], d[j], m(i, j));
      }
  }
  assemble_supports(T);
  if (layout_.absorbing_length_m > 0) assemble_absorbing_ends(T);
  if (layout_.rail_damping) damped_.push_back({"rail_lateral", K_rail_, *layout_.rail_damping});
}

// Lateral pad: k (b.u)^2 / 2 with b.u = v - h_f phi - y_sleeper; roll pad on phi; sleeper on the ballast.
void FeLateralTrack::assemble_supports(const FeTrack& T) {
  const auto& sp = layout_.support;
  const double hf = layout_.rail.foot_offset_m;
  for (std::size_t s = 0; s < sleeper_dofs_.size(); ++s) {
    const int base = node_base_[T.support_rail_node(static_cast<int>(s))], sl = sleeper_dofs_[s];
    std::vector<std::pair<int, double>> b = {{base, 1.0}, {base + 2, -hf}};
    if (sl >= 0) b.emplace_back(sl, -1.0);
    for (std::size_t p = 0; p < b.size(); ++p)
      for (std::size_t q = 0; q <= p; ++q) {
        const double bb = b[p].second * b[q].second;
        K_.add(b[p].first, b[q].first, sp.pad_stiffness_N_per_m * bb);
        C_.add(b[p].first, b[q].first, sp.pad_damping_N_s_per_m * bb);
      }
    K_.add(base + 2, base + 2, sp.rotational_stiffness_N_m_per_rad);
    C_.add(base + 2, base + 2, sp.rotational_damping_N_m_s_per_rad);
    if (sl < 0) continue;
    K_.add(sl, sl, sp.ballast_stiffness_N_per_m);
    C_.add(sl, sl, sp.ballast_damping_N_s_per_m);
    M_.add(sl, sl, sp.sleeper_mass_kg);
  }
}

// As FeTrack::assemble_absorbing_ends: c'(s) = c'_max s^2 on v, times I_p / A on phi.
void FeLateralTrack::assemble_absorbing_ends(const FeTrack& T) {
  const double La = layout_.absorbing_length_m, x0 = T.x_min(), x1 = T.x_max();
  const double r2 = layout_.rail.rhoIp / layout_.rail.mass_per_m;
  const auto& x = T.rail_node_x();
  const int nn = static_cast<int>(x.size());
  for (int i = 0; i < nn; ++i) {
    const double depth = std::max(La - (x[i] - x0), La - (x1 - x[i])) / La;
    if (depth <= 0) continue;
    const bool same_left = i > 0 && T.rail_node_piece(i - 1) == T.rail_node_piece(i);
    const bool same_right = i + 1 < nn && T.rail_node_piece(i + 1) == T.rail_node_piece(i);
    const double l = 0.5 * ((same_left ? x[i] - x[i - 1] : 0.0) + (same_right ? x[i + 1] - x[i] : 0.0));
    const double c = layout_.absorbing_damping_N_s_per_m2 * depth * depth * l;
    C_.add(node_base_[i], node_base_[i], c);
    C_.add(node_base_[i] + 2, node_base_[i] + 2, c * r2);
  }
}

LateralPoint FeLateralTrack::point(double x) const {
  const RailPoint rp = vertical_->rail_point(x);
  const auto [a, b] = vertical_->rail_element_nodes(static_cast<std::size_t>(rp.element));
  LateralPoint p;
  p.element = rp.element;
  for (int c = 0; c < 4; ++c) p.dofs[c] = node_base_[a] + c, p.dofs[4 + c] = node_base_[b] + c;
  p.v.setZero();
  p.phi.setZero();
  const Eigen::Vector4d nv = bending_[rp.element].deflection_shape(rp.local_m);
  const Eigen::Vector4d nr = hermite(rp.local_m, element_length_[rp.element]);
  for (int i = 0; i < 4; ++i) {
    p.v(kBend[i]) = nv(i);
    p.phi(kRoll[i]) = nr(i);
  }
  return p;
}

std::vector<int> FeLateralTrack::outer_end_dofs(bool right) const {
  const int node = right ? static_cast<int>(node_base_.size()) - 1 : 0;
  return {node_base_[node], node_base_[node] + 1, node_base_[node] + 2, node_base_[node] + 3};
}

}  // namespace railnoise::track
