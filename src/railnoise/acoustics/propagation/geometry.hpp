// SPDX-License-Identifier: GPL-3.0-or-later
// Track coordinates, receivers and source positions.
//
// Coordinates relative to the track: x along the track, y lateral from the track centre line
// (positive towards the receiver side), z vertical, 0 at the rail-head (top of rail) plane.
// The rails are at y = ±rail_y with rail_y = 0.75 m by default (standard gauge 1.435 m plus the
// ≈ 70 mm head width: rail centre lines ≈ 1.505 m apart; the 2.5 mm difference is neglected).
#pragma once

#include <string>
#include <vector>

namespace railnoise::acoustics {

struct Point3 {
  double x = 0.0, y = 0.0, z = 0.0;  // m
};
double distance(const Point3& a, const Point3& b);

struct Receiver {
  std::string name;
  Point3 position;
};

inline constexpr double default_rail_y = 0.75;  // m, half the rail centre-line spacing

// ISO 3095 / seed 002 standard point: 7.5 m from the track centre, 1.2 m above the rail head,
// at x (default 0). side = +1 or −1 picks the side of the track.
Receiver iso3095_receiver(double x = 0.0, int side = +1);

// Seed 000 receivers (insulated-joint case; the seed's Fig. 8 gives the layout in words only):
//  * "near_field_0.03m": 0.03 m from the fishplate's outer face, at the joint, at mid-height of the
//    fishplate;
//  * "far_1.5m", "far_3m", "far_6m": at the seed's "axle height (0.6 m)", perpendicular to the
//    wheel web plane at 1.5, 3 and 6 m from it, at the wheel's x.
// The seed does not say what the 0.6 m is measured from; it is taken here as z = 0.6 m above the
// rail head (a 0.46 m wheel's axle is 0.46 m above the rail head: set axle_height to move them).
// The fishplate face offset and mid-height are estimates for a 54E1 joint (web half-thickness
// 8 mm + fishplate ≈ 27 mm; fishplate centre ≈ 80 mm below the rail head).
struct Seed000ReceiverLayout {
  double joint_x = 0.0;                // m, x of the insulated joint
  double wheel_x = 0.0;                // m, x of the wheel for the far-field receivers
  double rail_y = default_rail_y;      // m, rail centre line (receiver side)
  double fishplate_face_offset = 0.035;  // m, fishplate outer face from the rail centre line
  double fishplate_centre_z = -0.08;   // m
  double wheel_plane_y = default_rail_y;  // m, wheel web plane (≈ over the rail)
  double axle_height = 0.6;            // m (z)
};
std::vector<Receiver> seed000_receivers(const Seed000ReceiverLayout& layout = {});

// Source positions of the TWINS-type efficiency model (physics-and-standards.md §9):
// wheel centre (z = wheel radius), rail 0.07 m below the rail head, sleeper 0.2 m below it.
Point3 wheel_source_position(double x, double wheel_radius, double rail_y = default_rail_y);
Point3 rail_source_position(double x, double rail_y = default_rail_y);
Point3 sleeper_source_position(double x, double rail_y = default_rail_y);
inline constexpr double rail_source_depth = 0.07;     // m below the rail head
inline constexpr double sleeper_source_depth = 0.20;  // m below the rail head

}  // namespace railnoise::acoustics
