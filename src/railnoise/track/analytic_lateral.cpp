// SPDX-License-Identifier: GPL-3.0-or-later
// Lateral-torsional rail: exact wave solution on a continuous foundation and the discrete-support
// Green's-function model. Derivation (docs/models.md, "Lateral and torsional rail"):
//
// Energies per metre (v, psi: lateral displacement and bending rotation of the shear centre,
// phi: roll; d = centroid above the shear centre; h_f = foot below it):
//   T = 1/2 m (v. + d phi.)^2 - 1/2 m d^2 phi.^2 + 1/2 rho I_p phi.^2 + 1/2 rho I_z psi.^2
//     (I_p about the shear centre, so the centroid's own roll inertia is rho I_p - m d^2),
//   U = 1/2 E I_z psi'^2 + 1/2 kappa G A (v' - psi)^2 + 1/2 G J phi'^2 + 1/2 E I_w phi''^2
//     + 1/2 s_y (v - h_f phi)^2 + 1/2 s_phi phi^2
// (Timoshenko lateral bending; Vlasov torsion with warping, Vlasov 1961; the coupling through the
// centroid offset and the foot support as in Wu & Thompson, JSV 1999/2000, and Thompson 2024 ch. 3).
// For u ~ e^{-i xi x} the dynamic stiffness in (V, Psi, Phi) is
//   [ kGA xi^2 - m w^2 + s_y,  -i xi kGA,                 c                                  ]
//   [ i xi kGA,                EI_z xi^2 + kGA - rho I_z w^2, 0                              ]
//   [ c,                       0,       EI_w xi^4 + GJ xi^2 - rho I_p w^2 + s_phi + s_y h_f^2 ]
// with c = -m d w^2 - s_y h_f. Eliminating Psi with B = EI_z mu + kGA - rho I_z w^2 (mu = xi^2):
//   P = kGA mu (EI_z mu - rho I_z w^2) + (s_y - m w^2) B,  R = EI_w mu^2 + GJ mu - rho I_p w^2 + s_phi + s_y h_f^2,
//   Delta = P R - c^2 B (a quartic in mu; a cubic without warping stiffness),
//   G_vv = B R / Delta, G_vphi = G_phiv = -c B / Delta, G_phiphi = P / Delta.
// Inverting the Fourier transform by residues at xi = -kappa_j (kappa_j^2 = mu_j, Im kappa_j < 0),
// as for the vertical rail (analytic.cpp): A_j = -i N(mu_j) / (2 kappa_j Delta'(mu_j)).
#include "railnoise/track/analytic_lateral.hpp"

#include <Eigen/Dense>
#include <fmt/format.h>

#include <cmath>
#include <unordered_map>
#include <numbers>
#include <string>

#include "railnoise/core/error.hpp"

namespace railnoise::track::analytic {
namespace {

constexpr cplx kI{0.0, 1.0};
using Poly = std::vector<cplx>;  // ascending coefficients in mu

void require(bool ok, const char* key, double v, const char* rule) {
  if (!ok) throw_input_error(key, fmt::format("{}", v), rule);
}
void require_positive(const char* key, double v) {
  require(v > 0.0 && std::isfinite(v), key, v, "must be a finite value > 0");
}
void require_non_negative(const char* key, double v) {
  require(v >= 0.0 && std::isfinite(v), key, v, "must be a finite value >= 0");
}

void check_beam(const LateralBeamProperties& b) {
  require_positive("rail.youngs_modulus", b.youngs_modulus_Pa);
  require_positive("rail.shear_modulus", b.shear_modulus_Pa);
  require_positive("rail.density", b.density_kg_per_m3);
  require_positive("rail.area", b.area_m2);
  require_positive("rail.lateral_second_moment", b.lateral_second_moment_m4);
  require_positive("rail.lateral_shear_coefficient", b.lateral_shear_coefficient);
  require_positive("rail.torsion_constant", b.torsion_constant_m4);
  require_non_negative("rail.warping_constant", b.warping_constant_m6);
  require_positive("rail.polar_moment", b.polar_moment_m4);
  require_non_negative("rail.loss_factor", b.loss_factor);
  require(std::isfinite(b.centroid_offset_m), "rail.centroid_height", b.centroid_offset_m, "must be finite");
  require(std::isfinite(b.foot_offset_m), "rail.shear_centre_height", b.foot_offset_m, "must be finite");
  // The roll inertia about the centroid, rho (I_p - A d^2), cannot be negative.
  require(b.polar_moment_m4 >= b.area_m2 * b.centroid_offset_m * b.centroid_offset_m,
          "rail.polar_moment", b.polar_moment_m4,
          "must be at least area * (centroid_height - shear_centre_height)^2 (the parallel-axis part)");
}

void check_omega(double omega) {
  require(std::isfinite(omega) && omega > 0.0, "frequency", omega / (2.0 * std::numbers::pi),
          "must be a finite value > 0 (a free rail has no static receptance)");
}

Poly mul(const Poly& a, const Poly& b) {
  Poly r(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
  return r;
}

Poly sub(Poly a, const Poly& b) {
  if (b.size() > a.size()) a.resize(b.size(), 0.0);
  for (std::size_t i = 0; i < b.size(); ++i) a[i] -= b[i];
  return a;
}

cplx eval(const Poly& p, cplx x) {
  cplx r = 0.0;
  for (std::size_t i = p.size(); i-- > 0;) r = r * x + p[i];
  return r;
}

// Drops vanishing leading coefficients (E I_w = 0 leaves a cubic).
void trim(Poly& p) {
  while (p.size() > 1 && std::abs(p.back()) == 0.0) p.pop_back();
}

// Roots of p by the eigenvalues of the companion matrix of p(s nu)/(lead s^n) (s scales the roots
// to order one), each polished by Newton steps on p itself.
std::vector<cplx> roots(const Poly& p) {
  const int n = static_cast<int>(p.size()) - 1;
  RAILNOISE_ASSERT(n >= 1, "lateral-torsional dispersion polynomial of degree 0");
  const double s = std::pow(std::abs(p[0] / p[n]), 1.0 / n);
  Eigen::MatrixXcd C = Eigen::MatrixXcd::Zero(n, n);
  for (int i = 1; i < n; ++i) C(i, i - 1) = 1.0;
  for (int i = 0; i < n; ++i) C(i, n - 1) = -p[i] * std::pow(s, i - n) / p[n];
  const Eigen::VectorXcd ev = Eigen::ComplexEigenSolver<Eigen::MatrixXcd>(C, false).eigenvalues();
  Poly dp(n);
  for (int i = 1; i <= n; ++i) dp[i - 1] = static_cast<double>(i) * p[i];
  std::vector<cplx> r;
  for (int i = 0; i < n; ++i) {
    cplx x = ev(i) * s;
    for (int it = 0; it < 3; ++it) {
      const cplx d = eval(dp, x);
      if (d == cplx(0.0, 0.0)) break;
      x -= eval(p, x) / d;
    }
    r.push_back(x);
  }
  return r;
}

cplx outgoing_sqrt(cplx k2) {
  cplx k = std::sqrt(k2);
  if (k.imag() > 0.0) k = -k;
  return k;
}

}  // namespace

std::array<cplx, 2> lateral_support_dynamic_stiffness(const LateralSupportProperties& s, double omega) {
  require_positive("track.support.lateral_pad_stiffness", s.lateral_pad_stiffness_N_per_m);
  require_non_negative("track.support.lateral_pad_damping", s.lateral_pad_damping_N_s_per_m);
  require_non_negative("track.support.rotational_pad_stiffness", s.rotational_pad_stiffness_N_m_per_rad);
  require_non_negative("track.support.rotational_pad_damping", s.rotational_pad_damping_N_m_s_per_rad);
  const cplx loss(1.0, s.pad_loss_factor);
  const cplx kp = s.lateral_pad_stiffness_N_per_m * loss + kI * omega * s.lateral_pad_damping_N_s_per_m;
  const cplx kr = s.rotational_pad_stiffness_N_m_per_rad * loss +
                  kI * omega * s.rotational_pad_damping_N_m_s_per_rad;
  if (s.rigid_sleeper) return {kp, kr};
  require_non_negative("track.support.sleeper_mass", s.sleeper_mass_kg);
  require_positive("track.support.lateral_ballast_stiffness", s.ballast_stiffness_N_per_m);
  const cplx kb = s.ballast_stiffness_N_per_m * cplx(1.0, s.ballast_loss_factor) +
                  kI * omega * s.ballast_damping_N_s_per_m;
  const double mw2 = s.sleeper_mass_kg * omega * omega;
  // Pad in series with (lateral ballast - sleeper inertia), as the vertical two-layer support.
  return {kp * (kb - mw2) / (kp + kb - mw2), kr};
}

std::array<cplx, 2> lateral_continuous_foundation(const LateralSupportProperties& s, double spacing_m,
                                                  double omega) {
  require_positive("track.sleeper_spacing", spacing_m);
  const auto K = lateral_support_dynamic_stiffness(s, omega);
  return {K[0] / spacing_m, K[1] / spacing_m};
}

Mat2 LateralWaves::receptance(double x_m) const {
  const double ax = std::abs(x_m);
  Mat2 g;
  for (std::size_t j = 0; j < wavenumbers.size(); ++j) {
    const cplx e = std::exp(-kI * wavenumbers[j] * ax);
    g.vv += amplitudes[j].vv * e;
    g.vp += amplitudes[j].vp * e;
    g.pv += amplitudes[j].pv * e;
    g.pp += amplitudes[j].pp * e;
  }
  return g;
}

LateralWaves lateral_torsional_waves(const LateralBeamProperties& b, cplx sy, cplx sphi, double omega) {
  check_beam(b);
  check_omega(omega);
  const cplx loss(1.0, b.loss_factor);
  const cplx EIz = b.youngs_modulus_Pa * loss * b.lateral_second_moment_m4;
  const cplx EIw = b.youngs_modulus_Pa * loss * b.warping_constant_m6;
  const cplx GJ = b.shear_modulus_Pa * loss * b.torsion_constant_m4;
  const cplx kGA = b.lateral_shear_coefficient * b.shear_modulus_Pa * loss * b.area_m2;
  const double w2 = omega * omega, m = b.mass_per_length(), rho = b.density_kg_per_m3;
  const double hf = b.foot_offset_m;
  const Poly B{kGA - rho * b.lateral_second_moment_m4 * w2, EIz};
  const Poly P = sub(mul(Poly{0.0, kGA}, Poly{-rho * b.lateral_second_moment_m4 * w2, EIz}),
                     mul(Poly{m * w2 - sy}, B));
  Poly R{-rho * b.polar_moment_m4 * w2 + sphi + sy * hf * hf, GJ, EIw};
  trim(R);
  const cplx c = -m * b.centroid_offset_m * w2 - sy * hf;
  Poly D = sub(mul(P, R), mul(Poly{c * c}, B));
  trim(D);
  const std::vector<cplx> mu = roots(D);
  const Poly BR = mul(B, R);
  LateralWaves w;
  for (std::size_t j = 0; j < mu.size(); ++j) {
    cplx dD = D.back();  // Delta'(mu_j) = lead prod_{k != j} (mu_j - mu_k)
    for (std::size_t k = 0; k < mu.size(); ++k)
      if (k != j) dD *= mu[j] - mu[k];
    const cplx kappa = outgoing_sqrt(mu[j]);
    if (dD == cplx(0.0, 0.0) || kappa == cplx(0.0, 0.0))
      throw NumericalError("lateral-torsional rail: coincident or zero wavenumbers (add damping)");
    const cplx f = -kI / (2.0 * kappa * dD);
    const cplx gvp = -c * eval(B, mu[j]) * f;
    w.wavenumbers.push_back(kappa);
    w.amplitudes.push_back(Mat2{eval(BR, mu[j]) * f, gvp, gvp, eval(P, mu[j]) * f});
  }
  return w;
}

namespace {

// The discrete-support solve for several load positions at once (one factorisation): the support
// displacements U (2 per support, 2 columns per load), and the pieces to evaluate the response.
struct LateralDiscreteSolve {
  LateralWaves g;
  std::vector<double> xs, xF;
  std::vector<Eigen::Matrix2cd> K;
  Eigen::MatrixXcd U;
  std::unordered_map<long long, Eigen::Matrix2cd> memo;
  // The supports are usually evenly spaced: the matrix needs G at few distinct separations.
  Eigen::Matrix2cd G(double x) {
    const long long key = std::llround(x * 1e9);  // separations equal to 1 nm share one value
    if (const auto it = memo.find(key); it != memo.end()) return it->second;
    const Mat2 m = g.receptance(x);
    Eigen::Matrix2cd r;
    r << m.vv, m.vp, m.pv, m.pp;
    memo.emplace(key, r);
    return r;
  }
  Mat2 response(double x, std::size_t load) {
    Eigen::Matrix2cd r = G(x - xF[load]);
    for (std::size_t j = 0; j < xs.size(); ++j)
      r -= G(x - xs[j]) * K[j] * U.block<2, 2>(static_cast<Eigen::Index>(2 * j), static_cast<Eigen::Index>(2 * load));
    return Mat2{r(0, 0), r(0, 1), r(1, 0), r(1, 1)};
  }
};

LateralDiscreteSolve solve_lateral_discrete(const LateralBeamProperties& b, const std::vector<double>& xs,
                                            const std::vector<LateralSupportProperties>& supports, double omega,
                                            const std::vector<double>& xF) {
  const std::size_t n = xs.size();
  if (supports.size() != 1 && supports.size() != n)
    throw_input_error("track.supports", fmt::format("{}", supports.size()),
                      fmt::format("give one support description or one per support position ({})", n));
  LateralDiscreteSolve s{lateral_torsional_waves(b, 0.0, 0.0, omega), xs, xF, {}, {}, {}};
  const double hf = b.foot_offset_m;
  // Support stiffness in (v, phi): S^T diag(K_y, K_phi) S with S = [[1, -h_f], [0, 1]].
  s.K.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const auto k = lateral_support_dynamic_stiffness(supports.size() == 1 ? supports[0] : supports[j], omega);
    s.K[j] << k[0], -hf * k[0], -hf * k[0], hf * hf * k[0] + k[1];
  }
  // u_m + sum_n G(x_m - x_n) K_n u_n = G(x_m - x_F), for both unit loads (columns) of every load.
  const auto N = static_cast<Eigen::Index>(2 * n), nl = static_cast<Eigen::Index>(2 * xF.size());
  s.U = Eigen::MatrixXcd::Zero(N, nl);
  if (n == 0) return s;
  Eigen::MatrixXcd M = Eigen::MatrixXcd::Identity(N, N);
  Eigen::MatrixXcd rhs(N, nl);
  for (std::size_t i = 0; i < n; ++i) {
    const auto ii = static_cast<Eigen::Index>(2 * i);
    for (std::size_t l = 0; l < xF.size(); ++l) rhs.block<2, 2>(ii, static_cast<Eigen::Index>(2 * l)) = s.G(xs[i] - xF[l]);
    for (std::size_t j = 0; j < n; ++j) M.block<2, 2>(ii, static_cast<Eigen::Index>(2 * j)) += s.G(xs[i] - xs[j]) * s.K[j];
  }
  s.U = Eigen::PartialPivLU<Eigen::MatrixXcd>(M).solve(rhs);
  if (!s.U.allFinite()) throw NumericalError("lateral-torsional discrete-support solve produced non-finite values");
  return s;
}

}  // namespace

std::vector<Mat2> lateral_torsional_discrete_receptance(
    const LateralBeamProperties& b, const std::vector<double>& xs,
    const std::vector<LateralSupportProperties>& supports, double omega, double xF,
    const std::vector<double>& x_r) {
  LateralDiscreteSolve s = solve_lateral_discrete(b, xs, supports, omega, {xF});
  std::vector<Mat2> out;
  for (double x : x_r) out.push_back(s.response(x, 0));
  return out;
}

std::vector<std::vector<Mat2>> lateral_torsional_discrete_responses(
    const LateralBeamProperties& b, const std::vector<double>& xs,
    const std::vector<LateralSupportProperties>& supports, double omega, const std::vector<double>& xF,
    const std::vector<std::vector<double>>& x_r) {
  LateralDiscreteSolve s = solve_lateral_discrete(b, xs, supports, omega, xF);
  std::vector<std::vector<Mat2>> out(xF.size());
  for (std::size_t l = 0; l < xF.size(); ++l)
    for (double x : x_r.at(l)) out[l].push_back(s.response(x, l));
  return out;
}

std::vector<Mat2> lateral_torsional_discrete_point_receptances(
    const LateralBeamProperties& b, const std::vector<double>& xs,
    const std::vector<LateralSupportProperties>& supports, double omega, const std::vector<double>& xF) {
  LateralDiscreteSolve s = solve_lateral_discrete(b, xs, supports, omega, xF);
  std::vector<Mat2> out;
  for (std::size_t l = 0; l < xF.size(); ++l) out.push_back(s.response(xF[l], l));
  return out;
}

}  // namespace railnoise::track::analytic
