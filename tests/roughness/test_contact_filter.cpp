// SPDX-License-Identifier: GPL-3.0-or-later
// Contact filters: the Hertzian line filter against its closed form (reference §7), the 2-D DPRS
// filter in its small-roughness limit, and both in the space domain.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "railnoise/core/error.hpp"
#include "railnoise/roughness/contact_filter.hpp"
#include "railnoise/roughness/synthesis.hpp"

namespace rr = railnoise::roughness;

namespace {
constexpr double pi = std::numbers::pi;
constexpr double a50 = 5.684e-3;      // Hertz semi-axis at 50 kN, R_w = 0.46 m, R_r = 0.30 m (§4.2)
constexpr double delta50 = 65.59e-6;  // static approach at 50 kN (§4.2)

// J₁ from its power series (independent of std::cyl_bessel_j), accurate for x ≤ 25.
double j1_series(double x) {
  long double sum = 0, term = x / 2.0L;
  for (int m = 0; m < 80; ++m) {
    sum += term;
    term *= -(x / 2.0L) * (x / 2.0L) / ((m + 1.0L) * (m + 2.0L));
  }
  return static_cast<double>(sum);
}
double h_closed(double ka) { return ka == 0 ? 1.0 : 2 * j1_series(ka) / ka; }

template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const railnoise::InputError& e) {
    return e.what();
  }
  return "";
}

railnoise::Profile sine_profile(double lambda, double amplitude, double dx, double length) {
  railnoise::Profile p;
  for (double x = 0; x <= length; x += dx) {
    p.x.push_back(x);
    p.z.push_back(amplitude * std::cos(2 * pi * x / lambda));
  }
  return p;
}
// Least-squares amplitude of cos and sin components at wavenumber k.
std::pair<double, double> project(const railnoise::Profile& p, double k) {
  double cc = 0, ss = 0, cs = 0, zc = 0, zs = 0;
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    const double c = std::cos(k * p.x[i]), s = std::sin(k * p.x[i]);
    cc += c * c, ss += s * s, cs += c * s, zc += p.z[i] * c, zs += p.z[i] * s;
  }
  const double det = cc * ss - cs * cs;
  return {(zc * ss - zs * cs) / det, (zs * cc - zc * cs) / det};
}
}  // namespace

// Closed form 2J₁(ka)/ka at the one-third-octave band centres 200 mm … 1.6 mm for a = 5.684 mm.
TEST(LineFilter, ClosedFormAtBandCentres) {
  for (int k = 7; k <= 28; ++k) {  // ka ≤ 22.5, where the series is accurate
    const double kw = 2 * pi / rr::band_centre_wavelength(k);
    EXPECT_NEAR(rr::hertz_line_filter(kw, a50), h_closed(kw * a50), 1e-10) << "band " << k;
  }
  // The reference's dB table (§7, 50 kN column, nominal wavelengths; rounded to 0.1 dB).
  const double lambda_mm[] = {100, 31.5, 16, 12.5, 10, 8, 6.3, 5, 4};
  const double dB[] = {-0.1, -1.4, -6.1, -11.3, -24.4, -20.1, -18.7, -39.5, -24.9};
  for (int i = 0; i < 9; ++i) {
    const double h = rr::hertz_line_filter(2 * pi / (lambda_mm[i] * 1e-3), a50);
    EXPECT_NEAR(20 * std::log10(std::abs(h)), dB[i], 0.051) << lambda_mm[i] << " mm";
  }
}

TEST(LineFilter, BesselZeros) {
  for (double z : {3.8317059702, 7.0155866698}) {
    EXPECT_NEAR(rr::hertz_line_filter(z / a50, a50), 0.0, 1e-9);
    EXPECT_GT(rr::hertz_line_filter(0.97 * z / a50, a50) * rr::hertz_line_filter(1.03 * z / a50, a50), -1.0);
    EXPECT_LT(rr::hertz_line_filter(0.97 * z / a50, a50) * rr::hertz_line_filter(1.03 * z / a50, a50), 0.0);
  }
  EXPECT_DOUBLE_EQ(rr::hertz_line_filter(0.0, a50), 1.0);
}

TEST(LineFilter, BandAverageAgainstTrapezoid) {
  for (int k = 10; k <= 28; k += 3) {
    const double lo = rr::band_lower_omega(k), hi = rr::band_upper_omega(k);
    const int n = 20000;
    double sum = 0;
    for (int i = 0; i <= n; ++i) {
      const double kw = lo + (hi - lo) * i / n;
      const double h = h_closed(kw * a50);
      sum += (i == 0 || i == n ? 0.5 : 1.0) * h * h;
    }
    const double expected = sum / n;
    EXPECT_NEAR(rr::hertz_line_power_gain(lo, hi, a50) / expected, 1.0, 1e-6) << "band " << k;
    EXPECT_NEAR(rr::band_power_gain(rr::LineFilter{a50}, k) / expected, 1.0, 1e-6);
  }
  // Band-averaged filter has no zeros: the 10 mm band (centre near the first zero) stays finite.
  EXPECT_GT(rr::band_power_gain(rr::LineFilter{a50}, 20), 1e-4);
}

// DPRS → line filter for small roughness; independent of b; uniform roughness passes unfiltered.
TEST(DprsFilter, SmallRoughnessTendsToLineFilter) {
  double worst = 0;
  for (double b_over_a : {0.01, 0.75, 1.0}) {
    const rr::DprsFilter f{a50, b_over_a * a50, delta50};
    for (double ka : {0.1, 0.5, 1.0, 2.0, 3.0, 3.8317, 5.0, 7.0156, 10.0, 20.0}) {
      const double k = ka / a50;
      const double line = h_closed(ka);
      const auto lin = rr::dprs_sinusoid_response(f, k, 0.0);  // linearised
      EXPECT_NEAR(lin.h1, line, 1e-9) << "ka = " << ka;
      const auto small = rr::dprs_sinusoid_response(f, k, 1e-3 * delta50);
      EXPECT_NEAR(small.h1, line, 1e-4) << "ka = " << ka << " b/a = " << b_over_a;
      worst = std::max(worst, std::abs(small.h1 - line));
    }
  }
  std::printf("    largest |h1 − 2J1(ka)/ka| at ε = 1e-3 δ0: %.2e\n", worst);
}

TEST(DprsFilter, LargeRoughnessLosesContact) {
  const rr::DprsFilter f{a50, 0.75 * a50, delta50};
  // Long wavelength: the whole contact moves with the roughness, whatever the amplitude.
  const auto longwave = rr::dprs_sinusoid_response(f, 0.01 / a50, 5 * delta50);
  EXPECT_NEAR(longwave.h1, 1.0, 1e-3);
  // Short wavelength, amplitude of the order of δ₀: springs in the valleys lose contact, the
  // contact rides on the peaks (mean r_eq > 0) and the filter departs from the linear one.
  const double k = 2.5 / a50;
  const auto big = rr::dprs_sinusoid_response(f, k, 0.5 * delta50);
  EXPECT_GT(big.mean, 0.005);
  EXPECT_GT(std::abs(big.h1 - h_closed(2.5)), 1e-3);
  // The deviation grows with the amplitude.
  const auto mid = rr::dprs_sinusoid_response(f, k, 0.1 * delta50);
  EXPECT_LT(std::abs(mid.h1 - h_closed(2.5)), std::abs(big.h1 - h_closed(2.5)));
}

// Space domain: moving average with the semi-ellipse kernel = 2J₁(ka)/ka (to the sampling error).
TEST(LineFilter, SpaceDomainMatchesClosedForm) {
  const double dx = 0.25e-3;
  const rr::ContactFilter f = rr::LineFilter{a50};
  for (double lambda : {0.1, 0.05, 0.02, 0.0125, 0.01, 0.008, 0.005}) {
    const auto p = sine_profile(lambda, 1e-6, dx, 0.5);
    const auto q = rr::apply(f, p);
    EXPECT_LT(q.x.front() - p.x.front(), a50 + dx);
    EXPECT_GE(q.x.front() - p.x.front(), a50 - 1e-12);
    const double k = 2 * pi / lambda;
    const auto [c, s] = project(q, k);
    EXPECT_NEAR(c / 1e-6, h_closed(k * a50), 2e-3) << "λ = " << lambda;
    EXPECT_NEAR(s / 1e-6, 0.0, 1e-6) << "λ = " << lambda;  // symmetric kernel: no phase shift
  }
}

TEST(DprsFilter, SpaceDomainSmallRoughnessEqualsLineFilter) {
  const double dx = 0.25e-3;
  const rr::DprsFilter d{a50, 0.75 * a50, delta50};
  for (double lambda : {0.05, 0.02, 0.01}) {
    const auto p = sine_profile(lambda, 1e-3 * delta50, dx, 0.2);
    const auto q = rr::apply(rr::ContactFilter{d}, p);
    const double k = 2 * pi / lambda;
    const auto [c, s] = project(q, k);
    EXPECT_NEAR(c / (1e-3 * delta50), h_closed(k * a50), 2e-3) << "λ = " << lambda;
  }
  // Equivalent roughness of a single position from a function: a uniform offset passes unchanged.
  EXPECT_NEAR(rr::dprs_equivalent_roughness(d, [](double) { return 3e-6; }), 3e-6, 1e-15);
}

// Filtered spectra: band levels of a filtered synthetic profile agree with the wavenumber-domain
// filtered band levels, and apply() on band levels agrees with both for a flat band spectrum.
TEST(ContactFilter, SpectrumAndProfileDomainsAgree) {
  const auto spec = rr::iso3095_limit_spectrum();
  const rr::ContactFilter f = rr::LineFilter{a50};
  const auto fs = rr::filtered_band_levels(spec, f, 6, 24);
  const auto fb = rr::apply(f, rr::band_levels(spec, 6, 24));
  for (std::size_t i = 0; i < fs.size(); ++i) EXPECT_NEAR(fs.level_dB[i], fb.level_dB[i], 1e-6);
  rr::SynthesisOptions o;
  o.range = {0.0031, 0.4};
  o.length = 20;
  o.dx = 0.25e-3;
  o.method = rr::SynthesisMethod::inverse_fft;
  std::vector<double> mean(24 - 6 + 1, 0.0);
  for (int s = 0; s < 8; ++s) {
    o.seed = 100 + s;
    const auto q = rr::apply(f, rr::synthesise(spec, o));
    const auto l = rr::profile_band_levels(q, 6, 24);
    for (std::size_t i = 0; i < l.size(); ++i) mean[i] += l.mean_square(i) / 8;
  }
  for (std::size_t i = 0; i < mean.size(); ++i)
    EXPECT_NEAR(10 * std::log10(mean[i] / 1e-12), fs.level_dB[i], 1.0) << "band " << fs.band[i];
  // DPRS band levels at the ISO limit amplitudes (a few µm ≪ δ₀ = 66 µm) stay close to the line filter.
  const auto fd = rr::apply(rr::ContactFilter{rr::DprsFilter{a50, 0.75 * a50, delta50}}, rr::band_levels(spec, 6, 24));
  for (std::size_t i = 0; i < fd.size(); ++i) EXPECT_NEAR(fd.level_dB[i], fb.level_dB[i], 0.5) << "band " << fd.band[i];
}

TEST(ContactFilter, BadInputs) {
  auto m = error_of([] { rr::hertz_line_filter(10, -1e-3); });
  EXPECT_NE(m.find("contact.a = -0.001"), std::string::npos) << m;
  m = error_of([] { rr::dprs_sinusoid_response(rr::DprsFilter{a50, 0, delta50}, 100, 1e-6); });
  EXPECT_NE(m.find("contact.b = 0"), std::string::npos) << m;
  m = error_of([] { rr::dprs_sinusoid_response(rr::DprsFilter{a50, a50, delta50}, 100, -1e-6); });
  EXPECT_NE(m.find("amplitude = -1e-06"), std::string::npos) << m;
  railnoise::Profile p{{0, 0.001, 0.003, 0.004}, {0, 0, 0, 0}};
  m = error_of([&] { rr::apply(rr::ContactFilter{rr::LineFilter{1e-4}}, p); });
  EXPECT_NE(m.find("uniformly spaced"), std::string::npos) << m;
  const auto s = sine_profile(0.01, 1e-6, 1e-3, 0.005);
  m = error_of([&] { rr::apply(rr::ContactFilter{rr::LineFilter{a50}}, s); });
  EXPECT_NE(m.find("shorter than the contact length"), std::string::npos) << m;
}
