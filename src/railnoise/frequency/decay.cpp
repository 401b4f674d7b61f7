// SPDX-License-Identifier: GPL-3.0-or-later
// EN 15461 track decay rate and the exponential rail field (docs/frequency.md §4).
#include "railnoise/frequency/decay.hpp"

#include <cmath>
#include <numbers>

#include "railnoise/frequency/checks.hpp"

namespace railnoise::frequency {
using detail::input_error;

namespace {
// 10 lg e and 20 lg e.
constexpr double k10lge = 10.0 / std::numbers::ln10;
constexpr double k20lge = 20.0 / std::numbers::ln10;

void check_ascending(std::span<const double> x, const char* key) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) input_error(key, x[i], "positions must be finite");
    if (i > 0 && !(x[i] > x[i - 1]))
      input_error(key, x[i], "positions must be strictly ascending");
  }
}
}  // namespace

std::vector<double> en15461_standard_grid_bays() {
  return {0, 0.25, 0.5, 0.75, 1, 1.25, 1.5, 1.75, 2, 2.25, 2.5, 3, 3.5, 4, 5,
          6, 7, 8, 10, 12, 16, 20, 24, 30, 36, 42, 48, 54, 66};
}

std::vector<double> en15461_delta_x(std::span<const double> x) {
  check_ascending(x, "en15461.grid");
  if (x.size() < 2) input_error("en15461.grid", static_cast<double>(x.size()), "needs at least 2 points");
  const std::size_t n = x.size();
  std::vector<double> dx(n);
  dx[0] = 0.5 * (x[1] - x[0]);
  for (std::size_t i = 1; i + 1 < n; ++i) dx[i] = 0.5 * (x[i + 1] - x[i - 1]);
  dx[n - 1] = x[n - 1] - x[n - 2];
  return dx;
}

double en15461_decay_rate_dB_per_m(std::span<const double> A2, std::span<const double> x) {
  if (A2.size() != x.size())
    input_error("en15461.frf", static_cast<double>(A2.size()),
                "one band-averaged FRF per grid point is needed");
  const std::vector<double> dx = en15461_delta_x(x);
  if (!(A2[0] > 0.0) || !std::isfinite(A2[0]))
    input_error("en15461.frf[0]", A2[0], "the point FRF must be finite and > 0");
  double sum = 0.0;
  for (std::size_t n = 0; n < A2.size(); ++n) {
    if (!(A2[n] >= 0.0) || !std::isfinite(A2[n]))
      input_error("en15461.frf", A2[n], "FRF mean squares must be finite and >= 0");
    sum += A2[n] / A2[0] * dx[n];
  }
  return k10lge / sum;
}

double en15461_floor_dB_per_m(std::span<const double> x) {
  check_ascending(x, "en15461.grid");
  if (x.empty() || !(x.back() - x.front() > 0.0))
    input_error("en15461.grid", 0.0, "needs at least 2 points");
  return k10lge / (x.back() - x.front());
}

double decay_rate_dB_per_m_from_beta(double beta) { return k20lge * beta; }
double beta_from_decay_rate(double dr) { return dr / k20lge; }

double field_factor(double beta, double x, double xw) { return std::exp(-2.0 * beta * std::abs(x - xw)); }

double passby_field_factor(double beta, double x, double xw0, double V, double T) {
  if (!(T > 0.0) || !(V > 0.0)) return field_factor(beta, x, xw0);
  // Distance s = x - x_w0 - V t runs from s0 = x - x_w0 down to s1 = s0 - V T.
  // G(s) = int_0^s e^{-2 beta |u|} du = sign(s) (1 - e^{-2 beta |s|}) / (2 beta).
  auto G = [beta](double s) {
    if (beta <= 0.0) return s;
    return std::copysign(-std::expm1(-2.0 * beta * std::abs(s)) / (2.0 * beta), s);
  };
  const double s0 = x - xw0;
  const double s1 = s0 - V * T;
  return (G(s0) - G(s1)) / (V * T);
}

std::vector<double> tributary_lengths(const std::vector<double>& x) {
  check_ascending(x, "field.rail_x");
  std::vector<double> dx(x.size(), 0.0);
  if (x.size() == 1) {
    dx[0] = 1.0;
    return dx;
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double left = i > 0 ? 0.5 * (x[i] - x[i - 1]) : 0.5 * (x[1] - x[0]);
    const double right = i + 1 < x.size() ? 0.5 * (x[i + 1] - x[i]) : left;
    dx[i] = left + right;
  }
  return dx;
}

}  // namespace railnoise::frequency
