// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/auralisation/synthesis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "railnoise/core/error.hpp"
#include "railnoise/signal/fft.hpp"

namespace railnoise::auralisation {

namespace {
constexpr double kRollOffDbPerOctave = 24.0;
constexpr double kFloor = 1e-6;  // −120 dB relative to the largest node

// lg of the node gains, floored.
std::vector<double> log_nodes(const std::vector<double>& g) {
  const double top = g.empty() ? 0.0 : *std::max_element(g.begin(), g.end());
  std::vector<double> out;
  for (double v : g) out.push_back(std::log10(std::max(v, kFloor * (top > 0 ? top : 1.0))));
  return out;
}

// lg |H| at one frequency from the lg node gains (centres lc, edges of the outer bands).
double log_gain_at(double f, const signal::BandSet& bands, const std::vector<double>& lc, const std::vector<double>& lg) {
  const auto& B = bands.bands;
  const double lf = std::log10(f);
  const double per_octave = kRollOffDbPerOctave / 20.0 / std::log10(2.0);  // lg|H| per lg f
  if (f < B.front().lower) return lg.front() - per_octave * (std::log10(B.front().lower) - lf);
  if (f > B.back().upper) return lg.back() - per_octave * (lf - std::log10(B.back().upper));
  if (lf <= lc.front()) return lg.front();
  if (lf >= lc.back()) return lg.back();
  const auto i = static_cast<std::size_t>(std::upper_bound(lc.begin(), lc.end(), lf) - lc.begin()) - 1;
  const double w = (lf - lc[i]) / (lc[i + 1] - lc[i]);
  return (1 - w) * lg[i] + w * lg[i + 1];
}
}  // namespace

std::vector<double> band_gain_curve(const signal::BandSet& bands, const std::vector<double>& node_gain,
                                    const std::vector<double>& frequencies) {
  RAILNOISE_ASSERT(bands.size() > 0 && node_gain.size() == bands.size(), "one node gain per band");
  std::vector<double> lc;
  for (const auto& b : bands.bands) lc.push_back(std::log10(b.centre));
  const std::vector<double> lg = log_nodes(node_gain);
  const double top = *std::max_element(node_gain.begin(), node_gain.end());
  std::vector<double> out;
  out.reserve(frequencies.size());
  for (double f : frequencies) out.push_back(f > 0 && top > 0 ? std::pow(10.0, log_gain_at(f, bands, lc, lg)) : 0.0);
  return out;
}

std::vector<double> filter_sum_resample(const std::vector<std::vector<double>>& x, double fs_in,
                                        const signal::BandSet& bands, const std::vector<std::vector<double>>& gains,
                                        double fs_out) {
  RAILNOISE_ASSERT(!x.empty() && x.size() == gains.size(), "one gain set per signal");
  const std::size_t n = x[0].size();
  const auto m = static_cast<std::size_t>(std::llround(static_cast<double>(n) * fs_out / fs_in));
  RAILNOISE_ASSERT(n >= 2 && m >= 2, "filter_sum_resample needs signals");
  // Bins 0 … m/2 of the output; those above the input's Nyquist bin stay 0.
  std::vector<signal::Complex> Y(m / 2 + 1, {0.0, 0.0});
  const std::size_t common = std::min(Y.size(), n / 2 + 1);
  std::vector<double> f(common);
  for (std::size_t k = 0; k < common; ++k) f[k] = static_cast<double>(k) * fs_in / static_cast<double>(n);
  for (std::size_t c = 0; c < x.size(); ++c) {
    RAILNOISE_ASSERT(x[c].size() == n, "signals of one length");
    const auto X = signal::real_fft(x[c]);
    const auto H = band_gain_curve(bands, gains[c], f);
    for (std::size_t k = 0; k < common; ++k) Y[k] += H[k] * X[k];
  }
  // A bin at the Nyquist frequency of one grid but not the other is halved (its power is shared
  // by ±f on the grid where it is not the Nyquist bin).
  if (common == Y.size() && m % 2 == 0 && common < n / 2 + 1) Y.back() *= 0.5;
  if (common == n / 2 + 1 && n % 2 == 0 && common < Y.size()) Y[common - 1] *= 0.5;
  auto y = signal::inverse_real_fft(Y, m);
  const double scale = static_cast<double>(m) / static_cast<double>(n);  // the DFT is unscaled
  for (double& v : y) v *= scale;
  return y;
}

double equalise(std::vector<double>& x, double fs, const signal::BandSet& bands, const std::vector<double>& target_ms,
                int iterations) {
  RAILNOISE_ASSERT(target_ms.size() == bands.size(), "one target per band");
  const std::size_t n = x.size();
  const auto X = signal::real_fft(x);
  const auto f = signal::rfft_frequencies(n, fs);
  std::vector<double> g(bands.size(), 1.0);
  std::vector<double> y = x;
  double worst = 0;
  for (int it = 0; it <= iterations; ++it) {
    const auto ms = signal::band_mean_squares_fft(y, fs, bands);
    worst = 0;
    for (std::size_t b = 0; b < g.size(); ++b) {
      if (!(target_ms[b] > 0)) {
        g[b] = 0;
        continue;
      }
      if (!(ms[b] > 0)) continue;
      worst = std::max(worst, std::abs(10 * std::log10(ms[b] / target_ms[b])));
      g[b] *= std::sqrt(target_ms[b] / ms[b]);
    }
    if (it == iterations) break;
    const auto H = band_gain_curve(bands, g, f);
    std::vector<signal::Complex> Y(X.size());
    for (std::size_t k = 0; k < X.size(); ++k) Y[k] = H[k] * X[k];
    y = signal::inverse_real_fft(Y, n);
  }
  x = std::move(y);
  return worst;
}

double StraightPath::distance_at(double t_e) const {
  return std::hypot(x0_m + speed_m_per_s * t_e - receiver_x_m, distance_m);
}

// c^2 (t − t_e)^2 = (a + V t_e)^2 + d^2, a = x0 − xr: (c^2 − V^2) t_e^2 − 2 (c^2 t + a V) t_e
// + c^2 t^2 − a^2 − d^2 = 0; the smaller root is the one before t.
double StraightPath::emission_time(double t) const {
  const double c = sound_speed_m_per_s, V = speed_m_per_s, a = x0_m - receiver_x_m, d = distance_m;
  RAILNOISE_ASSERT(std::abs(V) < c, "a subsonic source");
  const double A = c * c - V * V, B = c * c * t + a * V, C = c * c * t * t - a * a - d * d;
  const double disc = std::max(0.0, B * B - A * C);
  // The smaller root, written without cancellation: (B − √D)/A = C / (B + √D) when B > 0.
  return B > 0 ? C / (B + std::sqrt(disc)) : (B - std::sqrt(disc)) / A;
}

std::vector<double> moving_source(const StraightPath& path, const std::function<double(double)>& emitted, double t0_s,
                                  double fs, std::size_t samples, double r_ref_m) {
  std::vector<double> p(samples);
  for (std::size_t i = 0; i < samples; ++i) {
    const double te = path.emission_time(t0_s + static_cast<double>(i) / fs);
    p[i] = emitted(te) * r_ref_m / path.distance_at(te);
  }
  return p;
}

double periodic_cubic(const std::vector<double>& e, double position) {
  const auto n = static_cast<std::int64_t>(e.size());
  RAILNOISE_ASSERT(n >= 4, "periodic_cubic needs 4 samples");
  const double fl = std::floor(position);
  const double u = position - fl;
  auto at = [&](std::int64_t i) { return e[static_cast<std::size_t>(((i % n) + n) % n)]; };
  const auto i = static_cast<std::int64_t>(fl);
  const double p0 = at(i - 1), p1 = at(i), p2 = at(i + 1), p3 = at(i + 2);
  return p1 + 0.5 * u * (p2 - p0 + u * (2 * p0 - 5 * p1 + 4 * p2 - p3 + u * (3 * (p1 - p2) + p3 - p0)));
}

double random_sign(unsigned seed, std::size_t index) {
  std::uint64_t z = (static_cast<std::uint64_t>(seed) << 32) ^ (index + 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;  // splitmix64 finaliser
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return (z & 1u) ? 1.0 : -1.0;
}

}  // namespace railnoise::auralisation
