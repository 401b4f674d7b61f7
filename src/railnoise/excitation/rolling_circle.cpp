// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/excitation/rolling_circle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "railnoise/core/error.hpp"

namespace railnoise::excitation {

namespace {

constexpr double kNoRail = -std::numeric_limits<double>::infinity();
// Blocks are skipped only when their bound, raised by this fraction of the heights involved, is
// still below the best: far above rounding (the compiler may fuse multiply-adds differently in
// the bound and in the candidates), far below any height difference the search resolves.
constexpr double kBoundMargin = 1e-12;

// The highest value h + sqrt(R^2 - dx^2) a block of rail points can give: hmax the block's highest
// rail, d_first and d_last the offsets x - X of its first and last point.
double block_bound(double hmax, double d_first, double d_last, double R) {
  if (hmax == kNoRail) return kNoRail;
  const double d = d_first > 0 ? d_first : (d_last < 0 ? d_last : 0.0);
  if (std::abs(d) >= R) return kNoRail;
  return hmax + std::sqrt(R * R - d * d) + kBoundMargin * (std::abs(hmax) + R);
}

}  // namespace

// The best candidate so far: a later one replaces it only when strictly higher, so that of equal
// heights the first in the search's order is the contact.
struct RollingCircle::Best {
  double h = kNoRail;
  double x = 0;
  void consider(double hv, double xv) {
    if (hv > h) {
      h = hv;
      x = xv;
    }
  }
};

RollingCircle::RollingCircle(const RailSurface& rail, const WheelSurface& wheel, double angle_zero_x,
                             double resolution_m)
    : rail_(rail), wheel_(wheel), x0_(angle_zero_x), ds_(resolution_m) {
  // The circle can touch the surfaces only where its rise above the lowest point is below the
  // total height range of both surfaces: |x - X| <= sqrt(2 R range), plus half the widest gap.
  const double R = wheel.radius();
  const double range = rail.max_height_range() + wheel.max_reduction();
  // Bounded for any input: wheel points beyond a quarter turn (|s - s_bottom| > pi R / 2) and rail
  // points farther than R from the centre can never be the contact, so the window never needs to
  // exceed 1.6 R (the search then costs at most 2 x 1.6 R / resolution candidates per position).
  window_ = std::min(std::sqrt(2.0 * R * range) + 0.5 * rail.max_gap(), 1.6 * R) + 4.0 * ds_;
}

ContactGeometry RollingCircle::at(double X) const { return search(X, nullptr); }

ContactGeometry RollingCircle::at(double X, const RailHeightTable& table) const {
  const bool usable = &table.rail() == &rail_ && table.resolution() == ds_ && table.covers(X - window_, X + window_);
  return search(X, usable ? &table : nullptr);
}

ContactGeometry RollingCircle::search(double X, const RailHeightTable* table) const {
  const double R = wheel_.radius();
  const double s_bottom = X - x0_;
  const double W = window_;
  const bool rail_flat = rail_.featureless(X - W, X + W);
  const bool wheel_round = wheel_.round_near(s_bottom - 1.01 * W, s_bottom + 1.01 * W);
  if (rail_flat && wheel_round) return {-rail_.height(X), X};
  Best best{kNoRail, X};
  if (!wheel_round) wheel_points(X, best);
  if (!rail_flat) {
    if (table)
      tabulated_rail_points(X, wheel_round, *table, best);
    else
      rail_points(X, wheel_round, best);
  }
  return {R - best.h, best.x};
}

// Wheel material points s, at angle psi = (s - s_bottom)/R ahead of the bottom, over the rail.
void RollingCircle::wheel_points(double X, Best& best) const {
  const double R = wheel_.radius();
  const double s_bottom = X - x0_;
  const double lo = s_bottom - 1.01 * window_, hi = s_bottom + 1.01 * window_;
  std::vector<double> pts;
  for (double k = std::ceil(lo / ds_); k * ds_ <= hi; k += 1) pts.push_back(k * ds_);
  wheel_.feature_points(lo, hi, pts);
  for (double s : pts) {
    const double psi = (s - s_bottom) / R;
    const double rho = R - wheel_.radius_reduction(s);
    const double x = X + rho * std::sin(psi);
    if (!rail_.has_rail(x)) continue;
    best.consider(rail_.height(x) + rho * std::cos(psi), x);
  }
}

// Rail point x (of rail height `height`) under the wheel surface.
void RollingCircle::rail_candidate(double x, double height, double X, bool wheel_round, Best& best) const {
  const double R = wheel_.radius();
  const double dx = x - X;
  if (std::abs(dx) >= R) return;
  const double rho = wheel_round ? R : R - wheel_.radius_reduction(X - x0_ + R * std::asin(dx / R));
  if (std::abs(dx) >= rho) return;
  best.consider(height + std::sqrt(rho * rho - dx * dx), x);
}

// Rail points under the wheel, each height interpolated where it is needed: the grid points k ds
// of the window, then the rail's corners and profile samples there.
void RollingCircle::rail_points(double X, bool wheel_round, Best& best) const {
  const double lo = X - window_, hi = X + window_;
  std::vector<double> pts;
  for (double k = std::ceil(lo / ds_); k * ds_ <= hi; k += 1) pts.push_back(k * ds_);
  rail_.feature_points(lo, hi, pts);
  for (double x : pts)
    if (rail_.has_rail(x)) rail_candidate(x, rail_.height(x), X, wheel_round, best);
}

// The same candidates in the same order, the heights read from the table.
void RollingCircle::tabulated_rail_points(double X, bool wheel_round, const RailHeightTable& table, Best& best) const {
  const double lo = X - window_, hi = X + window_;
  const double kf = first_grid_k(lo, ds_), kl = last_grid_k(hi, ds_), k0 = table.first_k();
  if (kl >= kf) {
    const double floor = wheel_round ? round_wheel_floor(X, table, kf, kl) : kNoRail;
    const auto x_of = [&](std::size_t i) { return (k0 + static_cast<double>(i)) * ds_; };
    tabulated_run(table.grid(), static_cast<std::size_t>(kf - k0), static_cast<std::size_t>(kl - k0), x_of, X,
                  wheel_round, floor, best);
  }
  std::vector<double> corners;  // gap edges and steps: few, and only near them
  rail_.corner_points(lo, hi, corners);
  for (double x : corners)
    if (rail_.has_rail(x)) rail_candidate(x, rail_.height(x), X, wheel_round, best);
  for (std::size_t p = 0; p < rail_.profile_count(); ++p) {
    const auto& px = rail_.profile_x(p);
    const auto& run = table.samples(p);
    const auto begin = px.begin() + static_cast<std::ptrdiff_t>(table.first_sample(p));
    const auto end = begin + static_cast<std::ptrdiff_t>(run.height.size());
    const auto a = std::lower_bound(begin, end, lo), b = std::upper_bound(a, end, hi);
    if (a == b) continue;
    const auto x_of = [&](std::size_t i) { return begin[static_cast<std::ptrdiff_t>(i)]; };
    tabulated_run(run, static_cast<std::size_t>(a - begin), static_cast<std::size_t>(b - begin) - 1, x_of, X,
                  wheel_round, kNoRail, best);
  }
}

// Entries first..last of a run (x_of(i): where entry i is). Under a round wheel a block is skipped
// when its bound is below `floor` (a height some candidate reaches) or not above the best so far:
// none of its points can then be the first of the highest, which is what the search returns.
template <class XOf>
void RollingCircle::tabulated_run(const RailHeightTable::Run& run, std::size_t first, std::size_t last, XOf x_of,
                                  double X, bool wheel_round, double floor, Best& best) const {
  constexpr std::size_t B = RailHeightTable::kBlock;
  for (std::size_t b = first / B; b <= last / B; ++b) {
    const std::size_t s = std::max(first, b * B), e = std::min(last, b * B + B - 1);
    if (wheel_round) {
      const double bound = block_bound(run.block_max[b], x_of(s) - X, x_of(e) - X, wheel_.radius());
      if (bound < floor || bound <= best.h) continue;
    }
    for (std::size_t i = s; i <= e; ++i)
      if (run.height[i] != kNoRail) rail_candidate(x_of(i), run.height[i], X, wheel_round, best);
  }
}

// The best of the grid points next to X under a round wheel: a height the contact reaches at least.
double RollingCircle::round_wheel_floor(double X, const RailHeightTable& table, double k_first, double k_last) const {
  constexpr double kNear = 16;
  const double kn = std::clamp(std::round(X / ds_), k_first, k_last);
  const auto& h = table.grid().height;
  Best near{kNoRail, X};
  for (double k = std::max(k_first, kn - kNear); k <= std::min(k_last, kn + kNear); k += 1) {
    const double hk = h[static_cast<std::size_t>(k - table.first_k())];
    if (hk != kNoRail) rail_candidate(k * ds_, hk, X, true, near);
  }
  return near.h;
}

// ---- Trajectories ---------------------------------------------------------------------------

namespace {

double position(double X0, double dX, std::size_t n) { return X0 + dX * static_cast<double>(n); }

// How far a table from a may reach towards `wanted` within max_entries.
double table_end(const RailSurface& rail, double ds, double a, double wanted, std::size_t max_entries) {
  const auto max = static_cast<double>(max_entries);
  double b = std::min(wanted, a + 0.9 * max * ds);  // the grid and its block maxima fit
  for (int tries = 0; tries < 64; ++tries) {
    const auto n = static_cast<double>(RailHeightTable::entries(rail, ds, a, b));
    if (n <= max) return b;
    b = a + (b - a) * 0.9 * max / n;  // dense profile samples: shorter
  }
  return a;
}

// Samples the wheels' positions table by table: each table starts at the window of the position
// first in x still to do, reaches as far as its size allows, and serves every wheel's positions
// whose window it covers.
class Sampler {
 public:
  Sampler(const std::vector<RollingCircle>& wheels, const std::vector<double>& X0, double dX, std::size_t count,
          const std::function<void(double)>& progress, std::size_t max_table_entries)
      : wheels_(wheels), X0_(X0), dX_(dX), count_(count), progress_(progress), max_entries_(max_table_entries),
        next_(wheels.size(), 0), out_(wheels.size()) {
    RAILNOISE_ASSERT(X0.size() == wheels.size(), "one start position per wheel");
    for (auto& t : out_) {
      t.drop_m.resize(count);
      t.contact_x_m.resize(count);
    }
    report_every_ = std::max<std::size_t>(1, wheels.size() * count / 100);
  }

  std::vector<Trajectory> run() {
    const RailSurface* rail = wheels_.empty() ? nullptr : &wheels_[0].rail();
    double reach = -std::numeric_limits<double>::infinity();  // where the last window ends
    for (std::size_t w = 0; w < wheels_.size() && count_ > 0; ++w)
      reach = std::max(reach, position(X0_[w], dX_, count_ - 1) + wheels_[w].window());
    if (progress_) progress_(0.0);
    for (std::size_t first = next_wheel(); first < wheels_.size(); first = next_wheel()) {
      const double ds = wheels_[first].resolution();
      const double a = position(X0_[first], dX_, next_[first]) - wheels_[first].window();
      const double b = table_end(*rail, ds, a, reach, max_entries_);
      const RailHeightTable table(*rail, ds, a, b);
      const std::size_t before = done_;
      for (std::size_t w = 0; w < wheels_.size(); ++w)
        while (next_[w] < count_ && position(X0_[w], dX_, next_[w]) + wheels_[w].window() <= b) evaluate(w, &table);
      if (done_ == before) evaluate(first, nullptr);  // a window wider than any table: without one
    }
    if (progress_) progress_(1.0);
    return std::move(out_);
  }

 private:
  // The wheel whose next position's window starts first (wheels_.size(): all done).
  std::size_t next_wheel() const {
    std::size_t first = wheels_.size();
    double lo = std::numeric_limits<double>::infinity();
    for (std::size_t w = 0; w < wheels_.size(); ++w) {
      if (next_[w] >= count_) continue;
      const double a = position(X0_[w], dX_, next_[w]) - wheels_[w].window();
      if (a < lo) {
        lo = a;
        first = w;
      }
    }
    return first;
  }

  void evaluate(std::size_t w, const RailHeightTable* table) {
    if (progress_ && done_ > 0 && done_ % report_every_ == 0)
      progress_(static_cast<double>(done_) / static_cast<double>(wheels_.size() * count_));
    const std::size_t n = next_[w]++;
    const double X = position(X0_[w], dX_, n);
    const auto g = table ? wheels_[w].at(X, *table) : wheels_[w].at(X);
    out_[w].drop_m[n] = g.drop_m;
    out_[w].contact_x_m[n] = g.contact_x_m;
    ++done_;
  }

  const std::vector<RollingCircle>& wheels_;
  const std::vector<double>& X0_;
  double dX_;
  std::size_t count_;
  const std::function<void(double)>& progress_;
  std::size_t max_entries_;
  std::vector<std::size_t> next_;  // per wheel: the next position to evaluate
  std::vector<Trajectory> out_;
  std::size_t done_ = 0, report_every_ = 1;
};

}  // namespace

std::vector<Trajectory> sample_trajectories(const std::vector<RollingCircle>& wheels, const std::vector<double>& X0,
                                            double dX, std::size_t count, const std::function<void(double)>& progress,
                                            std::size_t max_table_entries) {
  return Sampler(wheels, X0, dX, count, progress, max_table_entries).run();
}

Trajectory sample_trajectory(const RollingCircle& rc, double X0, double dX, std::size_t count,
                             const std::function<void(double)>& progress) {
  return std::move(sample_trajectories({rc}, {X0}, dX, count, progress).front());
}

}  // namespace railnoise::excitation
