// SPDX-License-Identifier: GPL-3.0-or-later
// The mesh of the VTK output (docs/vtk.md): the rail as its cross-section polygon extruded along x
// through the vibration field's points, the sleepers as boxes, the wheels as discs. Coordinates as
// the sound stage's (acoustics/sound_model.hpp): x along the track, y lateral from the track centre
// (the modelled rail at +rail_y), z up from the rail head, metres.
//
// Cells: the rail polygon is cut into triangles (ear clipping), each extruded between two
// neighbouring field points into a wedge (VTK_WEDGE); a sleeper is one hexahedron
// (VTK_HEXAHEDRON); a wheel is a fan of wedges around its axle (the lateral y axis). Every cell is
// ordered as VTK wants it, so that its volume is positive.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "railnoise/acoustics/bem2d/geometry.hpp"

namespace railnoise::output::vtk {

// What a point or cell belongs to (the "component" arrays of the files).
enum class Component : int { rail = 0, sleeper = 1, wheel = 2 };

// VTK's cell type ids (vtkCellType.h).
inline constexpr std::uint8_t kWedge = 13, kHexahedron = 12;

// What is drawn, as plain values (pipeline/vtk_output.cpp fills them from the model).
struct Scene {
  acoustics::bem2d::Polygon rail_section;  // counter-clockwise (y right, z up), about the rail centre line
  std::vector<double> rail_y_m;            // centre line of each rail drawn
  std::vector<double> rail_x_m;            // the field points: one cross-section at each
  std::vector<double> sleeper_x_m;         // empty: none drawn (slab track)
  double sleeper_length_m = 1.25;          // half sleeper, from the track centre outwards, per rail
  double sleeper_width_m = 0.25;
  double sleeper_depth_m = 0.2;            // drawn depth (not a model input)
  std::vector<double> wheel_x_m;           // centre of each wheel where drawn
  double wheel_radius_m = 0.46, wheel_width_m = 0.135;
};

// Segments per wheel disc.
inline constexpr int kWheelSegments = 36;

struct Mesh {
  std::vector<std::array<double, 3>> points;
  std::vector<std::int64_t> connectivity, offsets;  // VTK's: offsets[c] = end of cell c's points
  std::vector<std::uint8_t> types;
  std::vector<Component> cell_component;
  // The field entity each point moves with: rail point, sleeper or wheel index.
  std::vector<Component> point_component;
  std::vector<int> point_entity;
};

// The mesh of a scene. A gap between field points of more than 1.5 times their smallest spacing
// (an omitted stretch) is not bridged.
Mesh build_mesh(const Scene& scene);

// Triangles of a simple counter-clockwise polygon (ear clipping), as vertex indices, each
// counter-clockwise.
std::vector<std::array<int, 3>> triangulate(const acoustics::bem2d::Polygon& polygon);

}  // namespace railnoise::output::vtk
