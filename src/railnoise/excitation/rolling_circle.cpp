// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/excitation/rolling_circle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace railnoise::excitation {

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

ContactGeometry RollingCircle::at(double X) const {
  const double R = wheel_.radius();
  const double s_bottom = X - x0_;
  const double W = window_;
  const bool rail_flat = rail_.featureless(X - W, X + W);
  const bool wheel_round = wheel_.round_near(s_bottom - 1.01 * W, s_bottom + 1.01 * W);
  if (rail_flat && wheel_round) return {-rail_.height(X), X};

  double best = -std::numeric_limits<double>::infinity();
  double best_x = X;
  auto consider = [&](double h, double x) {
    if (h > best) {
      best = h;
      best_x = x;
    }
  };
  std::vector<double> pts;

  if (!wheel_round) {
    // Wheel material points s, at angle psi = (s - s_bottom)/R ahead of the bottom.
    const double lo = s_bottom - 1.01 * W, hi = s_bottom + 1.01 * W;
    for (double k = std::ceil(lo / ds_); k * ds_ <= hi; k += 1) pts.push_back(k * ds_);
    wheel_.feature_points(lo, hi, pts);
    for (double s : pts) {
      const double psi = (s - s_bottom) / R;
      const double rho = R - wheel_.radius_reduction(s);
      const double x = X + rho * std::sin(psi);
      if (!rail_.has_rail(x)) continue;
      consider(rail_.height(x) + rho * std::cos(psi), x);
    }
  }
  if (!rail_flat) {
    // Rail points x under the wheel surface.
    pts.clear();
    const double lo = X - W, hi = X + W;
    for (double k = std::ceil(lo / ds_); k * ds_ <= hi; k += 1) pts.push_back(k * ds_);
    rail_.feature_points(lo, hi, pts);
    for (double x : pts) {
      if (!rail_.has_rail(x)) continue;
      const double dx = x - X;
      if (std::abs(dx) >= R) continue;
      const double rho = wheel_round ? R : R - wheel_.radius_reduction(s_bottom + R * std::asin(dx / R));
      if (std::abs(dx) >= rho) continue;
      consider(rail_.height(x) + std::sqrt(rho * rho - dx * dx), x);
    }
  }
  return {R - best, best_x};
}

Trajectory sample_trajectory(const RollingCircle& rc, double X0, double dX, std::size_t count,
                             const std::function<void(double)>& progress) {
  Trajectory t;
  t.drop_m.resize(count);
  t.contact_x_m.resize(count);
  const std::size_t report_every = std::max<std::size_t>(1, count / 100);
  for (std::size_t n = 0; n < count; ++n) {
    if (progress && n % report_every == 0) progress(static_cast<double>(n) / static_cast<double>(count));
    const auto g = rc.at(X0 + dX * static_cast<double>(n));
    t.drop_m[n] = g.drop_m;
    t.contact_x_m[n] = g.contact_x_m;
  }
  if (progress) progress(1.0);
  return t;
}

}  // namespace railnoise::excitation
