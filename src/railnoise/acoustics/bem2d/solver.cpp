// railnoise — wheel/rail noise prediction.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/acoustics/bem2d/solver.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <thread>

#include <fmt/format.h>

#include "railnoise/acoustics/bem2d/hankel.hpp"
#include "railnoise/core/error.hpp"

namespace railnoise::acoustics::bem2d {

namespace {

constexpr double kPi = std::numbers::pi;
const cdouble kI(0.0, 1.0);

// Gauss–Legendre rule on [-1, 1] by Newton iteration on P_n.
struct GaussRule {
  std::vector<double> x, w;
};

GaussRule make_gauss(int n) {
  GaussRule r;
  r.x.resize(n);
  r.w.resize(n);
  for (int i = 0; i < n; ++i) {
    double x = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = x;
      for (int m = 2; m <= n; ++m) {
        const double p2 = ((2.0 * m - 1.0) * x * p1 - (m - 1.0) * p0) / m;
        p0 = p1;
        p1 = p2;
      }
      if (n == 1) p0 = 1.0, p1 = x;
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-15) break;
    }
    r.x[i] = x;
    r.w[i] = 2.0 / ((1.0 - x * x) * dp * dp);
  }
  return r;
}

const GaussRule& gauss(int n) {
  static const std::array<GaussRule, 25> rules = [] {
    std::array<GaussRule, 25> a;
    for (int i = 1; i < 25; ++i) a[i] = make_gauss(i);
    return a;
  }();
  RAILNOISE_ASSERT(n >= 1 && n < 25, "Gauss rule order out of range");
  return rules[n];
}

struct Vec {
  double y, z;
};
Vec sub(Point a, Point b) { return {a.y - b.y, a.z - b.z}; }
double dot(Vec a, Point b) { return a.y * b.y + a.z * b.z; }
double dotp(Point a, Point b) { return a.y * b.y + a.z * b.z; }

double distance_to_segment(Point x, Point a, Point b) {
  const double ly = b.y - a.y, lz = b.z - a.z;
  const double l2 = ly * ly + lz * lz;
  double t = ((x.y - a.y) * ly + (x.z - a.z) * lz) / l2;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(x.y - a.y - t * ly, x.z - a.z - t * lz);
}

struct Integrals {
  cdouble L = 0.0, M = 0.0, Mt = 0.0;
};

// L = int G, M = int dG/dn_y, Mt = int dG/dn_x over the straight segment [a, b] with normal ns,
// for a collocation/field point x off the segment. Gauss–Legendre, with the order chosen from the
// distance/length ratio and k * length, and bisection when x is close to the segment.
void integrate_regular(Point x, Point nx, Point a, Point b, Point ns, double k, int depth, Integrals& out) {
  const double len = std::hypot(b.y - a.y, b.z - a.z);
  const double dist = distance_to_segment(x, a, b);
  const double ratio = dist / len;
  if (ratio < 0.6 && depth < 40) {
    const Point m{0.5 * (a.y + b.y), 0.5 * (a.z + b.z)};
    integrate_regular(x, nx, a, m, ns, k, depth + 1, out);
    integrate_regular(x, nx, m, b, ns, k, depth + 1, out);
    return;
  }
  int n = ratio >= 4.0 ? 3 : (ratio >= 1.5 ? 5 : 8);
  n = std::min(24, std::max(n, static_cast<int>(std::ceil(0.8 * k * len)) + 2));
  const GaussRule& g = gauss(n);
  const double half = 0.5 * len;
  const double qk = 0.25 * k;
  cdouble L = 0.0, M = 0.0, Mt = 0.0;
  for (int q = 0; q < n; ++q) {
    const double s = 0.5 * (1.0 + g.x[q]);
    const Point y{a.y + s * (b.y - a.y), a.z + s * (b.z - a.z)};
    const Vec d = sub(x, y);
    const double r = std::hypot(d.y, d.z);
    const Hankel01 h = hankel01(k * r);
    const double w = g.w[q] * half;
    L += w * h.h0;
    const cdouble f = (w / r) * h.h1;
    M += f * dot(d, ns);
    Mt += f * dot(d, nx);
  }
  out.L += (0.25 * kI) * L;
  out.M += (kI * qk) * M;
  out.Mt -= (kI * qk) * Mt;
}

// L over the element itself, x at its midpoint: the -ln(r)/(2 pi) part analytically, the rest
// (of order r^2 ln r) by Gauss–Legendre on each half.
cdouble self_single_layer(double length, double k) {
  const double H = 0.5 * length;
  const GaussRule& g = gauss(12);
  cdouble rest = 0.0;
  for (int q = 0; q < 12; ++q) {
    const double s = 0.5 * H * (1.0 + g.x[q]);
    const Hankel01 h = hankel01(k * s);
    rest += 0.5 * H * g.w[q] * (0.25 * kI * h.h0 + std::log(s) / (2.0 * kPi));
  }
  const cdouble log_part = -(H * std::log(H) - H) / (2.0 * kPi);
  return 2.0 * (log_part + rest);
}

// grad_x G(x, v) = -(i k / 4) H_1(k r) (x - v) / r.
Point grad_g(Point x, Point v, double k, cdouble& gy, cdouble& gz) {
  const Vec d = sub(x, v);
  const double r = std::hypot(d.y, d.z);
  const cdouble c = -(0.25 * kI * k) * hankel01(k * r).h1 / r;
  gy = c * d.y;
  gz = c * d.z;
  return {};
}

cdouble tangential_grad(Point x, Point t, Point v, double k) {
  cdouble gy, gz;
  grad_g(x, v, k, gy, gz);
  return t.y * gy + t.z * gz;
}

Point mirror(Point p, double zg) { return {p.y, 2.0 * zg - p.z}; }
Point mirror_dir(Point n) { return {n.y, -n.z}; }

// L and M of element e at a point x off the boundary (a CHIEF or field point), with the image
// element below the ground plane z = zg weighted by the reflection factor R (0: no ground).
Integrals integrals_at_point(Point x, const Element& e, double k, double R, double zg) {
  Integrals in;
  integrate_regular(x, {0.0, 0.0}, e.a, e.b, e.normal, k, 0, in);
  if (R != 0.0) {
    Integrals im;
    integrate_regular(x, {0.0, 0.0}, mirror(e.a, zg), mirror(e.b, zg), mirror_dir(e.normal), k, 0, im);
    in.L += R * im.L;
    in.M += R * im.M;
  }
  return in;
}

double image_coefficient(GroundType t) {
  switch (t) {
    case GroundType::none: return 0.0;
    case GroundType::rigid: return 1.0;
    case GroundType::pressure_release: return -1.0;
  }
  return 0.0;
}

void check_ground(const Mesh& mesh, const Ground& g) {
  if (g.type == GroundType::none) return;
  double zmin = mesh.elements.front().a.z;
  for (const Element& e : mesh.elements) zmin = std::min({zmin, e.a.z, e.b.z});
  if (!(zmin > g.z)) {
    throw_input_error("bem2d.ground.z", fmt::format("{:g} m", g.z),
         fmt::format("the ground plane must lie below the section (lowest point z = {:g} m)", zmin));
  }
}

// Mesh, frequency, fluid and ground of a solver; throws InputError naming the bad one.
void check_solver_inputs(const Mesh& mesh, double frequency, const SolverOptions& options) {
  if (mesh.elements.size() < 3)
    throw_input_error("bem2d.mesh", fmt::format("{} elements", mesh.elements.size()), "needs >= 3");
  if (!(frequency > 0.0) || !std::isfinite(frequency)) {
    throw_input_error("bem2d.frequency", fmt::format("{:g} Hz", frequency), "must be > 0");
  }
  if (!(options.fluid.density > 0.0) || !(options.fluid.sound_speed > 0.0)) {
    throw_input_error("bem2d.fluid",
                      fmt::format("rho = {:g}, c = {:g}", options.fluid.density, options.fluid.sound_speed),
                      "density and sound speed must be > 0");
  }
  check_ground(mesh, options.ground);
}

// CHIEF points: the explicit ones (checked to lie inside the section), else automatic ones.
std::vector<Point> chief_points_for(const Mesh& mesh, double k, const SolverOptions& options) {
  if (options.chief_locations.empty()) return automatic_chief_points(mesh, k, options.chief_points);
  Polygon outline;
  for (const Element& e : mesh.elements) outline.push_back(e.a);
  for (std::size_t c = 0; c < options.chief_locations.size(); ++c) {
    const Point x = options.chief_locations[c];
    if (!point_inside(outline, x)) {
      throw_input_error(fmt::format("bem2d.chief_locations[{}]", c), fmt::format("({:g}, {:g})", x.y, x.z),
           "CHIEF points must lie inside the section");
    }
  }
  return options.chief_locations;
}

// What every row of the system needs: the elements, the wavenumber, the formulation and the
// ground image.
struct RowContext {
  const std::vector<Element>& el;
  double k;
  bool bm;        // Burton–Miller
  cdouble alpha;  // Burton–Miller coupling (0 otherwise)
  double R;       // image coefficient of the ground (0: no ground)
  double zg;      // ground height
};

// Entries (i, j) of A and B for the collocation point at the midpoint of element i.
void boundary_entry(const RowContext& ctx, std::size_t i, std::size_t j, cdouble& a, cdouble& b) {
  const double k = ctx.k, R = ctx.R, zg = ctx.zg;
  const bool bm = ctx.bm;
  const Element& ei = ctx.el[i];
  const Point x = ei.mid, nx = ei.normal, tx = ei.tangent;
  const Element& ej = ctx.el[j];
  Integrals in;
  if (i == j) {
    in.L = self_single_layer(ej.length, k);
  } else {
    integrate_regular(x, nx, ej.a, ej.b, ej.normal, k, 0, in);
  }
  cdouble N = 0.0;
  if (bm) {
    N = k * k * dotp(nx, ej.normal) * in.L + tangential_grad(x, tx, ej.a, k) -
        tangential_grad(x, tx, ej.b, k);
  }
  if (R != 0.0) {
    const Point ia = mirror(ej.a, zg), ib = mirror(ej.b, zg), in_n = mirror_dir(ej.normal);
    Integrals im;
    integrate_regular(x, nx, ia, ib, in_n, k, 0, im);
    in.L += R * im.L;
    in.M += R * im.M;
    in.Mt += R * im.Mt;
    if (bm) {
      // The mirrored element runs from ib to ia, so that its normal is (t_z, -t_y).
      N += R * (k * k * dotp(nx, in_n) * im.L + tangential_grad(x, tx, ib, k) -
                tangential_grad(x, tx, ia, k));
    }
  }
  const double delta = i == j ? 1.0 : 0.0;
  a = 0.5 * delta - in.M - ctx.alpha * N;
  b = -(in.L + ctx.alpha * in.Mt + 0.5 * ctx.alpha * delta);
}

// CHIEF rows: sum_j M_j(x_c) p_j = sum_j L_j(x_c) q_j at the interior point x, in row `row`.
void chief_row(const RowContext& ctx, Point x, Eigen::Index row, Eigen::MatrixXcd& A, Eigen::MatrixXcd& B) {
  const double k = ctx.k, R = ctx.R, zg = ctx.zg;
  for (std::size_t j = 0; j < ctx.el.size(); ++j) {
    const Element& ej = ctx.el[j];
    const Integrals in = integrals_at_point(x, ej, k, R, zg);
    A(row, j) = in.M;
    B(row, j) = in.L;
  }
}

// Rows first, first + stride, ... of A p = B q: the boundary rows, then the CHIEF rows.
void assemble_rows(const RowContext& ctx, const std::vector<Point>& chief, std::size_t first, std::size_t stride,
                   Eigen::MatrixXcd& A, Eigen::MatrixXcd& B) {
  const std::size_t n = ctx.el.size();
  for (std::size_t i = first; i < n; i += stride)
    for (std::size_t j = 0; j < n; ++j) boundary_entry(ctx, i, j, A(i, j), B(i, j));
  for (std::size_t c = first; c < chief.size(); c += stride) chief_row(ctx, chief[c], n + c, A, B);
}
}  // namespace

const char* motion_name(Motion m) { return m == Motion::vertical ? "vertical" : "lateral"; }

Ground ground_below(const Polygon& polygon, double distance, GroundType type) {
  if (!(distance > 0.0) || !std::isfinite(distance)) {
    throw_input_error("bem2d.ground.distance", fmt::format("{:g} m", distance),
         "the ground must be a positive distance below the section");
  }
  return {type, polygon_min_z(polygon) - distance};
}

std::vector<cdouble> rigid_body_velocity(const Mesh& mesh, Motion motion) {
  std::vector<cdouble> v;
  v.reserve(mesh.elements.size());
  for (const Element& e : mesh.elements) v.emplace_back(motion == Motion::vertical ? e.normal.z : e.normal.y);
  return v;
}

Solver::Solver(Mesh mesh, double frequency, SolverOptions options)
    : mesh_(std::move(mesh)), frequency_(frequency), options_(options) {
  check_solver_inputs(mesh_, frequency, options_);
  k_ = 2.0 * kPi * frequency / options_.fluid.sound_speed;
  const double k = k_;
  const std::size_t n = mesh_.elements.size();
  const bool bm = options_.formulation == Formulation::burton_miller;
  const cdouble alpha = bm ? kI * options_.coupling / k : cdouble(0.0);
  const RowContext ctx{mesh_.elements, k, bm, alpha, image_coefficient(options_.ground.type), options_.ground.z};

  if (options_.formulation == Formulation::chief) chief_ = chief_points_for(mesh_, k, options_);
  const std::size_t rows_total = n + chief_.size();
  Eigen::MatrixXcd A(rows_total, n);
  rhs_operator_.resize(rows_total, n);
  const int threads = std::max(1, std::min<int>(options_.threads, static_cast<int>(n / 16) + 1));
  if (threads == 1) {
    assemble_rows(ctx, chief_, 0, 1, A, rhs_operator_);
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&, t] {
        assemble_rows(ctx, chief_, static_cast<std::size_t>(t), static_cast<std::size_t>(threads), A, rhs_operator_);
      });
    for (auto& th : pool) th.join();
  }
  if (chief_.empty()) {
    lu_.compute(A);
  } else {
    qr_.compute(A);
  }
}

double Solver::condition_estimate() const {
  if (chief_.empty()) return 1.0 / lu_.rcond();
  const auto d = qr_.matrixQR().diagonal().cwiseAbs();
  return d.maxCoeff() / d.minCoeff();
}

std::vector<Point> automatic_chief_points(const Mesh& mesh, double k, int count) {
  Polygon outline;
  double ymin = 1e300, ymax = -1e300, zmin = 1e300, zmax = -1e300;
  for (const Element& e : mesh.elements) {
    outline.push_back(e.a);
    ymin = std::min(ymin, e.a.y);
    ymax = std::max(ymax, e.a.y);
    zmin = std::min(zmin, e.a.z);
    zmax = std::max(zmax, e.a.z);
  }
  const double diag = std::hypot(ymax - ymin, zmax - zmin);
  if (count <= 0) count = std::min(80, 10 + static_cast<int>(std::ceil(k * diag)));
  auto boundary_distance = [&](Point x) {
    double d = 1e300;
    for (const Element& e : mesh.elements) d = std::min(d, distance_to_segment(x, e.a, e.b));
    return d;
  };
  auto halton = [](int i, int base) {
    double f = 1.0, r = 0.0;
    while (i > 0) {
      f /= base;
      r += f * (i % base);
      i /= base;
    }
    return r;
  };
  std::vector<Point> pts;
  // Keep the points at least one (longest) element length from the boundary, relaxing the
  // distance when a thin section does not leave room for enough points.
  for (double dmin = mesh.max_length; pts.size() < static_cast<std::size_t>(count) && dmin > 1e-6 * diag;
       dmin *= 0.5) {
    pts.clear();
    for (int i = 1; i < 20000 && pts.size() < static_cast<std::size_t>(count); ++i) {
      const Point x{ymin + (ymax - ymin) * halton(i, 2), zmin + (zmax - zmin) * halton(i, 3)};
      if (point_inside(outline, x) && boundary_distance(x) >= dmin) pts.push_back(x);
    }
  }
  return pts;
}

Solution Solver::solve(const std::vector<cdouble>& vn) const {
  const std::size_t n = mesh_.elements.size();
  if (vn.size() != n) {
    throw_input_error("bem2d.normal_velocity", fmt::format("{} values", vn.size()),
         fmt::format("needs one value per element ({})", n));
  }
  const double omega = 2.0 * kPi * frequency_;
  const double rho = options_.fluid.density, c = options_.fluid.sound_speed;
  Eigen::VectorXcd q(n);
  for (std::size_t j = 0; j < n; ++j) q[j] = kI * omega * rho * vn[j];
  const Eigen::VectorXcd b = rhs_operator_ * q;
  const Eigen::VectorXcd p = chief_.empty() ? Eigen::VectorXcd(lu_.solve(b)) : Eigen::VectorXcd(qr_.solve(b));
  Solution s;
  s.frequency = frequency_;
  s.normal_velocity = vn;
  s.pressure.assign(p.data(), p.data() + n);
  double w = 0.0, v2 = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    const double l = mesh_.elements[j].length;
    w += 0.5 * std::real(p[j] * std::conj(vn[j])) * l;
    v2 += 0.5 * std::norm(vn[j]) * l;
  }
  s.power = w;
  s.mean_square_velocity = v2 / mesh_.perimeter;
  s.sigma = v2 > 0.0 ? w / (rho * c * v2) : 0.0;
  s.sigma_unit_amplitude = w / (rho * c * mesh_.perimeter * 0.5);
  return s;
}

std::vector<cdouble> Solver::field_pressure(const Solution& s, const std::vector<Point>& points) const {
  const double omega = 2.0 * kPi * frequency_;
  const double rho = options_.fluid.density;
  const double R = image_coefficient(options_.ground.type);
  const double zg = options_.ground.z;
  Polygon outline;
  for (const Element& e : mesh_.elements) outline.push_back(e.a);
  std::vector<cdouble> out;
  out.reserve(points.size());
  for (std::size_t m = 0; m < points.size(); ++m) {
    const Point x = points[m];
    if (!std::isfinite(x.y) || !std::isfinite(x.z) || point_inside(outline, x)) {
      throw_input_error(fmt::format("bem2d.field_points[{}]", m), fmt::format("({:g}, {:g})", x.y, x.z),
           "field points must lie in the fluid, outside the section");
    }
    if (R != 0.0 && !(x.z > zg)) {
      throw_input_error(fmt::format("bem2d.field_points[{}]", m), fmt::format("({:g}, {:g})", x.y, x.z),
           fmt::format("field points must lie above the ground plane z = {:g} m", zg));
    }
    cdouble p = 0.0;
    for (std::size_t j = 0; j < mesh_.elements.size(); ++j) {
      const Element& e = mesh_.elements[j];
      const Integrals in = integrals_at_point(x, e, k_, R, zg);
      const cdouble q = kI * omega * rho * s.normal_velocity[j];
      p += s.pressure[j] * in.M - q * in.L;
    }
    out.push_back(p);
  }
  return out;
}

double cylinder_sigma_exact(int n, double ka) {
  auto H = [](int m, double x) {
    if (m < 0) {
      const double sign = (m % 2 == 0) ? 1.0 : -1.0;
      return sign * cdouble(std::cyl_bessel_j(-m, x), std::cyl_neumann(-m, x));
    }
    return cdouble(std::cyl_bessel_j(m, x), std::cyl_neumann(m, x));
  };
  // H_n' = H_{n-1} - (n/x) H_n  (H_{-1} = -H_1).
  const cdouble dh = H(n - 1, ka) - (static_cast<double>(n) / ka) * H(n, ka);
  return 2.0 / (kPi * ka * std::norm(dh));
}

}  // namespace railnoise::acoustics::bem2d
