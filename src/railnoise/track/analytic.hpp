// SPDX-License-Identifier: GPL-3.0-or-later
// Analytic track models used as independent references for the FE track and for sizing:
//  - Euler-Bernoulli rail on a continuous one- or two-layer foundation (Thompson 2024, eqs. 3.5-3.47);
//  - Timoshenko rail on discrete supports by the free-rail Green's function
//    (Heckl 1995; Thompson 2024, eqs. 3.69-3.74).
// Time dependence e^{i omega t}; receptance alpha = u/F; displacement positive in the force direction.
#pragma once

#include <complex>
#include <vector>

namespace railnoise::track::analytic {

using cplx = std::complex<double>;

struct BeamProperties {
  double youngs_modulus_Pa = 210e9;
  double shear_modulus_Pa = 80.77e9;
  double density_kg_per_m3 = 7800;
  double area_m2 = 6.977e-3;
  double second_moment_m4 = 2.3379e-5;
  double shear_coefficient = 0.4;  // Timoshenko kappa
  double loss_factor = 0.0;        // hysteretic: E* = E(1 + i eta), G* = G(1 + i eta)
  double mass_per_length() const { return density_kg_per_m3 * area_m2; }
};

// One discrete support: pad (spring + dashpot + loss) -> sleeper mass -> ballast (spring + dashpot + loss) -> ground.
struct SupportProperties {
  double pad_stiffness_N_per_m = 1.3e9;
  double pad_damping_N_s_per_m = 0.0;
  double pad_loss_factor = 0.0;
  double sleeper_mass_kg = 150.0;  // per rail seat; 0 with ballast_stiffness 0 -> single layer on rigid base
  double ballast_stiffness_N_per_m = 45e6;
  double ballast_damping_N_s_per_m = 0.0;
  double ballast_loss_factor = 0.0;
  bool single_layer = false;        // true: pad on a rigid base, sleeper/ballast ignored
};

// K(omega) = kp*(kb* - Ms w^2)/(kp* + kb* - Ms w^2), k* = k(1 + i eta) + i w c. Single layer: kp*.
cplx support_dynamic_stiffness(const SupportProperties& s, double omega);

// --- Euler-Bernoulli rail on a continuous foundation -------------------------------------------
// Foundation stiffness per unit length s(omega) from support properties smeared over `spacing_m`.
cplx continuous_foundation_stiffness(const SupportProperties& s, double spacing_m, double omega);
// Wavenumber k with k^4 = (m w^2 - s)/(EI), Re k > 0, Im k < 0 (Thompson eq. 3.6 branch rule).
cplx eb_wavenumber(const BeamProperties& b, cplx foundation_stiffness_per_m, double omega);
// Receptance at distance x from a harmonic point load: -(1/(4 EI k^3)) [ i e^{-ik|x|} + e^{-k|x|} ],
// so that alpha(0) = -(1+i)/(4 EI k^3).
cplx eb_receptance(const BeamProperties& b, cplx foundation_stiffness_per_m, double omega, double x_m);
// Decay rate of the propagating wave, 8.686 |Im k| dB/m.
double eb_decay_rate_dB_per_m(const BeamProperties& b, cplx foundation_stiffness_per_m, double omega);

// --- Timoshenko rail -------------------------------------------------------------------------
struct TimoshenkoFreeWaves {
  cplx kp, kd;  // propagating and decaying (near-field) wavenumbers, Im k <= 0
  cplx Fp, Fd;  // amplitudes: g(x) = Fp e^{-i kp |x|} + Fd e^{-i kd |x|}
};
TimoshenkoFreeWaves timoshenko_free_waves(const BeamProperties& b, double omega);
// Free (unsupported, infinite) rail receptance g(x) between two points a distance x apart.
cplx timoshenko_free_receptance(const TimoshenkoFreeWaves& w, double x_m);

// Infinite Timoshenko rail on discrete supports at support_x_m[n] with properties supports[n]
// (one entry, or one per support). Returns the receptance u(x_r)/F for a force at x_force,
// for each response point x_r: solve [I + K G] u_n = g(x_n - x_F), u(x) = g(x - x_F) - sum K_n g(x - x_n) u_n.
std::vector<cplx> timoshenko_discrete_receptance(const BeamProperties& b,
                                                 const std::vector<double>& support_x_m,
                                                 const std::vector<SupportProperties>& supports,
                                                 double omega, double x_force_m,
                                                 const std::vector<double>& x_response_m);

// Pinned-pinned frequency of a span L (simply supported beam, first mode): EB and Timoshenko.
double pinned_pinned_frequency_eb_Hz(const BeamProperties& b, double span_m);
double pinned_pinned_frequency_timoshenko_Hz(const BeamProperties& b, double span_m);

// Static deflection of an infinite EB beam on a Winkler foundation of modulus k (N/m^2) under P:
// w0 = P beta / (2k), beta = (k / 4EI)^{1/4}.
double winkler_static_deflection_m(const BeamProperties& b, double foundation_modulus_N_per_m2,
                                   double load_N);

}  // namespace railnoise::track::analytic
