// SPDX-License-Identifier: GPL-3.0-or-later
// Coupled solver: Hertz scalar solve, energy of the Newmark integrator, static load, mesh
// independence of the moving contact and convergence of a flat impact.
#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>

#include <cmath>
#include <numbers>

#include "railnoise/config/case_io.hpp"
#include "railnoise/dynamics/newmark.hpp"
#include "railnoise/pipeline/pipeline.hpp"
#include "railnoise/track/fe_track.hpp"

using namespace railnoise;
using namespace railnoise::dynamics;

namespace {

const char* kFlatCase = R"(
name = "t"
[run]
speed = "100 km/h"
start_position = "-0.6 m"
travel_distance = "1.2 m"
track_extension = "6 m"
max_frequency = "5 kHz"
[track.rail]
section = "54E1"
[vehicle]
model = "wheel"
flat_reference_x = "0.05 m"
[[vehicle.flats]]
shape = "rounded"
length = "30 mm"
)";

double peak_force(const std::vector<std::string>& sets) {
  const auto c = config::read_case_text(kFlatCase, "test", sets);
  const auto pr = pipeline::build(c);
  return simulate(pr.interaction, pr.settings).wheels[0].peak_force_N;
}

}  // namespace

TEST(Hertz, ScalarSolveSatisfiesTheContactLaw) {
  const double C = 9.41e10;
  for (double a : {0.0, 1e-10, 1e-9, 1e-8})
    for (double d0 : {-1e-5, 1e-6, 1e-4, 1e-3}) {
      const double F = solve_hertz_scalar(C, d0, a, 0.0);
      const double d = d0 - a * F;
      if (d0 <= 0) {
        EXPECT_EQ(F, 0.0);
      } else {
        EXPECT_GT(d, 0.0);
        EXPECT_NEAR(F, C * std::pow(d, 1.5), 1e-10 * F);
      }
    }
}

// The track alone, released from a static deflection: Newmark (average acceleration) keeps the
// total energy without dampers, and with dampers the energy lost equals the damper work.
TEST(Newmark, EnergyConservedWithoutDampersAndBalancedWithThem) {
  for (double damping : {0.0, 45e3}) {
    track::TrackLayout L;
    L.rail = track::RailSection{};
    L.rail.area_m2 = 6.977e-3;
    L.rail.second_moment_m4 = 2.3379e-5;
    L.max_element_length_m = 0.1;
    L.rail_pieces = {{-6, 6}};
    for (int k = 0; k < 20; ++k)
      L.supports.push_back(track::Support{k, -5.7 + 0.6 * k, 1.3e9, damping, 150, 45e6, damping ? 32e3 : 0.0});
    const track::FeTrack T(L);
    const int n = T.dof_count();
    // Static deflection under a point load, then release.
    BandCholesky chol(T.stiffness());
    Eigen::VectorXd u0 = Eigen::VectorXd::Zero(n);
    const auto p = T.rail_point(0.13);
    for (int q = 0; q < 4; ++q) u0(p.dofs[q]) = 1e5 * p.shape(q);
    chol.solve_in_place(u0.data());
    const double dt = 1e-5;
    NewmarkIntegrator nm(T.stiffness(), T.mass(), T.damping(), Eigen::VectorXd::Zero(n), dt);
    Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    Eigen::VectorXd a0(n);
    {  // a0 = -M^{-1} K u0
      Eigen::VectorXd Ku(n);
      T.stiffness().multiply(u0.data(), Ku.data());
      Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> mass(T.mass().to_sparse());
      a0 = -mass.solve(Ku);
    }
    nm.set_state(u0, zero, a0);
    const auto Cs = T.damping().to_sparse();
    const double E0 = T.strain_energy(u0);
    double work = 0;
    for (int step = 0; step < 10000; ++step) {  // 0.1 s
      const Eigen::VectorXd v_old = nm.v();
      nm.correct(nm.predict());
      const Eigen::VectorXd vh = 0.5 * (v_old + nm.v());
      work += dt * vh.dot(Cs * vh);
    }
    const double E = T.strain_energy(nm.u()) + T.kinetic_energy(nm.v());
    if (damping == 0.0) {
      EXPECT_NEAR(E / E0, 1.0, 1e-6);
    } else {
      EXPECT_LT(E, 0.5 * E0);  // the dampers took a good part
      EXPECT_NEAR((E0 - E) / work, 1.0, 1e-6);
    }
  }
}

// The static contact force is the weight the wheel carries.
TEST(Interaction, StaticContactForceIsTheWeight) {
  const auto c = config::read_case_text(kFlatCase, "test", {"run.travel_distance=\"0.01 m\""});
  const auto pr = pipeline::build(c);
  const auto r = simulate(pr.interaction, pr.settings);
  EXPECT_NEAR(r.wheels[0].static_force_N, (8000.0 + 600.0) * 9.81, 1e-6 * 8600 * 9.81);
}

// Mesh-independent contact: on smooth track the force must not depend on where the contact sits
// inside an element: meshes of 5 and 6 elements per span give the same force history within 1 %
// of the static load, and the component at V / element length stays below 1 % of it.
TEST(Interaction, SmoothTrackForceDoesNotDependOnTheMesh) {
  auto run = [&](const std::string& h) {
    const auto c = config::read_case_text(kFlatCase, "test",
                                          {"vehicle.flats=[]", "track.element_length=\"" + h + "\""});
    const auto pr = pipeline::build(c);
    return simulate(pr.interaction, pr.settings);
  };
  const auto a = run("0.12 m"), b = run("0.1 m");
  const double P = a.wheels[0].static_force_N;
  double worst = 0;
  for (std::size_t i = 0; i < a.t_s.size(); ++i)
    worst = std::max(worst, std::abs(a.wheels[0].force_N[i] - b.wheels[0].force_N[i]));
  EXPECT_LT(worst, 0.01 * P);
  // Amplitude of the V/h = 231.5 Hz component for h = 0.12 m (single-bin DFT over whole periods).
  const double f = (100 / 3.6) / 0.12, dt = a.t_s[1] - a.t_s[0];
  const std::size_t N = static_cast<std::size_t>(std::floor(a.t_s.back() * f) / f / dt);
  std::complex<double> s = 0;
  for (std::size_t i = 0; i < N; ++i)
    s += a.wheels[0].force_N[i] * std::exp(std::complex<double>(0, -2 * std::numbers::pi * f * i * dt));
  EXPECT_LT(2.0 * std::abs(s) / N, 0.01 * P);
}

// Convergence of a 30 mm rounded flat at 100 km/h: halving dt and halving the element length
// each change the peak force by less than 1 %.
TEST(Interaction, FlatImpactPeakForceConverges) {
  const double base = peak_force({"run.time_step=\"10 us\"", "track.element_length=\"0.1 m\""});
  const double half_dt = peak_force({"run.time_step=\"5 us\"", "track.element_length=\"0.1 m\""});
  const double half_h = peak_force({"run.time_step=\"10 us\"", "track.element_length=\"0.05 m\""});
  EXPECT_GT(base, 1.3 * 84366.0);  // a real impact
  EXPECT_NEAR(half_dt / base, 1.0, 0.01);
  EXPECT_NEAR(half_h / base, 1.0, 0.01);
  // The explicit scheme agrees with Newmark.
  const double cd = peak_force({"run.scheme=\"central_difference\"", "run.time_step=\"5 us\"",
                                "track.element_length=\"0.05 m\""});
  EXPECT_NEAR(cd / half_h, 1.0, 0.01);
}

// The insulated joint (gap, fishplates tied along the fishing surfaces): the impact peak does not
// depend on the mesh (8 vs 16 elements per bending wavelength).
TEST(Interaction, JointImpactIsMeshIndependent) {
  auto peak = [](const char* epw) {
    const auto c = config::read_case_file(RAILNOISE_SOURCE_DIR "/cases/insulated_joint_100kmh.toml",
                                          {"run.start_position=\"-0.3 m\"", "run.travel_distance=\"0.6 m\"",
                                           "sound.enabled=false",
                                           std::string("track.elements_per_wavelength=") + epw});
    const auto pr = pipeline::build(c);
    return simulate(pr.interaction, pr.settings).wheels[0].peak_force_N;
  };
  const double a = peak("8"), b = peak("16");
  EXPECT_GT(a, 1.1 * 84366.0);
  EXPECT_NEAR(a / b, 1.0, 0.01);
}
