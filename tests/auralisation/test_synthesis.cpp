// SPDX-License-Identifier: GPL-3.0-or-later
// The auralisation's signal blocks against closed forms: the Doppler shift of a moving tone
// (f0 c / (c ∓ V) on the line of motion), spherical spreading (p^2 ∝ 1/r^2), the emission time of
// t = t_e + r(t_e)/c, band-limited resampling of a periodic sine and the equaliser's band match.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "railnoise/auralisation/synthesis.hpp"
#include "railnoise/signal/bands.hpp"

using namespace railnoise;
using namespace railnoise::auralisation;

namespace {

constexpr double kC = 343.2, kFs = 48000;

// Frequency of a tone from its upward zero crossings in [i0, i1) (linear interpolation).
double zero_crossing_frequency(const std::vector<double>& p, std::size_t i0, std::size_t i1) {
  double first = -1, last = -1;
  int count = 0;
  for (std::size_t i = i0 + 1; i < i1; ++i)
    if (p[i - 1] < 0 && p[i] >= 0) {
      const double t = (static_cast<double>(i) - 1 + p[i - 1] / (p[i - 1] - p[i])) / kFs;
      if (first < 0) first = t;
      else ++count;
      last = t;
    }
  return count / (last - first);
}

}  // namespace

TEST(Auralisation, EmissionTimeSolvesTheRetardedTime) {
  const StraightPath path{-50, 40, 3, 7.5, kC};
  for (double t : {-1.0, 0.0, 0.3, 1.2, 4.0}) {
    const double te = path.emission_time(t);
    EXPECT_LT(te, t);
    EXPECT_NEAR(te + path.distance_at(te) / kC, t, 1e-12);
  }
}

TEST(Auralisation, DopplerShiftOnTheLineOfMotionIsExact) {
  // Source on the receiver's line (d = 0): f = f0 c / (c − V) approaching, f0 c / (c + V) receding.
  const double f0 = 1000, V = 41.67;
  const StraightPath path{-200, V, 0, 0, kC};
  const auto p = moving_source(path, [&](double te) { return std::sin(2 * std::numbers::pi * f0 * te); }, 0.0, kFs,
                               static_cast<std::size_t>(11 * kFs));
  // Approaching: received 0.5 … 1.5 s (source 180 … 140 m before); receding: 9 … 10 s (after 5 s).
  const double f_in = zero_crossing_frequency(p, static_cast<std::size_t>(0.5 * kFs), static_cast<std::size_t>(1.5 * kFs));
  const double f_out = zero_crossing_frequency(p, static_cast<std::size_t>(9 * kFs), static_cast<std::size_t>(10 * kFs));
  EXPECT_NEAR(f_in / (f0 * kC / (kC - V)), 1.0, 2e-6);
  EXPECT_NEAR(f_out / (f0 * kC / (kC + V)), 1.0, 2e-6);
  RecordProperty("doppler_approach_rel_error", std::abs(f_in / (f0 * kC / (kC - V)) - 1));
}

TEST(Auralisation, MovingPointSourceSpreadsAsOneOverRSquared) {
  // A source of constant strength passing at 7.5 m: the received p^2 at the instants whose
  // emission positions are x = 4 m and x = 30 m are in the ratio r2^2 / r1^2 (exact: the sample
  // instants are chosen on the grid and the emission positions computed from them).
  const double V = 30, d = 7.5;
  const StraightPath path{-40, V, 0, d, kC};
  const auto p = moving_source(path, [](double) { return 1.0; }, 0.0, kFs, static_cast<std::size_t>(3.5 * kFs), d);
  auto sample_at = [&](double x) {
    const double te = (x + 40) / V;
    return static_cast<std::size_t>(std::llround((te + path.distance_at(te) / kC) * kFs));
  };
  const std::size_t i1 = sample_at(4), i2 = sample_at(30);
  const double r1 = path.distance_at(path.emission_time(static_cast<double>(i1) / kFs));
  const double r2 = path.distance_at(path.emission_time(static_cast<double>(i2) / kFs));
  EXPECT_NEAR(r1, std::hypot(4.0, d), 0.01);  // within one sample's travel
  EXPECT_NEAR(r2, std::hypot(30.0, d), 0.01);
  EXPECT_NEAR(10 * std::log10(p[i1] * p[i1] / (p[i2] * p[i2])), 20 * std::log10(r2 / r1), 1e-9);
  // And a tone: the mean square over whole received periods near closest approach is (d / r)^2 / 2.
  const auto q = moving_source(path, [](double te) { return std::sin(2 * std::numbers::pi * 500 * te); }, 0.0, kFs,
                               static_cast<std::size_t>(3.5 * kFs), d);
  const std::size_t i0 = sample_at(0);
  double s2 = 0;
  const std::size_t n = 96 * 20;  // 20 periods of 500 Hz (no Doppler shift at closest approach)
  for (std::size_t i = i0 - n / 2; i < i0 + n / 2; ++i) s2 += q[i] * q[i];
  EXPECT_NEAR(10 * std::log10(2 * s2 / static_cast<double>(n)), 0.0, 0.01);
}

TEST(Auralisation, ResamplesAPeriodicSineExactly) {
  const double fs_in = 194325.0, f = 1000;
  const std::size_t n = 19432;  // 100 periods at fs_in/n·100 Hz
  const double f_exact = 100 * fs_in / static_cast<double>(n);
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = std::sin(2 * std::numbers::pi * f_exact * static_cast<double>(i) / fs_in);
  const auto bands = signal::make_band_set(signal::BandKind::third_octave, 100, 5000);
  const auto y = filter_sum_resample({x}, fs_in, bands, {std::vector<double>(bands.size(), 1.0)}, kFs);
  ASSERT_EQ(y.size(), static_cast<std::size_t>(std::llround(n * kFs / fs_in)));
  const double fs_out = static_cast<double>(y.size()) * fs_in / static_cast<double>(n);  // the grid's exact rate
  double err = 0;
  for (std::size_t i = 0; i < y.size(); ++i)
    err = std::max(err, std::abs(y[i] - std::sin(2 * std::numbers::pi * f_exact * static_cast<double>(i) / fs_out)));
  EXPECT_LT(err, 1e-9);
  (void)f;
}

TEST(Auralisation, EqualiserMatchesATargetSpectrum) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0, 1);
  std::vector<double> x(static_cast<std::size_t>(2 * kFs));
  for (double& v : x) v = g(rng);
  const auto bands = signal::make_band_set(signal::BandKind::third_octave, 50, 10000);
  std::vector<double> target;
  for (std::size_t b = 0; b < bands.size(); ++b) target.push_back(1e-3 * std::pow(10.0, (b % 5 == 0 ? 2.0 : -0.5 * b) / 10));
  const double err = equalise(x, kFs, bands, target);
  EXPECT_LT(err, 0.1);
  const auto ms = signal::band_mean_squares_fft(x, kFs, bands);
  for (std::size_t b = 0; b < bands.size(); ++b) EXPECT_NEAR(10 * std::log10(ms[b] / target[b]), 0.0, 0.1) << b;
}

TEST(Auralisation, PeriodicCubicInterpolatesAndWraps) {
  std::vector<double> e(64);
  for (std::size_t i = 0; i < e.size(); ++i) e[i] = std::cos(2 * std::numbers::pi * static_cast<double>(i) / 64);
  EXPECT_DOUBLE_EQ(periodic_cubic(e, 5.0), e[5]);
  EXPECT_NEAR(periodic_cubic(e, 63.5), std::cos(2 * std::numbers::pi * 63.5 / 64), 1e-4);
  EXPECT_NEAR(periodic_cubic(e, 64.0 + 3.0), e[3], 1e-12);
}
