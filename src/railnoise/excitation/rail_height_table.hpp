// SPDX-License-Identifier: GPL-3.0-or-later
// The rail heights the rolling-circle search reads (rolling_circle.hpp), computed once over a
// stretch [x_lo, x_hi] instead of interpolated afresh at every wheel position: at the grid points
// x = k ds of the search, and at the samples of the rail's profiles. An entry is -inf where there
// is no rail (a gap). Each run of entries also keeps the maximum of every block of kBlock
// entries: the bound that lets the search skip the blocks that cannot hold the contact.
#pragma once

#include <cstddef>
#include <vector>

#include "railnoise/excitation/surfaces.hpp"

namespace railnoise::excitation {

class RailHeightTable {
 public:
  static constexpr std::size_t kBlock = 32;
  // The most entries one table may hold (grid points, profile samples and block maxima; 8 MiB):
  // a longer stretch is covered by several tables one after the other (sample_trajectories).
  static constexpr std::size_t kMaxEntries = std::size_t{1} << 20;
  static constexpr double kMaxBytes = 8.0 * kMaxEntries;

  // Entries of one kind, in increasing x.
  struct Run {
    std::vector<double> height;     // the rail height there, -inf where there is no rail
    std::vector<double> block_max;  // block b: the maximum of height[kBlock b .. kBlock (b + 1) - 1]
  };

  RailHeightTable(const RailSurface& rail, double resolution_m, double x_lo, double x_hi);
  // The entries a table over [x_lo, x_hi] would hold, without building it.
  static std::size_t entries(const RailSurface& rail, double resolution_m, double x_lo, double x_hi);

  const RailSurface& rail() const { return rail_; }
  double resolution() const { return ds_; }
  bool covers(double a, double b) const { return a >= x_lo_ && b <= x_hi_; }
  // Grid point k ds is entry k - first_k() of grid().
  double first_k() const { return k_first_; }
  const Run& grid() const { return grid_; }
  // Sample j of profile p is entry j - first_sample(p) of samples(p).
  std::size_t first_sample(std::size_t p) const { return sample_first_[p]; }
  const Run& samples(std::size_t p) const { return samples_[p]; }

 private:
  const RailSurface& rail_;
  double ds_, x_lo_, x_hi_;
  double k_first_ = 0;
  Run grid_;
  std::vector<std::size_t> sample_first_;
  std::vector<Run> samples_;
};

// The grid points of the search in [lo, hi]: k = ceil(lo / ds) up to the last k with k ds <= hi
// (compared as the search compares them); last < first when there is none.
double first_grid_k(double lo, double ds);
double last_grid_k(double hi, double ds);

}  // namespace railnoise::excitation
