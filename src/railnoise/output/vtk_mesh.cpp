// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/output/vtk_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "railnoise/core/error.hpp"

namespace railnoise::output::vtk {

namespace bem2d = acoustics::bem2d;

namespace {

double cross(bem2d::Point o, bem2d::Point a, bem2d::Point b) {
  return (a.y - o.y) * (b.z - o.z) - (a.z - o.z) * (b.y - o.y);
}

// Whether p lies inside or on the counter-clockwise triangle (a, b, c).
bool in_triangle(bem2d::Point p, bem2d::Point a, bem2d::Point b, bem2d::Point c) {
  return cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0;
}

// Whether vertex ring[i] of the remaining polygon is an ear: convex, and no other vertex inside.
bool is_ear(const bem2d::Polygon& p, const std::vector<int>& ring, std::size_t i) {
  const std::size_t n = ring.size();
  const int a = ring[(i + n - 1) % n], b = ring[i], c = ring[(i + 1) % n];
  if (cross(p[a], p[b], p[c]) <= 0) return false;
  for (int v : ring)
    if (v != a && v != b && v != c && in_triangle(p[v], p[a], p[b], p[c])) return false;
  return true;
}

// The polygon mirrored about y = 0, still counter-clockwise.
bem2d::Polygon mirrored(const bem2d::Polygon& p) {
  bem2d::Polygon m;
  for (auto it = p.rbegin(); it != p.rend(); ++it) m.push_back({-it->y, it->z});
  return m;
}

int add_point(Mesh& m, std::array<double, 3> xyz, Component c, int entity) {
  m.points.push_back(xyz);
  m.point_component.push_back(c);
  m.point_entity.push_back(entity);
  return static_cast<int>(m.points.size()) - 1;
}

void add_cell(Mesh& m, std::uint8_t type, std::initializer_list<int> ids, Component c) {
  for (int id : ids) m.connectivity.push_back(id);
  m.offsets.push_back(static_cast<std::int64_t>(m.connectivity.size()));
  m.types.push_back(type);
  m.cell_component.push_back(c);
}

// Whether the rail runs on from field point i to i + 1 (no omitted stretch between them).
std::vector<bool> rail_links(const std::vector<double>& x) {
  double spacing = INFINITY;
  for (std::size_t i = 1; i < x.size(); ++i) spacing = std::min(spacing, x[i] - x[i - 1]);
  std::vector<bool> links;
  for (std::size_t i = 1; i < x.size(); ++i) links.push_back(x[i] - x[i - 1] <= 1.5 * spacing);
  return links;
}

void add_rail(Mesh& m, const Scene& s, double y_rail) {
  const bem2d::Polygon section = y_rail < 0 ? mirrored(s.rail_section) : s.rail_section;
  const auto triangles = triangulate(section);
  const std::vector<bool> links = rail_links(s.rail_x_m);
  const int first = static_cast<int>(m.points.size()), n = static_cast<int>(section.size());
  for (std::size_t i = 0; i < s.rail_x_m.size(); ++i)
    for (const auto& q : section)
      add_point(m, {s.rail_x_m[i], y_rail + q.y, q.z}, Component::rail, static_cast<int>(i));
  for (std::size_t i = 0; i + 1 < s.rail_x_m.size(); ++i) {
    if (!links[i]) continue;
    const int a = first + static_cast<int>(i) * n, b = a + n;
    // VTK_WEDGE: the base (0, 1, 2) turns so that its normal points away from (3, 4, 5); the
    // polygon's counter-clockwise triangles face +x, so the base at x_i is taken clockwise.
    for (const auto& t : triangles)
      add_cell(m, kWedge, {a + t[2], a + t[1], a + t[0], b + t[2], b + t[1], b + t[0]}, Component::rail);
  }
}

void add_sleepers(Mesh& m, const Scene& s, double y_rail) {
  const double z_top = bem2d::polygon_min_z(s.rail_section), z_bottom = z_top - s.sleeper_depth_m;
  const double y0 = y_rail < 0 ? -s.sleeper_length_m : 0.0, y1 = y_rail < 0 ? 0.0 : s.sleeper_length_m;
  for (std::size_t k = 0; k < s.sleeper_x_m.size(); ++k) {
    const double x0 = s.sleeper_x_m[k] - 0.5 * s.sleeper_width_m, x1 = x0 + s.sleeper_width_m;
    std::array<int, 8> v{};
    int j = 0;
    for (double z : {z_bottom, z_top})  // VTK_HEXAHEDRON: bottom face counter-clockwise seen from above
      for (auto [x, y] : {std::pair{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}})
        v[j++] = add_point(m, {x, y, z}, Component::sleeper, static_cast<int>(k));
    add_cell(m, kHexahedron, {v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]}, Component::sleeper);
  }
}

// A disc of kWheelSegments wedges around the axle; the tread touches the rail head (z = 0).
void add_wheel(Mesh& m, const Scene& s, double x, double y_rail, int wheel) {
  const double R = s.wheel_radius_m, y0 = y_rail - 0.5 * s.wheel_width_m, y1 = y0 + s.wheel_width_m;
  const int c0 = add_point(m, {x, y0, R}, Component::wheel, wheel);
  const int c1 = add_point(m, {x, y1, R}, Component::wheel, wheel);
  const int ring = static_cast<int>(m.points.size());
  for (int j = 0; j < kWheelSegments; ++j) {
    const double a = 2 * std::numbers::pi * j / kWheelSegments;
    add_point(m, {x + R * std::cos(a), y0, R + R * std::sin(a)}, Component::wheel, wheel);
    add_point(m, {x + R * std::cos(a), y1, R + R * std::sin(a)}, Component::wheel, wheel);
  }
  // The base (c0, j, j + 1) at y0 turns about -y, away from the face at y1 (VTK_WEDGE).
  for (int j = 0; j < kWheelSegments; ++j) {
    const int p = ring + 2 * j, q = ring + 2 * ((j + 1) % kWheelSegments);
    add_cell(m, kWedge, {c0, p, q, c1, p + 1, q + 1}, Component::wheel);
  }
}

}  // namespace

std::vector<std::array<int, 3>> triangulate(const bem2d::Polygon& p) {
  std::vector<int> ring;
  for (int i = 0; i < static_cast<int>(p.size()); ++i) ring.push_back(i);
  std::vector<std::array<int, 3>> triangles;
  while (ring.size() > 3) {
    std::size_t i = 0;
    while (i < ring.size() && !is_ear(p, ring, i)) ++i;
    RAILNOISE_ASSERT(i < ring.size(), "a simple counter-clockwise polygon has an ear");
    const std::size_t n = ring.size();
    triangles.push_back({ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]});
    ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
  }
  if (ring.size() == 3) triangles.push_back({ring[0], ring[1], ring[2]});
  return triangles;
}

Mesh build_mesh(const Scene& s) {
  Mesh m;
  for (double y : s.rail_y_m) add_rail(m, s, y);
  for (double y : s.rail_y_m) add_sleepers(m, s, y);
  for (double y : s.rail_y_m)
    for (std::size_t w = 0; w < s.wheel_x_m.size(); ++w) add_wheel(m, s, s.wheel_x_m[w], y, static_cast<int>(w));
  return m;
}

}  // namespace railnoise::output::vtk
