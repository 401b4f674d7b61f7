// SPDX-License-Identifier: GPL-3.0-or-later
// Synthesised profiles reproduce their spectrum: seed 002's setting (FRA class 5 "US V-class"
// plus short-wave roughness, wavelength range from the speed and 50 Hz – 5 kHz), analysed with
// the signal library's Welch PSD and third-octave band integration, averaged over 16 seeds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <string>

#include "railnoise/core/error.hpp"
#include "railnoise/roughness/synthesis.hpp"
#include "railnoise/signal/bands.hpp"
#include "railnoise/signal/fft.hpp"

namespace rr = railnoise::roughness;
namespace sg = railnoise::signal;

namespace {
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const railnoise::InputError& e) {
    return e.what();
  }
  return "";
}

// Band mean squares of a profile, computed here directly with the signal library:
// spatial frequency 1/λ in m⁻¹ plays the role of Hz, so signal band k − 30 is wavelength band k.
std::vector<double> band_ms(const railnoise::Profile& p, int k1, int k2) {
  const double dx = p.x[1] - p.x[0];
  sg::WelchOptions w;
  w.segment_length = 16384;
  w.window = sg::Window::hann;
  w.detrend = sg::Detrend::linear;
  const auto psd = sg::welch_psd(p.z, 1.0 / dx, w);
  sg::BandSet set;
  for (int k = k1; k <= k2; ++k) set.bands.push_back(sg::make_band(sg::BandKind::third_octave, k - 30));
  return sg::band_mean_squares_from_psd(psd, set);
}

// The spectrum of seed 002: FRA class 5 vertical + Sato short-wave roughness.
rr::Spectrum seed002_spectrum() { return rr::combine(rr::fra_spectrum(5), rr::sato_spectrum()); }

void check_bands(rr::SynthesisMethod method, int components_per_band) {
  const auto spec = seed002_spectrum();
  const double V = 160 / 3.6;
  rr::SynthesisOptions o;
  o.range = rr::wavelength_range(V, 50, 5000);
  o.length = 60;
  o.method = method;
  o.components_per_band = components_per_band;
  // Bands whose edges lie inside [Ω_min, Ω_max]: k = 2 … 20 (0.63 m … 1 cm).
  const int k1 = 2, k2 = 20;
  std::vector<double> mean(k2 - k1 + 1, 0.0);
  constexpr int seeds = 16;
  for (int s = 0; s < seeds; ++s) {
    o.seed = 1000 + s;
    const auto p = rr::synthesise(spec, o);
    const auto ms = band_ms(p, k1, k2);
    for (std::size_t i = 0; i < ms.size(); ++i) mean[i] += ms[i] / seeds;
  }
  const auto expected = rr::band_levels(spec, k1, k2);
  double worst = 0;
  for (int k = k1; k <= k2; ++k) {
    const double got = 10 * std::log10(mean[k - k1] / 1e-12);
    worst = std::max(worst, std::abs(got - expected.level_dB[k - k1]));
    EXPECT_NEAR(got, expected.level_dB[k - k1], 1.0) << "band k = " << k << " (λ = " << rr::band_nominal_wavelength(k)
                                                     << " m)";
  }
  std::printf("    largest band deviation over 16 seeds: %.3f dB\n", worst);
}
}  // namespace

TEST(Synthesis, WavelengthRangeFromSpeed) {
  const auto r = rr::wavelength_range(160 / 3.6, 50, 5000);
  EXPECT_NEAR(r.lambda_min, 160 / 3.6 / 5000, 1e-15);
  EXPECT_NEAR(r.lambda_max, 160 / 3.6 / 50, 1e-12);
}

TEST(Synthesis, HarmonicReproducesBandLevels) { check_bands(rr::SynthesisMethod::harmonic, 32); }
TEST(Synthesis, InverseFftReproducesBandLevels) { check_bands(rr::SynthesisMethod::inverse_fft, 0); }

TEST(Synthesis, BandSpectrumFromIso3095) {
  // Equivalent PSD of the ISO 3095 limit, synthesised and re-analysed: within 1 dB per band.
  const auto spec = rr::iso3095_limit_spectrum();
  rr::SynthesisOptions o;
  o.range = {0.01, 0.4};
  o.length = 30;
  o.method = rr::SynthesisMethod::inverse_fft;
  const int k1 = 5, k2 = 19;
  std::vector<double> mean(k2 - k1 + 1, 0.0);
  for (int s = 0; s < 16; ++s) {
    o.seed = 7 + s;
    const auto ms = band_ms(rr::synthesise(spec, o), k1, k2);
    for (std::size_t i = 0; i < ms.size(); ++i) mean[i] += ms[i] / 16;
  }
  const auto iso = rr::iso3095_limit();
  for (int k = k1; k <= k2; ++k)
    EXPECT_NEAR(10 * std::log10(mean[k - k1] / 1e-12), iso.level_of(k), 1.0) << "band k = " << k;
}

TEST(Synthesis, VarianceAndReproducibility) {
  const auto spec = seed002_spectrum();
  rr::SynthesisOptions o;
  o.range = rr::wavelength_range(120 / 3.6, 50, 5000);
  o.length = 20;
  o.seed = 42;
  o.method = rr::SynthesisMethod::inverse_fft;
  const auto a = rr::synthesise(spec, o);
  EXPECT_NEAR(a.x[1] - a.x[0], o.range.lambda_min / 10, 1e-15);
  EXPECT_GE(a.x.back() - a.x.front(), o.length);
  // Periodic FFT profile: the sample mean square is Σ a_k²/2 = ∫ S dΩ over the range exactly.
  const double ms = std::inner_product(a.z.begin(), a.z.end(), a.z.begin(), 0.0) / static_cast<double>(a.z.size());
  const double var = std::pow(spec.rms(o.range.lambda_min, o.range.lambda_max), 2);
  EXPECT_NEAR(ms / var, 1.0, 1e-9);
  // Same seed → same profile; another seed → another profile.
  const auto b = rr::synthesise(spec, o);
  EXPECT_EQ(a.z, b.z);
  o.seed = 43;
  const auto c = rr::synthesise(spec, o);
  EXPECT_NE(a.z, c.z);
  // Harmonic: deterministic too, and x0 shifts the same function z(x).
  o.method = rr::SynthesisMethod::harmonic;
  o.length = 2;
  o.components_per_band = 8;
  const auto h1 = rr::synthesise(spec, o);
  o.x0 = h1.x[100];
  const auto h2 = rr::synthesise(spec, o);
  for (std::size_t j = 0; j < 50; ++j) EXPECT_NEAR(h2.z[j], h1.z[j + 100], 1e-12);
}

TEST(Synthesis, BadOptions) {
  const auto spec = rr::fra_spectrum(5);
  rr::SynthesisOptions o;
  o.range = {-0.01, 1.0};
  o.length = 10;
  auto m = error_of([&] { rr::synthesise(spec, o); });
  EXPECT_NE(m.find("range.lambda_min = -0.01 m"), std::string::npos) << m;
  o.range = {0.01, 1.0};
  o.dx = 0.002;
  m = error_of([&] { rr::synthesise(spec, o); });
  EXPECT_NE(m.find("dx = 0.002 m"), std::string::npos) << m;
  EXPECT_NE(m.find("≤ λ_min/10"), std::string::npos) << m;
  o.dx = 0;
  o.length = 0.5;
  m = error_of([&] { rr::synthesise(spec, o); });
  EXPECT_NE(m.find("at least the longest wavelength"), std::string::npos) << m;
  m = error_of([] { rr::wavelength_range(40, 5000, 50); });
  EXPECT_NE(m.find("must be ≥ f_min"), std::string::npos) << m;
  m = error_of([] { rr::wavelength_range(-1, 50, 5000); });
  EXPECT_NE(m.find("speed = -1"), std::string::npos) << m;
}
