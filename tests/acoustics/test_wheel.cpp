// SPDX-License-Identifier: GPL-3.0-or-later
// Wheel radiation efficiencies (sphere/disk-based models), directivity and sound power.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "railnoise/acoustics/sources/directivity.hpp"
#include "railnoise/acoustics/sources/piston.hpp"
#include "railnoise/acoustics/sources/power.hpp"
#include "railnoise/acoustics/sources/wheel.hpp"
#include "railnoise/core/error.hpp"

namespace railnoise::acoustics {
namespace {

constexpr double pi = std::numbers::pi;

TEST(Wheel, SphereModeSeriesReproducesClosedForms) {
  for (double ka : {0.01, 0.1, 0.5, 1.0, 2.0, 5.0, 20.0}) {
    EXPECT_NEAR(sphere_mode_efficiency(0, ka) / pulsating_sphere_efficiency(ka), 1.0, 1e-10) << ka;
    EXPECT_NEAR(sphere_mode_efficiency(1, ka) / oscillating_sphere_efficiency(ka), 1.0, 1e-10) << ka;
  }
  // Higher orders radiate less at a given ka below cut-on, all → 1 at high ka.
  EXPECT_LT(sphere_mode_efficiency(3, 1.0), sphere_mode_efficiency(2, 1.0));
  EXPECT_NEAR(sphere_mode_efficiency(3, 200.0), 1.0, 1e-3);
}

TEST(Wheel, LowFrequencyLimitsOfTheModeFamilies) {
  const WheelGeometry w;  // R = 0.46 m, b = 0.135 m
  const Air air;
  const double f = 5.0, k = air.wavenumber(f);
  // Radial: compact monopole of area A_R: σ → k² A_R/(4π).
  EXPECT_NEAR(wheel_radiation_efficiency(w, WheelModeFamily::radial, f, air) / (k * k * w.radial_area() / (4 * pi)),
              1.0, 1e-3);
  // Axial: rigid disk (added mass 8ρR³/3): σ → 8 (kR)⁴/(27π²) on both faces 2πR².
  const double kr = k * w.radius;
  EXPECT_NEAR(wheel_radiation_efficiency(w, WheelModeFamily::axial, f, air) / (8 * std::pow(kr, 4) / (27 * pi * pi)),
              1.0, 1e-3);
  // Point dipole power W = ρ c k⁴ |M|²/(24π) with M = 2πa³U reproduces the oscillating sphere's
  // low-frequency σ = (ka)⁴/4 (consistency of the formula used for the disk).
  const double a = 0.2, ka = 1e-2, kk = ka / a, U = 1.0;
  const double m = 2 * pi * a * a * a * U;
  // Normal velocity U cos θ on the sphere: S⟨v_n²⟩ = 4πa² · ½U² · ⟨cos²θ⟩ = (2π/3) a² U² (bem.md §3.2).
  const double sigma = (std::pow(kk, 4) * m * m / (24 * pi)) / (4 * pi * a * a * 0.5 * U * U / 3.0);
  EXPECT_NEAR(sigma / oscillating_sphere_efficiency(ka), 1.0, 1e-6);
}

TEST(Wheel, EfficienciesTendToOneAndStayBelowUnity) {
  const WheelGeometry w;
  const Air air;
  for (auto fam : {WheelModeFamily::radial, WheelModeFamily::axial}) {
    double prev = 0.0;
    for (double f = 10; f < 20000; f *= 1.1) {
      const double s = wheel_radiation_efficiency(w, fam, f, air);
      EXPECT_LE(s, 1.0);
      EXPECT_GE(s, prev);  // monotonic
      prev = s;
    }
    EXPECT_NEAR(wheel_radiation_efficiency(w, fam, 10000, air), 1.0, 1e-3);
  }
  const auto bands = signal::make_band_set(signal::BandKind::third_octave, 50, 5000);
  const auto rad = wheel_band_efficiencies(w, WheelModeFamily::radial, bands, air);
  const auto ax = wheel_band_efficiencies(w, WheelModeFamily::axial, bands, air);
  std::printf("[wheel] band σ radial/axial:");
  for (std::size_t i = 0; i < bands.size(); i += 3)
    std::printf(" %s:%.3g/%.3g", bands.bands[i].label.c_str(), rad[i], ax[i]);
  std::printf("\n");
}

TEST(Directivity, FunctionsAndPowerNormalisation) {
  EXPECT_DOUBLE_EQ(directivity_amplitude(SourceKind::monopole, 0.3), 1.0);
  EXPECT_DOUBLE_EQ(directivity_amplitude(SourceKind::dipole, 0.3), 0.3);
  // Mean of the intensity factor over the sphere = 1: (1/2)∫_{-1}^{1} Q(μ) dμ.
  for (auto kind : {SourceKind::monopole, SourceKind::dipole}) {
    double s = 0.0;
    const int n = 2000;
    for (int i = 0; i < n; ++i) {
      const double mu = -1.0 + (i + 0.5) * 2.0 / n;
      s += directivity_intensity_factor(kind, mu) * 2.0 / n;
    }
    EXPECT_NEAR(0.5 * s, 1.0, 1e-6);
  }
}

TEST(Power, SoundPowerAndBandVectors) {
  EXPECT_DOUBLE_EQ(sound_power(415.0, 0.5, 2.0, 1e-6), 415.0 * 0.5 * 2.0 * 1e-6);
  EXPECT_NEAR(sound_power_level_db(1e-12), 0.0, 1e-12);
  const std::vector<double> s{0.1, 1.0}, v{1e-6, 4e-6};
  const auto w = sound_power_bands(400.0, s, 0.3, v);
  EXPECT_DOUBLE_EQ(w[1], 400.0 * 1.0 * 0.3 * 4e-6);
  EXPECT_THROW(sound_power_bands(400.0, s, 0.3, std::vector<double>{1.0}), InputError);
  EXPECT_THROW(sound_power(400.0, -0.1, 0.3, 1.0), InputError);
}

// Energy: a sleeper (rigid baffled piston, mass m on a ballast spring-damper) driven by a harmonic
// force radiates W = ρcσS⟨v²⟩, never more than the mechanical input power ½Re(F v*). The piston
// equation includes the radiation resistance ρcSσ, so the input power is ½|v|²(c + ρcSσ).
TEST(Power, RadiatedPowerNeverExceedsMechanicalInputPower) {
  const RectangularPiston p{1.25, 0.25};
  const Air air;
  const double mass = 120.0, stiffness = 100e6, damping = 50e3, force = 1000.0;
  const auto bands = signal::make_band_set(signal::BandKind::third_octave, 20, 10000);
  double max_ratio = 0.0;
  for (const auto& b : bands.bands) {
    const double f = b.centre, w = 2 * pi * f;
    const double sigma = rectangular_piston_efficiency_at(p, f, air);
    const double r_rad = air.impedance() * p.area() * sigma;
    const std::complex<double> z(damping + r_rad, w * mass - stiffness / w);  // F = Z v (e^{−iωt}: sign of Im irrelevant for |v|)
    const std::complex<double> v = force / z;
    const double p_in = 0.5 * std::real(force * std::conj(v));
    const double w_rad = sound_power(air.impedance(), sigma, p.area(), 0.5 * std::norm(v));
    EXPECT_LE(w_rad, p_in * (1 + 1e-12)) << f;
    max_ratio = std::max(max_ratio, w_rad / p_in);
  }
  std::printf("[power] sleeper piston: max W_rad/P_in over 20 Hz–10 kHz = %.4f\n", max_ratio);
}

}  // namespace
}  // namespace railnoise::acoustics
