// SPDX-License-Identifier: GPL-3.0-or-later
// Morlet continuous wavelet transform: ridge, normalisations, cone of influence.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "railnoise/signal/wavelet.hpp"
#include "signal_test_util.hpp"

namespace railnoise::signal {
namespace {

using test::two_pi;

// Frequency of the scale with the largest power at time column n.
double ridge_frequency(const WaveletMap& map, std::size_t n) {
  Eigen::Index best = 0;
  map.power.col(static_cast<Eigen::Index>(n)).maxCoeff(&best);
  return map.frequency[static_cast<std::size_t>(best)];
}

TEST(Wavelet, RidgeOfLinearChirpFollowsInstantaneousFrequency) {
  // x = sin(2π(f0 t + k t²/2)), f_i(t) = f0 + k t from 20 to 400 Hz in 4 s; 60 scales from 10 to
  // 800 Hz (step 7.7 %). Outside the cone of influence the ridge is within one scale step.
  const double fs = 2000, f0 = 20, k = 95;
  const std::size_t n = 8000;
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / fs;
    x[i] = std::sin(two_pi * (f0 * t + 0.5 * k * t * t));
  }
  for (auto norm : {WaveletNormalisation::mean_square, WaveletNormalisation::variance}) {
    WaveletOptions o;
    o.f_lo = 10;
    o.f_hi = 800;
    o.scales = 60;
    o.normalisation = norm;
    const auto map = morlet_wavelet_power(x, fs, o);
    const double step = std::log(map.frequency[1] / map.frequency[0]);
    std::size_t checked = 0;
    for (std::size_t i = 0; i < n; i += 50) {
      const double fi = f0 + k * map.time[i];
      if (fi < 2.0 * map.coi_frequency[i]) continue;  // well outside the cone of influence
      EXPECT_LE(std::abs(std::log(ridge_frequency(map, i) / fi)), step) << map.time[i];
      ++checked;
    }
    EXPECT_GT(checked, 100u);
  }
}

TEST(Wavelet, MeanSquareNormalisationGivesSineMeanSquareOnRidge) {
  // A sine of amplitude a at the frequency of a scale: P = a²/2 there, for any fs and f.
  for (double fs : {2000.0, 8192.0}) {
    for (double f : {50.0, 300.0}) {
      const auto x = test::sine(static_cast<std::size_t>(10 * fs), fs, f, 3.0);
      WaveletOptions o;
      o.f_lo = f / 2;
      o.f_hi = f * 2;
      o.scales = 3;  // f/2, f, 2f
      const auto map = morlet_wavelet_power(x, fs, o);
      ASSERT_NEAR(map.frequency[1], f, 1e-9);
      const auto mid = static_cast<Eigen::Index>(x.size() / 2);
      EXPECT_NEAR(map.power(1, mid) / 4.5, 1.0, 1e-3) << fs << " " << f;
    }
  }
}

TEST(Wavelet, WhiteNoisePowerMatchesBothNormalisations) {
  // White noise σ = 1.5 at fs = 1000 Hz, 2^16 samples. Variance normalisation (Torrence & Compo):
  // E[P] = 1. Mean-square normalisation: E[P] = S·B(s), S = 2σ²/fs, B = 1/(2√π s). The time mean
  // over the interior averages ≈ T/(2√2 s) independent samples (≥ 250 at 20 Hz): relative
  // standard deviation ≤ 6 %, 3 σ allowed per scale; the mean over scales to 4 %.
  const double fs = 1000, sigma = 1.5;
  const auto x = test::white_noise(1u << 16, sigma, 77);
  WaveletOptions o;
  o.f_lo = 20;
  o.f_hi = 200;
  o.scales = 12;
  for (auto norm : {WaveletNormalisation::variance, WaveletNormalisation::mean_square}) {
    o.normalisation = norm;
    const auto map = morlet_wavelet_power(x, fs, o);
    double overall = 0;
    for (std::size_t j = 0; j < o.scales; ++j) {
      double mean = 0;
      const std::size_t first = 2000, last = x.size() - 2000;
      for (std::size_t i = first; i < last; ++i) mean += map.power(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(i));
      mean /= static_cast<double>(last - first);
      const double s = map.scale[j];
      const double expected =
          norm == WaveletNormalisation::variance ? 1.0 : (2 * sigma * sigma / fs) / (2 * std::sqrt(std::numbers::pi) * s);
      const double ratio = mean / expected;
      EXPECT_NEAR(ratio, 1.0, 0.18) << map.frequency[j];
      overall += ratio / static_cast<double>(o.scales);
    }
    EXPECT_NEAR(overall, 1.0, 0.04);
  }
}

TEST(Wavelet, AxesAndConeOfInfluence) {
  const double fs = 1000;
  const auto x = test::white_noise(2001, 1.0, 3);
  WaveletOptions o;
  o.f_lo = 5;
  o.f_hi = 500;
  o.scales = 21;
  const auto map = morlet_wavelet_power(x, fs, o);
  EXPECT_EQ(map.power.rows(), 21);
  EXPECT_EQ(map.power.cols(), 2001);
  EXPECT_NEAR(map.frequency.front(), 5.0, 1e-12);
  EXPECT_NEAR(map.frequency.back(), 500.0, 1e-9);
  EXPECT_NEAR(map.frequency[10], 50.0, 1e-9);  // log spacing
  // f = ω0/(2π s); Fourier period λ = 4πs/(ω0 + √(2 + ω0²)) (Torrence & Compo Table 1).
  EXPECT_NEAR(map.scale[10], 6.0 / (two_pi * 50.0), 1e-12);
  EXPECT_NEAR(map.fourier_period[10] * 50.0, 2.0 * 6.0 / (6.0 + std::sqrt(38.0)), 1e-12);
  // e-folding time √2 s: at the middle (d = 1 s) the cone reaches f = ω0 √2/(2π · 1 s).
  EXPECT_NEAR(map.coi_frequency[1000], 6.0 * std::sqrt(2.0) / two_pi, 1e-12);
  EXPECT_DOUBLE_EQ(map.coi_frequency.front(), 500.0);
  EXPECT_DOUBLE_EQ(map.coi_frequency.back(), 500.0);
}

TEST(WaveletErrors, BadInputIsAClearInputError) {
  const auto x = test::sine(1000, 1000.0, 50.0);
  WaveletOptions o;
  o.f_lo = 10;
  o.f_hi = 600;
  const auto msg = test::input_error_message([&] { morlet_wavelet_power(x, 1000.0, o); });
  EXPECT_NE(msg.find("Nyquist frequency fs/2 = 500 Hz"), std::string::npos) << msg;
  o.f_hi = 400;
  o.scales = 1;
  EXPECT_NE(test::input_error_message([&] { morlet_wavelet_power(x, 1000.0, o); }).find("at least 2"),
            std::string::npos);
  o.scales = 10;
  const std::vector<double> constant(100, 2.0), empty;
  o.normalisation = WaveletNormalisation::variance;
  EXPECT_NE(test::input_error_message([&] { morlet_wavelet_power(constant, 1000.0, o); }).find("no variance"),
            std::string::npos);
  EXPECT_NE(test::input_error_message([&] { morlet_wavelet_power(empty, 1000.0, o); }).find("empty"),
            std::string::npos);
}

}  // namespace
}  // namespace railnoise::signal
