// SPDX-License-Identifier: GPL-3.0-or-later
// IEC 61260-1 bands, band levels from a PSD and from the filter bank.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "railnoise/signal/bands.hpp"
#include "railnoise/signal/levels.hpp"
#include "signal_test_util.hpp"

namespace railnoise::signal {
namespace {

double db(double ratio) { return 10.0 * std::log10(ratio); }

TEST(Bands, ExactMidFrequenciesAndEdges) {
  // Reference §1.1 table: 1 kHz band 891.2509 – 1122.0185 Hz; 31.5 Hz band 31.6228 Hz.
  const Band b = make_band(BandKind::third_octave, 0);
  EXPECT_DOUBLE_EQ(b.centre, 1000.0);
  EXPECT_NEAR(b.lower, 891.2509, 1e-4);
  EXPECT_NEAR(b.upper, 1122.0185, 1e-4);
  const Band low = make_band(BandKind::third_octave, -15);
  EXPECT_NEAR(low.centre, 31.6228, 1e-4);
  EXPECT_NEAR(low.lower, 28.1838, 1e-4);
  EXPECT_NEAR(low.upper, 35.4813, 1e-4);
  EXPECT_EQ(low.label, "31.5");
  const Band oct = make_band(BandKind::octave, 1);
  EXPECT_NEAR(oct.centre, 1000.0 * std::pow(10.0, 0.3), 1e-9);
  EXPECT_NEAR(oct.upper / oct.lower, std::pow(10.0, 0.3), 1e-12);
  EXPECT_EQ(oct.label, "2000");
}

TEST(Bands, NominalLabelsAreIso266PreferredNumbers) {
  const std::array<const char*, 34> thirds = {
      "10",   "12.5", "16",   "20",   "25",   "31.5",  "40",    "50",    "63",
      "80",   "100",  "125",  "160",  "200",  "250",   "315",   "400",   "500",
      "630",  "800",  "1000", "1250", "1600", "2000",  "2500",  "3150",  "4000",
      "5000", "6300", "8000", "10000", "12500", "16000", "20000"};
  const auto set = make_band_set(BandKind::third_octave, 10, 20000);
  ASSERT_EQ(set.size(), thirds.size());
  for (std::size_t i = 0; i < set.size(); ++i) {
    EXPECT_EQ(set.bands[i].label, thirds[i]);
    EXPECT_NEAR(set.bands[i].centre, 1000.0 * std::pow(10.0, (static_cast<double>(i) - 20) / 10), 1e-9);
  }
  const std::array<const char*, 10> octaves = {"31.5", "63",   "125",  "250",  "500",
                                               "1000", "2000", "4000", "8000", "16000"};
  const auto oct = make_band_set(BandKind::octave, 31.5, 16000);
  ASSERT_EQ(oct.size(), octaves.size());
  for (std::size_t i = 0; i < oct.size(); ++i) EXPECT_EQ(oct.bands[i].label, octaves[i]);
}

TEST(Bands, BandContainingAFrequency) {
  EXPECT_EQ(band_index_containing(BandKind::third_octave, 20.0), -17);
  EXPECT_EQ(band_index_containing(BandKind::third_octave, 1122.0), 0);
  EXPECT_EQ(band_index_containing(BandKind::third_octave, 1122.1), 1);
  EXPECT_EQ(band_index_containing(BandKind::octave, 1400.0), 0);
  EXPECT_EQ(band_index_containing(BandKind::octave, 1420.0), 1);
}

// A sine at each exact mid-frequency, 25 Hz … 20 kHz at fs = 48 kHz: all its power in its own band.
TEST(BandLevels, SineAtEachMidFrequencyLandsInItsBandByPsd) {
  // Rectangular periodogram of 2^20 samples (Δf = 0.046 Hz): the leakage of an off-bin sine
  // beyond ±k bins is ≈ 2/(π² k), k ≥ 63 bins at 25 Hz → < 0.015 dB lost from its band.
  const double fs = 48000;
  const auto bands = make_band_set(BandKind::third_octave, 25, 20000);
  for (std::size_t i = 0; i < bands.size(); ++i) {
    const auto x = test::sine(1u << 20, fs, bands.bands[i].centre, 1.0, 0.3 * i);
    const auto ms = band_mean_squares_fft(x, fs, bands);
    EXPECT_NEAR(db(ms[i] / 0.5), 0.0, 0.015) << bands.bands[i].label;
    for (std::size_t j = 0; j < bands.size(); ++j)
      if (j != i) {
        EXPECT_LT(db(ms[j] / 0.5), -30.0) << bands.bands[i].label << " in " << bands.bands[j].label;
      }
  }
}

TEST(BandLevels, SineAtEachMidFrequencyLandsInItsBandByFilterBank) {
  // 3 s per tone, the first 0.5 s (start-up transient) discarded. Own band: 0 dB within 0.03 dB.
  // Neighbours of a 6th-order Butterworth third-octave are ≈ 18 dB down (Ω_lp = 2.0 one band off).
  const double fs = 48000;
  const auto bands = make_band_set(BandKind::third_octave, 25, 20000);
  const FilterBank bank(bands, fs);
  for (std::size_t i = 0; i < bands.size(); ++i) {
    const auto x = test::sine(3 * 48000, fs, bands.bands[i].centre, 1.0, 0.3 * i);
    const auto ms = bank.mean_squares(x, 0.5);
    EXPECT_NEAR(db(ms[i] / 0.5), 0.0, 0.03) << bands.bands[i].label;
    for (std::size_t j = 0; j < bands.size(); ++j)
      if (j != i) {
        EXPECT_LT(db(ms[j] / 0.5), -15.0) << bands.bands[i].label << " in " << bands.bands[j].label;
      }
  }
}

TEST(BandLevels, PartialBinRedistributionInterpolatesCumulativePower) {
  // Flat PSD of 1 unit²/Hz with Δf = 1 Hz: a band from 891.25 to 1122.02 Hz holds exactly its
  // width in power, though its edges fall inside bins.
  Spectrum psd;
  psd.resolution = 1.0;
  psd.sampling_rate = 4096;
  psd.segment_length = 4096;
  for (int k = 0; k <= 2048; ++k) {
    psd.frequency.push_back(k);
    psd.value.push_back(1.0);
  }
  const auto bands = make_band_set(BandKind::third_octave, 1000, 1250);
  const auto ms = band_mean_squares_from_psd(psd, bands);
  for (std::size_t i = 0; i < bands.size(); ++i)
    EXPECT_NEAR(ms[i], bands.bands[i].upper - bands.bands[i].lower, 1e-9);
}

// Least-squares slope of levels against band number.
double slope(const std::vector<double>& levels) {
  const double n = static_cast<double>(levels.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < levels.size(); ++i) {
    const double x = static_cast<double>(i);
    sx += x, sy += levels[i], sxx += x * x, sxy += x * levels[i];
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// White noise, σ = 1, fs = 48 kHz, 2^20 samples (T = 21.8 s), third-octaves 100 Hz … 8 kHz.
// A band of width B holds σ² B/(fs/2); its estimate has a relative standard deviation of
// 1/√(B T) (time–bandwidth product; for the periodogram the same: B/Δf independent χ²₂ bins),
// i.e. 0.19 dB at 100 Hz and 0.02 dB at 8 kHz. Each band is allowed 5 standard deviations;
// the fitted slope over 20 bands is then known to about ±0.006 dB/band: allowed ±0.03.
class WhiteNoiseBands : public ::testing::Test {
 protected:
  static constexpr double fs = 48000;
  void SetUp() override {
    x = test::white_noise(1u << 20, 1.0, 2024);
    bands = make_band_set(BandKind::third_octave, 100, 8000);
  }
  double tolerance_db(const Band& b) const {
    const double T = static_cast<double>(x.size()) / fs;
    return 5.0 * 4.343 / std::sqrt((b.upper - b.lower) * T);
  }
  std::vector<double> x;
  BandSet bands;
};

TEST_F(WhiteNoiseBands, RiseOneDecibelPerBandByPsd) {
  const auto levels = levels_db(band_mean_squares_fft(x, fs, bands), 1.0);
  for (std::size_t i = 0; i < bands.size(); ++i) {
    const Band& b = bands.bands[i];
    EXPECT_NEAR(levels[i], db((b.upper - b.lower) / (fs / 2)), tolerance_db(b)) << b.label;
  }
  EXPECT_NEAR(slope(levels), 1.0, 0.03);
}

TEST_F(WhiteNoiseBands, RiseOneDecibelPerBandByFilterBank) {
  // A Butterworth band-pass of prototype order n passes white noise over its noise bandwidth
  // B·(π/2n)/sin(π/2n) = 1.0472 B for n = 3 (exact for the analog LP → BP transform).
  const auto levels = levels_db(FilterBank(bands, fs).mean_squares(x, 0.5), 1.0);
  const double enbw = (std::numbers::pi / 6) / std::sin(std::numbers::pi / 6);
  for (std::size_t i = 0; i < bands.size(); ++i) {
    const Band& b = bands.bands[i];
    EXPECT_NEAR(levels[i], db(enbw * (b.upper - b.lower) / (fs / 2)), tolerance_db(b)) << b.label;
  }
  EXPECT_NEAR(slope(levels), 1.0, 0.03);
}

// Class-1 limits on the relative attenuation ΔA = −20 lg(|H(f)|/|H(f_m)|) (dB), at the octave
// breakpoints Ω = G^{0, 1/8, 1/4, 3/8, 1/2, 1, 2, 3, 4} and their reciprocals. These are the
// IEC 61260:1995 (= ANSI S1.11-2004) class-1 values, as also used by public implementations of
// the class-1 mask; the 2014 edition's Table 1 could not be verified (no copy available), so
// this is the well-known class-1 mask, not necessarily the 2014 table. For fractional bands the
// breakpoints are mapped by Ω_b = 1 + (G^{1/2b} − 1)/(G^{1/2} − 1)·(Ω_1 − 1) (1995 edition).
struct MaskPoint {
  double octave_exponent, min_db, max_db;
};
constexpr std::array<MaskPoint, 9> class1_mask = {{{0.0, -0.3, 0.3},
                                                   {1.0 / 8, -0.3, 0.4},
                                                   {1.0 / 4, -0.3, 0.6},
                                                   {3.0 / 8, -0.3, 1.3},
                                                   {1.0 / 2, 2.0, 5.0},
                                                   {1.0, 17.5, 1e9},
                                                   {2.0, 42.0, 1e9},
                                                   {3.0, 61.0, 1e9},
                                                   {4.0, 70.0, 1e9}}};

void expect_class1(const FilterBank& bank, int b) {
  const double G = std::pow(10.0, 0.3), fs = bank.sampling_rate();
  for (std::size_t i = 0; i < bank.bands().size(); ++i) {
    const Band& band = bank.bands().bands[i];
    const double ref = bank.response(i, band.centre);
    EXPECT_NEAR(20 * std::log10(ref), 0.0, 0.01) << band.label;
    for (const auto& p : class1_mask) {
      const double omega = 1.0 + (std::pow(G, 0.5 / b) - 1.0) / (std::sqrt(G) - 1.0) *
                                     (std::pow(G, p.octave_exponent) - 1.0);
      for (double f : {band.centre * omega, band.centre / omega}) {
        if (f >= fs / 2) continue;
        const double att = -20.0 * std::log10(bank.response(i, f) / ref);
        EXPECT_GE(att, p.min_db) << band.label << " Hz band at " << f << " Hz";
        EXPECT_LE(att, p.max_db) << band.label << " Hz band at " << f << " Hz";
      }
    }
    // −3 dB-ish at the exact edges (Butterworth: 3.01 dB).
    EXPECT_NEAR(-20.0 * std::log10(bank.response(i, band.upper) / ref), 3.01, 0.05) << band.label;
    EXPECT_NEAR(-20.0 * std::log10(bank.response(i, band.lower) / ref), 3.01, 0.05) << band.label;
  }
}

TEST(FilterBank, MeetsClass1MaskForThirdOctaves) {
  for (double fs : {48000.0, 44100.0}) {
    const double top = fs > 45000 ? 20000 : 16000;
    expect_class1(FilterBank(make_band_set(BandKind::third_octave, 20, top), fs), 3);
  }
  expect_class1(FilterBank(make_band_set(BandKind::third_octave, 1, 1000), 4096.0), 3);
}

TEST(FilterBank, MeetsClass1MaskForOctaves) {
  for (double fs : {48000.0, 44100.0})
    expect_class1(FilterBank(make_band_set(BandKind::octave, 31.5, 8000), fs), 1);
}

TEST(FilterBank, FarStopBandIsBelowMinus70dBIncludingAliases) {
  // Beyond Ω = G^4 (third-octave: 5.39 f_m) up to fs/2, and down to 1 Hz, including the images
  // folded at every halving of the rate.
  const double fs = 48000;
  const FilterBank bank(make_band_set(BandKind::third_octave, 20, 20000), fs);
  for (std::size_t i = 0; i < bank.bands().size(); ++i) {
    const Band& band = bank.bands().bands[i];
    const double ref = bank.response(i, band.centre);
    double worst = 1e9;
    for (double f = band.centre * 5.392; f < fs / 2; f *= 1.005) worst = std::min(worst, -20 * std::log10(bank.response(i, f) / ref));
    for (double f = band.centre / 5.392; f > 1; f /= 1.005) worst = std::min(worst, -20 * std::log10(bank.response(i, f) / ref));
    EXPECT_GT(worst, 70.0) << band.label;
  }
}

TEST(FilterBank, MeasuredSineResponseMatchesEffectiveResponse) {
  // The multirate implementation against response(): sines in the pass band, on the skirts and
  // at an image frequency that folds onto a low band after decimation.
  const double fs = 48000;
  const auto bands = make_band_set(BandKind::third_octave, 25, 8000);
  const FilterBank bank(bands, fs);
  const std::size_t i = 3;  // 50 Hz band, filtered after 6 halvings
  ASSERT_EQ(bands.bands[i].label, "50");
  ASSERT_EQ(bank.stage(i), 6);
  for (double f : {50.1187, 45.0, 56.0, 63.1, 40.0, 23950.0, 750.0 * 32 + 50.0}) {
    const auto x = test::sine(4 * 48000, fs, f);
    const double measured = bank.mean_squares(x, 1.0)[i] / 0.5;
    const double expected = std::pow(bank.response(i, f), 2);
    if (expected > 1e-4)
      EXPECT_NEAR(db(measured / expected), 0.0, 0.05) << f;
    else
      EXPECT_LT(measured, 1e-6) << f;  // ≥ 60 dB down: only the transient's tail remains
  }
}

TEST(FilterBank, StaysStableAndAccurateForVeryLowBands) {
  // 1.25 Hz third-octave at fs = 48 kHz (f_m/fs = 2.6·10⁻⁵) after 12 halvings.
  const double fs = 48000;
  const auto bands = make_band_set(BandKind::third_octave, 1.25, 1.25);
  const FilterBank bank(bands, fs);
  EXPECT_EQ(bank.stage(0), 12);
  const auto x = test::sine(40 * 48000, fs, bands.bands[0].centre, 2.0);
  EXPECT_NEAR(db(bank.mean_squares(x, 10.0)[0] / 2.0), 0.0, 0.05);
}

TEST(BandErrors, BandsAboveNyquistAreRejected) {
  const auto bands = make_band_set(BandKind::third_octave, 100, 20000);
  const auto x = test::sine(1000, 44100.0, 1000.0);
  const auto msg = test::input_error_message([&] { FilterBank(bands, 44100.0); });
  EXPECT_NE(msg.find("above the Nyquist frequency fs/2 = 22050 Hz"), std::string::npos) << msg;
  EXPECT_NE(test::input_error_message([&] { band_mean_squares_fft(x, 44100.0, bands); }).find("Nyquist"),
            std::string::npos);
  EXPECT_NE(test::input_error_message([&] { make_band_set(BandKind::octave, 1000, 100); }).find("must not exceed"),
            std::string::npos);
  EXPECT_NE(test::input_error_message([&] { make_band_set(BandKind::octave, -1, 100); }).find("> 0"),
            std::string::npos);
  const std::vector<double> empty;
  EXPECT_NE(test::input_error_message([&] { band_mean_squares_filter_bank(empty, 48000.0, make_band_set(BandKind::octave, 63, 1000)); }).find("empty"),
            std::string::npos);
}

}  // namespace
}  // namespace railnoise::signal
