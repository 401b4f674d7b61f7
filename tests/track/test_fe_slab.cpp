// SPDX-License-Identifier: GPL-3.0-or-later
// Slab track: with a very stiff slab on a very stiff layer the rail sits on its pads on a rigid
// base, which the analytic Timoshenko discrete-support model gives independently (single layer).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "railnoise/core/band_matrix.hpp"
#include "railnoise/track/analytic.hpp"
#include "railnoise/track/fe_track.hpp"

using namespace railnoise;
using namespace railnoise::track;
namespace an = railnoise::track::analytic;

TEST(FeSlab, StiffSlabGivesRailOnPadsOnARigidBase) {
  RailSection r;
  r.area_m2 = 6.977e-3;
  r.second_moment_m4 = 2.3379e-5;
  TrackLayout L;
  L.rail = r;
  L.max_element_length_m = 0.6 / 16;
  const int N = 80;
  const double half = 0.5 * N * 0.6;
  L.rail_pieces = {{-half, half}};
  std::vector<double> xs;
  for (int k = 0; k < N; ++k) {
    xs.push_back(-half + (k + 0.5) * 0.6);
    L.supports.push_back(Support{k, xs.back(), 3e8, 3e4, 0, 0, 0});
  }
  // A rigid-like slab: huge bending stiffness and layer stiffness, light.
  L.slab = Slab{BeamElementProperties{1e13, 1e14, 1.0, 1e-4}, 1e15, 0.0};
  const FeTrack T(L);
  an::SupportProperties sp;
  sp.pad_stiffness_N_per_m = 3e8;
  sp.pad_damping_N_s_per_m = 3e4;
  sp.single_layer = true;
  an::BeamProperties b;
  b.shear_modulus_Pa = r.shear_modulus_Pa();
  b.area_m2 = r.area_m2;
  b.second_moment_m4 = r.second_moment_m4;
  const double x0 = xs[N / 2];
  const auto p = T.rail_point(x0);
  std::vector<std::complex<double>> rhs(T.dof_count());
  for (double f : {50.0, 200.0, 500.0, 800.0, 1500.0, 2000.0}) {
    const double w = 2 * std::numbers::pi * f;
    ComplexBandSolver S(T.stiffness(), T.damping(), T.mass(), w);
    std::fill(rhs.begin(), rhs.end(), 0.0);
    for (int q = 0; q < 4; ++q) rhs[p.dofs[q]] = p.shape(q);
    S.solve_in_place(rhs.data());
    std::complex<double> u = 0;
    for (int q = 0; q < 4; ++q) u += p.shape(q) * rhs[p.dofs[q]];
    const auto ref = an::timoshenko_discrete_receptance(b, xs, {sp}, w, x0, {x0})[0];
    EXPECT_NEAR(std::abs(u) / std::abs(ref), 1.0, 0.02) << f << " Hz";
  }
}
