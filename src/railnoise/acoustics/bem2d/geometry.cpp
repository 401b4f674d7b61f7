// railnoise — wheel/rail noise prediction.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/acoustics/bem2d/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "railnoise/core/error.hpp"

namespace railnoise::acoustics::bem2d {

namespace {

double cross(Point o, Point a, Point b) { return (a.y - o.y) * (b.z - o.z) - (a.z - o.z) * (b.y - o.y); }

bool on_segment(Point p, Point a, Point b) {
  return std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y) && std::min(a.z, b.z) <= p.z &&
         p.z <= std::max(a.z, b.z);
}

// Closed-segment intersection test with a relative tolerance on the orientation tests.
bool segments_intersect(Point a, Point b, Point c, Point d, double tol) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  auto sgn = [tol](double v) { return v > tol ? 1 : (v < -tol ? -1 : 0); };
  const int s1 = sgn(d1), s2 = sgn(d2), s3 = sgn(d3), s4 = sgn(d4);
  if (s1 * s2 < 0 && s3 * s4 < 0) return true;
  if (s1 == 0 && on_segment(a, c, d)) return true;
  if (s2 == 0 && on_segment(b, c, d)) return true;
  if (s3 == 0 && on_segment(c, a, b)) return true;
  if (s4 == 0 && on_segment(d, a, b)) return true;
  return false;
}

std::string fmt_point(Point p) { return fmt::format("({:g}, {:g})", p.y, p.z); }

}  // namespace

double polygon_area(const Polygon& p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point& u = p[i];
    const Point& v = p[(i + 1) % p.size()];
    a += u.y * v.z - v.y * u.z;
  }
  return 0.5 * a;
}

double polygon_perimeter(const Polygon& p) {
  double s = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point& u = p[i];
    const Point& v = p[(i + 1) % p.size()];
    s += std::hypot(v.y - u.y, v.z - u.z);
  }
  return s;
}

double polygon_min_z(const Polygon& p) {
  double m = p.empty() ? 0.0 : p[0].z;
  for (const Point& q : p) m = std::min(m, q.z);
  return m;
}

bool point_inside(const Polygon& p, Point x) {
  bool inside = false;
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
    const Point& a = p[i];
    const Point& b = p[j];
    if ((a.z > x.z) != (b.z > x.z)) {
      const double yc = a.y + (x.z - a.z) * (b.y - a.y) / (b.z - a.z);
      if (x.y < yc) inside = !inside;
    }
  }
  return inside;
}

Polygon validate_polygon(const Polygon& polygon, const std::string& key) {
  Polygon p = polygon;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!std::isfinite(p[i].y) || !std::isfinite(p[i].z)) {
      throw_input_error(fmt::format("{}[{}]", key, i), fmt_point(p[i]), "vertex coordinates must be finite numbers");
    }
  }
  if (p.size() >= 2 && p.front().y == p.back().y && p.front().z == p.back().z) p.pop_back();
  if (p.size() < 3) {
    throw_input_error(key, fmt::format("{} distinct vertices", p.size()),
         "a closed polygon needs at least 3 vertices");
  }
  double scale = 0.0;
  for (const Point& q : p) scale = std::max({scale, std::abs(q.y), std::abs(q.z)});
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point& a = p[i];
    const Point& b = p[(i + 1) % p.size()];
    scale = std::max(scale, std::hypot(b.y - a.y, b.z - a.z));
  }
  const double len_tol = 1e-12 * std::max(scale, 1e-300);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point& a = p[i];
    const Point& b = p[(i + 1) % p.size()];
    if (std::hypot(b.y - a.y, b.z - a.z) <= len_tol) {
      throw_input_error(fmt::format("{}[{}]", key, (i + 1) % p.size()), fmt_point(b),
           fmt::format("repeated vertex: edge {} -> {} has zero length; remove the duplicate point", i,
                       (i + 1) % p.size()));
    }
  }
  const std::size_t n = p.size();
  const double tol = 1e-12 * scale * scale;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool adjacent = (j == i + 1) || (i == 0 && j == n - 1);
      const Point a = p[i], b = p[(i + 1) % n], c = p[j], d = p[(j + 1) % n];
      if (adjacent) {
        // Adjacent edges share one vertex; they must not fold back onto each other.
        const Point shared = (j == i + 1) ? b : a;
        const Point u = (j == i + 1) ? a : b;
        const Point w = (j == i + 1) ? d : c;
        if (std::abs(cross(shared, u, w)) <= tol &&
            ((u.y - shared.y) * (w.y - shared.y) + (u.z - shared.z) * (w.z - shared.z)) > 0) {
          throw_input_error(key, fmt::format("edges {} and {}", i, j),
               fmt::format("the polygon is self-intersecting: edges {} and {} fold back on each other at {}",
                           i, j, fmt_point(shared)));
        }
        continue;
      }
      if (segments_intersect(a, b, c, d, tol)) {
        throw_input_error(key, fmt::format("edges {} and {}", i, j),
             fmt::format("the polygon is self-intersecting: edge {} {}-{} crosses edge {} {}-{}", i,
                         fmt_point(a), fmt_point(b), j, fmt_point(c), fmt_point(d)));
      }
    }
  }
  const double area = polygon_area(p);
  if (area <= 0.0) {
    throw_input_error(key, fmt::format("signed area {:g} m^2", area),
         "the polygon must be counter-clockwise (y to the right, z up) so that the normal points out of "
         "the section; reverse the order of the vertices");
  }
  return p;
}

Polygon circle_polygon(double radius, int n, Point centre, double phase) {
  RAILNOISE_ASSERT(n >= 3 && radius > 0.0, "circle_polygon needs n >= 3 and radius > 0");
  Polygon p;
  p.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double t = phase + 2.0 * std::numbers::pi * i / n;
    p.push_back({centre.y + radius * std::cos(t), centre.z + radius * std::sin(t)});
  }
  return p;
}

namespace {

struct RailDims {  // millimetres
  double height, foot_width, head_width, web, foot_edge, head_depth, fillet, chamfer;
};

// Simplified section: flat foot, foot top at slope 1:4 from the foot edge to the web, straight web,
// head underside at slope 1:4 from the web up to the head side, straight head sides, a 45-degree
// chamfer at the two head corners, and 45-degree chamfers ("fillets") at the four web junctions.
Polygon simplified_rail(const RailDims& d) {
  const double B = 0.5 * d.foot_width, W = 0.5 * d.head_width, t = 0.5 * d.web, f = d.fillet;
  auto foot_top = [&](double y) { return d.foot_edge + (B - y) / 4.0; };
  const double z_head_side = d.height - d.head_depth;
  auto head_under = [&](double y) { return z_head_side - (W - y) / 4.0; };
  std::vector<Point> right = {
      {B, 0.0},
      {B, d.foot_edge},
      {t + f, foot_top(t + f)},
      {t, foot_top(t) + f},
      {t, head_under(t) - f},
      {t + f, head_under(t + f)},
      {W, z_head_side},
      {W, d.height - d.chamfer},
      {W - d.chamfer, d.height},
  };
  Polygon p;
  for (const Point& q : right) p.push_back({q.y * 1e-3, q.z * 1e-3});
  for (auto it = right.rbegin(); it != right.rend(); ++it) p.push_back({-it->y * 1e-3, it->z * 1e-3});
  return p;
}

}  // namespace

Polygon rail_section(RailProfile profile) {
  switch (profile) {
    case RailProfile::rail_54E1:
      return simplified_rail({159.0, 140.0, 70.0, 16.0, 10.5, 36.0, 4.0, 6.0});
    case RailProfile::rail_60E1:
      return simplified_rail({172.0, 150.0, 72.0, 16.5, 11.5, 36.0, 4.0, 6.0});
  }
  throw InternalError("unknown rail profile");
}

Polygon rail_section(std::string_view name, const std::string& key) {
  if (name == "54E1" || name == "UIC54" || name == "54e1") return rail_section(RailProfile::rail_54E1);
  if (name == "60E1" || name == "UIC60" || name == "60e1") return rail_section(RailProfile::rail_60E1);
  throw_input_error(key, std::string(name), "unknown rail profile; use \"54E1\" or \"60E1\", or give a polygon");
}

Mesh make_mesh(const Polygon& polygon_in, double f_max, const MeshOptions& o) {
  const Polygon p = validate_polygon(polygon_in);
  if (!(f_max > 0.0) || !std::isfinite(f_max)) throw_input_error("bem2d.f_max", fmt::format("{:g}", f_max), "must be > 0");
  if (!(o.elements_per_wavelength >= 1.0)) {
    throw_input_error("bem2d.elements_per_wavelength", fmt::format("{:g}", o.elements_per_wavelength), "must be >= 1");
  }
  if (o.corner_levels < 0 || o.corner_levels > 10) {
    throw_input_error("bem2d.corner_levels", fmt::format("{}", o.corner_levels), "must be in 0..10");
  }
  const double perimeter = polygon_perimeter(p);
  double h = o.sound_speed / f_max / o.elements_per_wavelength;
  if (o.max_element_length > 0.0) h = std::min(h, o.max_element_length);
  if (o.min_elements > 0) h = std::min(h, perimeter / o.min_elements);

  const std::size_t n = p.size();
  std::vector<bool> corner(n, false);
  const double turn_limit = o.corner_angle_deg * std::numbers::pi / 180.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Point& prev = p[(i + n - 1) % n];
    const Point& cur = p[i];
    const Point& next = p[(i + 1) % n];
    const double a1 = std::atan2(cur.z - prev.z, cur.y - prev.y);
    const double a2 = std::atan2(next.z - cur.z, next.y - cur.y);
    double turn = std::remainder(a2 - a1, 2.0 * std::numbers::pi);
    corner[i] = std::abs(turn) > turn_limit;
  }

  Mesh mesh;
  for (std::size_t e = 0; e < n; ++e) {
    const Point a = p[e], b = p[(e + 1) % n];
    const double len = std::hypot(b.y - a.y, b.z - a.z);
    int m = std::max(1, static_cast<int>(std::ceil(len / h - 1e-9)));
    // Parameters (0..1) of the break points along the edge.
    std::vector<double> s;
    for (int i = 0; i <= m; ++i) s.push_back(static_cast<double>(i) / m);
    const bool ca = corner[e] && o.corner_levels > 0, cb = corner[(e + 1) % n] && o.corner_levels > 0;
    if (m == 1 && ca && cb) s = {0.0, 0.5, 1.0};
    std::vector<double> extra;
    if (ca) {
      double w = s[1] - s[0];
      for (int l = 0; l < o.corner_levels; ++l) {
        w *= 0.5;
        extra.push_back(s.front() + w);
      }
    }
    if (cb) {
      double w = s[s.size() - 1] - s[s.size() - 2];
      for (int l = 0; l < o.corner_levels; ++l) {
        w *= 0.5;
        extra.push_back(s.back() - w);
      }
    }
    s.insert(s.end(), extra.begin(), extra.end());
    std::sort(s.begin(), s.end());
    for (std::size_t i = 0; i + 1 < s.size(); ++i) {
      Element el;
      el.a = {a.y + s[i] * (b.y - a.y), a.z + s[i] * (b.z - a.z)};
      el.b = {a.y + s[i + 1] * (b.y - a.y), a.z + s[i + 1] * (b.z - a.z)};
      el.length = std::hypot(el.b.y - el.a.y, el.b.z - el.a.z);
      el.mid = {0.5 * (el.a.y + el.b.y), 0.5 * (el.a.z + el.b.z)};
      el.tangent = {(el.b.y - el.a.y) / el.length, (el.b.z - el.a.z) / el.length};
      el.normal = {el.tangent.z, -el.tangent.y};
      mesh.elements.push_back(el);
    }
  }
  mesh.perimeter = perimeter;
  mesh.max_length = 0.0;
  mesh.min_length = perimeter;
  for (const Element& el : mesh.elements) {
    mesh.max_length = std::max(mesh.max_length, el.length);
    mesh.min_length = std::min(mesh.min_length, el.length);
  }
  return mesh;
}

}  // namespace railnoise::acoustics::bem2d
