// SPDX-License-Identifier: GPL-3.0-or-later
// IEC 61672-1 frequency weightings: Annex E constants, check values, Table 3, digital filters.
#include <array>
#include <cmath>

#include <gtest/gtest.h>

#include "railnoise/signal/bands.hpp"
#include "railnoise/signal/levels.hpp"
#include "railnoise/signal/weighting.hpp"
#include "signal_test_util.hpp"

namespace railnoise::signal {
namespace {

// Half a unit of the printed 0.1 dB, plus 0.001 dB: at 160 Hz the exact-constant value is
// −13.34996 dB where the table prints −13.4 (a tie broken by the standard's own rounding; the
// rounded constants of Annex E move A by up to 0.005 dB, reference §1.2).
constexpr double printed_precision = 0.051;

TEST(Weighting, AnnexEConstantsAreDerivedExactly) {
  // Reference §1.2 [V+C]: the exact pole frequencies as printed in the Annex E implementation.
  const auto& k = iec61672_constants();
  EXPECT_NEAR(k.f1, 20.598997057618316, 1e-10);
  EXPECT_NEAR(k.f2, 107.65264864304629, 1e-10);
  EXPECT_NEAR(k.f3, 737.8622307362901, 1e-9);
  EXPECT_NEAR(k.f4, 12194.217147998012, 1e-8);
  EXPECT_DOUBLE_EQ(k.a1000_db, -2.000);
  EXPECT_DOUBLE_EQ(k.c1000_db, -0.062);
  // The normalisation constants are the bracket terms at 1 kHz rounded (−1.99966, −0.0619 dB).
  EXPECT_NEAR(a_weighting_bracket_db(1000.0), -1.99966, 1e-5);
  EXPECT_NEAR(c_weighting_bracket_db(1000.0), -0.0619, 1e-4);
}

TEST(Weighting, CheckValuesToOneHundredthDecibel) {
  const double f315 = 1000.0 * std::pow(10.0, -1.5), f4k = 1000.0 * std::pow(10.0, 0.6);
  EXPECT_NEAR(weighting_db(Weighting::A, f315), -39.44, 0.005);
  EXPECT_NEAR(weighting_db(Weighting::A, 1000.0), 0.00, 0.005);
  EXPECT_NEAR(weighting_db(Weighting::A, f4k), 0.97, 0.005);
  EXPECT_NEAR(weighting_db(Weighting::A, 1000.0), 0.0003, 0.0001);  // not re-normalised
  EXPECT_DOUBLE_EQ(weighting_db(Weighting::Z, 31.5), 0.0);
  EXPECT_TRUE(std::isinf(weighting_db(Weighting::A, 0.0)));
}

TEST(Weighting, Table3AValuesAtExactMidFrequencies) {
  // IEC 61672-1 Table 3, A column, 10 Hz … 20 kHz (reference §1.1, [V] via pyfar).
  const std::array<double, 34> table3 = {-70.4, -63.4, -56.7, -50.5, -44.7, -39.4, -34.6, -30.2, -26.2,
                                         -22.5, -19.1, -16.1, -13.4, -10.9, -8.6,  -6.6,  -4.8,  -3.2,
                                         -1.9,  -0.8,  0.0,   0.6,   1.0,   1.2,   1.3,   1.2,   1.0,
                                         0.5,   -0.1,  -1.1,  -2.5,  -4.3,  -6.6,  -9.3};
  const auto bands = make_band_set(BandKind::third_octave, 10, 20000);
  ASSERT_EQ(bands.size(), table3.size());
  for (std::size_t i = 0; i < bands.size(); ++i)
    EXPECT_NEAR(weighting_db(Weighting::A, bands.bands[i].centre), table3[i], printed_precision)
        << bands.bands[i].label;
}

TEST(Weighting, Table3CValuesAtExactMidFrequencies) {
  // C column of Table 3 [M: recalled, not read in a retrieved copy]; every value agrees with E.1
  // at the exact mid-frequency rounded to 0.1 dB, as the A column does.
  const std::array<double, 34> table3 = {-14.3, -11.2, -8.5, -6.2, -4.4, -3.0, -2.0, -1.3, -0.8,
                                         -0.5,  -0.3,  -0.2, -0.1, 0.0,  0.0,  0.0,  0.0,  0.0,
                                         0.0,   0.0,   0.0,  0.0,  -0.1, -0.2, -0.3, -0.5, -0.8,
                                         -1.3,  -2.0,  -3.0, -4.4, -6.2, -8.5, -11.2};
  const auto bands = make_band_set(BandKind::third_octave, 10, 20000);
  for (std::size_t i = 0; i < bands.size(); ++i)
    EXPECT_NEAR(weighting_db(Weighting::C, bands.bands[i].centre), table3[i], printed_precision)
        << bands.bands[i].label;
}

TEST(Weighting, BandLevelsAreWeightedAtExactMidFrequencies) {
  const auto bands = make_band_set(BandKind::third_octave, 31.5, 4000);
  std::vector<double> flat(bands.size(), 80.0);
  const auto a = weight_band_levels(flat, bands.centres(), Weighting::A);
  EXPECT_NEAR(a.front(), 80.0 - 39.440, 0.001);
  EXPECT_NEAR(a.back(), 80.0 + 0.970, 0.001);
  const auto z = weight_band_levels(flat, bands.centres(), Weighting::Z);
  EXPECT_EQ(z, flat);
  std::vector<double> short_levels(3, 80.0);
  EXPECT_NE(test::input_error_message([&] { weight_band_levels(short_levels, bands.centres(), Weighting::A); })
                .find("one level per band"),
            std::string::npos);
}

TEST(WeightingFilter, DigitalResponseFollowsAnalyticCurveUpToQuarterSamplingRate) {
  // Much tighter than class 1 (IEC 61672-1 class-1 tolerances are ±0.7 dB at 1 kHz, ≥ ±1 dB
  // elsewhere [M]): within 0.1 dB from 10 Hz to fs/4 for common rates.
  for (double fs : {16000.0, 32000.0, 44100.0, 48000.0, 51200.0, 96000.0}) {
    for (auto w : {Weighting::A, Weighting::C}) {
      const Sos sos = weighting_filter(w, fs);
      double worst = 0;
      for (double f = 10.0; f <= fs / 4; f *= 1.01) {
        const double digital = 20 * std::log10(std::abs(frequency_response(sos, f, fs)));
        worst = std::max(worst, std::abs(digital - weighting_db(w, f)));
      }
      EXPECT_LT(worst, 0.1) << fs << (w == Weighting::A ? " A" : " C");
    }
  }
}

TEST(WeightingFilter, TimeSignalIsWeightedByTheCurve) {
  // Sines through the causal A filter: the level change is the designed |H(f)|² and within
  // 0.06 dB of A(f) (first 0.5 s discarded).
  const double fs = 48000;
  for (double f : {31.6228, 100.0, 1000.0, 3981.07, 10000.0}) {
    const auto x = test::sine(2 * 48000, fs, f);
    const auto y = apply_weighting(x, fs, Weighting::A);
    const std::vector<double> tail(y.begin() + 24000, y.end());
    const double level = 10 * std::log10(test::mean_sq(tail) / 0.5);
    const double designed = 20 * std::log10(std::abs(frequency_response(weighting_filter(Weighting::A, fs), f, fs)));
    EXPECT_NEAR(level, designed, 0.005) << f;
    EXPECT_NEAR(level, weighting_db(Weighting::A, f), 0.06) << f;
  }
  const auto x = test::sine(1000, fs, 50.0);
  EXPECT_EQ(apply_weighting(x, fs, Weighting::Z), x);
}

TEST(WeightingErrors, BadInputIsRejected) {
  EXPECT_NE(test::input_error_message([] { weighting_filter(Weighting::A, 1000.0); }).find("above 2 kHz"),
            std::string::npos);
  EXPECT_NE(test::input_error_message([] { weighting_db(Weighting::A, std::nan("")); }).find("finite"),
            std::string::npos);
  const std::vector<double> empty;
  EXPECT_NE(test::input_error_message([&] { apply_weighting(empty, 48000.0, Weighting::A); }).find("empty"),
            std::string::npos);
}

}  // namespace
}  // namespace railnoise::signal
