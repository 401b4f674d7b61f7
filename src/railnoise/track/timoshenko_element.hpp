// SPDX-License-Identifier: GPL-3.0-or-later
// Two-node Timoshenko beam element with interdependent interpolation (exact static shape
// functions: cubic w, quadratic theta). Free of shear locking; exact for nodal loads in statics.
// Degrees of freedom (w1, theta1, w2, theta2), theta = rotation of the cross-section (= w' for
// Euler-Bernoulli), w in the load direction.
#pragma once

#include <Eigen/Dense>

namespace railnoise::track {

struct BeamElementProperties {
  double EI = 0;    // bending stiffness
  double kGA = 0;   // shear stiffness kappa G A
  double rhoA = 0;  // mass per length
  double rhoI = 0;  // rotary inertia per length
};

class TimoshenkoElement {
 public:
  TimoshenkoElement(const BeamElementProperties& p, double length);

  double length() const { return L_; }
  // K: closed form, e.g. Przemieniecki (1968); phi = 12 EI / (kGA L^2).
  Eigen::Matrix4d stiffness() const;
  // Consistent mass from the exact shape functions (translational + rotary inertia),
  // integrated exactly by 4-point Gauss quadrature.
  Eigen::Matrix4d consistent_mass() const;
  // HRZ lumped mass: the diagonal of the consistent mass scaled to the element mass.
  Eigen::Matrix4d lumped_mass() const;

  // Shape functions of deflection and rotation at local position a in [0, L].
  Eigen::Vector4d deflection_shape(double a) const;
  Eigen::Vector4d rotation_shape(double a) const;
  // Consistent nodal loads of a unit uniformly distributed load.
  Eigen::Vector4d uniform_load() const;

  // Deflection under a unit point load at a when both nodes are clamped: the part of the
  // displacement under a load inside an element that the nodal interpolation does not carry.
  // Exact (computed from the two sub-elements [0, a] and [a, L]); zero at the nodes.
  double clamped_point_compliance(double a) const;

 private:
  BeamElementProperties p_;
  double L_;
  Eigen::Matrix4d coeff_;  // maps nodal values to polynomial coefficients of w
};

Eigen::Matrix4d timoshenko_stiffness(const BeamElementProperties& p, double L);

}  // namespace railnoise::track
