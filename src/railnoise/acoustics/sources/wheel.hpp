// SPDX-License-Identifier: GPL-3.0-or-later
// Wheel radiation efficiency per mode family: radial motion radiates as a monopole, axial motion as
// a dipole with its axis lateral (TWINS-type source model, physics-and-standards.md §9).
//
// Thompson & Jones (2002, JSV 253(2)) give simple formulae for the wheel's radiation ratio per mode
// family; those formulae were NOT retrieved (only the abstract), so they are not used. Instead the
// families use exact sphere results (bem.md §3.1, §3.2) with an equivalent radius chosen so that the
// low-frequency limit is exact for the wheel's radiating surface, and σ → 1 at high frequency:
//
//  * radial (monopole): pulsating sphere σ = (ka)²/(1 + (ka)²), a = √(A_R/(4π)), A_R = 2π R b the
//    tread area (R wheel radius, b tread width). A compact surface A_R moving in phase with normal
//    velocity v has volume velocity Q = A_R v and radiates W = ρ c k² |Q|²/(8π), i.e.
//    σ → k² A_R/(4π) — exactly the equal-area sphere's (ka)² limit. The mid-frequency shape is the
//    sphere's, not the wheel's (the tread is a short cylinder band, not a sphere).
//  * axial (dipole): oscillating rigid sphere σ = (ka)⁴/(4 + (ka)⁴) with a = R (32/(27π²))^{1/4}
//    ≈ 0.589 R, σ referred to both faces of a rigid disk of radius R (A_A = 2π R²). At low frequency
//    a rigid unbaffled disk oscillating broadside has the added mass m = (8/3) ρ R³ (Lamb,
//    Hydrodynamics §108, recalled), hence the dipole moment M = (m/ρ) U and W = ρ c k⁴ |M|²/(24π),
//    σ → 8 (kR)⁴/(27 π²) ≈ 0.0300 (kR)⁴; the equivalent radius reproduces this limit. The point-
//    dipole W formula was checked here against the oscillating sphere (M = 2π a³ U gives bem.md
//    §3.2's (ka)⁴/4 limit). The hub/axle and the tyre's axial offset are neglected.
//  * general axisymmetric sphere mode n: σ_n = 1/((ka)² |h_n′(ka)|²) (bem.md §3.2), available for
//    modes with n nodal circles of a spherical equivalent (n = 0, 1 reproduce the closed forms).
#pragma once

#include <vector>

#include "railnoise/acoustics/sources/air.hpp"
#include "railnoise/acoustics/sources/directivity.hpp"
#include "railnoise/signal/bands.hpp"

namespace railnoise::acoustics {

double pulsating_sphere_efficiency(double ka);    // (ka)²/(1 + (ka)²)
double oscillating_sphere_efficiency(double ka);  // (ka)⁴/(4 + (ka)⁴)
double sphere_mode_efficiency(int n, double ka);  // 1/((ka)²|h_n′(ka)|²), n ≥ 0, ka > 0

enum class WheelModeFamily { radial, axial };
const char* to_string(WheelModeFamily family);
SourceKind source_kind(WheelModeFamily family);  // radial → monopole, axial → dipole

struct WheelGeometry {
  double radius = 0.46;        // m, rolling radius (seed 000: 0.46 m)
  double tread_width = 0.135;  // m, radiating width of the tread/rim (typical UIC wheel, assumption)

  double radial_area() const;  // A_R = 2π R b
  double axial_area() const;   // A_A = 2π R² (both faces of the equivalent disk)
};
void require_valid(const WheelGeometry& wheel);

double wheel_equivalent_radius(const WheelGeometry& wheel, WheelModeFamily family);
double wheel_radiating_area(const WheelGeometry& wheel, WheelModeFamily family);
double wheel_radiation_efficiency(const WheelGeometry& wheel, WheelModeFamily family, double frequency,
                                  const Air& air = {});
// Band average over [f₁, f₂] (flat velocity spectrum in the band).
double wheel_band_efficiency(const WheelGeometry& wheel, WheelModeFamily family,
                             const signal::Band& band, const Air& air = {});
std::vector<double> wheel_band_efficiencies(const WheelGeometry& wheel, WheelModeFamily family,
                                            const signal::BandSet& bands, const Air& air = {});

}  // namespace railnoise::acoustics
