// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/roughness/synthesis.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "railnoise/roughness/detail.hpp"
#include "railnoise/signal/bands.hpp"
#include "railnoise/signal/fft.hpp"

namespace railnoise::roughness {

namespace {
constexpr double two_pi = 2 * std::numbers::pi;

double draw_phase(std::mt19937_64& g) {
  return two_pi * static_cast<double>(g() >> 11) * 0x1.0p-53;
}

// Sampling of the profile.
struct Grid {
  double dx;      // sample step (m)
  std::size_t n;  // number of samples
};

// Checks the wavelength range, length, step and start of the options; returns the sampling.
Grid checked_grid(const SynthesisOptions& o) {
  const double lmin = o.range.lambda_min, lmax = o.range.lambda_max;
  if (!std::isfinite(lmin) || !(lmin > 0))
    detail::input_error("range.lambda_min", fmt::format("{} m", lmin), "a wavelength must be a finite number > 0 (m)");
  if (!std::isfinite(lmax) || !(lmax > lmin))
    detail::input_error("range.lambda_max", fmt::format("{} m", lmax),
                        fmt::format("must be finite and > lambda_min = {} m", lmin));
  if (!std::isfinite(o.length) || !(o.length >= lmax))
    detail::input_error("length", fmt::format("{} m", o.length),
                        fmt::format("the profile must be at least the longest wavelength λ_max = {} m long", lmax));
  double dx = o.dx == 0 ? lmin / 10 : o.dx;
  if (!std::isfinite(dx) || !(dx > 0) || dx > lmin / 10 * (1 + 1e-12))
    detail::input_error("dx", fmt::format("{} m", o.dx),
                        fmt::format("must be > 0 and ≤ λ_min/10 = {} m (or 0 for λ_min/10)", lmin / 10));
  if (!std::isfinite(o.x0)) detail::input_error("x0", fmt::format("{}", o.x0), "must be finite");
  const double samples = std::ceil(o.length / dx - 1e-9) + 1;
  if (samples > 2e8)
    detail::input_error("length", fmt::format("{} m", o.length),
                        fmt::format("needs {:.3g} samples at dx = {} m; at most 2e8", samples, dx));
  return {dx, static_cast<std::size_t>(samples)};
}

// Inverse FFT: one component per FFT bin in [wmin, wmax], with the power of the bin.
std::vector<double> inverse_fft_heights(const Spectrum& spectrum, const SynthesisOptions& o, double wmin,
                                        double wmax, Grid grid, std::mt19937_64& rng) {
  const double dx = grid.dx;
  const std::size_t n = grid.n;
  const double dw = two_pi / (static_cast<double>(n) * dx);
  std::vector<signal::Complex> X(n / 2 + 1, 0.0);
  const auto k_lo = static_cast<std::size_t>(std::max(1.0, std::floor(wmin / dw + 0.5)));
  const auto k_hi = std::min(static_cast<std::size_t>(std::floor(wmax / dw + 0.5)), (n - 1) / 2);
  for (std::size_t k = k_lo; k <= k_hi; ++k) {
    const double lo = std::max(wmin, (static_cast<double>(k) - 0.5) * dw);
    const double hi = std::min(wmax, (static_cast<double>(k) + 0.5) * dw);
    const double phi = draw_phase(rng);
    if (hi <= lo) continue;
    const double a = std::sqrt(2 * spectrum.integral(lo, hi));
    // Phase referred to x = 0, so that z(x) = Σ a cos(Ω x + φ) whatever x0 is.
    X[k] = std::polar(0.5 * static_cast<double>(n) * a, phi + static_cast<double>(k) * dw * o.x0);
  }
  return signal::inverse_real_fft(X, n);
}

// Harmonic: components_per_band log-spaced cosines per one-third octave of [wmin, wmax], each
// with the power of its sub-band, summed into p.z at the positions p.x.
void add_cosine_components(const Spectrum& spectrum, const SynthesisOptions& o, double wmin, double wmax,
                           double dx, std::mt19937_64& rng, Profile& p) {
  const std::size_t n = p.x.size();
  if (o.components_per_band < 1)
    detail::input_error("components_per_band", std::to_string(o.components_per_band), "must be ≥ 1");
  const double decades = std::log10(wmax / wmin);
  const auto m = static_cast<std::size_t>(std::max(1.0, std::ceil(10.0 * decades * o.components_per_band)));
  const double ratio = std::pow(wmax / wmin, 1.0 / static_cast<double>(m));
  std::vector<double> amp(m), omega(m), phase(m), c(m), s(m), cd(m), sd(m);
  for (std::size_t i = 0; i < m; ++i) {
    const double lo = wmin * std::pow(ratio, static_cast<double>(i));
    const double hi = i + 1 == m ? wmax : lo * ratio;
    omega[i] = std::sqrt(lo * hi);
    amp[i] = std::sqrt(2 * spectrum.integral(lo, hi));
    phase[i] = draw_phase(rng);
    cd[i] = std::cos(omega[i] * dx);
    sd[i] = std::sin(omega[i] * dx);
  }
  // Phasor recurrence per component, re-anchored to the exact cosine every 512 samples.
  constexpr std::size_t anchor = 512;
  for (std::size_t j = 0; j < n; ++j) {
    if (j % anchor == 0)
      for (std::size_t i = 0; i < m; ++i) {
        const double arg = omega[i] * p.x[j] + phase[i];
        c[i] = std::cos(arg);
        s[i] = std::sin(arg);
      }
    double zj = 0;
    for (std::size_t i = 0; i < m; ++i) {
      zj += amp[i] * c[i];
      const double cn = c[i] * cd[i] - s[i] * sd[i];
      s[i] = s[i] * cd[i] + c[i] * sd[i];
      c[i] = cn;
    }
    p.z[j] = zj;
  }
}
}  // namespace

WavelengthRange wavelength_range(double speed, double f_min, double f_max) {
  detail::require_positive(speed, "speed");
  detail::require_positive(f_min, "f_min");
  detail::require_positive(f_max, "f_max");
  if (f_max < f_min)
    detail::input_error("f_max", fmt::format("{} Hz", f_max), fmt::format("must be ≥ f_min = {} Hz", f_min));
  return {speed / f_max, speed / f_min};
}

Profile synthesise(const Spectrum& spectrum, const SynthesisOptions& o) {
  const Grid grid = checked_grid(o);
  const double dx = grid.dx;
  const std::size_t n = grid.n;
  const double wmin = two_pi / o.range.lambda_max, wmax = two_pi / o.range.lambda_min;
  std::mt19937_64 rng(o.seed);

  Profile p;
  p.x.resize(n);
  for (std::size_t j = 0; j < n; ++j) p.x[j] = o.x0 + static_cast<double>(j) * dx;
  p.z.assign(n, 0.0);

  if (o.method == SynthesisMethod::inverse_fft) {
    auto z = inverse_fft_heights(spectrum, o, wmin, wmax, grid, rng);
    p.z = std::move(z);
    return p;
  }
  add_cosine_components(spectrum, o, wmin, wmax, dx, rng, p);
  return p;
}

BandLevels profile_band_levels(const Profile& profile, int k_first, int k_last, std::size_t segment_length) {
  const std::size_t n = profile.x.size();
  if (n < 16 || profile.z.size() != n)
    detail::input_error("profile", fmt::format("{} samples", n),
                        "a profile needs at least 16 samples and as many heights as positions");
  const double dx = (profile.x.back() - profile.x.front()) / static_cast<double>(n - 1);
  if (!(dx > 0)) detail::input_error("profile", "", "positions must increase");
  for (std::size_t j = 1; j < n; ++j)
    if (std::abs(profile.x[j] - profile.x[j - 1] - dx) > 1e-6 * dx)
      detail::input_error("profile", fmt::format("x = {} m", profile.x[j]),
                          "positions must be uniformly spaced for a spectral analysis");
  if (k_last < k_first)
    detail::input_error("bands", fmt::format("{} … {}", k_first, k_last), "the first band must not follow the last");
  // Spatial frequency 1/λ (m⁻¹) as "Hz": signal band x = k − 30 is wavelength band k.
  const double fs = 1.0 / dx;
  signal::WelchOptions w;
  w.segment_length = std::min(segment_length, n);
  w.overlap = 0.5;
  w.window = signal::Window::hann;
  w.detrend = signal::Detrend::linear;
  const auto psd = signal::welch_psd(profile.z, fs, w);
  signal::BandSet set;
  set.kind = signal::BandKind::third_octave;
  for (int k = k_first; k <= k_last; ++k) set.bands.push_back(signal::make_band(signal::BandKind::third_octave, k - 30));
  const auto ms = signal::band_mean_squares_from_psd(psd, set);
  BandLevels out;
  out.name = "profile";
  for (int k = k_first; k <= k_last; ++k) {
    const double v = ms[static_cast<std::size_t>(k - k_first)];
    out.band.push_back(k);
    out.level_dB.push_back(v > 0 ? 10 * std::log10(v / (reference_roughness * reference_roughness))
                                 : -std::numeric_limits<double>::infinity());
  }
  return out;
}

}  // namespace railnoise::roughness
