// SPDX-License-Identifier: GPL-3.0-or-later
// Seed 001 pass-by model: eq. 8 (line source formula) against direct numerical integration of
// eqs. 6–7, eq. 10 against the point-source integral, eq. 11 composition, pass-by histories.
//
// Assumption behind eq. 8: the t-integral of eq. 7 covers the whole passage (∫_{−∞}^{∞}). With a
// finite window T the exact ratio eq.7/eq.8 is passby_time_window_factor(); here T is chosen so
// that V T/2 − L/2 = 60 d (ratio ≥ 0.989, −0.05 dB) for short (L ≪ d), comparable and long
// (L ≫ d) sources: eq. 8 needs no assumption on L/d.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "railnoise/acoustics/propagation/spreading.hpp"
#include "railnoise/acoustics/sources/passby.hpp"
#include "railnoise/core/error.hpp"

namespace railnoise::acoustics {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double rho_c = 420.0;  // seed 001

double db(double ratio) { return 10.0 * std::log10(ratio); }

struct Case {
  double length, distance, speed;
};

TEST(Passby, LineSourceFormulaEqualsDirectIntegrationOfEqs6And7) {
  const double sigma = 0.8, v2 = 1e-6;  // σ_r, ⟨v̄²⟩ (1 mm/s rms)
  const double h = rail_radiating_width(0.070, 0.150);  // 54E1-like head and foot widths
  const double w = line_power_per_length(sigma, rho_c, h, v2);
  for (const Case c : {Case{0.6, 7.5, 41.67}, Case{20.0, 7.5, 41.67}, Case{100.0, 1.5, 27.78},
                       Case{10.0, 0.03, 27.78}}) {
    const double duration = 2.0 * (0.5 * c.length + 60.0 * c.distance) / c.speed;
    const PassbyGeometry g{c.distance, c.speed, duration};
    const double eq8 = line_source_passby_mean_square(sigma, rho_c, c.length * h, v2, g);
    const LineSourceProfile src{c.length, {w}};
    const double direct = line_source_passby_mean_square_direct(src, rho_c, g);
    const double err = db(direct / eq8);
    std::printf("[passby] L=%g d=%g V=%g T=%.3g: eq.8 vs direct %.4f dB (window factor %.5f)\n",
                c.length, c.distance, c.speed, duration, err,
                passby_time_window_factor(c.length, c.distance, c.speed, duration));
    EXPECT_LT(std::abs(err), 0.1);
    // The quadrature itself is exact to 1e-7 against the closed-form window factor.
    EXPECT_NEAR(direct / eq8, passby_time_window_factor(c.length, c.distance, c.speed, duration), 1e-7);
  }
}

TEST(Passby, NonUniformRailVibrationUsesTheSpatialMean) {
  // Decaying rail vibration, W(ξ) ∝ e^{−2β|ξ|} (β = 0.1 Np/m, decay 0.87 dB/m): eq. 8 with the
  // spatial mean of ⟨v²⟩ (the profile's mean W) against the direct integral.
  const double length = 60.0, d = 7.5, v = 40.0, beta = 0.1;
  std::vector<double> wprof;
  const int n = 121;
  for (int j = 0; j < n; ++j) {
    const double xi = -0.5 * length + length * j / (n - 1.0);
    wprof.push_back(2.0 * std::exp(-2.0 * beta * std::abs(xi)));
  }
  const LineSourceProfile src{length, wprof};
  const double t = 2.0 * (0.5 * length + 60 * d) / v;
  const PassbyGeometry g{d, v, t};
  const double mean_w = src.total_power() / length;
  // eq. 8 written with W: σ ρc h ⟨v̄²⟩ = mean W, A = L h → ⟨p²⟩ = ρc · mean W · L/(4dVT).
  const double eq8 = line_source_passby_mean_square(1.0, rho_c, length, mean_w / rho_c, g);
  const double direct = line_source_passby_mean_square_direct(src, rho_c, g);
  std::printf("[passby] decaying profile: eq.8 vs direct %.4f dB\n", db(direct / eq8));
  EXPECT_LT(std::abs(db(direct / eq8)), 0.1);
}

TEST(Passby, ShortAveragingWindowBreaksEq8) {
  // T only just covering the source: eq. 8 overestimates by more than 1 dB.
  const double length = 20.0, d = 7.5, v = 40.0;
  const double t = 2.0 * (0.5 * length + 1.0 * d) / v;
  const PassbyGeometry g{d, v, t};
  const double eq8 = line_source_passby_mean_square(1.0, rho_c, length, 1.0, g);
  const double direct = line_source_passby_mean_square_direct({length, {rho_c}}, rho_c, g);
  EXPECT_LT(db(direct / eq8), -1.0);
  EXPECT_NEAR(direct / eq8, passby_time_window_factor(length, d, v, t), 1e-7);
}

TEST(Passby, WheelPointSourcesEq10) {
  // One wheel: eq. 10 against the time average of p²(t) = ρc W/(4π r²), W = σ ρc A ⟨v²⟩.
  const double sigma = 0.9, a_r = 0.39, a_a = 1.33, v2 = 4e-6, d = 7.5, v = 41.67;
  const PassbyGeometry g{d, v, 2.0 * 60.0 * d / v};
  const std::vector<WheelPassbyTerm> wheels{{a_r, a_a, v2}};
  const double eq10 = wheel_passby_mean_square(sigma, rho_c, wheels, g);
  const double power = sigma * rho_c * (a_r + a_a) * v2;
  const double direct = point_source_passby_mean_square_direct(power, rho_c, g);
  std::printf("[passby] wheel eq.10 vs direct %.4f dB\n", db(direct / eq10));
  EXPECT_LT(std::abs(db(direct / eq10)), 0.1);
  // Four wheels with the same vibration: four times one.
  const std::vector<WheelPassbyTerm> four(4, wheels[0]);
  EXPECT_NEAR(wheel_passby_mean_square(sigma, rho_c, four, g) / eq10, 4.0, 1e-12);
}

TEST(Passby, Eq11CompositionAndAreas) {
  EXPECT_DOUBLE_EQ(rail_radiating_width(0.07, 0.15), 2.0 * (0.07 + 0.15));
  EXPECT_DOUBLE_EQ(rail_radiating_area(30.0, 0.07, 0.15), 30.0 * 0.44);
  EXPECT_DOUBLE_EQ(sleeper_radiating_area(50, 0.25, 0.8), 2.0 * 50 * 0.25 * 0.8);
  const PassbyGeometry g{7.5, 41.67, 10.0};
  Seed001Rail rail{30.0, 0.07, 0.15, {0.5, 1.0}, {1e-6, 2e-6}};
  Seed001Sleepers sl{50, 0.25, 0.8, {0.3, 1.0}, {1e-7, 1e-7}};
  Seed001Wheels wh{{0.6, 1.0}, {{0.39, 1.33, {3e-6, 1e-6}}, {0.39, 1.33, {1e-6, 1e-6}}}};
  const auto p = seed001_passby(rail, sl, wh, rho_c, g);
  ASSERT_EQ(p.size(), 2u);
  const double k = rho_c * rho_c / (4 * 7.5 * 41.67 * 10.0);
  EXPECT_NEAR(p[0].rail, 0.5 * k * 30 * 0.44 * 1e-6, 1e-18);
  EXPECT_NEAR(p[1].sleepers, 1.0 * k * 20.0 * 1e-7, 1e-18);
  EXPECT_NEAR(p[0].wheels, 0.6 * k * (1.72 * 3e-6 + 1.72 * 1e-6), 1e-18);
  EXPECT_DOUBLE_EQ(p[1].total(), p[1].rail + p[1].sleepers + p[1].wheels);
  sl.efficiency.pop_back();
  EXPECT_THROW(seed001_passby(rail, sl, wh, rho_c, g), InputError);
}

TEST(Passby, LevelHistories) {
  // Point source: peak ρcW/(4πd²) at t = −x₀/V, −6 dB where r² = 2d²... check at r = √2 d.
  const double w = 1e-3, d = 7.5, v = 30.0;
  const std::vector<double> times{-d / v, 0.0, d / v};
  const std::vector<double> powers{w}, offsets{0.0};
  const auto p2 = point_sources_passby_history(powers, offsets, rho_c, d, v, times);
  EXPECT_NEAR(p2[1], rho_c * w / (4 * pi * d * d), 1e-15);
  EXPECT_NEAR(p2[0] / p2[1], 0.5, 1e-12);
  EXPECT_NEAR(p2[2] / p2[1], 0.5, 1e-12);
  // Line source centred on the receiver (t = 0): the finite incoherent line of propagation.
  const double length = 40.0, wl = 0.01;
  const auto l2 = line_source_passby_history({length, {wl}}, rho_c, d, v, std::vector<double>{0.0, 1.0});
  EXPECT_NEAR(l2[0] / finite_line_spreading(wl, d, -0.5 * length, 0.5 * length, rho_c), 1.0, 1e-9);
  EXPECT_NEAR(l2[1] / finite_line_spreading(wl, d, -0.5 * length + v, 0.5 * length + v, rho_c), 1.0, 1e-9);
}

TEST(Passby, RejectsBadInput) {
  EXPECT_THROW(line_source_passby_mean_square(1.0, rho_c, 1.0, 1.0, {0.0, 1.0, 1.0}), InputError);
  EXPECT_THROW(line_source_passby_mean_square(1.0, rho_c, 1.0, 1.0, {1.0, -1.0, 1.0}), InputError);
  EXPECT_THROW(sleeper_radiating_area(0, 0.25, 0.8), InputError);
  EXPECT_THROW(rail_radiating_width(-0.07, 0.15), InputError);
  EXPECT_THROW(line_source_passby_mean_square_direct({0.0, {1.0}}, rho_c, {1.0, 1.0, 1.0}), InputError);
}

}  // namespace
}  // namespace railnoise::acoustics
