// SPDX-License-Identifier: GPL-3.0-or-later
// Vertical vehicle models: rigid bodies (bounce, pitch) joined by spring-dashpot suspensions.
// Displacements positive downward; pitch positive when the front goes down.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "railnoise/vehicle/options.hpp"

namespace railnoise::vehicle {

struct VehicleModel {
  Eigen::MatrixXd M, C, K;     // dense, small
  Eigen::VectorXd gravity;     // gravity load (N, downward positive)
  std::vector<std::string> dof_names;
  std::vector<int> wheel_dofs;          // vertical DOF of each wheel, first (leading) wheel first
  std::vector<double> wheel_offset_m;   // distance of each wheel behind the leading wheel (>= 0)
  std::vector<std::string> wheel_names; // "wheel1", ...
  double wheel_radius_m = 0.46;
  int dof_count() const { return static_cast<int>(M.rows()); }
  double total_weight_N() const { return gravity.sum(); }
};

// model = wheel: [sprung mass, wheel]; model = car: half a car on one rail:
// [car body bounce, car body pitch, bogie 1 bounce, pitch, bogie 2 bounce, pitch, wheels 1..4].
VehicleModel build_vehicle(const VehicleOptions& o, double gravity_m_per_s2 = 9.81);

}  // namespace railnoise::vehicle
