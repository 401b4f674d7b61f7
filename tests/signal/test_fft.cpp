// SPDX-License-Identifier: GPL-3.0-or-later
// FFT scaling (Parseval), windows, Welch PSD and frequency-domain integration.
#include <cmath>

#include <gtest/gtest.h>

#include "railnoise/signal/fft.hpp"
#include "signal_test_util.hpp"

namespace railnoise::signal {
namespace {

using test::two_pi;

double integral(const Spectrum& s) {
  double sum = 0;
  for (double v : s.value) sum += v * s.resolution;
  return sum;
}

TEST(Fft, RoundTripRestoresSignal) {
  for (std::size_t n : {1u, 2u, 7u, 1000u, 1024u}) {
    const auto x = test::white_noise(n, 1.0, 11 + n);
    const auto y = inverse_real_fft(real_fft(x), n);
    for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR(y[i], x[i], 1e-12) << n;
  }
}

TEST(Fft, ParsevalHoldsForPeriodogramToE10) {
  // Σ_k P_k Δf = (1/N) Σ x_n² for even and odd N (one-sided factor 1 at DC and Nyquist).
  for (std::size_t n : {4096u, 10007u, 48000u}) {
    auto x = test::white_noise(n, 2.5, n);
    for (double& v : x) v += 0.7;  // a DC part checks the k = 0 weight
    const auto psd = power_spectral_density(x, 1000.0);
    EXPECT_NEAR(integral(psd) / test::mean_sq(x), 1.0, 1e-10) << n;
  }
}

TEST(Fft, AmplitudeSpectrumReadsSineAmplitudeAndDc) {
  const double fs = 1024, n = 4096;
  auto x = test::sine(4096, fs, 100 * fs / n, 3.0, 0.4);
  for (double& v : x) v += 0.5;
  const auto a = amplitude_spectrum(x, fs);
  EXPECT_NEAR(a.value[100], 3.0, 1e-12);
  EXPECT_NEAR(a.value[0], 0.5, 1e-12);
  EXPECT_NEAR(a.frequency[100], 25.0, 1e-12);
  EXPECT_LT(a.value[101], 1e-12);
}

TEST(Fft, FlatTopWindowReadsOffBinSineAmplitude) {
  // Flat-top: the amplitude of a sine between bins is read within its scallop loss (< 0.01 dB).
  const double fs = 1000;
  for (double bin : {100.0, 100.25, 100.5}) {
    const auto x = test::sine(4096, fs, bin * fs / 4096, 2.0, 1.0);
    const auto a = amplitude_spectrum(x, fs, Window::flat_top);
    double peak = 0;
    for (double v : a.value) peak = std::max(peak, v);
    EXPECT_NEAR(20 * std::log10(peak / 2.0), 0.0, 0.01) << bin;
  }
}

TEST(Fft, WindowedPeriodogramIsPowerCorrected) {
  // For a stationary sine the window-power correction keeps Σ P Δf equal to the mean square.
  const auto x = test::sine(8192, 1000.0, 123.4, 1.5);
  for (auto w : {Window::hann, Window::flat_top}) {
    const auto psd = power_spectral_density(x, 1000.0, w);
    EXPECT_NEAR(integral(psd), 1.5 * 1.5 / 2, 2e-3 * 1.125) << static_cast<int>(w);
  }
}

TEST(Welch, RectangularWithoutOverlapAveragesSegmentPowerExactly) {
  const auto x = test::white_noise(64 * 512, 1.3, 5);
  WelchOptions o;
  o.segment_length = 512;
  o.overlap = 0;
  o.window = Window::rectangular;
  const auto psd = welch_psd(x, 2000.0, o);
  EXPECT_EQ(psd.segments, 64u);
  EXPECT_NEAR(integral(psd) / test::mean_sq(x), 1.0, 1e-10);
}

TEST(Welch, WhiteNoiseDensityIsVarianceOverHalfTheSamplingRate) {
  // One-sided PSD of white noise: σ²/(fs/2). With 2^18 samples, L = 1024 and 50 % overlap there
  // are K = 511 segments; each Hann-window bin estimate has a relative standard deviation of about
  // 1/√(K/1.1) ≈ 4.6 % (Welch 1967, overlap correlation ≈ 1.1 for Hann at 50 %). The band mean over
  // 510 bins is therefore known to ≈ 0.3 %: tolerance 2 %. Single bins: 6.5 σ → 30 %.
  const double sigma = 2.0, fs = 1000.0;
  const auto x = test::white_noise(1u << 18, sigma, 42);
  for (auto w : {Window::hann, Window::flat_top}) {
    WelchOptions o;
    o.segment_length = 1024;
    o.window = w;
    const auto psd = welch_psd(x, fs, o);
    EXPECT_EQ(psd.segments, 511u);
    const double expected = sigma * sigma / (fs / 2);
    double mean = 0;
    for (std::size_t k = 1; k + 1 < psd.value.size(); ++k) {
      mean += psd.value[k];
      if (w == Window::hann) {
        EXPECT_NEAR(psd.value[k] / expected, 1.0, 0.3) << k;
      }
    }
    mean /= static_cast<double>(psd.value.size() - 2);
    EXPECT_NEAR(mean / expected, 1.0, 0.02) << static_cast<int>(w);
  }
}

TEST(Welch, DetrendRemovesMeanAndLine) {
  std::vector<double> x(4096);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 5.0 + 0.01 * static_cast<double>(i);
  WelchOptions o;
  o.segment_length = 512;
  o.detrend = Detrend::linear;
  const auto psd = welch_psd(x, 100.0, o);
  for (double v : psd.value) EXPECT_LT(v, 1e-20);
}

// Periodic synthetic acceleration (whole periods in the record) and its analytic integrals.
struct Tones {
  std::vector<double> f{6.0, 10.0, 37.5, 200.0};
  std::vector<double> a{0.5, 2.0, 1.0, 3.0};
};

TEST(Integration, VelocityMatchesAnalyticAboveCornerWithinTenthPercent) {
  // a = Σ A sin(ωt) → v = −Σ A/ω cos(ωt); corner 2 Hz (4th order): the lowest tone is at 3 f_c,
  // where the high-pass magnitude is 1 − 8·10⁻⁵. A DC bias on the acceleration must not drift.
  const double fs = 2048, fc = 2.0;
  const std::size_t n = 8192;  // 4 s: every tone has whole periods
  Tones t;
  std::vector<double> acc(n, 0.3), vel(n, 0.0), disp(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double time = static_cast<double>(i) / fs;
    for (std::size_t j = 0; j < t.f.size(); ++j) {
      const double w = two_pi * t.f[j];
      acc[i] += t.a[j] * std::sin(w * time);
      vel[i] += -t.a[j] / w * std::cos(w * time);
      disp[i] += -t.a[j] / (w * w) * std::sin(w * time);
    }
  }
  IntegrationOptions o;
  o.highpass_corner = fc;
  const auto v = integrate_spectral(acc, fs, o);
  o.times = 2;
  const auto d = integrate_spectral(acc, fs, o);
  double vmax = 0, dmax = 0, verr = 0, derr = 0;
  for (std::size_t i = 0; i < n; ++i) {
    vmax = std::max(vmax, std::abs(vel[i]));
    dmax = std::max(dmax, std::abs(disp[i]));
    verr = std::max(verr, std::abs(v[i] - vel[i]));
    derr = std::max(derr, std::abs(d[i] - disp[i]));
  }
  EXPECT_LT(verr / vmax, 1e-3);
  EXPECT_LT(derr / dmax, 1e-3);
}

TEST(Integration, HighPassMagnitudeIsTheDocumentedButterworth) {
  // A single tone at f: the integral is scaled by 1/√(1 + (f_c/f)^{2n}) exactly.
  const double fs = 1000, fc = 5;
  for (double f : {2.5, 5.0, 10.0}) {
    const auto acc = test::sine(4000, fs, f);  // 4 s, whole periods
    IntegrationOptions o;
    o.highpass_corner = fc;
    const auto v = integrate_spectral(acc, fs, o);
    const double expected = 1.0 / (two_pi * f) / std::sqrt(1.0 + std::pow(fc / f, 8));
    EXPECT_NEAR(std::sqrt(2.0 * test::mean_sq(v)) / expected, 1.0, 1e-9) << f;
  }
}

TEST(Integration, DifferentiationIsExactForPeriodicSignals) {
  const double fs = 1000, f = 12.0;
  const auto x = test::sine(1000, fs, f, 2.0);
  const auto dx = differentiate_spectral(x, fs);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = static_cast<double>(i) / fs;
    EXPECT_NEAR(dx[i], 2.0 * two_pi * f * std::cos(two_pi * f * t), 1e-9);
  }
}

TEST(FftErrors, BadInputIsAClearInputError) {
  std::vector<double> empty, nan{1.0, std::nan(""), 2.0}, ok{1.0, 2.0, 3.0};
  EXPECT_NE(test::input_error_message([&] { power_spectral_density(empty, 100.0); }).find("empty"),
            std::string::npos);
  const auto nan_msg = test::input_error_message([&] { amplitude_spectrum(nan, 100.0); });
  EXPECT_NE(nan_msg.find("sample 1 is not a finite number"), std::string::npos) << nan_msg;
  EXPECT_NE(test::input_error_message([&] { welch_psd(ok, 0.0); }).find("sampling rate"),
            std::string::npos);
  EXPECT_NE(test::input_error_message([&] { welch_psd(ok, -5.0); }).find("must be a finite number > 0"),
            std::string::npos);
  IntegrationOptions o;
  o.highpass_corner = 80;
  EXPECT_NE(test::input_error_message([&] { integrate_spectral(ok, 100.0, o); }).find("Nyquist"),
            std::string::npos);
  WelchOptions w;
  w.overlap = 1.0;
  EXPECT_NE(test::input_error_message([&] { welch_psd(ok, 100.0, w); }).find("overlap"),
            std::string::npos);
}

}  // namespace
}  // namespace railnoise::signal
