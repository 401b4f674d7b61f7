// SPDX-License-Identifier: GPL-3.0-or-later
// Vertical-lateral coupling at the wheel/rail contact for the frequency-domain model (issue 10;
// Thompson 1993, "Wheel-rail noise generation, part III: rail vibration", JSV 161; the TWINS
// approach): 2 x 2 receptance matrices in (vertical, lateral) at the contact for the rail, the
// wheel and the contact spring, and F = (A_W + A_R + A_C)^{-1} (r, 0)^T. Derivation:
// docs/frequency.md, "Vertical and lateral coupling".
#pragma once

#include <array>
#include <complex>
#include <optional>

#include "railnoise/frequency/receptance.hpp"
#include "railnoise/track/analytic_lateral.hpp"

namespace railnoise::frequency {

// Mat2c (receptance.hpp): [row][column], index 0 vertical, 1 lateral.

// The lateral-torsional rail and how the contact sits on it.
struct LateralCoupling {
  track::analytic::LateralBeamProperties rail;
  track::analytic::LateralSupportProperties support;
  double sleeper_spacing_m = 0.6;
  bool discrete = true;            // discrete supports (else a continuous foundation)
  int supports_each_side = 40;
  double contact_offset_m = 0.01;  // e: lateral position of the contact from the rail centreline
  double contact_height_m = 0.13;  // h_c: contact (head top) above the shear centre
  std::optional<double> contact_stiffness_N_per_m;  // lateral contact spring; nullopt: free
};

// Generalised (v, phi) receptance of the rail for a load at x_force_m (m from a support), response
// at x_response_m.
track::analytic::Mat2 lateral_rail_receptance(const LateralCoupling& c, double omega, double x_force_m,
                                              double x_response_m);
// Discrete supports: the receptances at x_r[l] for a load at x_F[l], every load (one factorisation).
std::vector<std::vector<track::analytic::Mat2>> lateral_rail_responses(const LateralCoupling& c, double omega,
                                                                       const std::vector<double>& x_force_m,
                                                                       const std::vector<std::vector<double>>& x_r);
// The point receptances at several load positions (discrete: one factorisation for all).
std::vector<track::analytic::Mat2> lateral_rail_point_receptances(const LateralCoupling& c, double omega,
                                                                  const std::vector<double>& x_force_m);
// The continuous-foundation waves (c.discrete false).
track::analytic::LateralWaves lateral_rail_waves(const LateralCoupling& c, double omega);
// Lateral head displacement per lateral head force at the transfer points (EN 15461 lateral TDR).
std::vector<cplx> lateral_head_transfer(const LateralCoupling& c, double omega, double x_force_m,
                                        const std::vector<double>& x_response_m);

// The rail's 2 x 2 contact receptance from the vertical point receptance and the generalised
// lateral-torsional one G (both at the contact): with L = [[0, e], [1, h_c]] (vertical e phi,
// lateral v + h_c phi), A_R = diag(alpha_v, 0) + L G L^T.
Mat2c rail_contact_matrix(cplx alpha_vertical, const track::analytic::Mat2& G, double e, double h);

// The contact response to a unit vertical roughness: F = (A_W + A_R + A_C)^{-1} (1, 0)^T, wheel
// A_W = diag(alpha_W, -1/(M w^2)) (a rigid wheel laterally), contact A_C = diag(1/k_H, 1/k_y); a free
// lateral contact carries no lateral force (F_y = 0).
struct CoupledContactResponse {
  std::array<cplx, 2> force;           // (F_z, F_y) per unit roughness
  std::array<cplx, 2> rail_velocity;   // i w A_R F: vertical at the contact (incl. e phi), lateral at the head
  cplx rail_vertical_beam_velocity;    // i w alpha_v F_z: the vertical bending that radiates as before
  cplx wheel_axial_velocity;           // i w A_W,yy F_y
  cplx wheel_vertical_velocity;        // i w alpha_W F_z
};
CoupledContactResponse coupled_contact_response(cplx alpha_wheel, double wheel_mass_kg, cplx alpha_vertical,
                                                const track::analytic::Mat2& G, cplx alpha_contact,
                                                const LateralCoupling& c, double omega);
// The same from the rail's contact matrix A_R itself (a sampled rail) and the radiating vertical
// displacement per contact force (rail_vertical_beam_velocity = i w radiating . F).
CoupledContactResponse coupled_contact_response(cplx alpha_wheel, double wheel_mass_kg, const Mat2c& A_R,
                                                const std::array<cplx, 2>& radiating, cplx alpha_contact,
                                                std::optional<double> lateral_contact_stiffness_N_per_m, double omega);

}  // namespace railnoise::frequency
