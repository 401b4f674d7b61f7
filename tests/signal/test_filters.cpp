// SPDX-License-Identifier: GPL-3.0-or-later
// Butterworth SOS design and zero-phase filtering.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "railnoise/signal/filters.hpp"
#include "signal_test_util.hpp"

namespace railnoise::signal {
namespace {

double mag_db(const Sos& sos, double f, double fs) {
  return 20 * std::log10(std::abs(frequency_response(sos, f, fs)));
}

// Bilinear transform with pre-warping maps the analog Butterworth magnitude exactly:
// |H(f)|² = 1/(1 + Ω_lp^{2n}), Ω = 2fs tan(πf/fs), with Ω_lp = Ω/Ωc (low-pass), Ωc/Ω
// (high-pass) and (Ω² − Ω1Ω2)/(Ω(Ω2 − Ω1)) (band-pass).
TEST(Butterworth, DigitalMagnitudeIsTheWarpedAnalogButterworth) {
  const double fs = 48000;
  for (int n : {1, 2, 3, 4, 7}) {
    const auto lp = butterworth_lowpass(n, 2000, fs);
    const auto hp = butterworth_highpass(n, 300, fs);
    const auto bp = butterworth_bandpass(n, 891.25, 1122.02, fs);
    EXPECT_EQ(lp.size(), static_cast<std::size_t>((n + 1) / 2));
    EXPECT_EQ(bp.size(), static_cast<std::size_t>(n));
    const double wl = prewarp(2000, fs), wh = prewarp(300, fs), w1 = prewarp(891.25, fs), w2 = prewarp(1122.02, fs);
    for (double f = 5; f < fs / 2; f *= 1.07) {
      const double w = prewarp(f, fs);
      const double bl = std::pow(w1 * w2 - w * w, 2) / std::pow(w * (w2 - w1), 2);
      auto expected = [&](double ratio2) { return -10 * std::log10(1 + std::pow(ratio2, n)); };
      EXPECT_NEAR(mag_db(lp, f, fs), expected((w / wl) * (w / wl)), 1e-6 + 1e-8 * std::abs(expected((w / wl) * (w / wl)))) << n << " lp " << f;
      EXPECT_NEAR(mag_db(hp, f, fs), expected((wh / w) * (wh / w)), 1e-6 + 1e-8 * std::abs(expected((wh / w) * (wh / w)))) << n << " hp " << f;
      EXPECT_NEAR(mag_db(bp, f, fs), expected(bl), 1e-6 + 1e-8 * std::abs(expected(bl))) << n << " bp " << f;
    }
    EXPECT_NEAR(mag_db(lp, 2000, fs), -3.0103, 1e-4);
    EXPECT_NEAR(mag_db(hp, 300, fs), -3.0103, 1e-4);
  }
}

TEST(Butterworth, VeryLowBandPassIsStable) {
  // 2–2.5 Hz at 48 kHz (poles within 3·10⁻⁴ of the unit circle): stable, 0 dB at the centre.
  const double fs = 48000;
  const auto bp = butterworth_bandpass(3, 2.0, 2.5, fs);
  for (const auto& b : bp) EXPECT_LT(b.a2, 1.0);
  EXPECT_NEAR(mag_db(bp, std::sqrt(5.0), fs), 0.0, 1e-6);
  const auto x = test::sine(30 * 48000, fs, std::sqrt(5.0));
  const auto y = sos_filter(bp, x);
  const std::vector<double> tail(y.begin() + 20 * 48000, y.end());
  EXPECT_NEAR(10 * std::log10(test::mean_sq(tail) / 0.5), 0.0, 0.01);
}

TEST(ZeroPhase, PassBandSineIsUnchangedAndInPhase) {
  // 50 Hz + 5 kHz through a zero-phase 2 kHz low-pass: the 50 Hz part comes back with no delay
  // (|H|² = 1 − 10⁻¹⁴ there) and the 5 kHz part is 2·10·lg(1 + (Ω/Ωc)^8) ≈ 64 dB down.
  const double fs = 48000;
  const auto low = test::sine(9600, fs, 50.0, 1.0, 0.3);
  const auto high = test::sine(9600, fs, 5000.0, 0.5);
  std::vector<double> x(low.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = low[i] + high[i];
  // End effects (odd reflection) last a few time constants of the slowest pole (≈ 5 samples
  // here); the interior is compared.
  const auto y = lowpass_zero_phase(x, fs, 2000.0, 4);
  double err = 0;
  for (std::size_t i = 100; i + 100 < x.size(); ++i) err = std::max(err, std::abs(y[i] - low[i]));
  EXPECT_LT(err, 1e-3);  // 0.5·10^{−64/20} ≈ 3·10⁻⁴ of 5 kHz residue
}

TEST(ZeroPhase, CornerIsMinusSixDecibels) {
  const double fs = 8000, fc = 400;
  const auto x = test::sine(16000, fs, fc);
  const auto y = lowpass_zero_phase(x, fs, fc, 3);
  const std::vector<double> mid_x(x.begin() + 4000, x.end() - 4000), mid_y(y.begin() + 4000, y.end() - 4000);
  EXPECT_NEAR(10 * std::log10(test::mean_sq(mid_y) / test::mean_sq(mid_x)), -6.0206, 1e-3);
  // In phase: y = x/2 sample by sample.
  for (std::size_t i = 0; i < mid_x.size(); ++i) EXPECT_NEAR(mid_y[i], 0.5 * mid_x[i], 1e-3);
}

TEST(ZeroPhase, HighPassRemovesOffset) {
  // A 3-unit offset is removed everywhere, start included (steady-state initial states); the
  // odd reflection moves the local mean of a sine by up to 2× its end value, which decays with
  // the 10 Hz pole's time constant (≈ 45 samples): the interior beyond 0.15 s is compared.
  const double fs = 2000;
  const auto s = test::sine(4000, fs, 100.0);
  std::vector<double> x(s);
  for (double& v : x) v += 3.0;
  const auto y = highpass_zero_phase(x, fs, 10.0, 2);
  double err = 0, edge = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const bool interior = i >= 300 && i + 300 < x.size();
    (interior ? err : edge) = std::max(interior ? err : edge, std::abs(y[i] - s[i]));
  }
  EXPECT_LT(err, 1e-3);
  EXPECT_LT(edge, 0.7);  // bounded by 2 × the end value's distance from the local mean
}

TEST(ZeroPhase, BandPassKeepsItsBand) {
  const double fs = 4000;
  const auto in_band = test::sine(8000, fs, 100.0);
  const auto out_band = test::sine(8000, fs, 1000.0);
  std::vector<double> x(in_band.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = in_band[i] + out_band[i];
  const auto y = bandpass_zero_phase(x, fs, 70.0, 140.0, 4);
  double err = 0;
  for (std::size_t i = 1000; i + 1000 < x.size(); ++i) err = std::max(err, std::abs(y[i] - in_band[i]));
  EXPECT_LT(err, 1e-3);
}

TEST(FilterErrors, BadDesignsAreRejected) {
  EXPECT_NE(test::input_error_message([] { butterworth_lowpass(4, 30000, 48000); }).find("Nyquist"), std::string::npos);
  EXPECT_NE(test::input_error_message([] { butterworth_lowpass(0, 300, 48000); }).find("order"), std::string::npos);
  EXPECT_NE(test::input_error_message([] { butterworth_bandpass(3, 500, 400, 48000); }).find("lower edge"),
            std::string::npos);
  const std::vector<double> nan = {1.0, std::nan("")};
  EXPECT_NE(test::input_error_message([&] { lowpass_zero_phase(nan, 1000, 100); }).find("not a finite"),
            std::string::npos);
}

}  // namespace
}  // namespace railnoise::signal
