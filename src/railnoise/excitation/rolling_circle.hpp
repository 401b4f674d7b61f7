// SPDX-License-Identifier: GPL-3.0-or-later
// Geometry pre-processing: the trajectory of a rigid wheel of radius R rolling over the combined
// wheel and rail running surfaces (Wu & Thompson 2002: the relative displacement excitation
// differs from the defect shape because of the wheel's curvature). The wheel bridges gaps and dips
// narrower than its curvature; a new flat gives a cusp.
#pragma once

#include <functional>
#include <vector>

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
  // sampled candidates: wheel material points over the rail, and rail points under the wheel).
  ContactGeometry at(double X) const;

 private:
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

}  // namespace railnoise::excitation
