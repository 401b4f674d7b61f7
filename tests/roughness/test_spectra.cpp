// SPDX-License-Identifier: GPL-3.0-or-later
// Spectra, band levels, ISO 3095 limit and CSV band tables against the reference
// (shared/reference/physics-and-standards.md §1.3, §2, §10).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "railnoise/core/error.hpp"
#include "railnoise/roughness/bands.hpp"
#include "railnoise/roughness/spectrum.hpp"

namespace rr = railnoise::roughness;
using railnoise::InputError;

namespace {
constexpr double pi = std::numbers::pi;

std::string write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("railnoise_roughness_" + name);
  std::ofstream(path) << text;
  return path.string();
}

// Message of the InputError thrown by f ("" if none).
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

// Reference §2.1 check values (cm²/(rad/m)), all six classes at Ω = 0.1, 1, 10 rad/m; §10 #9.
TEST(FraSpectrum, VerticalCheckValues) {
  const double table[6][3] = {{2.9829e+01, 1.2249e-01, 2.0437e-05}, {2.5084e+01, 1.0300e-01, 1.7186e-05},
                              {1.6793e+01, 6.8959e-02, 1.1506e-05}, {1.3245e+01, 5.4390e-02, 9.0748e-06},
                              {5.1616e+00, 2.1196e-02, 3.5364e-06}, {8.3521e-01, 3.4298e-03, 5.7224e-07}};
  const double omega[3] = {0.1, 1.0, 10.0};
  for (int c = 1; c <= 6; ++c) {
    const auto s = rr::fra_spectrum(c, rr::Direction::vertical);
    for (int j = 0; j < 3; ++j) {
      const double cm2 = s.psd(omega[j]) * 1e4;  // m² → cm²
      EXPECT_NEAR(cm2 / table[c - 1][j], 1.0, 1e-4) << "class " << c << " Ω = " << omega[j];
    }
  }
  // §10 #9 in SI: 2.1196e-2 cm²/(rad/m) = 2.1196e-6 m²/(rad/m).
  EXPECT_NEAR(rr::fra_spectrum(5).psd(1.0), 2.1196e-6, 5e-11);
  EXPECT_TRUE(rr::fra_spectrum(5).verified());
  EXPECT_FALSE(rr::fra_spectrum(5, rr::Direction::alignment).verified());
  EXPECT_FALSE(rr::fra_spectrum(5, rr::Direction::cross_level).verified());
}

// rms over wavelength bands from the closed-form integral (reference table: 4.07 and 15.50 mm).
TEST(FraSpectrum, RmsMatchesClosedForm) {
  const double k = 0.25, Av = 0.2095e-4, wc = 0.8245;
  auto prim = [&](double w) { return k * Av * (-1.0 / w - std::atan(w / wc) / wc); };
  auto closed = [&](double lmin, double lmax) {
    return std::sqrt(prim(2 * pi / lmin) - prim(2 * pi / lmax));
  };
  const auto s = rr::fra_spectrum(5);
  EXPECT_NEAR(s.rms(1.5, 30.0), closed(1.5, 30.0), 1e-9 * closed(1.5, 30.0));
  EXPECT_NEAR(s.rms(1.5, 30.0) * 1e3, 4.07, 0.005);
  EXPECT_NEAR(s.rms(1.5, 300.0) * 1e3, 15.50, 0.005);
  // Class 1 and 6 from the same table.
  EXPECT_NEAR(rr::fra_spectrum(1).rms(1.5, 30.0) * 1e3, 9.79, 0.005);
  EXPECT_NEAR(rr::fra_spectrum(6).rms(1.5, 300.0) * 1e3, 6.23, 0.005);
}

// Reference §2.2 and §10 #10.
TEST(GermanSpectrum, CheckValues) {
  const auto low = rr::german_spectrum(rr::Disturbance::low);
  const auto high = rr::german_spectrum(rr::Disturbance::high);
  EXPECT_NEAR(low.psd(1.0) / 1.6313e-7, 1.0, 1e-4);
  EXPECT_NEAR(low.psd(0.1) / 3.8118e-5, 1.0, 1e-4);
  EXPECT_NEAR(low.psd(10.0) / 2.7231e-11, 1.0, 1e-4);
  EXPECT_NEAR(high.psd(1.0) / 4.3694e-7, 1.0, 1e-4);
  EXPECT_NEAR(high.psd(0.1) / 1.0210e-4, 1.0, 1e-4);
  EXPECT_NEAR(high.psd(10.0) / 7.2940e-11, 1.0, 1e-4);
  // rms over λ = 1–80 m: 2.07 / 3.39 mm vertical, 1.50 / 2.56 mm alignment.
  EXPECT_NEAR(low.rms(1, 80) * 1e3, 2.07, 0.005);
  EXPECT_NEAR(high.rms(1, 80) * 1e3, 3.39, 0.005);
  EXPECT_NEAR(rr::german_spectrum(rr::Disturbance::low, rr::Direction::alignment).rms(1, 80) * 1e3, 1.50, 0.005);
  EXPECT_NEAR(rr::german_spectrum(rr::Disturbance::high, rr::Direction::alignment).rms(1, 80) * 1e3, 2.56, 0.005);
  // Closed form of the vertical integral.
  const double Av = 4.032e-7, wc = 0.8246, wr = 0.0206;
  auto prim = [&](double w) { return Av * wc * wc / (wc * wc - wr * wr) * (std::atan(w / wr) / wr - std::atan(w / wc) / wc); };
  const double exact = std::sqrt(prim(2 * pi / 1.0) - prim(2 * pi / 80.0));
  EXPECT_NEAR(low.rms(1, 80), exact, 1e-10 * exact);
  // Cross-level and gauge: the formulas of §2.2 at one point.
  const double w = 1.0, w2 = 1.0, c2 = wc * wc, r2 = wr * wr, s2 = 0.438 * 0.438;
  EXPECT_NEAR(rr::german_spectrum(rr::Disturbance::low, rr::Direction::cross_level).psd(w),
              Av / (0.75 * 0.75) * c2 * w2 / ((w2 + r2) * (w2 + c2) * (w2 + s2)), 1e-20);
  EXPECT_NEAR(rr::german_spectrum(rr::Disturbance::low, rr::Direction::gauge).psd(w),
              0.532e-7 * c2 * w2 / ((w2 + r2) * (w2 + c2) * (w2 + s2)), 1e-20);
}

// Reference §2.4 [C]: Sato's PSD in third-octave bands. Its A = 4.15e-8 is unverified [M]; this
// only checks the conversion against the reference's own computed levels.
TEST(SatoSpectrum, BandLevelsAsComputedInTheReference) {
  const auto s = rr::sato_spectrum();
  EXPECT_FALSE(s.verified());
  const double lambda[] = {0.5, 0.2, 0.1, 0.05, 0.04, 0.02, 0.01, 0.005};
  const double level[] = {17.9, 9.9, 3.9, -2.1, -4.1, -10.1, -16.1, -22.1};
  for (int i = 0; i < 8; ++i) {
    const int k = rr::band_for_wavelength(lambda[i]);
    const auto l = rr::band_levels(s, k, k);
    EXPECT_NEAR(l.level_dB[0], level[i], 0.051) << "λ = " << lambda[i];
  }
}

TEST(WavelengthBands, Grid) {
  EXPECT_EQ(rr::band_for_wavelength(0.1), 10);
  EXPECT_EQ(rr::band_for_wavelength(0.01), 20);
  EXPECT_EQ(rr::band_for_wavelength(0.4), 4);
  EXPECT_EQ(rr::band_for_wavelength(0.315), 5);
  EXPECT_EQ(rr::band_for_wavelength(0.00315), 25);
  EXPECT_NEAR(rr::band_centre_wavelength(10), 0.1, 1e-15);
  EXPECT_NEAR(rr::band_nominal_wavelength(5), 0.315, 1e-12);
  EXPECT_NEAR(rr::band_nominal_wavelength(16), 0.025, 1e-12);
  // Edges 2π·10^(k/10 ± 1/20) rad/m.
  EXPECT_NEAR(rr::band_lower_omega(10), 2 * pi * 10 * std::pow(10.0, -0.05), 1e-9);
  EXPECT_NEAR(rr::band_upper_omega(10), 2 * pi * 10 * std::pow(10.0, 0.05), 1e-9);
}

// Reference §1.3 and §10 #3.
TEST(Iso3095, LimitValues) {
  const auto iso = rr::iso3095_limit();
  ASSERT_EQ(iso.size(), 22u);
  EXPECT_DOUBLE_EQ(iso.level_of(rr::band_for_wavelength(0.10)), 4.9);
  EXPECT_DOUBLE_EQ(iso.level_of(rr::band_for_wavelength(0.01)), -8.0);
  EXPECT_DOUBLE_EQ(iso.level_of(rr::band_for_wavelength(0.40)), 17.1);
  EXPECT_DOUBLE_EQ(iso.level_of(rr::band_for_wavelength(0.00315)), -11.0);
  EXPECT_DOUBLE_EQ(iso.level_of(rr::band_for_wavelength(0.0315)), -5.0);
  const auto ext = rr::iso3095_limit(true);
  ASSERT_EQ(ext.size(), 35u);
  EXPECT_DOUBLE_EQ(ext.level_of(rr::band_for_wavelength(2.0)), 17.1);
  EXPECT_DOUBLE_EQ(ext.level_of(rr::band_for_wavelength(0.0025)), -11.6);
  EXPECT_DOUBLE_EQ(ext.level_of(rr::band_for_wavelength(0.0008)), -14.0);
  EXPECT_DOUBLE_EQ(ext.level_of(rr::band_for_wavelength(0.10)), 4.9);
}

// Band levels → equivalent PSD → band levels is the identity; the PSD is constant in a band.
TEST(BandSpectrum, RoundTripAndDensity) {
  const auto iso = rr::iso3095_limit();
  const auto s = rr::band_spectrum(iso);
  const auto back = rr::band_levels(s, 4, 25);
  for (std::size_t i = 0; i < iso.size(); ++i) EXPECT_NEAR(back.level_dB[i], iso.level_dB[i], 1e-9);
  const double lo = rr::band_lower_omega(10), hi = rr::band_upper_omega(10);
  const double density = std::pow(10.0, 0.49) * 1e-12 / (hi - lo);
  EXPECT_NEAR(s.psd(lo * 1.001) / density, 1.0, 1e-12);
  EXPECT_NEAR(s.psd(hi * 0.999) / density, 1.0, 1e-12);
  EXPECT_EQ(s.psd(2 * pi / 1.0), 0.0);  // outside the table
  EXPECT_TRUE(std::isinf(rr::band_levels(s, 0, 0).level_dB[0]));
}

// Wheel + rail: energetic sum (reference §10 #15 rail E = −8.0 dB, wheel n = −10.1 dB at 10 mm).
TEST(Combine, EnergeticSum) {
  rr::BandLevels rail{{19, 20, 21}, {-7.4, -8.0, -8.6}, "rail"};
  rr::BandLevels wheel{{20, 21, 22}, {-10.1, -8.6, 0.0}, "wheel"};
  const auto c = rr::combine(rail, wheel);
  ASSERT_EQ(c.size(), 2u);  // shared bands only
  EXPECT_EQ(c.band[0], 20);
  EXPECT_NEAR(c.level_dB[0], 10 * std::log10(std::pow(10.0, -0.8) + std::pow(10.0, -1.01)), 1e-12);
  EXPECT_NEAR(c.level_dB[1], -8.6 + 10 * std::log10(2.0), 1e-12);
  // The same through spectra: PSDs add.
  const auto cs = rr::combine(rr::band_spectrum(rail), rr::band_spectrum(wheel));
  const auto l = rr::band_levels(cs, 20, 21);
  EXPECT_NEAR(l.level_dB[0], c.level_dB[0], 1e-9);
  EXPECT_NEAR(l.level_dB[1], c.level_dB[1], 1e-9);
  // Irregularity + short-wave roughness (seed 002): PSDs add pointwise.
  const auto v = rr::combine(rr::fra_spectrum(5), rr::sato_spectrum());
  EXPECT_NEAR(v.psd(20.0), rr::fra_spectrum(5).psd(20.0) + 4.15e-8 / 8000.0, 1e-18);
  EXPECT_FALSE(v.verified());
  EXPECT_NE(error_of([&] { rr::combine(rr::BandLevels{{1}, {0.0}, "a"}, rr::BandLevels{{2}, {0.0}, "b"}); })
                .find("share no wavelength band"),
            std::string::npos);
}

TEST(BandCsv, ReadsMillimetresAndMetres) {
  const auto p = write_temp("mm.csv", "# CNOSSOS-style rail roughness\nwavelength_mm,level_dB\n10,-8.0\n100,4.9\n31.5,-5\n");
  const auto t = rr::read_band_levels_csv(p);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t.band[0], 10);  // sorted by decreasing wavelength
  EXPECT_EQ(t.band[1], 15);
  EXPECT_EQ(t.band[2], 20);
  EXPECT_DOUBLE_EQ(t.level_dB[1], -5.0);
  const auto q = write_temp("m.csv", "level_dB,wavelength_m\n4.9,0.1\n-8.0,0.01\n");
  const auto u = rr::read_band_levels_csv(q);
  ASSERT_EQ(u.size(), 2u);
  EXPECT_DOUBLE_EQ(u.level_of(10), 4.9);
  EXPECT_DOUBLE_EQ(u.level_of(20), -8.0);
}

TEST(Errors, FraClassOutOfRange) {
  const auto m = error_of([] { rr::fra_spectrum(7); });
  EXPECT_NE(m.find("fra.class = 7"), std::string::npos) << m;
  EXPECT_NE(m.find("must be 1, 2, 3, 4, 5 or 6"), std::string::npos) << m;
  EXPECT_NE(error_of([] { rr::fra_spectrum(0); }).find("fra.class = 0"), std::string::npos);
  EXPECT_NE(error_of([] { rr::fra_spectrum(5, rr::Direction::gauge); }).find("no FRA gauge coefficients"),
            std::string::npos);
}

TEST(Errors, BadWavelengths) {
  auto m = error_of([] { rr::band_for_wavelength(-0.1); });
  EXPECT_NE(m.find("wavelength = -0.1 m"), std::string::npos) << m;
  EXPECT_NE(m.find("must be a finite number > 0"), std::string::npos) << m;
  m = error_of([] { rr::band_for_wavelength(0.0112); });
  EXPECT_NE(m.find("is not a one-third-octave band centre wavelength"), std::string::npos) << m;
  m = error_of([] { rr::fra_spectrum(5).rms(-1.0, 30.0); });
  EXPECT_NE(m.find("lambda_min = -1"), std::string::npos) << m;
}

TEST(Errors, BadCsv) {
  auto m = error_of([] { rr::read_band_levels_csv(write_temp("empty.csv", "")); });
  EXPECT_NE(m.find("the file is empty"), std::string::npos) << m;
  m = error_of([] { rr::read_band_levels_csv(write_temp("header.csv", "wavelength_mm,level_dB\n")); });
  EXPECT_NE(m.find("no data rows"), std::string::npos) << m;
  m = error_of([] { rr::read_band_levels_csv(write_temp("neg.csv", "wavelength_mm,level_dB\n-10,3\n"), "rail.roughness"); });
  EXPECT_NE(m.find("rail.roughness = -10 mm (data row 1)"), std::string::npos) << m;
  EXPECT_NE(m.find("a wavelength must be > 0"), std::string::npos) << m;
  m = error_of([] { rr::read_band_levels_csv(write_temp("odd.csv", "wavelength_mm,level_dB\n10,3\n11,3\n")); });
  EXPECT_NE(m.find("11 mm (data row 2)"), std::string::npos) << m;
  EXPECT_NE(m.find("not a one-third-octave band centre"), std::string::npos) << m;
  m = error_of([] { rr::read_band_levels_csv(write_temp("dup.csv", "wavelength_mm,level_dB\n10,3\n10,4\n")); });
  EXPECT_NE(m.find("this band is given twice"), std::string::npos) << m;
  m = error_of([] { rr::read_band_levels_csv(write_temp("cols.csv", "lambda,level_dB\n10,3\n")); });
  EXPECT_NE(m.find("neither a `wavelength_mm` nor a `wavelength_m` column"), std::string::npos) << m;
  m = error_of([] { rr::read_band_levels_csv(write_temp("both.csv", "wavelength_mm,wavelength_m,level_dB\n10,0.01,3\n")); });
  EXPECT_NE(m.find("both `wavelength_mm` and `wavelength_m`"), std::string::npos) << m;
  m = error_of([] { rr::read_band_levels_csv(write_temp("nolevel.csv", "wavelength_mm,L\n10,3\n")); });
  EXPECT_NE(m.find("no `level_dB` column"), std::string::npos) << m;
  m = error_of([] { rr::read_band_levels_csv("/nonexistent/railnoise_roughness.csv"); });
  EXPECT_NE(m.find("cannot open"), std::string::npos) << m;
}
