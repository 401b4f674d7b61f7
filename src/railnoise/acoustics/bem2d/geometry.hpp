// railnoise — wheel/rail noise prediction.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Cross-section geometry for the 2D BEM: polygons (y lateral, z vertical up, metres), their
// validation, the built-in simplified 54E1 / 60E1 rail sections, and the boundary-element mesh.
// See docs/bem2d.md.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace railnoise::acoustics::bem2d {

struct Point {
  double y = 0.0;  // lateral coordinate [m]
  double z = 0.0;  // vertical coordinate, positive up [m]
};

// A closed polygon given by its vertices, counter-clockwise (seen with y to the right and z up),
// so that the outward normal of edge (a -> b) is (t_z, -t_y) with t = (b - a)/|b - a|.
// The closing edge (last -> first) is implied; a repeated first point at the end is accepted.
using Polygon = std::vector<Point>;

// Checks a user polygon and returns it without the repeated closing point. Throws
// railnoise::InputError (key = `key`) when: fewer than 3 vertices, a non-finite coordinate, a
// zero-length edge (repeated vertex), two edges that intersect (self-intersection), or a clockwise
// orientation (signed area <= 0; the message says to reverse the vertex order).
Polygon validate_polygon(const Polygon& polygon, const std::string& key = "section.polygon");

double polygon_area(const Polygon& polygon);       // signed area, > 0 for counter-clockwise [m^2]
double polygon_perimeter(const Polygon& polygon);  // [m]
bool point_inside(const Polygon& polygon, Point p);  // even-odd rule; points on the edge: unspecified
double polygon_min_z(const Polygon& polygon);

// Regular n-gon inscribed in the circle of radius `radius` around `centre`, counter-clockwise,
// with a vertex at angle `phase` [rad] (used for the cylinder tests).
Polygon circle_polygon(double radius, int n, Point centre = {}, double phase = 0.0);

// Simplified EN 13674-1 rail sections (foot bottom at z = 0, symmetric about y = 0); the vertex
// lists and their areas/perimeters are documented in docs/bem2d.md.
enum class RailProfile { rail_54E1, rail_60E1 };
Polygon rail_section(RailProfile profile);
// "54E1" / "60E1" (also "UIC54", "UIC60"); anything else throws InputError(key).
Polygon rail_section(std::string_view name, const std::string& key = "section.profile");

struct MeshOptions {
  double elements_per_wavelength = 6.0;  // element length <= lambda(f_max) / this
  double sound_speed = 343.0;            // for lambda [m/s]
  double max_element_length = 0.0;       // extra absolute cap [m]; 0: none
  int min_elements = 64;                 // cap so that the perimeter has at least this many elements
  int corner_levels = 1;                 // bisections of the element at each corner (0: none)
  double corner_angle_deg = 20.0;        // a vertex is a corner when the edge direction turns more
};

// One straight constant element; collocation at the midpoint.
struct Element {
  Point a, b;      // end points, in the polygon's counter-clockwise order
  Point mid;       // collocation point
  Point tangent;   // (b - a)/length
  Point normal;    // outward unit normal (out of the body, into the fluid)
  double length = 0.0;
};

struct Mesh {
  std::vector<Element> elements;
  double perimeter = 0.0;
  double max_length = 0.0;  // longest element [m]
  double min_length = 0.0;
};

// Mesh of a (validated) polygon for frequencies up to f_max [Hz]: every edge is divided uniformly
// into elements no longer than min(lambda(f_max)/epw, max_element_length, perimeter/min_elements),
// then the element touching each corner is bisected `corner_levels` times towards the corner.
Mesh make_mesh(const Polygon& polygon, double f_max, const MeshOptions& options = {});

}  // namespace railnoise::acoustics::bem2d
