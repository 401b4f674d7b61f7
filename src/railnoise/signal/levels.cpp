// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/signal/levels.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "railnoise/signal/checks.hpp"

namespace railnoise::signal {
namespace {

constexpr double minus_infinity = -std::numeric_limits<double>::infinity();

double power_of(double level) { return std::pow(10.0, level / 10.0); }

double db_of(double power) { return power > 0 ? 10.0 * std::log10(power) : minus_infinity; }

void require_level(double level, const char* what) {
  if (std::isnan(level) || level == std::numeric_limits<double>::infinity())
    throw_input_error(what, fmt::format("{}", level), "a level must be a number (or −∞ for zero power)");
}

void require_time_constant(double tau) { require_positive(tau, "time constant"); }

}  // namespace

double reference_value(Quantity q) {
  switch (q) {
    case Quantity::pressure: return reference::pressure;
    case Quantity::velocity: return reference::velocity;
    case Quantity::acceleration: return reference::acceleration;
    case Quantity::force: return reference::force;
  }
  return reference::pressure;
}

double mean_square(std::span<const double> x) {
  require_signal(x);
  double acc = 0;
  for (double v : x) acc += v * v;
  return acc / static_cast<double>(x.size());
}

double level_db(double ms, double reference) {
  require_positive(reference, "reference value");
  if (!(ms >= 0) || !std::isfinite(ms))
    throw_input_error("mean square", fmt::format("{}", ms), "a mean square must be finite and >= 0");
  return db_of(ms / (reference * reference));
}

std::vector<double> levels_db(std::span<const double> mean_squares, double reference) {
  std::vector<double> out;
  for (double ms : mean_squares) out.push_back(level_db(ms, reference));
  return out;
}

double mean_square_from_level(double level, double reference) {
  require_positive(reference, "reference value");
  require_level(level, "level");
  return power_of(level) * reference * reference;
}

double leq_db(std::span<const double> x, double reference) { return level_db(mean_square(x), reference); }

double laeq_db(std::span<const double> p, double fs, double reference) {
  return leq_db(apply_weighting(p, fs, Weighting::A), reference);
}

double time_constant(TimeWeighting tw) { return tw == TimeWeighting::fast ? 0.125 : 1.0; }

LevelHistory time_weighted_level(std::span<const double> x, double fs, double tau,
                                 double reference, double output_interval) {
  require_signal(x);
  require_sampling_rate(fs);
  require_time_constant(tau);
  require_positive(reference, "reference value");
  if (!(output_interval >= 0) || !std::isfinite(output_interval))
    throw_input_error("output interval", fmt::format("{}", output_interval), "must be >= 0 s");
  const auto every = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(output_interval * fs)));
  const double alpha = std::exp(-1.0 / (fs * tau));
  const double ref2 = reference * reference;
  LevelHistory h;
  double y = 0;
  for (std::size_t n = 0; n < x.size(); ++n) {
    y = alpha * y + (1.0 - alpha) * x[n] * x[n];
    if (n % every == 0) {
      h.time.push_back(static_cast<double>(n) / fs);
      h.level.push_back(db_of(y / ref2));
    }
  }
  return h;
}

double max_time_weighted_level(std::span<const double> x, double fs, double tau, double reference) {
  const auto h = time_weighted_level(x, fs, tau, reference);
  return *std::max_element(h.level.begin(), h.level.end());
}

double lafmax_db(std::span<const double> p, double fs, double reference) {
  return max_time_weighted_level(apply_weighting(p, fs, Weighting::A), fs,
                                 time_constant(TimeWeighting::fast), reference);
}

double sound_exposure_level(std::span<const double> p, double fs, Weighting w, double reference) {
  const auto weighted = apply_weighting(p, fs, w);
  // ∫ x² dt = mean square × T, T = N/fs; T0 = 1 s.
  return level_db(mean_square(weighted) * static_cast<double>(p.size()) / fs, reference);
}

double add_levels(std::span<const double> levels) {
  double sum = 0;
  for (double l : levels) {
    require_level(l, "level");
    sum += power_of(l);
  }
  return db_of(sum);
}

double add_levels(double a, double b) {
  const double both[] = {a, b};
  return add_levels(both);
}

double subtract_levels(double total, double part) {
  require_level(total, "total level");
  require_level(part, "subtracted level");
  if (part > total)
    throw_input_error("subtracted level", fmt::format("{} dB from {} dB", part, total),
                      "cannot subtract a level larger than the total: the remainder would have "
                      "negative energy");
  return db_of(power_of(total) - power_of(part));
}

std::vector<double> add_band_levels(const std::vector<std::vector<double>>& components) {
  if (components.empty())
    throw_input_error("band levels", "", "at least one component is needed");
  const std::size_t n = components.front().size();
  std::vector<double> total(n, 0.0);
  for (std::size_t c = 0; c < components.size(); ++c) {
    if (components[c].size() != n)
      throw_input_error("band levels", fmt::format("component {} has {} bands", c, components[c].size()),
                        fmt::format("all components must have the same bands ({} expected)", n));
    for (std::size_t i = 0; i < n; ++i) {
      require_level(components[c][i], "band level");
      total[i] += power_of(components[c][i]);
    }
  }
  for (double& t : total) t = db_of(t);
  return total;
}

}  // namespace railnoise::signal
