// SPDX-License-Identifier: GPL-3.0-or-later
// Levels, time weighting and level arithmetic.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "railnoise/signal/levels.hpp"
#include "signal_test_util.hpp"

namespace railnoise::signal {
namespace {

constexpr double fs = 48000;

TEST(Levels, ReferenceValues) {
  EXPECT_DOUBLE_EQ(reference_value(Quantity::pressure), 20e-6);
  EXPECT_DOUBLE_EQ(reference_value(Quantity::velocity), 1e-9);
  EXPECT_DOUBLE_EQ(reference_value(Quantity::acceleration), 1e-6);
  EXPECT_DOUBLE_EQ(reference_value(Quantity::force), 1.0);
  EXPECT_NEAR(level_db(1.0, reference::pressure), 93.9794, 1e-4);  // 1 Pa rms
  EXPECT_NEAR(level_db(1e-6, reference::velocity), 120.0, 1e-12);   // 1 mm/s rms
  EXPECT_NEAR(mean_square_from_level(120.0, reference::velocity), 1e-6, 1e-18);
  EXPECT_EQ(level_db(0.0, 1.0), -std::numeric_limits<double>::infinity());
}

TEST(Levels, LeqOfToneIsItsRmsLevel) {
  const auto p = test::sine(96000, fs, 1000.0, std::sqrt(2.0) * 0.1);  // 0.1 Pa rms
  EXPECT_NEAR(leq_db(p, reference::pressure), 73.9794, 1e-3);
}

TEST(Levels, LAeqOfStationary1kHzToneEqualsItsRmsLevel) {
  // A(1 kHz) = +0.0003 dB; the filter's start-up transient (≈ 10 ms at 20.6 Hz) is negligible in 2 s.
  const auto p = test::sine(96000, fs, 1000.0, std::sqrt(2.0) * 0.1);
  EXPECT_NEAR(laeq_db(p, fs), 73.9794, 0.01);
  // 100 Hz: the level drops by A(100 Hz) = −19.14 dB.
  const auto q = test::sine(96000, fs, 100.0, std::sqrt(2.0) * 0.1);
  EXPECT_NEAR(laeq_db(q, fs), 73.9794 - 19.142, 0.05);
}

// Tone burst of 1 Pa rms, 1 kHz, from t0 to t1. For a mean square stepping from 0 to P and back,
// the exponential time weighting gives P(1 − e^{−(t−t0)/τ}) during the burst and
// y(t1) e^{−(t−t1)/τ} after it (IEC 61672-1, 3.7). The 2 kHz ripple of p² is attenuated by
// 1/(4πfτ): ≤ 0.02 dB from 20 ms on; the discretisation shifts time by one sample (≤ 0.004 dB).
double analytic_level(double t, double t0, double t1, double tau) {
  const double p0 = reference::pressure;
  auto rise = [&](double dt) { return 1.0 - std::exp(-dt / tau); };
  const double y = t <= t1 ? rise(t - t0) : rise(t1 - t0) * std::exp(-(t - t1) / tau);
  return 10 * std::log10(y / (p0 * p0));
}

void check_burst(double tau) {
  const double t0 = 0.1, t1 = t0 + 3 * tau;
  std::vector<double> p(static_cast<std::size_t>((t1 + 4 * tau) * fs), 0.0);
  for (std::size_t i = static_cast<std::size_t>(t0 * fs); i < static_cast<std::size_t>(t1 * fs); ++i)
    p[i] = std::sqrt(2.0) * std::sin(test::two_pi * 1000.0 * (static_cast<double>(i) / fs - t0));
  const auto h = time_weighted_level(p, fs, tau, reference::pressure);
  for (double dt : {0.16, 0.4, 1.0, 2.0, 2.9}) {
    const double t = t0 + dt * tau;
    const auto n = static_cast<std::size_t>(std::llround(t * fs));
    EXPECT_NEAR(h.level[n], analytic_level(h.time[n], t0, t1, tau), 0.03) << "rise " << t;
  }
  for (double dt : {0.2, 1.0, 2.0, 3.5}) {
    const double t = t1 + dt * tau;
    const auto n = static_cast<std::size_t>(std::llround(t * fs));
    EXPECT_NEAR(h.level[n], analytic_level(h.time[n], t0, t1, tau), 0.03) << "decay " << t;
  }
  // Decay rate 10 lg(e)/τ: 34.7 dB/s for Fast, 4.34 dB/s for Slow.
  const auto a = static_cast<std::size_t>((t1 + tau) * fs), b = static_cast<std::size_t>((t1 + 3 * tau) * fs);
  EXPECT_NEAR((h.level[a] - h.level[b]) / (h.time[b] - h.time[a]), 10 * std::log10(std::exp(1.0)) / tau, 1e-6);
}

TEST(TimeWeighting, FastToneBurstFollowsAnalyticRiseAndDecay) { check_burst(time_constant(TimeWeighting::fast)); }

TEST(TimeWeighting, SlowToneBurstFollowsAnalyticRiseAndDecay) { check_burst(time_constant(TimeWeighting::slow)); }

TEST(TimeWeighting, OutputIntervalDecimatesTheHistory) {
  const auto p = test::sine(48000, fs, 1000.0);
  const auto h = time_weighted_level(p, fs, 0.125, reference::pressure, 0.01);
  ASSERT_EQ(h.time.size(), 100u);
  EXPECT_NEAR(h.time[1], 0.01, 1e-12);
}

TEST(TimeWeighting, LAFmaxAndSelOfStationaryTone) {
  // Stationary 1 Pa rms 1 kHz tone, 2 s: L_AFmax = 93.98 dB (+ ≤ 0.003 dB ripple),
  // L_AE = L_Aeq + 10 lg(2 s / 1 s).
  const auto p = test::sine(96000, fs, 1000.0, std::sqrt(2.0));
  EXPECT_NEAR(lafmax_db(p, fs), 93.9794, 0.01);
  EXPECT_NEAR(sound_exposure_level(p, fs), 93.9794 + 10 * std::log10(2.0), 0.01);
  EXPECT_NEAR(sound_exposure_level(p, fs, Weighting::Z), 93.9794 + 10 * std::log10(2.0), 1e-3);
}

TEST(LevelArithmetic, EnergeticAdditionAndSubtraction) {
  EXPECT_NEAR(add_levels(60.0, 60.0), 63.0103, 1e-4);
  const std::vector<double> three = {70.0, 70.0, 70.0};
  EXPECT_NEAR(add_levels(three), 70.0 + 10 * std::log10(3.0), 1e-12);
  EXPECT_NEAR(add_levels(80.0, -std::numeric_limits<double>::infinity()), 80.0, 1e-12);
  EXPECT_NEAR(subtract_levels(add_levels(60.0, 57.0), 57.0), 60.0, 1e-10);
  EXPECT_EQ(subtract_levels(60.0, 60.0), -std::numeric_limits<double>::infinity());
}

TEST(LevelArithmetic, SubtractingALargerLevelIsAnError) {
  const auto msg = test::input_error_message([] { subtract_levels(60.0, 63.0); });
  EXPECT_NE(msg.find("cannot subtract a level larger than the total"), std::string::npos) << msg;
  EXPECT_NE(msg.find("63 dB from 60 dB"), std::string::npos) << msg;
}

TEST(LevelArithmetic, BandLevelsOfComponentsSumToTotal) {
  const std::vector<double> wheel = {80, 85, 90}, rail = {83, 80, 70}, sleeper = {86, 70, -std::numeric_limits<double>::infinity()};
  const auto total = add_band_levels({wheel, rail, sleeper});
  ASSERT_EQ(total.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_NEAR(total[i], 10 * std::log10(std::pow(10, wheel[i] / 10) + std::pow(10, rail[i] / 10) +
                                          std::pow(10, sleeper[i] / 10)),
                1e-12);
  // Subtracting a component from the total returns the sum of the others.
  EXPECT_NEAR(subtract_levels(total[0], sleeper[0]), add_levels(wheel[0], rail[0]), 1e-9);
  const std::vector<double> two = {80, 80};
  const auto msg = test::input_error_message([&] { add_band_levels({wheel, two}); });
  EXPECT_NE(msg.find("same bands"), std::string::npos) << msg;
}

TEST(LevelErrors, BadInputIsAClearInputError) {
  const std::vector<double> empty, nan = {0.1, std::numeric_limits<double>::quiet_NaN()};
  EXPECT_NE(test::input_error_message([&] { leq_db(empty, 1.0); }).find("empty"), std::string::npos);
  EXPECT_NE(test::input_error_message([&] { leq_db(nan, 1.0); }).find("not a finite number"), std::string::npos);
  const std::vector<double> ok = {0.1, 0.2};
  EXPECT_NE(test::input_error_message([&] { time_weighted_level(ok, 0.0, 0.125, 1.0); }).find("sampling rate"),
            std::string::npos);
  EXPECT_NE(test::input_error_message([&] { level_db(1.0, 0.0); }).find("reference value"), std::string::npos);
  EXPECT_NE(test::input_error_message([&] { add_levels(std::nan(""), 1.0); }).find("level"), std::string::npos);
}

}  // namespace
}  // namespace railnoise::signal
