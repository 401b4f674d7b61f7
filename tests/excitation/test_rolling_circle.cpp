// SPDX-License-Identifier: GPL-3.0-or-later
// Rolling-circle pre-processing against the geometric envelopes of physics-and-standards.md §5.2:
// 50 mm flats on a 0.46 m wheel peak at 0.680 mm (new, cusp) and 0.330 mm (rounded).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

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

// ---- The tabulated search (RailHeightTable) against the direct one ---------------------------

namespace {

// A rough rail (a profile sampled every 0.7 mm, 30 um), a joint gap of 4 mm with a 0.3 mm step
// and a 1 mm dip at x = 0, under a wheel with a 50 mm new flat and one without.
struct RoughJoint {
  RailSurface rail;
  WheelSurface flat{0.46}, round{0.46};
  RoughJoint() {
    std::vector<double> x, z;
    for (int i = 0; i <= 6000; ++i) {
      x.push_back(-2.0 + 7e-4 * i);
      z.push_back(30e-6 * std::sin(37.0 * x.back()) + 8e-6 * std::sin(913.0 * x.back() + 0.3));
    }
    rail.add_profile(x, z);
    rail.add_gap(-0.002, 0.002);
    rail.add_step(0.0, 3e-4);
    rail.add_cosine_dip(0.0, 1e-3, 0.2);
    flat.add_new_flat(0.0, 0.05);
  }
};

// Every position of both trajectories equals the direct search at that position, to the bit.
void expect_direct(const std::vector<RollingCircle>& wheels, const std::vector<double>& X0, double dX,
                   const std::vector<Trajectory>& got) {
  ASSERT_EQ(got.size(), wheels.size());
  std::size_t differ = 0;
  for (std::size_t w = 0; w < wheels.size(); ++w)
    for (std::size_t n = 0; n < got[w].drop_m.size(); ++n) {
      const auto g = wheels[w].at(X0[w] + dX * static_cast<double>(n));
      if (g.drop_m != got[w].drop_m[n] || g.contact_x_m != got[w].contact_x_m[n]) ++differ;
    }
  EXPECT_EQ(differ, 0u) << "positions where the tabulated search differs from the direct one";
}

}  // namespace

TEST(RollingCircle, TheTabulatedSearchGivesTheDirectOneExactly) {
  const RoughJoint s;
  const std::vector<RollingCircle> wheels{RollingCircle(s.rail, s.flat, -0.05), RollingCircle(s.rail, s.round, 0.0)};
  // Over the joint: the flat strikes at X = -0.05 m + k 2 pi R, the wheels bridge the gap.
  const std::vector<double> X0{-0.3, -0.25};
  const double dX = 4.4e-4;
  const auto t = sample_trajectories(wheels, X0, dX, 1300);
  expect_direct(wheels, X0, dX, t);
  // The joint is in there: a drop into the dip, the flat's cusp.
  EXPECT_GT(*std::max_element(t[0].drop_m.begin(), t[0].drop_m.end()), 0.5e-3);
  EXPECT_GT(*std::max_element(t[1].drop_m.begin(), t[1].drop_m.end()), 0.2e-3);
}

TEST(RollingCircle, TablesOneAfterTheOtherGiveTheSameTrajectories) {
  // Tables of at most 4000 entries (some 0.18 m) over a 1.3 m stretch: about ten of them, each
  // serving the positions whose window it covers; the direct search where none can.
  const RoughJoint s;
  const std::vector<RollingCircle> wheels{RollingCircle(s.rail, s.flat, -0.05), RollingCircle(s.rail, s.round, 0.0)};
  const std::vector<double> X0{-0.6, -0.1};
  const double dX = 1.1e-3;
  std::vector<double> fractions;
  const auto t = sample_trajectories(wheels, X0, dX, 700, [&](double f) { fractions.push_back(f); }, 4000);
  expect_direct(wheels, X0, dX, t);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_EQ(fractions.back(), 1.0);
  EXPECT_GE(fractions.size(), 100u);
  // No table holds even one window (a window needs some 2000 entries here): the direct search.
  expect_direct(wheels, X0, dX, sample_trajectories(wheels, X0, dX, 50, {}, 500));
}

TEST(RollingCircle, TheTableReadsTheRailAsHeightDoes) {
  const RoughJoint s;
  const RailHeightTable t(s.rail, 5e-5, -0.5, 0.5);
  ASSERT_TRUE(t.covers(-0.5, 0.5));
  EXPECT_FALSE(t.covers(-0.5001, 0.0));
  EXPECT_EQ(t.first_k(), -10000);
  ASSERT_EQ(t.grid().height.size(), 20001u);
  for (std::size_t i = 0; i < t.grid().height.size(); ++i) {
    const double x = (t.first_k() + static_cast<double>(i)) * 5e-5;
    const double h = t.grid().height[i];
    if (s.rail.has_rail(x)) {
      ASSERT_EQ(h, s.rail.height(x)) << x;
    } else {
      ASSERT_EQ(h, -std::numeric_limits<double>::infinity()) << x;
    }
  }
  const auto& px = s.rail.profile_x(0);
  const auto& samples = t.samples(0).height;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double x = px[t.first_sample(0) + i];
    ASSERT_GE(x, -0.5);
    ASSERT_LE(x, 0.5);
    if (s.rail.has_rail(x)) {
      ASSERT_EQ(samples[i], s.rail.height(x)) << x;
    }
  }
  EXPECT_EQ(RailHeightTable::entries(s.rail, 5e-5, -0.5, 0.5),
            20001u + 626u + samples.size() + (samples.size() + 31) / 32);
}
