// SPDX-License-Identifier: GPL-3.0-or-later
// Band-limited resampling and alignment by cross-correlation (signal/correlation.hpp) against
// analytic signals: a sine resampled equals the sine sampled at the new rate, a tone above the new
// Nyquist frequency is removed (not folded), a known delay and sign are found.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "railnoise/signal/correlation.hpp"
#include "signal_test_util.hpp"

using namespace railnoise::signal;
using railnoise::signal::test::sine;
using railnoise::signal::test::white_noise;

TEST(Resample, SineEqualsTheSineSampledAtTheNewRate) {
  // 1 kHz at 48 kHz, 100 whole periods: 48 kHz -> 44.1 kHz (M = 4410) and -> 96 kHz (M = 9600).
  const auto x = sine(4800, 48000, 1000, 0.7, 0.3);
  for (double fs_out : {44100.0, 96000.0}) {
    const Resampled r = resample_fft(x, 48000, fs_out);
    EXPECT_DOUBLE_EQ(r.sampling_rate, fs_out);
    const auto expected = sine(r.x.size(), fs_out, 1000, 0.7, 0.3);
    ASSERT_EQ(r.x.size(), expected.size());
    double worst = 0;
    for (std::size_t i = 0; i < r.x.size(); ++i) worst = std::max(worst, std::abs(r.x[i] - expected[i]));
    EXPECT_LT(worst, 1e-10) << fs_out;
  }
}

TEST(Resample, ToneAboveTheNewNyquistIsRemovedNotFolded) {
  // 30 kHz at 96 kHz to 48 kHz: a plain decimation would fold it onto 18 kHz at full amplitude.
  const std::size_t n = 9600;
  auto x = sine(n, 96000, 30000, 1.0);
  const auto keep = sine(n, 96000, 10000, 0.5);
  for (std::size_t i = 0; i < n; ++i) x[i] += keep[i];
  const Resampled r = resample_fft(x, 96000, 48000);
  ASSERT_EQ(r.x.size(), 4800u);
  const auto expected = sine(4800, 48000, 10000, 0.5);
  double worst = 0;
  for (std::size_t i = 0; i < r.x.size(); ++i) worst = std::max(worst, std::abs(r.x[i] - expected[i]));
  EXPECT_LT(worst, 1e-10);
}

TEST(Resample, RateObtainedIsWithinHalfASampleOverTheRecord) {
  const auto x = white_noise(1001, 1.0, 3);
  const Resampled r = resample_fft(x, 1000.0, 333.0);  // M = round(333.333) = 333
  EXPECT_EQ(r.x.size(), 333u);
  EXPECT_NEAR(r.sampling_rate, 1000.0 * 333 / 1001, 1e-12);
  EXPECT_LE(std::abs(r.sampling_rate - 333.0) / 333.0, 0.5 / 333);
}

TEST(Alignment, FindsAKnownDelayAndAnOppositeSign) {
  const auto b = white_noise(3000, 1.0, 7);
  for (long delay : {0L, 37L, -120L}) {
    std::vector<double> a(3400, 0.0);
    for (std::size_t n = 0; n < b.size(); ++n) {
      const long k = static_cast<long>(n) + delay + 200;  // a[n + delay + 200] = -0.5 b[n]
      a[static_cast<std::size_t>(k)] = -0.5 * b[n];
    }
    const Alignment al = align_by_cross_correlation(a, b);
    EXPECT_EQ(al.lag_samples, delay + 200);
    EXPECT_NEAR(al.correlation, -1.0, 1e-12);
    EXPECT_EQ(al.length, 3000u);
    EXPECT_EQ(al.a_start, static_cast<std::size_t>(delay + 200));
    EXPECT_EQ(al.b_start, 0u);
  }
}

TEST(Alignment, ShorterFirstRecordAndMinimumOverlap) {
  const auto b = white_noise(2000, 1.0, 11);
  std::vector<double> a(b.begin() + 500, b.begin() + 1500);  // a[n] = b[n + 500]: a[n + lag] = b[n] at lag -500
  const Alignment al = align_by_cross_correlation(a, b);
  EXPECT_EQ(al.lag_samples, -500);
  EXPECT_EQ(al.a_start, 0u);
  EXPECT_EQ(al.b_start, 500u);
  EXPECT_EQ(al.length, 1000u);
  EXPECT_NEAR(al.correlation, 1.0, 1e-12);
}

TEST(Pearson, KnownValues) {
  const std::vector<double> a = {1, 2, 3, 4}, b = {2, 4, 6, 8.5}, c = {5, 5, 5, 5};
  // Pearson of (1,2,3,4) and (2,4,6,8.5) by hand: cov 3.125 · 4/3... computed as Σ dxdy / sqrt(Σdx² Σdy²).
  const double mx = 2.5, my = 5.125;
  double sxy = 0, sxx = 0, syy = 0;
  for (int i = 0; i < 4; ++i) {
    sxy += (a[i] - mx) * (b[i] - my);
    sxx += (a[i] - mx) * (a[i] - mx);
    syy += (b[i] - my) * (b[i] - my);
  }
  EXPECT_NEAR(pearson_correlation(a, b), sxy / std::sqrt(sxx * syy), 1e-15);
  EXPECT_GT(pearson_correlation(a, b), 0.99);
  EXPECT_EQ(pearson_correlation(a, c), 0.0);
}
