// SPDX-License-Identifier: GPL-3.0-or-later
// The waveguide rail as the rolling path sees it (run.rail_model = "waveguide"; docs/frequency.md §8):
// the contact point's displacement is the head's rigid-body motion, so the local compliance under
// the patch (which the Hertz spring already holds) is left out: the patch-mean minus the head motion
// is a static compliance of the Boussinesq size; the contact receptance against the damped Timoshenko
// beam up to where they part. docs/validation.md, "Waveguide rail in the rolling path".
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "railnoise/core/error.hpp"
#include "railnoise/frequency/receptance.hpp"
#include "railnoise/waveguide/response.hpp"

namespace railnoise::waveguide {
namespace {

constexpr double kEta = 0.02;

struct ContactRail {
  SectionMesh mesh;
  SafeMatrices full, reduced;
  Material material;
  ContactPatches cp;
  SectionPatches sp;
  ContactRail() {
    material.loss_factor = kEta;
    mesh = mesh_section(acoustics::bem2d::rail_section(acoustics::bem2d::RailProfile::rail_54E1), MeshSizing{});
    full = assemble_safe(mesh, material);
    cp = contact_patches(mesh, 0.02, 0.0);
    sp = section_patches(mesh, 0.02);
    reduced = reduce_safe(full, ReductionOptions{}, {cp.load_vertical, cp.load_lateral, sp.foot_vertical, sp.foot_rocking,
                                                     sp.foot_lateral, sp.section_vertical, sp.section_lateral});
  }
};

const ContactRail& contact_rail() {
  static const ContactRail r;
  return r;
}

SupportModel support(const std::string& type) {
  SupportModel s;
  s.type = type;
  s.support.pad_loss_factor = 0.25, s.support.ballast_loss_factor = 1.0;
  return s;
}

frequency::BeamProperties beam_of(const Polygon& p, const Material& m) {
  double A = 0, Sz = 0, Izz = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point a = p[i], b = p[(i + 1) % p.size()];
    const double cr = a.y * b.z - b.y * a.z;
    A += cr / 2, Sz += (a.z + b.z) * cr / 6, Izz += (a.z * a.z + a.z * b.z + b.z * b.z) * cr / 12;
  }
  frequency::BeamProperties r;
  r.youngs_modulus_Pa = m.youngs_modulus_Pa, r.shear_modulus_Pa = m.shear_modulus_Pa(), r.density_kg_per_m3 = m.density_kg_per_m3;
  r.area_m2 = A, r.second_moment_m4 = Izz - Sz * Sz / A, r.shear_coefficient = 0.4, r.loss_factor = m.loss_factor;
  return r;
}

std::vector<double> sixth_octaves(double f0, double f1) {
  std::vector<double> f;
  for (double x = f0; x <= f1 * 1.0001; x *= std::pow(2.0, 1.0 / 6)) f.push_back(x);
  return f;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Boussinesq: mean deflection of an elastic half-space under a uniform pressure on a square of side a,
// 0.95 (1 - nu^2) P / (E a) (Johnson, Contact Mechanics (1985) sec. 3.2; Timoshenko & Goodier sec. 138:
// 0.95 for the square's mean).
TEST(WaveguideRollingRail, ContactPointLeavesOutTheLocalCompliance) {
  const ContactRail& r = contact_rail();
  const WaveguideTrack t(r.mesh, r.full, r.reduced, kEta, support("continuous"), 0.02);
  const double a = 0.02, nu = r.material.poisson_ratio, E = r.material.youngs_modulus_Pa;
  const double boussinesq = 0.95 * (1 - nu * nu) / (E * a);
  std::vector<double> local;
  for (double f : {100.0, 300.0}) {
    const RailSolution s = t.solution(f, 0.0, 0.0);
    const auto u = s.transfer(t.to_model(r.cp.load_vertical), 0.0,
                              std::vector<Eigen::VectorXd>{t.to_model(r.cp.patch_vertical), t.to_model(r.cp.head_vertical)},
                              std::vector<double>{0.0});
    local.push_back(std::real(u[0][0] - u[1][0]));
    std::printf("%g Hz: patch %.4e, head %.4e m/N, local %.4e m/N (Boussinesq square %.4e)\n", f, std::abs(u[0][0]),
                std::abs(u[1][0]), local.back(), boussinesq);
  }
  // Positive and below the half-space value (the head's mean moves with part of the local field, and
  // the mesh, ~15 mm edges, smooths its singular part), and static: nearly the same at 100 and 300 Hz.
  EXPECT_GT(local[0], 0.2 * boussinesq);
  EXPECT_LT(local[0], boussinesq);
  EXPECT_NEAR(local[1] / local[0], 1.0, 0.15);
}

// The contact point's vertical receptance against the Timoshenko beam on the same continuous
// support: median within 2 % over 50 Hz - 1.5 kHz; the ratio printed to 5 kHz shows where they part.
TEST(WaveguideRollingRail, ContactVerticalReceptanceMatchesTimoshenkoBelowTheCutOns) {
  const ContactRail& r = contact_rail();
  const SupportModel s = support("continuous");
  const WaveguideTrack t(r.mesh, r.full, r.reduced, kEta, s, 0.02);
  frequency::ContinuousTrack beam;
  beam.rail = beam_of(acoustics::bem2d::rail_section("54E1"), r.material), beam.support = s.support;
  std::vector<double> errors, errors_mean;
  for (double f : sixth_octaves(50, 5000)) {
    const auto u = t.solution(f, 0, 0).transfer(t.to_model(r.cp.load_vertical), 0.0,
                                                std::vector<Eigen::VectorXd>{t.to_model(r.cp.head_vertical),
                                                                             t.to_model(r.cp.section_vertical)},
                                                std::vector<double>{0.0});
    const cplx a_wg = u[0][0];
    const cplx a_tb = frequency::continuous_track_waves(beam, 2 * std::numbers::pi * f).receptance(0.0);
    std::printf("%7.1f Hz: |alpha| waveguide contact / Timoshenko %.4f, section mean / Timoshenko %.4f\n", f,
                std::abs(a_wg) / std::abs(a_tb), std::abs(u[1][0]) / std::abs(a_tb));
    if (f <= 1500) {
      errors.push_back(std::abs(std::abs(a_wg) / std::abs(a_tb) - 1));
      errors_mean.push_back(std::abs(std::abs(u[1][0]) / std::abs(a_tb) - 1));
      // The head moves on the web and the foot (web compression, foot bending): a structural
      // compliance the beam lacks, of the size of a few 1e-10 m/N (docs/frequency.md §8.3).
      EXPECT_LT(std::abs(a_wg - u[1][0]), 4e-10) << f << " Hz";
    }
  }
  EXPECT_LT(median(errors_mean), 0.02) << "the section's mean under the contact load is the beam's displacement";
  EXPECT_LT(median(errors), 0.05) << "the head adds the web's compliance";
}

TEST(WaveguideRollingRail, AContactOffTheHeadTopIsRefused) {
  const ContactRail& r = contact_rail();
  try {
    contact_patches(r.mesh, 0.02, 0.05);
    ADD_FAILURE() << "accepted a contact 50 mm off the head centre";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("contact.lateral_offset"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("must lie on the flat head top"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace railnoise::waveguide
