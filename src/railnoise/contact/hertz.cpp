// SPDX-License-Identifier: GPL-3.0-or-later
// Exact elliptic Hertz contact (K. L. Johnson, Contact Mechanics, CUP 1985, ch. 4, §4.2; eq. 4.39
// for the eccentricity; formulas as listed in /work/shared/reference/physics-and-standards.md §4.1).
// Notation: A <= B are the relative curvatures, the long semi-axis a lies
// along the direction of the smaller curvature A, b <= a, e^2 = 1 - (b/a)^2, and K, E are the
// complete elliptic integrals of the first and second kind of modulus e (parameter m = e^2).
#include "railnoise/contact/hertz.hpp"

#include "railnoise/core/error.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <string>

namespace railnoise::contact {
namespace {

[[noreturn]] void input_error(const std::string& key, double value, const std::string& rule) {
  throw_input_error(key, fmt::format("{}", value), rule);
}

void check_radius(const char* key, double r) {
  // +infinity is a straight profile; anything else must be a positive finite radius.
  if (std::isnan(r) || r <= 0.0)
    input_error(key, r,
                "a contact radius must be > 0 (use infinity for a straight or flat profile; "
                "concave profiles are not supported)");
}

void check_material(const char* which, const ElasticMaterial& m) {
  if (!(m.youngs_modulus_Pa > 0.0) || !std::isfinite(m.youngs_modulus_Pa))
    input_error(std::string(which) + ".youngs_modulus", m.youngs_modulus_Pa,
                "Young's modulus must be a finite value > 0");
  if (!(m.poisson_ratio > -1.0 && m.poisson_ratio < 0.5))
    input_error(std::string(which) + ".poisson_ratio", m.poisson_ratio,
                "Poisson's ratio must lie strictly between -1 and 0.5");
}

// D(m) = (K(m) - E(m)) / m, finite at m = 0 (D(0) = pi/4). For small m the difference K - E
// cancels, so use the series K - E = (pi/2) sum_{n>=1} c_n^2 (2n/(2n-1)) m^n with
// c_n = (2n)!/(4^n n!^2) (Abramowitz & Stegun 17.3.11-12).
double k_minus_e_over_m(double m) {
  if (m >= 0.1) {
    const double e = std::sqrt(m);
    return (std::comp_ellint_1(e) - std::comp_ellint_2(e)) / m;
  }
  double c = 1.0, mp = 1.0, sum = 0.0;
  for (int n = 1; n < 200; ++n) {
    c *= (2.0 * n - 1.0) / (2.0 * n);
    const double term = c * c * (2.0 * n / (2.0 * n - 1.0)) * mp;
    sum += term;
    if (term < 1e-18 * sum) break;
    mp *= m;
  }
  return 0.5 * std::numbers::pi * sum;
}

// Curvature ratio B/A as a function of m = e^2 (Johnson eq. 4.39):
//   B/A = [E/(1-m) - K] / (K - E) = (K - D) / ((1 - m) D),  D = (K - E)/m,
// the second form being free of cancellation as m -> 0 (where B/A -> 1).
double curvature_ratio(double m) {
  const double K = std::comp_ellint_1(std::sqrt(m));
  const double D = k_minus_e_over_m(m);
  return (K - D) / ((1.0 - m) * D);
}

}  // namespace

HertzConstants hertz_constants(const ContactRadii& radii, const ElasticMaterial& wheel,
                               const ElasticMaterial& rail) {
  check_radius("contact.wheel_rolling_radius", radii.wheel_rolling_radius_m);
  check_radius("contact.wheel_transverse_radius", radii.wheel_transverse_radius_m);
  check_radius("contact.rail_crown_radius", radii.rail_crown_radius_m);
  check_radius("contact.rail_longitudinal_radius", radii.rail_longitudinal_radius_m);
  check_material("contact.wheel", wheel);
  check_material("contact.rail", rail);

  HertzConstants h;
  // Relative curvatures for aligned principal axes (Johnson §4.2); 1/inf = 0.
  h.A = 0.5 * (1.0 / radii.wheel_rolling_radius_m + 1.0 / radii.rail_longitudinal_radius_m);
  h.B = 0.5 * (1.0 / radii.wheel_transverse_radius_m + 1.0 / radii.rail_crown_radius_m);
  if (!(h.A > 0.0) || !(h.B > 0.0))
    input_error(h.A > 0.0 ? "contact.rail_crown_radius" : "contact.wheel_rolling_radius",
                h.A > 0.0 ? radii.rail_crown_radius_m : radii.wheel_rolling_radius_m,
                "both bodies are straight in one direction, so the contact is a line, not a "
                "Hertzian point contact");

  // Effective (contact) modulus E* = [(1 - v1^2)/E1 + (1 - v2^2)/E2]^-1 (Johnson ch. 4).
  h.effective_modulus_Pa = 1.0 / ((1.0 - wheel.poisson_ratio * wheel.poisson_ratio) /
                                      wheel.youngs_modulus_Pa +
                                  (1.0 - rail.poisson_ratio * rail.poisson_ratio) /
                                      rail.youngs_modulus_Pa);

  // The long semi-axis lies along the smaller relative curvature.
  h.semi_axis_a_along_rolling = h.B >= h.A;
  const double A_small = std::min(h.A, h.B);
  const double ratio = std::max(h.A, h.B) / A_small;
  if (ratio > 1e8)
    input_error("contact.radii", ratio,
                "the ratio of the principal relative curvatures exceeds 1e8; the contact is "
                "practically a line contact");

  // Solve B/A = f(m) for m = e^2 (Johnson eq. 4.39). f increases monotonically from 1 at m = 0;
  // bisect on k' = b/a = sqrt(1 - m) in (0, 1], which keeps resolution near m -> 1.
  double m = 0.0;
  if (ratio > 1.0) {
    double lo = 0.0, hi = 1.0;  // k' bracket: f(1 - lo^2) > ratio >= f(1 - hi^2)
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi) break;
      if (curvature_ratio(1.0 - mid * mid) > ratio)
        lo = mid;
      else
        hi = mid;
    }
    const double kp = 0.5 * (lo + hi);
    m = 1.0 - kp * kp;
  }
  h.eccentricity_squared = m;
  h.K = std::comp_ellint_1(std::sqrt(m));
  h.E = std::comp_ellint_2(std::sqrt(m));
  h.K_minus_E_over_e2 = k_minus_e_over_m(m);

  // P = C_H delta^{3/2}: with a = gamma P^{1/3}, gamma^3 = 3 D / (2 pi E* A)  (Johnson §4.2:
  // a^3 = 3P(K - E)/(2 pi E* e^2 A)) and delta = 3 P K / (2 pi a E*),
  // delta = 3 K P^{2/3} / (2 pi gamma E*), hence C_H = (2 pi gamma E* / (3 K))^{3/2}.
  const double gamma = std::cbrt(3.0 * h.K_minus_E_over_e2 /
                                 (2.0 * std::numbers::pi * h.effective_modulus_Pa * A_small));
  h.C_H = std::pow(2.0 * std::numbers::pi * gamma * h.effective_modulus_Pa / (3.0 * h.K), 1.5);
  return h;
}

HertzPatch hertz_patch(const HertzConstants& h, double load_N) {
  RAILNOISE_ASSERT(h.C_H > 0.0 && h.effective_modulus_Pa > 0.0 && h.A > 0.0 && h.B > 0.0,
                   "hertz_patch needs constants from hertz_constants()");
  if (!std::isfinite(load_N) || load_N < 0.0)
    input_error("contact.load", load_N, "the normal load must be a finite value >= 0");
  HertzPatch p;
  if (load_N == 0.0) return p;  // no contact

  const double A_small = std::min(h.A, h.B);
  const double Es = h.effective_modulus_Pa;
  // Johnson §4.2: a^3 = 3P D/(2 pi E* A), b = a sqrt(1 - e^2), delta = 3 P K/(2 pi a E*).
  const double a = std::cbrt(3.0 * load_N * h.K_minus_E_over_e2 / (2.0 * std::numbers::pi * Es * A_small));
  const double b = a * std::sqrt(1.0 - h.eccentricity_squared);
  p.semi_axis_rolling_m = h.semi_axis_a_along_rolling ? a : b;
  p.semi_axis_lateral_m = h.semi_axis_a_along_rolling ? b : a;
  p.approach_m = 3.0 * load_N * h.K / (2.0 * std::numbers::pi * a * Es);
  p.max_pressure_Pa = 3.0 * load_N / (2.0 * std::numbers::pi * a * b);
  // dP/d delta for P = C_H delta^{3/2}: 1.5 C_H delta^{1/2} = 1.5 C_H^{2/3} P^{1/3}.
  p.linear_stiffness_N_per_m = 1.5 * std::cbrt(h.C_H * h.C_H * load_N);
  return p;
}

}  // namespace railnoise::contact
