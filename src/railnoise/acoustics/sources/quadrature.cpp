// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/acoustics/sources/quadrature.hpp"

#include <cmath>
#include <map>
#include <mutex>
#include <numbers>

#include "railnoise/core/error.hpp"

namespace railnoise::acoustics::quad {
namespace {

Rule make_rule(int n) {
  Rule r;
  r.nodes.resize(static_cast<std::size_t>(n));
  r.weights.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    // Tricomi's initial guess, then Newton on P_n(x) using the three-term recurrence.
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      const double pn = n == 1 ? x : p1;
      const double pnm1 = n == 1 ? 1.0 : p0;
      dp = n * (x * pn - pnm1) / (x * x - 1.0);
      const double dx = pn / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    r.nodes[static_cast<std::size_t>(i)] = x;
    r.weights[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - x * x) * dp * dp);
  }
  return r;
}

double apply(const Rule& r, const std::function<double(double)>& f, double a, double b) {
  const double h = 0.5 * (b - a), m = 0.5 * (a + b);
  double s = 0.0;
  for (std::size_t i = 0; i < r.nodes.size(); ++i) s += r.weights[i] * f(m + h * r.nodes[i]);
  return s * h;
}

double adapt(const Rule& r, const std::function<double(double)>& f, double a, double b, double whole,
             double tol, int depth) {
  const double m = 0.5 * (a + b);
  const double left = apply(r, f, a, m), right = apply(r, f, m, b);
  const double refined = left + right;
  if (depth <= 0 || std::abs(refined - whole) <= tol) return refined;
  return adapt(r, f, a, m, left, 0.5 * tol, depth - 1) + adapt(r, f, m, b, right, 0.5 * tol, depth - 1);
}

}  // namespace

const Rule& gauss_legendre(int n) {
  RAILNOISE_ASSERT(n >= 1 && n <= 200, "Gauss-Legendre order out of range");
  static std::mutex mutex;
  static std::map<int, Rule> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(n);
  if (it == cache.end()) it = cache.emplace(n, make_rule(n)).first;
  return it->second;
}

double composite(const std::function<double(double)>& f, double a, double b, int panels, int n) {
  const Rule& r = gauss_legendre(n);
  const double h = (b - a) / panels;
  double s = 0.0;
  for (int p = 0; p < panels; ++p) s += apply(r, f, a + p * h, a + (p + 1) * h);
  return s;
}

double adaptive(const std::function<double(double)>& f, double a, double b, double rel_tol,
                double abs_tol, int n, int max_depth) {
  if (a == b) return 0.0;
  const Rule& r = gauss_legendre(n);
  // Estimate the scale with a composite rule first so the relative tolerance is meaningful.
  const double estimate = composite(f, a, b, 8, n);
  const double tol = std::max(abs_tol, rel_tol * std::abs(estimate));
  const double h = (b - a) / 8;
  double s = 0.0;
  for (int p = 0; p < 8; ++p) {
    const double lo = a + p * h, hi = a + (p + 1) * h;
    s += adapt(r, f, lo, hi, apply(r, f, lo, hi), tol / 8, max_depth);
  }
  return s;
}

double adaptive_piecewise(const std::function<double(double)>& f, const std::vector<double>& points,
                          double rel_tol, int n) {
  double estimate = 0.0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i)
    estimate += std::abs(composite(f, points[i], points[i + 1], 4, n));
  double s = 0.0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i)
    s += adaptive(f, points[i], points[i + 1], 0.0, rel_tol * estimate / (points.size() - 1), n);
  return s;
}

}  // namespace railnoise::acoustics::quad
