// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/excitation/rail_height_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace railnoise::excitation {

namespace {

constexpr double kNoRail = -std::numeric_limits<double>::infinity();

void fill_block_maxima(RailHeightTable::Run& run) {
  const std::size_t n = run.height.size(), B = RailHeightTable::kBlock;
  run.block_max.assign((n + B - 1) / B, kNoRail);
  for (std::size_t i = 0; i < n; ++i) run.block_max[i / B] = std::max(run.block_max[i / B], run.height[i]);
}

// [first, last) of the samples of x in [lo, hi].
std::pair<std::size_t, std::size_t> samples_in(const std::vector<double>& x, double lo, double hi) {
  const auto a = std::lower_bound(x.begin(), x.end(), lo);
  const auto b = std::upper_bound(a, x.end(), hi);
  return {static_cast<std::size_t>(a - x.begin()), static_cast<std::size_t>(b - x.begin())};
}

std::size_t grid_points(double lo, double hi, double ds) {
  const double k0 = first_grid_k(lo, ds), k1 = last_grid_k(hi, ds);
  return k1 < k0 ? 0 : static_cast<std::size_t>(k1 - k0) + 1;
}

std::size_t with_blocks(std::size_t n) { return n + (n + RailHeightTable::kBlock - 1) / RailHeightTable::kBlock; }

}  // namespace

double first_grid_k(double lo, double ds) { return std::ceil(lo / ds); }

double last_grid_k(double hi, double ds) {
  double k = std::floor(hi / ds);
  while ((k + 1) * ds <= hi) k += 1;
  while (k * ds > hi) k -= 1;
  return k;
}

RailHeightTable::RailHeightTable(const RailSurface& rail, double resolution_m, double x_lo, double x_hi)
    : rail_(rail), ds_(resolution_m), x_lo_(x_lo), x_hi_(x_hi), k_first_(first_grid_k(x_lo, resolution_m)) {
  RailSurface::Sweep sweep(rail);
  const std::size_t n = grid_points(x_lo, x_hi, ds_);
  grid_.height.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = (k_first_ + static_cast<double>(i)) * ds_;  // as the search forms k ds
    grid_.height[i] = rail.has_rail(x) ? sweep.height(x) : kNoRail;
  }
  fill_block_maxima(grid_);
  for (std::size_t p = 0; p < rail.profile_count(); ++p) {
    const auto& px = rail.profile_x(p);
    const auto [a, b] = samples_in(px, x_lo, x_hi);
    RailSurface::Sweep at_samples(rail);
    Run run;
    run.height.resize(b - a);
    for (std::size_t j = a; j < b; ++j) run.height[j - a] = rail.has_rail(px[j]) ? at_samples.height(px[j]) : kNoRail;
    fill_block_maxima(run);
    sample_first_.push_back(a);
    samples_.push_back(std::move(run));
  }
}

std::size_t RailHeightTable::entries(const RailSurface& rail, double resolution_m, double x_lo, double x_hi) {
  std::size_t n = with_blocks(grid_points(x_lo, x_hi, resolution_m));
  for (std::size_t p = 0; p < rail.profile_count(); ++p) {
    const auto [a, b] = samples_in(rail.profile_x(p), x_lo, x_hi);
    n += with_blocks(b - a);
  }
  return n;
}

}  // namespace railnoise::excitation
