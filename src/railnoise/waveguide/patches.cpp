// SPDX-License-Identifier: GPL-3.0-or-later
// Load/response patches and the foot spring layer on the section's boundary (docs/waveguide.md §5.1):
// integrals of the quadratic edge shape functions by 3-point Gauss quadrature along each edge.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "railnoise/core/error.hpp"
#include "railnoise/waveguide/response.hpp"

namespace railnoise::waveguide {
namespace {

struct Edge {
  int a, mid, b;  // end, midside, end node
};

std::vector<Edge> boundary_edges(const SectionMesh& m) {
  std::map<std::pair<int, int>, std::pair<int, int>> count;  // sorted ends -> (uses, midside)
  for (const auto& t : m.triangles)
    for (int j = 0; j < 3; ++j) {
      const int a = t[j], b = t[(j + 1) % 3], mid = t[3 + j];
      auto& c = count[{std::min(a, b), std::max(a, b)}];
      c.first++, c.second = mid;
    }
  std::vector<Edge> out;
  for (const auto& [ends, c] : count)
    if (c.first == 1) out.push_back({ends.first, c.second, ends.second});
  return out;
}

constexpr std::array<double, 3> kGaussT = {0.1127016653792583, 0.5, 0.8872983346207417};
constexpr std::array<double, 3> kGaussW = {5.0 / 18, 8.0 / 18, 5.0 / 18};

// Quadratic edge shape functions at parameter t in [0, 1] (nodes a, mid, b).
std::array<double, 3> edge_shape(double t) { return {(1 - t) * (1 - 2 * t), 4 * t * (1 - t), t * (2 * t - 1)}; }

double edge_length(const SectionMesh& m, const Edge& e) {
  return std::hypot(m.nodes[e.b].y - m.nodes[e.a].y, m.nodes[e.b].z - m.nodes[e.a].z);
}

// Adds int_edge N_i f(y) ds to w at the DOF `dof(node)`; returns int_edge f ds.
template <class F, class Dof>
double add_edge_load(const SectionMesh& m, const Edge& e, F f, Dof dof, Eigen::VectorXd& w) {
  const double L = edge_length(m, e);
  const std::array<int, 3> nodes = {e.a, e.mid, e.b};
  double total = 0;
  for (int q = 0; q < 3; ++q) {
    const auto N = edge_shape(kGaussT[q]);
    const double y = (1 - kGaussT[q]) * m.nodes[e.a].y + kGaussT[q] * m.nodes[e.b].y;
    const double v = f(y) * kGaussW[q] * L;
    for (int i = 0; i < 3; ++i) w(dof(nodes[i])) += N[i] * v;
    total += v;
  }
  return total;
}

template <class Dof>
void add_edge_layer(const SectionMesh& m, const Edge& e, double scale, Dof dof, std::vector<Eigen::Triplet<double>>& t) {
  const double L = edge_length(m, e);
  const std::array<int, 3> nodes = {e.a, e.mid, e.b};
  for (int q = 0; q < 3; ++q) {
    const auto N = edge_shape(kGaussT[q]);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) t.emplace_back(dof(nodes[i]), dof(nodes[j]), scale * N[i] * N[j] * kGaussW[q] * L);
  }
}

std::vector<Edge> select(const SectionMesh& m, const std::vector<Edge>& edges, auto pred) {
  std::vector<Edge> out;
  for (const Edge& e : edges)
    if (pred(m.nodes[e.a]) && pred(m.nodes[e.b])) out.push_back(e);
  return out;
}

// The edges of `side` whose midpoints lie within half_width of `centre` along coordinate `along`
// (y or z); at least the nearest one.
std::vector<Edge> patch(const SectionMesh& m, const std::vector<Edge>& side, double centre, double half_width, bool along_y) {
  auto mid = [&](const Edge& e) {
    return along_y ? 0.5 * (m.nodes[e.a].y + m.nodes[e.b].y) : 0.5 * (m.nodes[e.a].z + m.nodes[e.b].z);
  };
  std::vector<Edge> out;
  for (const Edge& e : side)
    if (std::abs(mid(e) - centre) <= half_width) out.push_back(e);
  if (out.empty())
    out.push_back(*std::min_element(side.begin(), side.end(), [&](const Edge& p, const Edge& q) {
      return std::abs(mid(p) - centre) < std::abs(mid(q) - centre);
    }));
  return out;
}

}  // namespace

namespace {

struct Sides {
  std::vector<Edge> top, side, foot;
  double head_y = 0, side_z = 0;
};

// The head top (z = z_max), the head side (largest y above 70 % of the height) and the foot bottom
// (z = z_min) of the section's boundary.
Sides find_sides(const SectionMesh& m, const std::vector<Edge>& edges) {
  double zmin = 1e300, zmax = -1e300;
  for (const Point& p : m.nodes) zmin = std::min(zmin, p.z), zmax = std::max(zmax, p.z);
  const double tol = 1e-7 * (zmax - zmin), z_head = zmin + 0.7 * (zmax - zmin);
  double ymax = -1e300;
  for (const Edge& e : edges)
    if (m.nodes[e.a].z > z_head && m.nodes[e.b].z > z_head) ymax = std::max({ymax, m.nodes[e.a].y, m.nodes[e.b].y});
  Sides s;
  s.top = select(m, edges, [&](Point p) { return std::abs(p.z - zmax) <= tol; });
  s.foot = select(m, edges, [&](Point p) { return std::abs(p.z - zmin) <= tol; });
  s.side = select(m, edges, [&](Point p) { return std::abs(p.y - ymax) <= tol && p.z > z_head; });
  if (s.foot.empty() || s.top.empty() || s.side.empty())
    throw_input_error("waveguide.section", fmt::format("{} top, {} side, {} foot edges", s.top.size(), s.side.size(), s.foot.size()),
                      "the section needs a flat top (z = max), a vertical head side (largest y above 70 % of the height) "
                      "and a flat foot (z = min) for the load and support patches");
  double ly = 0, lz = 0, wy = 0, wz = 0;
  for (const Edge& e : s.top) ly += edge_length(m, e) * 0.5 * (m.nodes[e.a].y + m.nodes[e.b].y), wy += edge_length(m, e);
  for (const Edge& e : s.side) lz += edge_length(m, e) * 0.5 * (m.nodes[e.a].z + m.nodes[e.b].z), wz += edge_length(m, e);
  s.head_y = ly / wy, s.side_z = lz / wz;
  return s;
}

Eigen::VectorXd uniform(const SectionMesh& m, const std::vector<Edge>& edges, auto dof) {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(3 * static_cast<Eigen::Index>(m.nodes.size()));
  double total = 0;
  for (const Edge& e : edges) total += add_edge_load(m, e, [](double) { return 1.0; }, dof, w);
  return w / total;
}

}  // namespace

SectionPatches section_patches(const SectionMesh& m, double load_width_m) {
  if (!(load_width_m > 0) || !std::isfinite(load_width_m))
    throw_input_error("waveguide.load_width", fmt::format("{:g} m", load_width_m), "must be a finite length > 0");
  const int n = static_cast<int>(m.nodes.size());
  const Sides s = find_sides(m, boundary_edges(m));
  auto uy = [n](int node) { return dof_uy(n, node); };
  auto uz = [n](int node) { return dof_uz(n, node); };
  SectionPatches p;
  p.head_vertical = uniform(m, patch(m, s.top, s.head_y, 0.5 * load_width_m, true), uz);
  p.head_lateral = uniform(m, patch(m, s.side, s.side_z, 0.5 * load_width_m, false), uy);
  p.foot_vertical = uniform(m, s.foot, uz);
  p.foot_lateral = uniform(m, s.foot, uy);
  double b = 0, yc = 0;
  for (const Edge& e : s.foot) b += edge_length(m, e), yc += edge_length(m, e) * 0.5 * (m.nodes[e.a].y + m.nodes[e.b].y);
  yc /= b;
  p.foot_width_m = b;
  p.foot_rocking = Eigen::VectorXd::Zero(3 * n);
  double second = 0;
  for (const Edge& e : s.foot) second += add_edge_load(m, e, [yc](double y) { return (y - yc) * (y - yc); }, uz, p.foot_rocking);
  p.foot_rocking.setZero();
  for (const Edge& e : s.foot) add_edge_load(m, e, [yc](double y) { return y - yc; }, uz, p.foot_rocking);
  p.foot_rocking /= second;
  p.foot_rocking_arm_m2 = second / b;
  std::vector<Eigen::Triplet<double>> tv, tl;
  for (const Edge& e : s.foot) add_edge_layer(m, e, 1.0 / b, uz, tv), add_edge_layer(m, e, 1.0 / b, uy, tl);
  p.foot_layer.resize(3 * n, 3 * n), p.foot_layer_lateral.resize(3 * n, 3 * n);
  p.foot_layer.setFromTriplets(tv.begin(), tv.end());
  p.foot_layer_lateral.setFromTriplets(tl.begin(), tl.end());
  // Section mean: int N_i dA / A (the quadratic triangle's vertex integrals vanish; midsides A_e/3).
  p.section_vertical = Eigen::VectorXd::Zero(3 * n), p.section_lateral = Eigen::VectorXd::Zero(3 * n);
  double area = 0;
  for (const auto& t : m.triangles) {
    const Point a = m.nodes[t[0]], b = m.nodes[t[1]], c = m.nodes[t[2]];
    const double ae = 0.5 * ((b.y - a.y) * (c.z - a.z) - (c.y - a.y) * (b.z - a.z));
    area += ae;
    for (int j = 3; j < 6; ++j) p.section_vertical(uz(t[j])) += ae / 3, p.section_lateral(uy(t[j])) += ae / 3;
  }
  p.section_vertical /= area, p.section_lateral /= area;
  p.head_point = {s.head_y, m.nodes[s.top.front().a].z};
  double ymax = m.nodes[s.side.front().a].y;
  p.side_point = {ymax, s.side_z};
  return p;
}

namespace {

// The head region's area integrals of the shape functions: int N_i, int N_i (y - y_c), int N_i (z - z_c)
// over the triangles whose centroid lies in the top fifth of the height (straight sides: the map is
// affine), with the region's area, centroid and polar moment about the centroid.
struct HeadIntegrals {
  std::vector<std::array<double, 3>> n;  // per node: int N, int N dy, int N dz
  double area = 0, polar = 0;
  Point centroid;
};

// Dunavant's 6-point rule (degree 4; barycentric L1, L2, weight): exact for N_i times a linear function.
constexpr std::array<std::array<double, 3>, 6> kTri6 = {{
    {0.108103018168070, 0.445948490915965, 0.223381589678011}, {0.445948490915965, 0.108103018168070, 0.223381589678011},
    {0.445948490915965, 0.445948490915965, 0.223381589678011}, {0.816847572980459, 0.091576213509771, 0.109951743655322},
    {0.091576213509771, 0.816847572980459, 0.109951743655322}, {0.091576213509771, 0.091576213509771, 0.109951743655322},
}};

std::vector<std::array<int, 6>> head_triangles(const SectionMesh& m) {
  double zmin = 1e300, zmax = -1e300;
  for (const Point& p : m.nodes) zmin = std::min(zmin, p.z), zmax = std::max(zmax, p.z);
  const double z_head = zmax - 0.2 * (zmax - zmin);
  std::vector<std::array<int, 6>> out;
  for (const auto& t : m.triangles)
    if ((m.nodes[t[0]].z + m.nodes[t[1]].z + m.nodes[t[2]].z) / 3 >= z_head) out.push_back(t);
  return out;
}

HeadIntegrals head_integrals(const SectionMesh& m) {
  HeadIntegrals h;
  h.n.assign(m.nodes.size(), {0.0, 0.0, 0.0});
  const auto tris = head_triangles(m);
  double sy = 0, sz = 0, srr = 0;
  for (int pass = 0; pass < 2; ++pass) {
    for (const auto& t : tris) {
      const Point a = m.nodes[t[0]], b = m.nodes[t[1]], c = m.nodes[t[2]];
      const double ae = 0.5 * ((b.y - a.y) * (c.z - a.z) - (c.y - a.y) * (b.z - a.z));
      for (const auto& g : kTri6) {
        const double L1 = g[0], L2 = g[1], L0 = 1 - L1 - L2, w = ae * g[2];
        const double y = L0 * a.y + L1 * b.y + L2 * c.y, z = L0 * a.z + L1 * b.z + L2 * c.z;
        if (pass == 0) {
          h.area += w, sy += w * y, sz += w * z, srr += w * (y * y + z * z);
          continue;
        }
        const std::array<double, 6> N = {L0 * (2 * L0 - 1), L1 * (2 * L1 - 1), L2 * (2 * L2 - 1),
                                         4 * L0 * L1, 4 * L1 * L2, 4 * L2 * L0};
        for (int i = 0; i < 6; ++i) {
          auto& v = h.n[static_cast<std::size_t>(t[i])];
          v[0] += w * N[i], v[1] += w * N[i] * (y - h.centroid.y), v[2] += w * N[i] * (z - h.centroid.z);
        }
      }
    }
    if (pass == 0) {
      if (!(h.area > 0)) throw_input_error("waveguide.section", "no head", "the section has no area in the top fifth of its height");
      h.centroid = {sy / h.area, sz / h.area};
      h.polar = srr - h.area * (h.centroid.y * h.centroid.y + h.centroid.z * h.centroid.z);
    }
  }
  return h;
}

}  // namespace

ContactPatches contact_patches(const SectionMesh& m, double load_width_m, double offset_m) {
  if (!(load_width_m > 0) || !std::isfinite(load_width_m))
    throw_input_error("waveguide.load_width", fmt::format("{:g} m", load_width_m), "must be a finite length > 0");
  const int n = static_cast<int>(m.nodes.size());
  const Sides s = find_sides(m, boundary_edges(m));
  double y_lo = 1e300, y_hi = -1e300;
  for (const Edge& e : s.top) y_lo = std::min({y_lo, m.nodes[e.a].y, m.nodes[e.b].y}), y_hi = std::max({y_hi, m.nodes[e.a].y, m.nodes[e.b].y});
  const double yc = s.head_y + offset_m;
  if (!std::isfinite(offset_m) || yc - 0.5 * load_width_m < y_lo - 1e-9 || yc + 0.5 * load_width_m > y_hi + 1e-9)
    throw_input_error("contact.lateral_offset", fmt::format("{:g} m", offset_m),
                      fmt::format("the contact patch ({:g} m wide) must lie on the flat head top, y = {:.4g} .. {:.4g} m "
                                  "(the head centre at {:.4g} m)", load_width_m, y_lo, y_hi, s.head_y));
  auto uy = [n](int node) { return dof_uy(n, node); };
  auto uz = [n](int node) { return dof_uz(n, node); };
  const std::vector<Edge> top = patch(m, s.top, yc, 0.5 * load_width_m, true);
  ContactPatches c;
  c.load_vertical = uniform(m, top, uz);
  c.load_lateral = uniform(m, top, uy);
  c.patch_vertical = c.load_vertical;
  c.contact_point = {yc, m.nodes[s.top.front().a].z};
  const HeadIntegrals h = head_integrals(m);
  c.head_centroid = h.centroid, c.head_area_m2 = h.area;
  // Rigid fit u_y = V - theta (z - z_c), u_z = W + theta (y - y_c): V, W the means, theta =
  // int ((y - y_c) u_z - (z - z_c) u_y) / int r^2; evaluated at the contact point.
  const double dy = c.contact_point.y - h.centroid.y, dz = c.contact_point.z - h.centroid.z;
  c.head_vertical = Eigen::VectorXd::Zero(3 * n), c.head_lateral = Eigen::VectorXd::Zero(3 * n);
  for (int i = 0; i < n; ++i) {
    const auto& v = h.n[static_cast<std::size_t>(i)];
    c.head_vertical(uz(i)) += v[0] / h.area + dy * v[1] / h.polar;
    c.head_vertical(uy(i)) += -dy * v[2] / h.polar;
    c.head_lateral(uy(i)) += v[0] / h.area + dz * v[2] / h.polar;
    c.head_lateral(uz(i)) += -dz * v[1] / h.polar;
  }
  c.section_vertical = section_patches(m, load_width_m).section_vertical;
  return c;
}

}  // namespace railnoise::waveguide
