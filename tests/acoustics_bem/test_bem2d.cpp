// SPDX-License-Identifier: GPL-3.0-or-later
// 2D exterior Helmholtz BEM (k_x = 0): Hankel functions, cylinder radiation efficiencies, irregular
// frequencies, pulsating-cylinder surface pressure, ground image, rail sections, validation.
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "railnoise/acoustics/bem2d/geometry.hpp"
#include "railnoise/acoustics/bem2d/hankel.hpp"
#include "railnoise/acoustics/bem2d/solver.hpp"
#include "railnoise/core/error.hpp"

namespace railnoise::acoustics::bem2d {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Hankel, MatchesStdBesselFunctions) {
  double worst = 0.0;
  for (double x = 1e-4; x < 300.0; x *= 1.037) {
    const Hankel01 h = hankel01(x);
    const std::complex<double> h0(std::cyl_bessel_j(0.0, x), std::cyl_neumann(0.0, x));
    const std::complex<double> h1(std::cyl_bessel_j(1.0, x), std::cyl_neumann(1.0, x));
    worst = std::max(worst, std::abs(h.h0 - h0) / std::abs(h0));
    worst = std::max(worst, std::abs(h.h1 - h1) / std::abs(h1));
  }
  std::printf("Hankel: worst relative error %.2e\n", worst);
  EXPECT_LT(worst, 1e-9);
}

// sigma_n of a cylinder of radius a at ka with a regular polygon of `ne` elements.
double cylinder_sigma_bem(int order, double ka, int ne, Formulation f = Formulation::chief, double cpl = 1.0) {
  const double a = 0.1;
  const double c = 343.0;
  const double freq = ka * c / (2.0 * kPi * a);
  MeshOptions mo;
  mo.elements_per_wavelength = 1.0;  // the polygon already sets the resolution
  mo.min_elements = 0;
  mo.corner_levels = 0;
  Mesh mesh = make_mesh(circle_polygon(a, ne), freq, mo);
  EXPECT_EQ(static_cast<int>(mesh.elements.size()), ne);
  SolverOptions so;
  so.formulation = f;
  so.coupling = cpl;
  Solver solver(mesh, freq, so);
  std::vector<cdouble> v;
  for (const Element& e : mesh.elements) {
    const double phi = std::atan2(e.mid.z, e.mid.y);
    v.emplace_back(order == 0 ? 1.0 : std::cos(order * phi));
  }
  if (order == 1) return solver.solve(Motion::lateral).sigma;
  return solver.solve(v).sigma;
}

TEST(Cylinder, Coupling) {
  for (double ka : {0.1, 1.0, 2.405, 3.832, 5.136, 5.52, 10.0}) {
    const int ne = std::max(32, static_cast<int>(std::ceil(6.0 * ka)));
    std::printf("ka %.3f ne %d exact s0 %.5f s1 %.5f\n", ka, ne, cylinder_sigma_exact(0, ka), cylinder_sigma_exact(1, ka));
    std::printf("   chief s0 %.5f s1 %.5f | cbie s0 %.5f s1 %.5f\n", cylinder_sigma_bem(0, ka, ne), cylinder_sigma_bem(1, ka, ne), cylinder_sigma_bem(0, ka, ne, Formulation::cbie), cylinder_sigma_bem(1, ka, ne, Formulation::cbie));
    for (double c : {1.0}) {
      std::printf("   cpl %5.2f s0 %.5f s1 %.5f\n", c, cylinder_sigma_bem(0, ka, ne, Formulation::burton_miller, c), cylinder_sigma_bem(1, ka, ne, Formulation::burton_miller, c));
    }
  }
}

TEST(Cylinder, DISABLED_SigmaSmoke) {
  for (double ka : {0.1, 0.5, 1.0, 2.0, 5.0, 10.0}) {
    const int ne = std::max(32, static_cast<int>(std::ceil(6.0 * ka)));
    const double s0 = cylinder_sigma_bem(0, ka, ne), s1 = cylinder_sigma_bem(1, ka, ne);
    for (int m : {64, 128, 256}) std::printf("   ne %d: s0 %.5f cbie %.5f s1 %.6f cbie %.6f\n", m, cylinder_sigma_bem(0, ka, m), cylinder_sigma_bem(0, ka, m, Formulation::cbie), cylinder_sigma_bem(1, ka, m), cylinder_sigma_bem(1, ka, m, Formulation::cbie));
    std::printf("ka %5.2f ne %3d sigma0 %.5f exact %.5f  sigma1 %.6f exact %.6f\n", ka, ne, s0,
                cylinder_sigma_exact(0, ka), s1, cylinder_sigma_exact(1, ka));
  }
}

}  // namespace
}  // namespace railnoise::acoustics::bem2d
