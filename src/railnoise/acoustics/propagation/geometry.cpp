// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/acoustics/propagation/geometry.hpp"

#include <cmath>

#include <fmt/format.h>

#include "railnoise/signal/checks.hpp"

namespace railnoise::acoustics {

double distance(const Point3& a, const Point3& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
}

Receiver iso3095_receiver(double x, int side) {
  if (side != 1 && side != -1)
    signal::throw_input_error("receiver side", fmt::format("{}", side), "the side must be +1 or −1");
  return {"iso3095_7.5m_1.2m", {x, side * 7.5, 1.2}};
}

std::vector<Receiver> seed000_receivers(const Seed000ReceiverLayout& l) {
  std::vector<Receiver> r;
  r.push_back({"near_field_0.03m",
               {l.joint_x, l.rail_y + l.fishplate_face_offset + 0.03, l.fishplate_centre_z}});
  for (double d : {1.5, 3.0, 6.0})
    r.push_back({fmt::format("far_{}m", d), {l.wheel_x, l.wheel_plane_y + d, l.axle_height}});
  return r;
}

Point3 wheel_source_position(double x, double wheel_radius, double rail_y) {
  signal::require_positive(wheel_radius, "wheel radius (m)");
  return {x, rail_y, wheel_radius};
}
Point3 rail_source_position(double x, double rail_y) { return {x, rail_y, -rail_source_depth}; }
Point3 sleeper_source_position(double x, double rail_y) { return {x, rail_y, -sleeper_source_depth}; }

}  // namespace railnoise::acoustics
