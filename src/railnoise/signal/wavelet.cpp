// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/signal/wavelet.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "railnoise/signal/checks.hpp"
#include "railnoise/signal/fft.hpp"

namespace railnoise::signal {
namespace {

constexpr double pi = std::numbers::pi;

void require_options(const WaveletOptions& o, double fs) {
  require_positive(o.f_lo, "wavelet lowest frequency");
  require_positive(o.f_hi, "wavelet highest frequency");
  if (!(o.f_lo < o.f_hi))
    throw_input_error("wavelet frequency range", fmt::format("{} Hz to {} Hz", o.f_lo, o.f_hi),
                      "the lowest frequency must be below the highest");
  if (o.f_hi > 0.5 * fs)
    throw_input_error("wavelet highest frequency", fmt::format("{} Hz", o.f_hi),
                      fmt::format("must not exceed the Nyquist frequency fs/2 = {} Hz", 0.5 * fs));
  if (o.scales < 2)
    throw_input_error("wavelet scales", fmt::format("{}", o.scales), "at least 2 scales are needed");
  if (!(o.omega0 >= 5.0 && o.omega0 <= 20.0))
    throw_input_error("Morlet omega0", fmt::format("{}", o.omega0),
                      "must lie in [5, 20] so that the wavelet is admissible (zero mean)");
}

std::size_t next_power_of_two(std::size_t n) {
  std::size_t m = 1;
  while (m < n) m <<= 1;
  return m;
}

// Mean-removed copy of x zero-padded to m samples; returns the variance through `variance`.
std::vector<double> padded_anomaly(std::span<const double> x, std::size_t m, double& variance) {
  double mean = 0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  std::vector<double> y(m, 0.0);
  variance = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    y[i] = x[i] - mean;
    variance += y[i] * y[i];
  }
  variance /= static_cast<double>(x.size());
  return y;
}

void fill_axes(WaveletMap& map, std::size_t n, double fs, const WaveletOptions& o) {
  const double ratio = std::log(o.f_hi / o.f_lo) / static_cast<double>(o.scales - 1);
  for (std::size_t j = 0; j < o.scales; ++j) {
    const double f = o.f_lo * std::exp(ratio * static_cast<double>(j));
    const double s = o.omega0 / (2.0 * pi * f);
    map.frequency.push_back(f);
    map.scale.push_back(s);
    map.fourier_period.push_back(4.0 * pi * s / (o.omega0 + std::sqrt(2.0 + o.omega0 * o.omega0)));
  }
  for (std::size_t i = 0; i < n; ++i) {
    map.time.push_back(static_cast<double>(i) / fs);
    const double d = static_cast<double>(std::min(i, n - 1 - i)) / fs;  // distance to nearer end
    const double f_coi = d > 0 ? o.omega0 * std::sqrt(2.0) / (2.0 * pi * d) : 0.5 * fs;
    map.coi_frequency.push_back(std::min(0.5 * fs, f_coi));
  }
}

// Ψ(sω) amplitude factor of the chosen normalisation (the Gaussian is applied by the caller).
double psi_factor(WaveletNormalisation norm, double s, double fs) {
  if (norm == WaveletNormalisation::mean_square) return 2.0;
  return std::sqrt(2.0 * pi * s * fs) * std::pow(pi, -0.25);  // T&C eq. (6), δt = 1/fs
}

// One row of the power map: W_n(s) = (1/M) Σ_{k>0} X_k Ψ(sω_k) e^{iω_k n δt}.
void transform_scale(const std::vector<Complex>& spectrum, double s, double fs, double omega0,
                     double factor, double power_scale, ComplexFft& fft, double* row,
                     std::size_t n) {
  const std::size_t m = fft.data().size();
  auto buf = fft.data();
  std::fill(buf.begin(), buf.end(), Complex(0.0, 0.0));
  const double domega = 2.0 * pi * fs / static_cast<double>(m);
  // The Gaussian is below 1e-16 outside |sω − ω0| < 8.6.
  const double k_lo = std::max(1.0, std::floor((omega0 - 8.6) / (s * domega)));
  const double k_hi = std::min(static_cast<double>(m / 2), std::ceil((omega0 + 8.6) / (s * domega)));
  for (auto k = static_cast<std::size_t>(k_lo); k <= static_cast<std::size_t>(k_hi); ++k) {
    const double u = s * domega * static_cast<double>(k) - omega0;
    buf[k] = spectrum[k] * (factor * std::exp(-0.5 * u * u));
  }
  fft.execute();
  const double scale = power_scale / (static_cast<double>(m) * static_cast<double>(m));
  for (std::size_t i = 0; i < n; ++i) row[i] = std::norm(buf[i]) * scale;
}

}  // namespace

WaveletMap morlet_wavelet_power(std::span<const double> x, double fs, const WaveletOptions& options) {
  require_signal(x);
  require_sampling_rate(fs);
  require_options(options, fs);
  const std::size_t n = x.size();
  const std::size_t m = next_power_of_two(n);
  WaveletMap map;
  map.normalisation = options.normalisation;
  const auto padded = padded_anomaly(x, m, map.variance);
  const bool by_variance = options.normalisation == WaveletNormalisation::variance;
  if (by_variance && !(map.variance > 0))
    throw_input_error("signal", "constant",
                      "a constant signal has no variance to normalise the wavelet power by");
  fill_axes(map, n, fs, options);
  const auto spectrum = real_fft(padded);
  ComplexFft fft(m, true);
  map.power.resize(static_cast<Eigen::Index>(options.scales), static_cast<Eigen::Index>(n));
  const double power_scale = by_variance ? 1.0 / map.variance : 0.5;
  for (std::size_t j = 0; j < options.scales; ++j)
    transform_scale(spectrum, map.scale[j], fs, options.omega0,
                    psi_factor(options.normalisation, map.scale[j], fs), power_scale, fft,
                    map.power.row(static_cast<Eigen::Index>(j)).data(), n);
  return map;
}

}  // namespace railnoise::signal
