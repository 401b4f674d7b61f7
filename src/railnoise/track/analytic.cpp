// SPDX-License-Identifier: GPL-3.0-or-later
// Analytic track references.
//  - Euler-Bernoulli rail on a continuous foundation: D. J. Thompson, Railway Noise and Vibration,
//    2nd ed. (2024), ch. 3 (eqs. 3.5-3.47, as cited by the rolland reference implementation and
//    /work/shared/reference/physics-and-standards.md §3.1); derived here as the closed-form Fourier
//    inversion of E*I u'''' + (s - m w^2) u = F delta(x).
//  - Timoshenko rail on discrete supports: M. A. Heckl, "Railway noise - can random sleeper
//    spacings help?", Acustica 81 (1995) 559-564, and Thompson (2024) eqs. 3.69-3.74: the free
//    rail Green's function plus the support reactions, solved as an N x N system.
//  - Pinned-pinned frequencies: simply supported span, first mode (wavenumber pi/L) in the EB and
//    Timoshenko dispersion relations.
// Time dependence e^{i w t}: an outgoing or decaying wave e^{-ikx} (x > 0) needs Im k <= 0, and
// Re k > 0 for a lossless propagating wave (the limit of vanishing damping).
#include "railnoise/track/analytic.hpp"

#include "railnoise/core/error.hpp"

#include <Eigen/Dense>
#include <fmt/format.h>

#include <cmath>
#include <unordered_map>
#include <numbers>
#include <string>

namespace railnoise::track::analytic {
namespace {

constexpr cplx kI{0.0, 1.0};

[[noreturn]] void input_error(const std::string& key, double value, const std::string& rule) {
  throw_input_error(key, fmt::format("{}", value), rule);
}

void require_positive(const char* key, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) input_error(key, v, "must be a finite value > 0");
}

void require_non_negative(const char* key, double v) {
  if (!(v >= 0.0) || !std::isfinite(v)) input_error(key, v, "must be a finite value >= 0");
}

void check_bending(const BeamProperties& b) {
  require_positive("rail.youngs_modulus", b.youngs_modulus_Pa);
  require_positive("rail.density", b.density_kg_per_m3);
  require_positive("rail.area", b.area_m2);
  require_positive("rail.second_moment", b.second_moment_m4);
  require_non_negative("rail.loss_factor", b.loss_factor);
}

void check_timoshenko(const BeamProperties& b) {
  check_bending(b);
  require_positive("rail.shear_modulus", b.shear_modulus_Pa);
  require_positive("rail.shear_coefficient", b.shear_coefficient);
}

void check_omega(double omega, bool allow_zero) {
  if (!std::isfinite(omega) || omega < 0.0 || (!allow_zero && omega == 0.0))
    input_error("frequency", omega / (2.0 * std::numbers::pi),
                allow_zero ? "the frequency must be a finite value >= 0"
                           : "the frequency must be a finite value > 0 (a free rail has no "
                             "static receptance)");
}

// Complex bending stiffness E(1 + i eta) I.
cplx complex_EI(const BeamProperties& b) {
  return b.youngs_modulus_Pa * cplx(1.0, b.loss_factor) * b.second_moment_m4;
}

// Square root with the radiation branch: Im k <= 0; for a real positive argument k > 0.
cplx radiating_sqrt(cplx k2) {
  cplx k = std::sqrt(k2);  // principal: Re >= 0
  if (k.imag() > 0.0) k = -k;
  return k;
}

}  // namespace

cplx support_dynamic_stiffness(const SupportProperties& s, double omega) {
  // Complex spring k(1 + i eta) + i w c for pad and ballast (reference §3.1/§3.2).
  const cplx kp = s.pad_stiffness_N_per_m * cplx(1.0, s.pad_loss_factor) +
                  kI * omega * s.pad_damping_N_s_per_m;
  const bool rigid_base = s.single_layer ||
                          (s.sleeper_mass_kg == 0.0 && s.ballast_stiffness_N_per_m == 0.0 &&
                           s.ballast_damping_N_s_per_m == 0.0);
  if (rigid_base) return kp;
  const cplx kb = s.ballast_stiffness_N_per_m * cplx(1.0, s.ballast_loss_factor) +
                  kI * omega * s.ballast_damping_N_s_per_m;
  const double ms_w2 = s.sleeper_mass_kg * omega * omega;
  // Pad in series with (ballast - sleeper inertia): K = kp (kb - Ms w^2)/(kp + kb - Ms w^2).
  return kp * (kb - ms_w2) / (kp + kb - ms_w2);
}

cplx continuous_foundation_stiffness(const SupportProperties& s, double spacing_m, double omega) {
  require_positive("track.sleeper_spacing", spacing_m);
  // K is homogeneous of degree one in (kp, cp, kb, cb, Ms), so smearing every support parameter
  // over the spacing (reference §3.1, double-layer foundation) equals K(w)/spacing.
  return support_dynamic_stiffness(s, omega) / spacing_m;
}

cplx eb_wavenumber(const BeamProperties& b, cplx foundation_stiffness_per_m, double omega) {
  check_bending(b);
  check_omega(omega, true);
  // Thompson (2024) eq. 3.6: k^4 = (m w^2 - s)/(E* I).
  const cplx k4 = (b.mass_per_length() * omega * omega - foundation_stiffness_per_m) / complex_EI(b);
  // Of the four roots |k4|^{1/4} e^{i(theta + 2 pi n)/4}, take the one with arg in (-pi/2, 0]:
  // Re k > 0, Im k < 0 (decaying outgoing wave); lossless below cut-on (theta = pi) this is
  // |k| e^{-i pi/4}, lossless above cut-on (theta = 0) it is the real positive root.
  const double theta = std::arg(k4);
  const double phi = theta > 0.0 ? 0.25 * theta - 0.5 * std::numbers::pi : 0.25 * theta;
  return std::polar(std::pow(std::abs(k4), 0.25), phi);
}

cplx eb_receptance(const BeamProperties& b, cplx foundation_stiffness_per_m, double omega,
                   double x_m) {
  const cplx k = eb_wavenumber(b, foundation_stiffness_per_m, omega);
  if (k == cplx(0.0, 0.0))
    throw NumericalError(
        "Euler-Bernoulli receptance is unbounded: zero wavenumber (a free rail at 0 Hz, or a "
        "lossless rail exactly at its cut-on frequency; add damping)");
  // Residues of u(xi) = F / (E*I (xi^4 - k^4)) at xi = -k (propagating) and xi = -ik (near
  // field), both in the upper half plane for x > 0:
  // alpha(x) = -1/(4 E*I k^3) [ i e^{-ik|x|} + e^{-k|x|} ]  (reference §3.1: the mobility is
  // Y = i w alpha = w/(4 EI k^3) [e^{-ik|x|} - i e^{-k|x|}]).
  const double ax = std::abs(x_m);
  return -(kI * std::exp(-kI * k * ax) + std::exp(-k * ax)) / (4.0 * complex_EI(b) * k * k * k);
}

double eb_decay_rate_dB_per_m(const BeamProperties& b, cplx foundation_stiffness_per_m,
                              double omega) {
  // |e^{-ikx}| = e^{Im k x}: 20 log10(e) |Im k| = 8.686 |Im k| dB/m.
  const cplx k = eb_wavenumber(b, foundation_stiffness_per_m, omega);
  return 20.0 / std::numbers::ln10 * std::abs(k.imag());
}

TimoshenkoFreeWaves timoshenko_free_waves(const BeamProperties& b, double omega) {
  check_timoshenko(b);
  check_omega(omega, false);
  const cplx loss(1.0, b.loss_factor);
  const cplx Es = b.youngs_modulus_Pa * loss;
  const cplx kGA = b.shear_coefficient * b.shear_modulus_Pa * loss * b.area_m2;
  const cplx EI = Es * b.second_moment_m4;
  const double rho = b.density_kg_per_m3;
  const double m = b.mass_per_length();
  const double w2 = omega * omega;

  // Fourier transform of the Timoshenko equations
  //   -m w^2 w - kGA (w'' - psi') = F delta(x),  -rho I w^2 psi - EI psi'' - kGA (w' - psi) = 0
  // gives W(xi) = F (xi^2 + c1) / (kGA (xi^4 + c2 xi^2 + c3)) with (reference §3.2)
  const cplx c1 = kGA / EI - rho * w2 / Es;
  const cplx c2 = -m * w2 / kGA - rho * w2 / Es;
  const cplx c3 = (m * w2 / EI) * (rho * w2 * b.second_moment_m4 / kGA - 1.0);

  // Roots in xi^2. The discriminant c2^2 - 4 c3 = w^4 (m/kGA - rho/E)^2 + 4 m w^2/EI is positive
  // for a lossless rail, so the principal square root is continuous. mu_p = (-c2 + disc)/2 has no
  // cancellation; mu_d follows from mu_p mu_d = c3 (no cancellation near the cut-off where c3 = 0).
  const cplx disc = std::sqrt(c2 * c2 - 4.0 * c3);
  const cplx mu_p = 0.5 * (-c2 + disc);
  const cplx mu_d = c3 / mu_p;

  TimoshenkoFreeWaves w;
  // Branches: Im k <= 0 and, for a real k^2 > 0, k > 0. Below the cut-off
  // f_c = sqrt(kGA/(rho I))/(2 pi), mu_d < 0 and k_d = -i sqrt|mu_d| (near field); above it mu_d > 0
  // and k_d is a second propagating wave with k_d > 0. (The rule "k_d = -sqrt(k_d^2)" would give
  // an incoming wave there.)
  w.kp = radiating_sqrt(mu_p);
  w.kd = radiating_sqrt(mu_d);

  // Residues at xi = -k (upper half plane for x > 0): with P'(xi) = 4 xi^3 + 2 c2 xi,
  //   F_k = (-i/kGA) (k^2 + c1)/(4 k^3 + 2 c2 k)   (reference §3.2; Heckl 1995 eq. 2b lacks the
  // leading minus sign, as noted in rolland's tsb_analytical.py). 4k^3 + 2 c2 k = 2k (2 mu + c2) = +2k disc for k_p and -2k disc for k_d.
  w.Fp = (-kI / kGA) * (mu_p + c1) / (2.0 * w.kp * disc);
  w.Fd = (-kI / kGA) * (mu_d + c1) / (-2.0 * w.kd * disc);
  return w;
}

cplx timoshenko_free_receptance(const TimoshenkoFreeWaves& w, double x_m) {
  const double ax = std::abs(x_m);
  return w.Fp * std::exp(-kI * w.kp * ax) + w.Fd * std::exp(-kI * w.kd * ax);
}

std::vector<cplx> timoshenko_discrete_receptance(const BeamProperties& b,
                                                 const std::vector<double>& support_x_m,
                                                 const std::vector<SupportProperties>& supports,
                                                 double omega, double x_force_m,
                                                 const std::vector<double>& x_response_m) {
  const std::size_t n = support_x_m.size();
  if (supports.size() != 1 && supports.size() != n)
    input_error("track.supports", static_cast<double>(supports.size()),
                fmt::format("give one support description or one per support position ({})", n));
  const TimoshenkoFreeWaves w = timoshenko_free_waves(b, omega);

  std::vector<cplx> K(n);
  for (std::size_t j = 0; j < n; ++j)
    K[j] = support_dynamic_stiffness(supports.size() == 1 ? supports[0] : supports[j], omega);

  // Rail displacement under the unit load and the support reactions -K_n u_n:
  //   u(x) = g(x - x_F) - sum_n K_n g(x - x_n) u_n,
  // collocated at the supports: sum_n [delta_mn + g(x_m - x_n) K_n] u_n = g(x_m - x_F)
  // (Heckl 1995; reference §3.2).
  // The supports are usually evenly spaced: the matrix needs g at few distinct separations.
  std::unordered_map<long long, cplx> memo;
  auto g_between = [&](double x) {
    const long long key = std::llround(x * 1e9);  // separations equal to 1 nm share one value
    if (const auto it = memo.find(key); it != memo.end()) return it->second;
    return memo.emplace(key, timoshenko_free_receptance(w, x)).first->second;
  };
  Eigen::VectorXcd u(static_cast<Eigen::Index>(n));
  if (n > 0) {
    Eigen::MatrixXcd M(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    Eigen::VectorXcd rhs(static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < n; ++i) {
      const auto ii = static_cast<Eigen::Index>(i);
      rhs(ii) = timoshenko_free_receptance(w, support_x_m[i] - x_force_m);
      for (std::size_t j = 0; j < n; ++j) {
        M(ii, static_cast<Eigen::Index>(j)) =
            g_between(support_x_m[i] - support_x_m[j]) * K[j] +
            (i == j ? 1.0 : 0.0);
      }
    }
    u = Eigen::PartialPivLU<Eigen::MatrixXcd>(M).solve(rhs);
    if (!u.allFinite())
      throw NumericalError("Timoshenko discrete-support solve produced non-finite displacements");
  }

  std::vector<cplx> out;
  out.reserve(x_response_m.size());
  for (double x : x_response_m) {
    cplx r = timoshenko_free_receptance(w, x - x_force_m);
    for (std::size_t j = 0; j < n; ++j)
      r -= K[j] * timoshenko_free_receptance(w, x - support_x_m[j]) * u(static_cast<Eigen::Index>(j));
    out.push_back(r);
  }
  return out;
}

double pinned_pinned_frequency_eb_Hz(const BeamProperties& b, double span_m) {
  check_bending(b);
  require_positive("track.sleeper_spacing", span_m);
  // w = (pi/L)^2 sqrt(EI/m)  =>  f = pi/(2 L^2) sqrt(EI/m).
  return std::numbers::pi / (2.0 * span_m * span_m) *
         std::sqrt(b.youngs_modulus_Pa * b.second_moment_m4 / b.mass_per_length());
}

double pinned_pinned_frequency_timoshenko_Hz(const BeamProperties& b, double span_m) {
  check_timoshenko(b);
  require_positive("track.sleeper_spacing", span_m);
  // The Timoshenko dispersion relation at xi = q = pi/L (simply supported span: w = 0, psi' = 0
  // at the ends, w ~ sin(qx), psi ~ cos(qx)):
  //   (rho I m/kGA) w^4 - [m + rho I q^2 + EI q^2 m/kGA] w^2 + EI q^4 = 0;
  // the smaller root is the flexural mode, taken as 2c/(b + sqrt(b^2 - 4ac)) (no cancellation).
  const double q = std::numbers::pi / span_m;
  const double m = b.mass_per_length();
  const double EI = b.youngs_modulus_Pa * b.second_moment_m4;
  const double rhoI = b.density_kg_per_m3 * b.second_moment_m4;
  const double kGA = b.shear_coefficient * b.shear_modulus_Pa * b.area_m2;
  const double qa = rhoI * m / kGA;
  const double qb = m + rhoI * q * q + EI * q * q * m / kGA;
  const double qc = EI * q * q * q * q;
  const double w2 = 2.0 * qc / (qb + std::sqrt(qb * qb - 4.0 * qa * qc));
  return std::sqrt(w2) / (2.0 * std::numbers::pi);
}

double winkler_static_deflection_m(const BeamProperties& b, double foundation_modulus_N_per_m2,
                                   double load_N) {
  check_bending(b);
  require_positive("track.foundation_modulus", foundation_modulus_N_per_m2);
  // Hetenyi (1946): w0 = P beta/(2k), beta = (k/(4EI))^{1/4}.
  const double beta = std::pow(
      foundation_modulus_N_per_m2 / (4.0 * b.youngs_modulus_Pa * b.second_moment_m4), 0.25);
  return load_N * beta / (2.0 * foundation_modulus_N_per_m2);
}

}  // namespace railnoise::track::analytic
