// SPDX-License-Identifier: GPL-3.0-or-later
// The SAFE dispersion of the 54E1 polygon against an independent 3D solid FE of a short rail segment
// with Bloch-periodic ends (waveguide/periodic.cpp: 18-node wedges from the full 3D elasticity,
// u(L) = e^{-i kappa L} u(0)): on the same section mesh the 3D model's branch frequencies at a given
// kappa converge to the SAFE model's as the wedges shorten (rate ~ h^4 for quadratic elements).
// docs/validation.md, "Waveguide dispersion vs. a periodic 3D FE".
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "railnoise/core/error.hpp"
#include "railnoise/waveguide/safe.hpp"

namespace railnoise::waveguide {
namespace {

TEST(WaveguidePeriodic3D, BranchFrequenciesConvergeToTheSafeModel) {
  // A coarse section mesh keeps the 3D model small (fast in CI); the comparison is on the same mesh.
  MeshSizing sizing;
  sizing.max_element_size_m = 0.03, sizing.elements_through_thickness = 1.0, sizing.f_max_Hz = 3000;
  const SectionMesh mesh = mesh_section(acoustics::bem2d::rail_section(acoustics::bem2d::RailProfile::rail_54E1), sizing);
  const Material mat;
  const SafeMatrices safe = assemble_safe(mesh, mat);
  constexpr int kBranches = 6;
  for (double kappa : {4.0, 12.0}) {
    const std::vector<double> ref = frequencies_at_wavenumber_Hz(safe, kappa, kBranches);
    double previous = 1e300;
    for (int layers : {1, 2, 4}) {
      // L = 0.04 m: the Bloch aliases kappa + 2 pi m / L (157 rad/m apart) lie far above these branches.
      const std::vector<double> f = periodic_segment_frequencies_Hz(mesh, mat, 0.04, layers, kappa, kBranches);
      ASSERT_EQ(f.size(), static_cast<std::size_t>(kBranches));
      double worst = 0;
      for (int j = 0; j < kBranches; ++j) worst = std::max(worst, std::abs(f[j] / ref[j] - 1));
      std::printf("kappa %4.1f rad/m, %d layers: SAFE %.1f %.1f %.1f %.1f %.1f %.1f Hz, 3D %.1f %.1f %.1f %.1f %.1f %.1f Hz, "
                  "worst %.2e\n", kappa, layers, ref[0], ref[1], ref[2], ref[3], ref[4], ref[5], f[0], f[1], f[2], f[3], f[4],
                  f[5], worst);
      EXPECT_LT(worst, previous) << layers << " layers";
      if (layers > 1) {
        EXPECT_LT(worst, previous / 4) << "quadratic wedges: the error falls ~16x per halving";
      }
      previous = worst;
    }
    EXPECT_LT(previous, 1e-4) << "kappa " << kappa;
  }
}

TEST(WaveguidePeriodic3D, RefusesABadSegment) {
  MeshSizing sizing;
  sizing.max_element_size_m = 0.04, sizing.f_max_Hz = 2000;
  const SectionMesh mesh = mesh_section(acoustics::bem2d::rail_section(acoustics::bem2d::RailProfile::rail_54E1), sizing);
  for (auto [L, layers] : {std::pair{0.0, 1}, std::pair{0.1, 0}}) {
    try {
      periodic_segment_frequencies_Hz(mesh, Material{}, L, layers, 1.0, 3);
      ADD_FAILURE() << "accepted L = " << L << ", layers = " << layers;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("needs L > 0, at least one layer"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace railnoise::waveguide
