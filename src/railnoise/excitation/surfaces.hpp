// SPDX-License-Identifier: GPL-3.0-or-later
// Running-surface geometry of rail and wheel, the input of the rolling-circle pre-processing.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace railnoise::excitation {

// Rail running surface: height r(x) (m, up positive) and gaps where there is no rail.
class RailSurface {
 public:
  void add_gap(double x_begin, double x_end);
  void add_step(double x, double height);          // +height for x > x
  void add_cosine_dip(double x_centre, double depth, double length);
  void add_profile(std::vector<double> x, std::vector<double> z);  // linear, zero outside; x increasing

  bool has_rail(double x) const;  // false inside a gap
  double height(double x) const;  // 0 where nothing is defined
  // Whether anything departs from a flat continuous rail in [a, b].
  bool featureless(double a, double b) const;
  // Points where the surface has corners or samples in [a, b] (gap edges, step, profile samples):
  // corner_points (gap edges, then the steps), then each profile's samples in [a, b].
  void feature_points(double a, double b, std::vector<double>& out) const;
  void corner_points(double a, double b, std::vector<double>& out) const;
  double max_height_range() const;  // bound on max - min height (for the search window)
  double max_gap() const;
  // The profiles' sample positions (for tables of the heights there, see rail_height_table.hpp).
  std::size_t profile_count() const { return profiles_.size(); }
  const std::vector<double>& profile_x(std::size_t p) const { return profiles_[p].x; }

  // height(x) at non-decreasing x without a search per call: one moving index per profile.
  // Gives exactly height(x) (the same interval, the same arithmetic).
  class Sweep {
   public:
    explicit Sweep(const RailSurface& rail) : rail_(rail), next_(rail.profiles_.size(), 0) {}
    double height(double x);

   private:
    const RailSurface& rail_;
    std::vector<std::size_t> next_;  // per profile: the first sample beyond the last x
  };

 private:
  struct Step { double x, h; };
  struct Dip { double x, depth, length; };
  struct Sampled { std::vector<double> x, z; };
  // The height with profile p's contribution at x given by profile_value(p, x).
  template <class ProfileValue>
  double height_with(double x, ProfileValue&& profile_value) const;
  std::vector<std::pair<double, double>> gaps_;
  std::vector<Step> steps_;
  std::vector<Dip> dips_;
  std::vector<Sampled> profiles_;
};

// Wheel running surface: radius reduction d(s) >= 0 for flats (m) along the arc length s
// (0 <= s < 2 pi R); negative for material added (roughness can be either sign).
class WheelSurface {
 public:
  explicit WheelSurface(double radius_m) : R_(radius_m) {}
  double radius() const { return R_; }
  double circumference() const;

  // New (sharp-edged) flat of chord length L centred at s_c: rho = R cos(alpha)/cos(psi),
  // alpha = asin(L / 2R). Depth R (1 - cos alpha).
  void add_new_flat(double s_centre, double length);
  // Rounded flat of length L: d = (D/2)(1 + cos(2 pi (s - s_c)/L)) for |s - s_c| <= L/2,
  // D = L^2 / (16 R) (Wu & Thompson convention, physics-and-standards.md §5.2).
  void add_rounded_flat(double s_centre, double length, double depth);
  // Measured roughness (s, z), z = radius increase; periodic over the circumference.
  void add_roughness(std::vector<double> s, std::vector<double> z);

  double radius_reduction(double s) const;  // d(s), s taken modulo the circumference
  bool round_near(double s_lo, double s_hi) const;  // no defect within [s_lo, s_hi] (mod C)
  void feature_points(double s_lo, double s_hi, std::vector<double>& out) const;  // unwrapped s
  double max_reduction() const;

 private:
  struct Flat { double s, length, depth; bool sharp; };
  double R_;
  std::vector<Flat> flats_;
  std::vector<double> rough_s_, rough_z_;
};

// Depth of a new flat of length L, and the inverse relations.
double new_flat_depth(double radius, double length);
double new_flat_length(double radius, double depth);
double rounded_flat_depth(double radius, double length);   // L^2 / (16 R)
double rounded_flat_length(double radius, double depth);   // 4 sqrt(R d)

}  // namespace railnoise::excitation
