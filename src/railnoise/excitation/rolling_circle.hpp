// SPDX-License-Identifier: GPL-3.0-or-later
// Geometry pre-processing: the trajectory of a rigid wheel of radius R rolling over the combined
// wheel and rail running surfaces (Wu & Thompson 2002: the relative displacement excitation
// differs from the defect shape because of the wheel's curvature). The wheel bridges gaps and dips
// narrower than its curvature; a new flat gives a cusp.
#pragma once

#include <functional>
#include <vector>

#include "railnoise/excitation/rail_height_table.hpp"
#include "railnoise/excitation/surfaces.hpp"

namespace railnoise::excitation {

struct ContactGeometry {
  double drop_m = 0;       // e(X): downward displacement of the rigid wheel's centre
  double contact_x_m = 0;  // where on the rail the rigid wheel touches
};

class RollingCircle {
 public:
  // `angle_zero_x`: wheel-centre position at which arc length s = 0 of the wheel is at the bottom;
  // the wheel rolls without slip, so the bottom point is s = X - angle_zero_x.
  // `resolution`: sampling of the surfaces (m); the error on a round wheel is resolution^2 / (8R).
  RollingCircle(const RailSurface& rail, const WheelSurface& wheel, double angle_zero_x,
                double resolution_m = 5e-5);

  // H(X) = max over surface points of the circle-over-rail height (exact maximisation over the
  // sampled candidates: wheel material points over the rail, and rail points under the wheel;
  // of equal heights the first candidate: wheel points, rail grid points, corners, samples).
  ContactGeometry at(double X) const;
  // The same result, with the rail heights read from `table` where it covers the search window
  // (and of this rail at this resolution; else as at(X)). Under a round wheel the blocks of rail
  // points whose bound cannot reach the best height are skipped: they cannot be the contact.
  ContactGeometry at(double X, const RailHeightTable& table) const;

  const RailSurface& rail() const { return rail_; }
  double resolution() const { return ds_; }
  double window() const { return window_; }  // rail points within X +- window can be the contact

 private:
  struct Best;
  ContactGeometry search(double X, const RailHeightTable* table) const;
  void wheel_points(double X, Best& best) const;
  void rail_points(double X, bool wheel_round, Best& best) const;
  void tabulated_rail_points(double X, bool wheel_round, const RailHeightTable& table, Best& best) const;
  template <class XOf>
  void tabulated_run(const RailHeightTable::Run& run, std::size_t first, std::size_t last, XOf x_of, double X,
                     bool wheel_round, double floor, Best& best) const;
  double round_wheel_floor(double X, const RailHeightTable& table, double k_first, double k_last) const;
  void rail_candidate(double x, double height, double X, bool wheel_round, Best& best) const;

  const RailSurface& rail_;
  const WheelSurface& wheel_;
  double x0_, ds_, window_;
};

// The trajectory at X_n = X0 + n dX, n = 0..count-1.
struct Trajectory {
  std::vector<double> drop_m;
  std::vector<double> contact_x_m;
};
// progress(fraction done) every 1 % of the positions (long runs over rough or defective surfaces).
Trajectory sample_trajectory(const RollingCircle& rc, double X0, double dX, std::size_t count,
                             const std::function<void(double)>& progress = {});
// The trajectories of several wheels on one rail (wheel w at X0[w] + n dX): the rail heights
// are tabulated once per stretch and read by all the wheels (RailHeightTable; a stretch longer
// than one table of max_table_entries allows is covered by tables one after the other, and a
// window wider than that is searched directly). The same values as at(X), to the bit.
std::vector<Trajectory> sample_trajectories(const std::vector<RollingCircle>& wheels, const std::vector<double>& X0,
                                            double dX, std::size_t count,
                                            const std::function<void(double)>& progress = {},
                                            std::size_t max_table_entries = RailHeightTable::kMaxEntries);

}  // namespace railnoise::excitation
