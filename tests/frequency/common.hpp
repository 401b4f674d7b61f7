// SPDX-License-Identifier: GPL-3.0-or-later
// Shared track, wheel and contact parameters for the frequency-domain tests.
#pragma once

#include "railnoise/frequency/receptance.hpp"

#include <complex>
#include <numbers>

namespace freqtest {

using railnoise::frequency::BeamProperties;
using railnoise::frequency::SupportProperties;
using cplx = std::complex<double>;
constexpr double kPi = std::numbers::pi;
constexpr cplx kI{0.0, 1.0};

// UIC60 (physics-and-standards.md §3.5): E 210 GPa, G 81 GPa, I 3.038e-5 m^4, 60.2 kg/m,
// kappa 0.4, rail loss factor 0.02.
inline BeamProperties uic60(double eta = 0.02) {
  BeamProperties b;
  b.youngs_modulus_Pa = 210e9;
  b.shear_modulus_Pa = 81e9;
  b.density_kg_per_m3 = 7850;
  b.area_m2 = 60.2 / 7850;
  b.second_moment_m4 = 3.038e-5;
  b.shear_coefficient = 0.4;
  b.loss_factor = eta;
  return b;
}

// §3.6 rolland test track: pad 300 MN/m eta 0.25, sleeper 162 kg per rail seat, ballast 50 MN/m
// eta 1.0, spacing 0.6 m.
inline SupportProperties two_layer() {
  SupportProperties s;
  s.pad_stiffness_N_per_m = 300e6;
  s.pad_loss_factor = 0.25;
  s.sleeper_mass_kg = 162;
  s.ballast_stiffness_N_per_m = 50e6;
  s.ballast_loss_factor = 1.0;
  return s;
}

inline SupportProperties one_layer(double k = 300e6, double eta = 0.25) {
  SupportProperties s;
  s.pad_stiffness_N_per_m = k;
  s.pad_loss_factor = eta;
  s.single_layer = true;
  return s;
}

inline double omega(double f) { return 2.0 * kPi * f; }

// k with k^4 = k4 written out independently of the library: of the four roots pick the one with
// Re k > 0 and Im k < 0 (Thompson 2024 eq. 3.6 branch; physics-and-standards.md §3.1).
inline cplx eb_root_by_enumeration(cplx k4) {
  const cplx r = std::pow(k4, 0.25);
  const cplx cand[4] = {r, kI * r, -r, -kI * r};
  for (const cplx& k : cand)
    if (k.real() > 0.0 && k.imag() < 0.0) return k;
  return r;
}

}  // namespace freqtest
