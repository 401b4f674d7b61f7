// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/excitation/surfaces.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace railnoise::excitation {

namespace {
// Linear between the samples of the interval [x[i-1], x[i]) that holds xv (i: the first sample
// beyond xv), 0 outside the samples.
double interpolate_in(const std::vector<double>& x, const std::vector<double>& z, double xv, std::size_t i) {
  if (xv <= x.front() || xv >= x.back()) return 0.0;
  const double t = (xv - x[i - 1]) / (x[i] - x[i - 1]);
  return z[i - 1] + t * (z[i] - z[i - 1]);
}
double interpolate(const std::vector<double>& x, const std::vector<double>& z, double xv) {
  if (xv <= x.front() || xv >= x.back()) return 0.0;
  const auto it = std::upper_bound(x.begin(), x.end(), xv);
  return interpolate_in(x, z, xv, static_cast<std::size_t>(it - x.begin()));
}
double positive_mod(double a, double m) {
  double r = std::fmod(a, m);
  return r < 0 ? r + m : r;
}
}  // namespace

// --- rail ----------------------------------------------------------------------------------
void RailSurface::add_gap(double a, double b) { gaps_.emplace_back(a, b); }
void RailSurface::add_step(double x, double h) {
  if (h != 0.0) steps_.push_back({x, h});
}
void RailSurface::add_cosine_dip(double x, double depth, double length) {
  if (depth > 0.0) dips_.push_back({x, depth, length});
}
void RailSurface::add_profile(std::vector<double> x, std::vector<double> z) {
  profiles_.push_back({std::move(x), std::move(z)});
}

bool RailSurface::has_rail(double x) const {
  for (auto [a, b] : gaps_)
    if (x > a && x < b) return false;
  return true;
}

template <class ProfileValue>
double RailSurface::height_with(double x, ProfileValue&& profile_value) const {
  double h = 0.0;
  for (const auto& s : steps_)
    if (x > s.x) h += s.h;
  for (const auto& d : dips_)
    if (std::abs(x - d.x) < 0.5 * d.length)
      h -= 0.5 * d.depth * (1.0 + std::cos(2.0 * std::numbers::pi * (x - d.x) / d.length));
  for (std::size_t p = 0; p < profiles_.size(); ++p) h += profile_value(p, x);
  return h;
}

double RailSurface::height(double x) const {
  return height_with(x, [this](std::size_t p, double xv) { return interpolate(profiles_[p].x, profiles_[p].z, xv); });
}

double RailSurface::Sweep::height(double x) {
  return rail_.height_with(x, [this](std::size_t p, double xv) {
    const Sampled& s = rail_.profiles_[p];
    std::size_t& i = next_[p];  // moves to upper_bound(xv): the x are increasing, and so are the calls
    while (i < s.x.size() && s.x[i] <= xv) ++i;
    return interpolate_in(s.x, s.z, xv, i);
  });
}

bool RailSurface::featureless(double a, double b) const {
  for (auto [ga, gb] : gaps_)
    if (gb >= a && ga <= b) return false;
  for (const auto& s : steps_) {
    if (s.x >= a && s.x <= b) return false;
  }
  for (const auto& d : dips_)
    if (d.x + 0.5 * d.length >= a && d.x - 0.5 * d.length <= b) return false;
  for (const auto& p : profiles_)
    if (p.x.back() >= a && p.x.front() <= b) return false;
  // A step before a, with nothing else, shifts the whole window: still a flat rail.
  return true;
}

void RailSurface::feature_points(double a, double b, std::vector<double>& out) const {
  corner_points(a, b, out);
  for (const auto& p : profiles_) {
    auto lo = std::lower_bound(p.x.begin(), p.x.end(), a);
    for (auto it = lo; it != p.x.end() && *it <= b; ++it) out.push_back(*it);
  }
}

void RailSurface::corner_points(double a, double b, std::vector<double>& out) const {
  for (auto [ga, gb] : gaps_) {
    if (ga >= a && ga <= b) out.push_back(ga);
    if (gb >= a && gb <= b) out.push_back(gb);
  }
  for (const auto& s : steps_)
    if (s.x >= a && s.x <= b) {
      out.push_back(s.x);
      out.push_back(std::nextafter(s.x, 1e300));
    }
}

double RailSurface::max_height_range() const {
  double range = 0.0;
  for (const auto& s : steps_) range += std::abs(s.h);
  for (const auto& d : dips_) range += d.depth;
  for (const auto& p : profiles_) {
    const auto [lo, hi] = std::minmax_element(p.z.begin(), p.z.end());
    range += std::max(0.0, *hi) - std::min(0.0, *lo);
  }
  return range;
}

double RailSurface::max_gap() const {
  double g = 0;
  for (auto [a, b] : gaps_) g = std::max(g, b - a);
  return g;
}

// --- wheel ---------------------------------------------------------------------------------
double WheelSurface::circumference() const { return 2.0 * std::numbers::pi * R_; }

void WheelSurface::add_new_flat(double s_centre, double length) {
  flats_.push_back({positive_mod(s_centre, circumference()), length, new_flat_depth(R_, length), true});
}
void WheelSurface::add_rounded_flat(double s_centre, double length, double depth) {
  flats_.push_back({positive_mod(s_centre, circumference()), length, depth, false});
}
void WheelSurface::add_roughness(std::vector<double> s, std::vector<double> z) {
  rough_s_ = std::move(s);
  rough_z_ = std::move(z);
}

double WheelSurface::radius_reduction(double s) const {
  const double C = circumference();
  double d = 0.0;
  for (const auto& f : flats_) {
    // signed distance along the circumference from the flat centre
    double u = positive_mod(s - f.s + 0.5 * C, C) - 0.5 * C;
    if (f.sharp) {
      const double alpha = std::asin(0.5 * f.length / R_);
      const double psi = u / R_;
      if (std::abs(psi) < alpha) d = std::max(d, R_ - R_ * std::cos(alpha) / std::cos(psi));
    } else if (std::abs(u) < 0.5 * f.length) {
      d = std::max(d, 0.5 * f.depth * (1.0 + std::cos(2.0 * std::numbers::pi * u / f.length)));
    }
  }
  if (!rough_s_.empty()) d -= interpolate(rough_s_, rough_z_, positive_mod(s, C));
  return d;
}

bool WheelSurface::round_near(double s_lo, double s_hi) const {
  if (!rough_s_.empty()) return false;
  const double C = circumference();
  for (const auto& f : flats_) {
    const double half = f.sharp ? R_ * std::asin(0.5 * f.length / R_) : 0.5 * f.length;
    // Any periodic image of [s - half, s + half] overlapping [s_lo, s_hi]?
    const double k = std::floor((s_lo - (f.s + half)) / C);
    for (double kk = k; kk <= k + 2; kk += 1) {
      const double a = f.s - half + kk * C, b = f.s + half + kk * C;
      if (b >= s_lo && a <= s_hi) return false;
    }
  }
  return true;
}

void WheelSurface::feature_points(double s_lo, double s_hi, std::vector<double>& out) const {
  const double C = circumference();
  for (const auto& f : flats_) {
    const double half = f.sharp ? R_ * std::asin(0.5 * f.length / R_) : 0.5 * f.length;
    const double k0 = std::floor((s_lo - f.s - half) / C);
    for (double k = k0; k <= k0 + 2; k += 1)
      for (double p : {f.s - half + k * C, f.s + k * C, f.s + half + k * C})
        if (p >= s_lo && p <= s_hi) out.push_back(p);
  }
}

double WheelSurface::max_reduction() const {
  double d = 0;
  for (const auto& f : flats_) d = std::max(d, f.depth);
  if (!rough_z_.empty()) {
    const auto [lo, hi] = std::minmax_element(rough_z_.begin(), rough_z_.end());
    d += std::max(0.0, *hi) - std::min(0.0, *lo);
  }
  return d;
}

double new_flat_depth(double R, double L) { return R - std::sqrt(R * R - 0.25 * L * L); }
double new_flat_length(double R, double d) { return 2.0 * std::sqrt(2.0 * R * d - d * d); }
double rounded_flat_depth(double R, double L) { return L * L / (16.0 * R); }
double rounded_flat_length(double R, double d) { return 4.0 * std::sqrt(R * d); }

}  // namespace railnoise::excitation
