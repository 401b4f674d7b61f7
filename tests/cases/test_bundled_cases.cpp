// SPDX-License-Identifier: GPL-3.0-or-later
// Every bundled case loads, prepares and runs (shortened), and its static state carries the
// vehicle's weight; the car model shares it over four wheels that interact through one rail.
#include <gtest/gtest.h>

#include <filesystem>

#include "railnoise/config/case_io.hpp"
#include "railnoise/pipeline/pipeline.hpp"

using namespace railnoise;
namespace fs = std::filesystem;

namespace {
dynamics::InteractionResult run_short(const std::string& path, std::vector<std::string> sets) {
  const auto c = config::read_case_file(path, sets);
  const auto pr = pipeline::build(c);
  return dynamics::simulate(pr.interaction, pr.settings);
}
}  // namespace

TEST(BundledCases, EveryCaseRunsShortened) {
  std::vector<fs::path> files;
  for (const char* dir : {"cases", "bench/cases"})
    for (const auto& e : fs::directory_iterator(fs::path(RAILNOISE_SOURCE_DIR) / dir))
      if (e.path().extension() == ".toml") files.push_back(e.path());
  ASSERT_GE(files.size(), 3u);
  for (const auto& f : files) {
    const auto c = config::read_case_file(f.string());
    // Keep the part of the run around x = 0 (joint, flat impact), 0.25 m either side.
    // (train.enabled = false: a shortened run holds no wheel revolution for a pass-by.)
    const auto r = run_short(f.string(), {"run.start_position=\"-0.25 m\"", "run.travel_distance=\"0.5 m\"",
                                          "run.max_frequency=\"3 kHz\"", "run.time_step=\"auto\"",
                                          "train.enabled=false"});
    // Independent weight: wheel + sprung mass, or half the car + one bogie + four wheels per rail.
    const double weight =
        c.vehicle.model == "car"
            ? 9.81 * (0.5 * c.vehicle.carbody_mass_kg + c.vehicle.bogie_mass_kg + 4 * c.vehicle.wheel_mass_kg)
            : 9.81 * (c.vehicle.wheel_mass_kg + c.vehicle.sprung_mass_kg);
    double total = 0;
    for (const auto& w : r.wheels) {
      total += w.static_force_N;
      EXPECT_GT(w.peak_force_N, w.static_force_N) << f;
      for (double F : w.force_N) ASSERT_TRUE(std::isfinite(F) && F >= 0.0) << f;
    }
    EXPECT_NEAR(total / weight, 1.0, 1e-9) << f;
  }
}

TEST(BundledCases, CarOnFourWheelsetsSharesItsWeight) {
  const char* toml = R"(
name = "car"
[run]
speed = "60 km/h"
start_position = "0 m"
travel_distance = "0.3 m"
max_frequency = "2 kHz"
[vehicle]
model = "car"
wheel_radius = "0.42 m"
wheel_mass = "900 kg"
primary_stiffness = "1280 kN/m"
primary_damping = "5 kN s/m"
secondary_stiffness = "195 kN/m"
secondary_damping = "20 kN s/m"
)";
  const auto c = config::read_case_text(toml, "car");
  const auto pr = pipeline::build(c);
  const auto r = dynamics::simulate(pr.interaction, pr.settings);
  ASSERT_EQ(r.wheels.size(), 4u);
  const double weight = 9.81 * (0.5 * c.vehicle.carbody_mass_kg + c.vehicle.bogie_mass_kg + 4 * c.vehicle.wheel_mass_kg);
  double total = 0;
  for (const auto& w : r.wheels) {
    total += w.static_force_N;
    // Symmetric car: each wheel carries a quarter (statically determinate in the vertical plane).
    EXPECT_NEAR(w.static_force_N / (0.25 * weight), 1.0, 1e-6);
  }
  EXPECT_NEAR(total / weight, 1.0, 1e-9);
  // Wheel positions: 2.5 m within a bogie, 12.6 m between bogie centres.
  EXPECT_NEAR(r.wheels[0].x_wheel_m[0] - r.wheels[1].x_wheel_m[0], 2.5, 1e-12);
  EXPECT_NEAR(r.wheels[0].x_wheel_m[0] - r.wheels[3].x_wheel_m[0], 15.1, 1e-12);
}
