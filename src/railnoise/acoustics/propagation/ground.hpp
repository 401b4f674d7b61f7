// SPDX-License-Identifier: GPL-3.0-or-later
// Ground reflection by an image source (time dependence e^{−iωt}).
//
// The ground is the plane z = height (track coordinates; default −0.2 m, about the sleeper/ballast
// top below the rail head). For a source S and receiver P, the image S′ is S mirrored in the plane;
// r₁ = |SP|, r₂ = |S′P|, cos θ = (z_S + z_P − 2 z_g)/r₂ (θ from the normal). The coherent field is
//   p = A [ D₁ e^{ikr₁}/r₁ + Q D₂ e^{ikr₂}/r₂ ],
// so the pressure relative to the free direct field is 1 + Q (r₁/r₂) e^{ik(r₂−r₁)} for a monopole.
// Reflection coefficient Q (plane-wave, locally reacting surface):
//   rigid: Q = 1;  admittance β (normalised, β = ρc/Z_s): Q = R_p = (cos θ − β)/(cos θ + β).
// Delany–Bazley (1970) impedance of a semi-infinite porous layer of flow resistivity σ (Pa·s/m²):
//   Z_c/ρc = 1 + 9.08 (f/σ′)^{−0.75} + i 11.9 (f/σ′)^{−0.73},  σ′ = σ/1000 (kPa·s/m²),
// the sign of the imaginary part for e^{−iωt} (Im Z > 0: porous, mass-like + resistive; the usual
// "− j 11.9" is the e^{+jωt} form). Equivalent to 1 + 0.0571 X^{−0.754} + i 0.087 X^{−0.732}
// with X = ρ₀ f/σ (ρ₀ = 1.2); the fit covers 0.01 ≤ X ≤ 1. Used as a locally reacting surface,
// β = ρc/Z_c. The plane-wave coefficient ignores the spherical-wave (ground-wave) correction, which
// matters near grazing incidence over soft ground, is not modelled.
#pragma once

#include <complex>

#include "railnoise/acoustics/propagation/geometry.hpp"

namespace railnoise::acoustics {

enum class GroundModel { rigid, admittance, delany_bazley };

struct Ground {
  GroundModel model = GroundModel::rigid;
  double height = -0.2;                  // m, z of the reflecting plane
  std::complex<double> admittance{0.0};  // β for GroundModel::admittance
  double flow_resistivity = 0.0;         // Pa·s/m² for GroundModel::delany_bazley

  static Ground rigid(double height = -0.2);
  static Ground with_admittance(std::complex<double> beta, double height = -0.2);
  static Ground porous(double flow_resistivity, double height = -0.2);
};
void require_valid(const Ground& g);

std::complex<double> delany_bazley_impedance(double frequency, double flow_resistivity);
// β at frequency f (0 for rigid).
std::complex<double> surface_admittance(const Ground& g, double frequency);
std::complex<double> plane_wave_reflection_coefficient(std::complex<double> beta, double cos_theta);
std::complex<double> reflection_coefficient(const Ground& g, double frequency, double cos_theta);

struct ImageGeometry {
  double direct = 0.0;         // r₁, m
  double reflected = 0.0;      // r₂, m
  double cos_incidence = 0.0;  // cos θ
  Point3 image;                // S′
};
Point3 mirror(const Point3& p, double ground_height);
// Source and receiver must not lie below the plane (on it is allowed: the sleeper source at
// z = −0.2 m sits on the default plane, where the image doubles the pressure).
ImageGeometry image_geometry(const Point3& source, const Point3& receiver, double ground_height);

// 1 + Q (r₁/r₂) e^{ik(r₂ − r₁)}: complex pressure of direct + image relative to the direct path.
std::complex<double> two_path_factor(double k, const ImageGeometry& geo, std::complex<double> q);

}  // namespace railnoise::acoustics
