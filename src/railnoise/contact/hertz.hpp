// SPDX-License-Identifier: GPL-3.0-or-later
// Hertzian normal contact between wheel and rail (Johnson, Contact Mechanics, ch. 4).
#pragma once

#include <limits>

namespace railnoise::contact {

struct ElasticMaterial {
  double youngs_modulus_Pa = 210e9;
  double poisson_ratio = 0.3;
};

// Principal radii of the two bodies at the contact (m). Infinity = straight / flat.
struct ContactRadii {
  double wheel_rolling_radius_m = 0.46;                                   // R_w,x
  double wheel_transverse_radius_m = std::numeric_limits<double>::infinity();  // R_w,y (conical tread: inf)
  double rail_crown_radius_m = 0.30;                                      // R_r,y
  double rail_longitudinal_radius_m = std::numeric_limits<double>::infinity();  // R_r,x (straight rail)
};

// Load-independent constants of the exact elliptic Hertz solution.
struct HertzConstants {
  double C_H = 0.0;                 // P = C_H * delta^{3/2}  (N/m^1.5)
  double A = 0.0, B = 0.0;          // relative curvatures (1/m), A along rolling direction x
  double effective_modulus_Pa = 0;  // E* = [(1-v1^2)/E1 + (1-v2^2)/E2]^-1
  double eccentricity_squared = 0;  // e^2 = 1 - (b/a)^2  (a along x when B > A; see .cpp)
  double K = 0.0, E = 0.0;          // complete elliptic integrals of the first/second kind, parameter e^2
  bool semi_axis_a_along_rolling = true;
  double K_minus_E_over_e2 = 0.0;   // (K - E)/e^2, computed without cancellation (pi/4 at e = 0)
};

// Exact constants: solves B/A = [E(e)/(1-e^2) - K(e)] / [K(e) - E(e)] for e (Johnson eq. 4.39).
HertzConstants hertz_constants(const ContactRadii& radii, const ElasticMaterial& wheel,
                               const ElasticMaterial& rail);

// Contact patch and linearised stiffness at normal load P (N).
struct HertzPatch {
  double semi_axis_rolling_m = 0;     // semi-axis along the rolling direction
  double semi_axis_lateral_m = 0;     // semi-axis across
  double approach_m = 0;              // delta
  double max_pressure_Pa = 0;         // p0 = 3P / (2 pi a b)
  double linear_stiffness_N_per_m = 0;  // dP/d delta = 1.5 C_H^{2/3} P^{1/3}
};
HertzPatch hertz_patch(const HertzConstants& h, double load_N);

}  // namespace railnoise::contact
