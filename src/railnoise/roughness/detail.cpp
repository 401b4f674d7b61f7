// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/roughness/detail.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <mutex>
#include <numbers>

#include "railnoise/core/error.hpp"

namespace railnoise::roughness::detail {

void input_error(const std::string& key, const std::string& value, const std::string& rule,
                 const std::string& file, int line) {
  throw InputError(Diagnostic{file, line, 0, key, value, rule});
}

void require_positive(double value, const std::string& key) {
  if (!(std::isfinite(value) && value > 0))
    input_error(key, fmt::format("{}", value), "must be a finite number > 0");
}

namespace {
GaussLegendre compute(int n) {
  GaussLegendre g;
  g.x.resize(static_cast<std::size_t>(n));
  g.w.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    // Initial guess (Tricomi), then Newton on P_n via the three-term recurrence.
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double dp = 1;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      const double pn = n == 0 ? 1 : (n == 1 ? x : p1);
      const double pnm1 = n == 1 ? 1 : p0;
      dp = n * (x * pn - pnm1) / (x * x - 1);
      const double dx = pn / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    g.x[static_cast<std::size_t>(i)] = x;
    g.w[static_cast<std::size_t>(i)] = 2.0 / ((1 - x * x) * dp * dp);
  }
  return g;
}
}  // namespace

const GaussLegendre& gauss_legendre(int n) {
  static std::mutex m;
  static std::map<int, GaussLegendre> cache;
  std::lock_guard lock(m);
  auto it = cache.find(n);
  if (it == cache.end()) it = cache.emplace(n, compute(n)).first;
  return it->second;
}

}  // namespace railnoise::roughness::detail
