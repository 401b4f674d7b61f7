// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/track/timoshenko_element.hpp"

#include <array>

#include "railnoise/core/error.hpp"

namespace railnoise::track {

Eigen::Matrix4d timoshenko_stiffness(const BeamElementProperties& p, double L) {
  const double phi = 12.0 * p.EI / (p.kGA * L * L);
  const double c = p.EI / ((1.0 + phi) * L * L * L);
  const double L2 = L * L;
  Eigen::Matrix4d K;
  K << 12, 6 * L, -12, 6 * L,                              //
      6 * L, (4 + phi) * L2, -6 * L, (2 - phi) * L2,       //
      -12, -6 * L, 12, -6 * L,                             //
      6 * L, (2 - phi) * L2, -6 * L, (4 + phi) * L2;
  return c * K;
}

TimoshenkoElement::TimoshenkoElement(const BeamElementProperties& p, double length)
    : p_(p), L_(length) {
  RAILNOISE_ASSERT(length > 0 && p.EI > 0 && p.kGA > 0, "beam element properties");
  // Homogeneous Timoshenko solution (no load inside): w = c0 + c1 x + c2 x^2 + c3 x^3. With
  // M = EI theta' and V = kGA (w' - theta), equilibrium EI theta'' + kGA (w' - theta) = 0 and
  // V' = 0 give theta = w' + 6 c3 EI / kGA (constant shear strain along the element).
  const double g = 6.0 * p.EI / p.kGA;
  Eigen::Matrix4d T;
  T << 1, 0, 0, 0,                         //
      0, 1, 0, g,                          //
      1, L_, L_ * L_, L_ * L_ * L_,        //
      0, 1, 2 * L_, 3 * L_ * L_ + g;
  coeff_ = T.inverse();
}

Eigen::Vector4d TimoshenkoElement::deflection_shape(double a) const {
  const Eigen::RowVector4d mono(1, a, a * a, a * a * a);
  return (mono * coeff_).transpose();
}

Eigen::Vector4d TimoshenkoElement::rotation_shape(double a) const {
  const double g = 6.0 * p_.EI / p_.kGA;
  const Eigen::RowVector4d mono(0, 1, 2 * a, 3 * a * a + g);
  return (mono * coeff_).transpose();
}

Eigen::Matrix4d TimoshenkoElement::stiffness() const { return timoshenko_stiffness(p_, L_); }

// 4-point Gauss-Legendre rule on [0, L]: exact for the degree-6 integrands of the mass matrix.
static constexpr std::array<double, 4> kGaussX = {-0.8611363115940526, -0.3399810435848563,
                                                  0.3399810435848563, 0.8611363115940526};
static constexpr std::array<double, 4> kGaussW = {0.3478548451374538, 0.6521451548625461,
                                                  0.6521451548625461, 0.3478548451374538};

Eigen::Matrix4d TimoshenkoElement::consistent_mass() const {
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  for (int q = 0; q < 4; ++q) {
    const double a = 0.5 * L_ * (1.0 + kGaussX[q]);
    const double w = 0.5 * L_ * kGaussW[q];
    const Eigen::Vector4d Nw = deflection_shape(a), Nt = rotation_shape(a);
    M += w * (p_.rhoA * Nw * Nw.transpose() + p_.rhoI * Nt * Nt.transpose());
  }
  return M;
}

Eigen::Matrix4d TimoshenkoElement::lumped_mass() const {
  const Eigen::Matrix4d Mc = consistent_mass();
  const double translational = Mc(0, 0) + Mc(2, 2);
  const double scale = p_.rhoA * L_ / translational;
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  for (int i = 0; i < 4; ++i) M(i, i) = scale * Mc(i, i);
  return M;
}

Eigen::Vector4d TimoshenkoElement::uniform_load() const {
  Eigen::Vector4d f = Eigen::Vector4d::Zero();
  for (int q = 0; q < 4; ++q) {
    const double a = 0.5 * L_ * (1.0 + kGaussX[q]);
    f += 0.5 * L_ * kGaussW[q] * deflection_shape(a);
  }
  return f;
}

double TimoshenkoElement::clamped_point_compliance(double a) const {
  const double b = L_ - a;
  if (a <= 1e-12 * L_ || b <= 1e-12 * L_) return 0.0;
  // Stiffness of the load node (w, theta) between a clamped [0, a] and a clamped [a, L]: the end
  // block of the element stiffness of [0, a] plus the start block of [a, L] (timoshenko_stiffness),
  // written out; the compliance is its inverse's (w, w) entry.
  auto blocks = [&](double l, double sign, double& kww, double& kwt, double& ktt) {
    const double phi = 12.0 * p_.EI / (p_.kGA * l * l);
    const double c = p_.EI / ((1.0 + phi) * l * l * l);
    kww += 12.0 * c;
    kwt += sign * 6.0 * l * c;
    ktt += (4.0 + phi) * l * l * c;
  };
  double kww = 0, kwt = 0, ktt = 0;
  blocks(a, -1.0, kww, kwt, ktt);  // node 2 of [0, a]
  blocks(b, +1.0, kww, kwt, ktt);  // node 1 of [a, L]
  return ktt / (kww * ktt - kwt * kwt);
}

}  // namespace railnoise::track
