// SPDX-License-Identifier: GPL-3.0-or-later
// Rolling-circle pre-processing against the geometric envelopes of physics-and-standards.md §5.2:
// 50 mm flats on a 0.46 m wheel peak at 0.680 mm (new, cusp) and 0.330 mm (rounded).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "railnoise/excitation/rolling_circle.hpp"

using namespace railnoise::excitation;

namespace {
double drop_at(const WheelSurface& w, const RailSurface& r, double X) {
  return RollingCircle(r, w, 0.0, 2e-5).at(X).drop_m;
}
}  // namespace

TEST(RollingCircle, NewFlatGivesACuspOfTheChordDepth) {
  const double R = 0.46, L = 0.05;
  WheelSurface w(R);
  w.add_new_flat(0.0, L);
  RailSurface r;
  EXPECT_NEAR(drop_at(w, r, 0.0), 0.680e-3, 0.5e-6);
  // Envelope R - sqrt(R^2 - (L/2 - |X|)^2): 8 mm -> 315 um, 16 mm -> 88 um (reference table).
  EXPECT_NEAR(drop_at(w, r, 0.008), 315e-6, 1e-6);
  EXPECT_NEAR(drop_at(w, r, -0.016), 88e-6, 1e-6);
  EXPECT_NEAR(drop_at(w, r, 0.030), 0.0, 1e-9);
  // It recurs every revolution.
  EXPECT_NEAR(drop_at(w, r, 2 * M_PI * R), 0.680e-3, 0.5e-6);
}

TEST(RollingCircle, RoundedFlatIsBridgedByTheWheel) {
  const double R = 0.46, L = 0.05;
  WheelSurface w(R);
  w.add_rounded_flat(0.0, L, rounded_flat_depth(R, L));
  EXPECT_NEAR(rounded_flat_depth(R, L), 0.3397e-3, 0.05e-6);
  RailSurface r;
  EXPECT_NEAR(drop_at(w, r, 0.0), 0.3301e-3, 0.3e-6);  // below the depth 0.3397 mm
  EXPECT_NEAR(drop_at(w, r, 0.010), 131e-6, 1e-6);
  EXPECT_NEAR(drop_at(w, r, -0.020), 15e-6, 1e-6);
}

TEST(RollingCircle, GapIsBridgedAndStepIsClimbed) {
  const double R = 0.46;
  WheelSurface w(R);
  RailSurface r;
  r.add_gap(-0.003, 0.003);
  // Over a 6 mm gap the centre drops R - sqrt(R^2 - 0.003^2) and touches the rail edges.
  const auto g = RollingCircle(r, w, 0.0).at(0.0);
  EXPECT_NEAR(g.drop_m, R - std::sqrt(R * R - 9e-6), 1e-9);
  EXPECT_NEAR(std::abs(g.contact_x_m), 0.003, 1e-9);
  RailSurface s;
  s.add_step(0.0, 1e-3);  // 1 mm up-step: the wheel meets the corner before the step
  const auto a = RollingCircle(s, w, 0.0).at(-0.01);
  EXPECT_NEAR(a.drop_m, -(std::sqrt(R * R - 0.01 * 0.01) - (R - 1e-3)) , 1e-9);
  EXPECT_NEAR(a.contact_x_m, 0.0, 1e-6);
  EXPECT_NEAR(RollingCircle(s, w, 0.0).at(0.5).drop_m, -1e-3, 1e-12);
}

TEST(RollingCircle, TheSearchIsBoundedForAnyProfileHeight) {
  // A 1e6 m "bump" (a profile in the wrong unit that got past validation): the search window
  // grows with sqrt(2 R height), 959 m here, but no candidate beyond 1.6 R can be the contact, so
  // it is capped there. The wheel rides over the apex: drop = -(height) exactly; 100 positions
  // take about 0.5 s (before the cap, about 6 s each).
  const double R = 0.46, H = 1e6;
  WheelSurface w(R);
  RailSurface r;
  r.add_profile({-0.5, 0.0, 0.5}, {0.0, H, 0.0});
  const RollingCircle rc(r, w, 0.0);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_NEAR(rc.at(0.0).drop_m, -H, 1e-9 * H);
  EXPECT_NEAR(rc.at(0.0).contact_x_m, 0.0, 1e-12);
  const auto traj = sample_trajectory(rc, -0.25, 5e-3, 100);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(s, 10.0) << "the rolling-circle search is not bounded";
  EXPECT_EQ(traj.drop_m.size(), 100u);
}
