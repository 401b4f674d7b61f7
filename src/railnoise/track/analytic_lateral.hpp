// SPDX-License-Identifier: GPL-3.0-or-later
// Analytic lateral-torsional rail models (issue 10): a Timoshenko beam in lateral bending coupled
// with Vlasov torsion (St Venant stiffness G J and warping stiffness E I_w) through the offset of
// the centroid from the shear centre and through the lateral support at the rail foot, which sits
// below the shear centre. The equations and their sources are in docs/models.md, "Lateral and
// torsional rail" (Wu & Thompson, JSV 1999/2000; Thompson, Railway Noise and Vibration, 2nd ed.
// 2024, ch. 3; Vlasov 1961).
//
// Generalised coordinates: v = lateral displacement of the shear centre, phi = roll about it (a
// positive phi moves the head, at height h_c above the shear centre, by + h_c phi and the foot, at
// h_f below it, by - h_f phi). Generalised loads: Q (lateral force through the shear centre) and
// T (torque about it). Time dependence e^{i omega t}, as track/analytic.hpp.
#pragma once

#include <array>
#include <complex>
#include <vector>

namespace railnoise::track::analytic {

using cplx = std::complex<double>;

struct LateralBeamProperties {
  double youngs_modulus_Pa = 210e9;
  double shear_modulus_Pa = 80.77e9;
  double density_kg_per_m3 = 7800;
  double area_m2 = 7.670e-3;
  double lateral_second_moment_m4 = 5.123e-6;  // I_z (bending about the vertical axis)
  double lateral_shear_coefficient = 0.19;
  double torsion_constant_m4 = 2.092e-6;       // J
  double warping_constant_m6 = 4.23e-8;        // I_w
  double polar_moment_m4 = 4.90e-5;            // I_p about the shear centre
  double centroid_offset_m = 0.042;            // d: centroid above the shear centre
  double foot_offset_m = 0.039;                // h_f: pad (foot underside) below the shear centre
  double loss_factor = 0.0;                    // E* = E(1 + i eta), G* = G(1 + i eta)
  double mass_per_length() const { return density_kg_per_m3 * area_m2; }
};

// One discrete support: lateral pad (spring + dashpot + loss) at the foot -> sleeper mass on a
// lateral ballast spring (or a rigid sleeper); roll pad (spring + dashpot + loss) on a sleeper
// rigid in roll.
struct LateralSupportProperties {
  double lateral_pad_stiffness_N_per_m = 50e6;
  double lateral_pad_damping_N_s_per_m = 0.0;
  double rotational_pad_stiffness_N_m_per_rad = 2.4e6;
  double rotational_pad_damping_N_m_s_per_rad = 0.0;
  double pad_loss_factor = 0.0;
  bool rigid_sleeper = false;
  double sleeper_mass_kg = 150.0;
  double ballast_stiffness_N_per_m = 45e6;
  double ballast_damping_N_s_per_m = 0.0;
  double ballast_loss_factor = 0.0;
};

// Dynamic stiffness of one support: {K_y (at the foot, N/m), K_phi (N m/rad)}.
// K_y = k_p* (k_b* - M w^2)/(k_p* + k_b* - M w^2) (rigid sleeper: k_p*), K_phi = k_phi*.
std::array<cplx, 2> lateral_support_dynamic_stiffness(const LateralSupportProperties& s, double omega);

// A 2 x 2 matrix in (v, phi): response to (Q, T).
struct Mat2 {
  cplx vv{}, vp{}, pv{}, pp{};
};

// Free waves of the lateral-torsional rail on a continuous foundation (s_y per metre at the foot,
// s_phi per metre in roll; both 0: the free rail): G(x) = sum_j A_j e^{-i kappa_j |x|}, Im kappa_j <= 0.
struct LateralWaves {
  std::vector<cplx> wavenumbers;
  std::vector<Mat2> amplitudes;
  Mat2 receptance(double x_m) const;
};
LateralWaves lateral_torsional_waves(const LateralBeamProperties& b, cplx lateral_foundation_per_m,
                                     cplx roll_foundation_per_m, double omega);
// Smeared foundation of discrete supports at spacing L: {K_y / L, K_phi / L}.
std::array<cplx, 2> lateral_continuous_foundation(const LateralSupportProperties& s, double spacing_m,
                                                  double omega);

// The rail on discrete supports at support_x_m[n] (one description or one per support), by the
// free-rail Green's function (Heckl 1995, as timoshenko_discrete_receptance, with a 2 x 2 support
// stiffness S^T diag(K_y, K_phi) S, S = [[1, -h_f], [0, 1]], at each support): the receptance
// matrix at each response point for a load at x_force_m.
std::vector<Mat2> lateral_torsional_discrete_receptance(
    const LateralBeamProperties& b, const std::vector<double>& support_x_m,
    const std::vector<LateralSupportProperties>& supports, double omega, double x_force_m,
    const std::vector<double>& x_response_m);
// The receptance matrices at the points x_r[l] for a load at x_F[l], every load (one factorisation).
std::vector<std::vector<Mat2>> lateral_torsional_discrete_responses(
    const LateralBeamProperties& b, const std::vector<double>& support_x_m,
    const std::vector<LateralSupportProperties>& supports, double omega, const std::vector<double>& x_force_m,
    const std::vector<std::vector<double>>& x_response_m);
// The point receptance matrices at several load positions x_F (one factorisation for all).
std::vector<Mat2> lateral_torsional_discrete_point_receptances(
    const LateralBeamProperties& b, const std::vector<double>& support_x_m,
    const std::vector<LateralSupportProperties>& supports, double omega, const std::vector<double>& x_force_m);

}  // namespace railnoise::track::analytic
