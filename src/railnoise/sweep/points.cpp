// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/sweep/points.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace railnoise::sweep {

namespace {

// Uniform double in [0, 1) from the top 53 bits (the same on every platform).
double unit_uniform(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

// Uniform index in [0, n) by rejection (no modulo bias), platform-independent.
std::size_t uniform_index(std::mt19937_64& g, std::size_t n) {
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  std::uint64_t x;
  do x = g();
  while (x >= limit);
  return static_cast<std::size_t>(x % n);
}

// A value of the range at u in [0, 1): linear, or linear in lg x; whole numbers rounded.
Value range_value(const Varied::Range& r, double u) {
  double x = r.log ? r.min_si * std::pow(r.max_si / r.min_si, u) : r.min_si + (r.max_si - r.min_si) * u;
  if (r.integer) {
    x = std::round(x);
    const std::string lit = fmt::format("{}", static_cast<std::int64_t>(x));
    return Value{lit, lit, x};
  }
  const std::string lit = r.unit.empty() ? fmt::format("{}", x) : fmt::format("\"{} {}\"", x, r.unit);
  return Value{lit, r.unit.empty() ? lit : fmt::format("{} {}", x, r.unit), x};
}

std::vector<std::vector<Assignment>> grid(const Study& s) {
  std::vector<std::vector<Assignment>> out{{}};
  for (const auto& v : s.varied) {
    std::vector<std::vector<Assignment>> next;
    for (const auto& partial : out)
      for (const auto& value : v.values) {
        auto p = partial;
        p.push_back(Assignment{v.key, value});
        next.push_back(std::move(p));
      }
    out = std::move(next);
  }
  return out;
}

std::vector<std::vector<Assignment>> zip(const Study& s) {
  const std::size_t n = s.varied.empty() ? 1 : s.varied.front().values.size();
  std::vector<std::vector<Assignment>> out(n);
  for (std::size_t i = 0; i < n; ++i)
    for (const auto& v : s.varied) out[i].push_back(Assignment{v.key, v.values[i]});
  return out;
}

// Latin hypercube: per key a random permutation of the strata (Fisher-Yates), then a uniform
// position in each stratum. random: independent draws.
std::vector<std::vector<Assignment>> sampled(const Study& s) {
  std::mt19937_64 g(s.seed);
  const auto n = static_cast<std::size_t>(s.samples);
  std::vector<std::vector<Assignment>> out(n);
  for (const auto& v : s.varied) {
    std::vector<std::size_t> strata(n);
    std::iota(strata.begin(), strata.end(), std::size_t{0});
    if (s.method == "latin_hypercube")
      for (std::size_t i = n; i > 1; --i) std::swap(strata[i - 1], strata[uniform_index(g, i)]);
    for (std::size_t i = 0; i < n; ++i) {
      const double u = s.method == "latin_hypercube"
                           ? (static_cast<double>(strata[i]) + unit_uniform(g)) / static_cast<double>(n)
                           : unit_uniform(g);
      out[i].push_back(Assignment{v.key, range_value(*v.range, u)});
    }
  }
  return out;
}

}  // namespace

std::string point_id(std::size_t index) { return fmt::format("point_{:04d}", index + 1); }

std::vector<std::string> Point::overrides(const Study& s) const {
  std::vector<std::string> o = s.fixed;
  for (const auto& a : inputs) o.push_back(a.key + "=" + a.value.literal);
  return o;
}

std::string Point::describe() const {
  std::vector<std::string> parts;
  for (const auto& a : inputs) parts.push_back(a.key + " = " + a.value.label);
  return fmt::format("{}", fmt::join(parts, ", "));
}

std::vector<Point> make_points(const Study& s) {
  std::vector<std::vector<Assignment>> base;
  if (s.varied.empty()) base = {{}};
  else if (s.method == "zip") base = zip(s);
  else if (s.method == "grid") base = grid(s);
  else base = sampled(s);
  std::vector<Point> out;
  const int realisations = s.monte_carlo ? s.monte_carlo->realisations : 0;
  for (const auto& inputs : base) {
    for (int r = 0; r < std::max(1, realisations); ++r) {
      Point p;
      p.index = out.size();
      p.id = point_id(p.index);
      p.inputs = inputs;
      if (s.monte_carlo) {
        p.seed = s.monte_carlo->first_seed + r;
        const std::string lit = fmt::format("{}", *p.seed);
        p.inputs.push_back(Assignment{s.monte_carlo->key, Value{lit, lit, static_cast<double>(*p.seed)}});
      }
      out.push_back(std::move(p));
    }
  }
  return out;
}

}  // namespace railnoise::sweep
