// SPDX-License-Identifier: GPL-3.0-or-later
// The trajectories a build samples (the rolling-circle search over tables of the rail's heights,
// excitation::sample_trajectories) are those of the direct search at every position, to the bit,
// for every bundled case at every speed it runs.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "railnoise/config/case_io.hpp"
#include "railnoise/excitation/rolling_circle.hpp"
#include "railnoise/pipeline/model.hpp"

using namespace railnoise;

namespace {

// Positions (of all wheels) where the model's trajectory differs from the direct search.
std::size_t differing_positions(const pipeline::Model& m) {
  const auto& c = m.resolved;
  const double dX = c.run.speed_m_per_s * m.settings.dt_s;
  std::size_t differ = 0;
  for (std::size_t w = 0; w < m.wheel_surfaces.size(); ++w) {
    const excitation::RollingCircle rc(m.rail_surface, m.wheel_surfaces[w], c.vehicle.flat_reference_x_m);
    const double X0 = c.run.start_position_m - m.vehicle.wheel_offset_m[w];
    const auto& t = m.interaction.trajectories.at(w);
    EXPECT_EQ(t.drop_m.size(), m.settings.steps + 1);
    for (std::size_t n = 0; n < t.drop_m.size(); ++n) {
      const auto g = rc.at(X0 + dX * static_cast<double>(n));
      if (g.drop_m != t.drop_m[n] || g.contact_x_m != t.contact_x_m[n]) ++differ;
    }
  }
  return differ;
}

void expect_direct_trajectories(const std::string& file) {
  const config::Case c = config::read_case_file(std::string(RAILNOISE_SOURCE_DIR) + "/" + file);
  std::vector<double> speeds = c.run.speeds_m_per_s;
  if (speeds.empty()) speeds.push_back(c.run.speed_m_per_s);
  for (double v : speeds) {
    config::Case ci = c;
    ci.run.speed_m_per_s = v;
    ci.run.speeds_m_per_s.clear();
    const pipeline::Model m = pipeline::build(ci);
    EXPECT_EQ(differing_positions(m), 0u) << file << " at " << v * 3.6 << " km/h";
  }
}

}  // namespace

TEST(Trajectories, InsulatedJointAreThoseOfTheDirectSearch) {
  expect_direct_trajectories("cases/insulated_joint_100kmh.toml");
}

TEST(Trajectories, WheelFlatAreThoseOfTheDirectSearch) { expect_direct_trajectories("cases/wheel_flat_150kmh.toml"); }

TEST(Trajectories, UrbanRollingNoiseAtEverySpeedAreThoseOfTheDirectSearch) {
  expect_direct_trajectories("cases/urban_rolling_noise.toml");
}

TEST(Trajectories, ReferenceFlatAreThoseOfTheDirectSearch) {
  expect_direct_trajectories("bench/cases/reference_flat.toml");
}
