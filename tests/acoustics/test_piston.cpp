// SPDX-License-Identifier: GPL-3.0-or-later
// Baffled piston radiation efficiency: exact rectangular piston (1D polar form) against an
// independent 2D Cartesian quadrature of the same Rayleigh double integral, the low-frequency limit
// k²S/(2π) (derived from the Rayleigh integral), the circular piston's closed form for a circle of
// equal area (agreement in both limits) and the high-frequency limit σ → 1.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "railnoise/acoustics/sources/piston.hpp"
#include "railnoise/core/error.hpp"

namespace railnoise::acoustics {
namespace {

constexpr double pi = std::numbers::pi;
const RectangularPiston sleeper{1.25, 0.25};  // half-sleeper top, physics-and-standards.md §9
const RectangularPiston square{0.5, 0.5};

TEST(Piston, PolarFormEqualsCartesianDoubleIntegral) {
  double worst = 0.0;
  for (const auto& p : {sleeper, square})
    for (double k : {0.05, 0.5, 2.0, 5.0, 10.0, 20.0, 40.0}) {
      const double polar = rectangular_piston_efficiency(p, k);
      const int panels = 4 + static_cast<int>(k * std::max(p.length, p.width) / 2);
      const double cart = rectangular_piston_efficiency_cartesian(p, k, panels, 12);
      const double rel = std::abs(polar / cart - 1.0);
      worst = std::max(worst, rel);
      EXPECT_LT(rel, 1e-8) << "k = " << k << " a = " << p.length << " b = " << p.width;
    }
  std::printf("[piston] polar vs Cartesian: worst relative difference %.2e\n", worst);
}

TEST(Piston, LowFrequencyLimitIsK2SOver2Pi) {
  for (const auto& p : {sleeper, square}) {
    const double k = 1e-3;
    const double ratio = rectangular_piston_efficiency(p, k) / piston_low_frequency_efficiency(p.area(), k);
    EXPECT_NEAR(ratio, 1.0, 1e-6);
  }
  // The next term of sin(kR)/R = k(1 − (kR)²/6 + …) lowers σ by (k²/6)⟨R²⟩; with ⟨R²⟩ = (a² + b²)/6
  // for two uniform points in the rectangle: σ/σ₀ = 1 − k²(a² + b²)/36.
  const double k = 0.1;
  const double expected = 1.0 - k * k * (sleeper.length * sleeper.length + sleeper.width * sleeper.width) / 36.0;
  EXPECT_NEAR(rectangular_piston_efficiency(sleeper, k) / piston_low_frequency_efficiency(sleeper.area(), k),
              expected, 1e-6);
}

TEST(Piston, SquareAgreesWithEqualAreaCircleInBothLimits) {
  const double a_eq = std::sqrt(square.area() / pi);
  // Low frequency: both k²S/(2π).
  for (double k : {1e-3, 1e-2}) {
    const double r = rectangular_piston_efficiency(square, k) / circular_piston_efficiency(a_eq, k);
    EXPECT_NEAR(r, 1.0, 1e-4) << k;
  }
  // The circle's closed form reproduces the k²S/(2π) limit: 1 − J1(2x)/x = x²/2 − …
  EXPECT_NEAR(circular_piston_efficiency(a_eq, 1e-2) / piston_low_frequency_efficiency(square.area(), 1e-2), 1.0, 1e-4);
  // High frequency: both → 1 (edge oscillation decays like 1/(ka)^{3/2} for the circle).
  for (double k : {200.0, 400.0}) {
    EXPECT_NEAR(rectangular_piston_efficiency(square, k), 1.0, 0.02) << k;
    EXPECT_NEAR(circular_piston_efficiency(a_eq, k), 1.0, 0.01) << k;
  }
  std::printf("[piston] square 0.5 m vs circle a = %.4f m:", a_eq);
  for (double ka : {0.1, 0.5, 1.0, 2.0, 5.0, 10.0}) {
    const double k = ka / a_eq;
    std::printf(" ka=%.1f: %.4f/%.4f", ka, rectangular_piston_efficiency(square, k),
                circular_piston_efficiency(a_eq, k));
  }
  std::printf("\n");
}

TEST(Piston, NeverRadiatesMuchMoreThanUnity) {
  const Air air;
  for (const auto& p : {sleeper, square}) {
    double worst = 0.0, worst_f = 0.0;
    for (double f = 10.0; f <= 20000.0; f *= 1.02) {
      const double s = rectangular_piston_efficiency_at(p, f, air);
      EXPECT_GE(s, 0.0);
      if (s > worst) {
        worst = s;
        worst_f = f;
      }
    }
    EXPECT_LT(worst, 1.2);
    std::printf("[piston] %g x %g m: max σ over 10 Hz–20 kHz: %.4f at %.0f Hz\n", p.length, p.width,
                worst, worst_f);
  }
}

TEST(Piston, BandAverageOfTheLowFrequencyLaw) {
  // Below ka ≈ 0.1 σ ∝ f², so the band mean is σ₀(f) averaged: (f₂³ − f₁³)/(3(f₂ − f₁)) · σ₀(1 Hz).
  const Air air;
  const auto band = signal::make_band(signal::BandKind::third_octave, -20);  // 10 Hz band
  const double s1 = piston_low_frequency_efficiency(sleeper.area(), air.wavenumber(1.0));
  const double expected = s1 * (std::pow(band.upper, 3) - std::pow(band.lower, 3)) / (3.0 * (band.upper - band.lower));
  EXPECT_NEAR(rectangular_piston_band_efficiency(sleeper, band, air) / expected, 1.0, 2e-3);
  const auto bands = signal::make_band_set(signal::BandKind::third_octave, 20.0, 10000.0);
  const auto t0 = std::chrono::steady_clock::now();
  const auto s = rectangular_piston_band_efficiencies(sleeper, bands, air);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(s.size(), bands.size());
  std::printf("[piston] %zu band efficiencies (20 Hz–10 kHz) in %.3f s\n", s.size(), secs);
  std::printf("[piston] sleeper 1.25 x 0.25 m band σ:");
  for (std::size_t i = 0; i < s.size(); i += 3) std::printf(" %s:%.3g", bands.bands[i].label.c_str(), s[i]);
  std::printf("\n");
  EXPECT_NEAR(s.back(), 1.0, 0.05);
  // The fixed band rule against a fine adaptive average of the same σ(f).
  for (std::size_t i = 0; i < bands.size(); i += 4) {
    const auto& b = bands.bands[i];
    double ref = 0.0;
    const int m = 400;
    for (int j = 0; j < m; ++j) {
      const double f = b.lower + (j + 0.5) * (b.upper - b.lower) / m;
      ref += rectangular_piston_efficiency_at(sleeper, f, air) / m;
    }
    EXPECT_NEAR(s[i] / ref, 1.0, 1e-4) << b.label;
  }
}

TEST(Piston, RejectsBadGeometry) {
  EXPECT_THROW(rectangular_piston_efficiency({0.0, 0.2}, 1.0), InputError);
  EXPECT_THROW(rectangular_piston_efficiency({1.0, -0.2}, 1.0), InputError);
  EXPECT_THROW(rectangular_piston_efficiency(sleeper, -1.0), InputError);
  EXPECT_THROW(circular_piston_efficiency(0.0, 1.0), InputError);
}

}  // namespace
}  // namespace railnoise::acoustics
