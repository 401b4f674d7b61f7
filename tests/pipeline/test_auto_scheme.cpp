// SPDX-License-Identifier: GPL-3.0-or-later
// run.scheme = "auto" (the default) meets the engine's accuracy target on every bundled case and on
// the benchmark case: the peak contact force within 1 % of the converged value. Shortened runs
// around each case's peak (sound off); the converged value is Newmark on a finer mesh, extrapolated
// to dt -> 0 from two time steps (Richardson, second order), which the project did not tune.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <string>
#include <vector>

#include "railnoise/config/case_io.hpp"
#include "railnoise/pipeline/pipeline.hpp"

using namespace railnoise;

namespace {

struct Peak {
  double force_N = 0;
  std::string scheme, choice;
};

Peak peak_force(const std::string& file, std::vector<std::string> sets) {
  sets.push_back("sound.enabled=false");
  const auto c = config::read_case_file(std::string(RAILNOISE_SOURCE_DIR) + "/" + file, sets);
  const auto m = pipeline::build(c);
  const auto r = dynamics::simulate(m.interaction, m.settings);
  Peak p{0, m.resolved.run.scheme, m.scheme_choice};
  for (const auto& w : r.wheels) p.force_N = std::max(p.force_N, w.peak_force_N);
  return p;
}

// Newmark on `finer` mesh settings at dt and dt/2, extrapolated: F(0) = F(dt/2) + (F(dt/2) - F(dt)) / 3.
double converged_peak(const std::string& file, const std::vector<std::string>& window,
                      const std::vector<std::string>& finer, double dt_s) {
  auto with = [&](double dt) {
    std::vector<std::string> s = window;
    s.insert(s.end(), finer.begin(), finer.end());
    s.push_back("run.scheme=\"newmark\"");
    s.push_back("run.time_step=" + std::to_string(dt));
    return peak_force(file, s).force_N;
  };
  const double coarse = with(dt_s), fine = with(0.5 * dt_s);
  // The extrapolation is only trusted when the two are close (the asymptotic range).
  EXPECT_LT(std::abs(fine - coarse), 0.02 * fine) << file;
  return fine + (fine - coarse) / 3.0;
}

void expect_within_1_percent(const std::string& file, const std::vector<std::string>& window,
                             const std::vector<std::string>& finer, double dt_s, const std::string& scheme) {
  const Peak got = peak_force(file, window);
  const double ref = converged_peak(file, window, finer, dt_s);
  EXPECT_EQ(got.scheme, scheme) << got.choice;
  std::printf("%s: auto %s %.1f N, converged %.1f N: %+.3f %%\n", file.c_str(), got.scheme.c_str(), got.force_N, ref,
              100.0 * (got.force_N / ref - 1.0));
  EXPECT_LT(std::abs(got.force_N / ref - 1.0), 0.01)
      << file << ": auto (" << got.choice << ") " << got.force_N << " N, converged " << ref << " N";
}

}  // namespace

// The joint impact is the most sensitive to the time step: Newmark at its default 5 us is 1.3 %
// low here; auto's central difference at 0.9 times the stable limit (2.6 us) is well inside 1 %.
TEST(AutoScheme, InsulatedJointPeakWithin1PercentOfConverged) {
  expect_within_1_percent("cases/insulated_joint_100kmh.toml", {"run.start_position=-0.3", "run.travel_distance=0.6"},
                          {"track.elements_per_wavelength=18"}, 2.5e-6, "central_difference");
}

TEST(AutoScheme, WheelFlatPeakWithin1PercentOfConverged) {
  expect_within_1_percent("cases/wheel_flat_150kmh.toml", {"run.start_position=-0.4", "run.travel_distance=0.6"},
                          {"track.elements_per_wavelength=18"}, 2.5e-6, "central_difference");
}

TEST(AutoScheme, UrbanRollingNoisePeakWithin1PercentOfConverged) {
  expect_within_1_percent("cases/urban_rolling_noise.toml",
                          {"run.speeds=[]", "run.travel_distance=0.4"}, {"track.elements_per_wavelength=18"},
                          5e-6, "central_difference");
}

// The benchmark case gives a coarse mesh (0.15 m, 2.5 elements per bending wavelength at 5 kHz):
// auto keeps Newmark, since the lumped mass there would be 0.8 % high.
TEST(AutoScheme, BenchmarkFlatKeepsNewmarkOnItsCoarseMeshAndIsWithin1Percent) {
  expect_within_1_percent("bench/cases/reference_flat.toml", {"run.start_position=-1.2", "run.travel_distance=2.4"},
                          {"track.element_length=0.05"}, 5e-6, "newmark");
}

TEST(AutoScheme, StatesItsChoiceAndWhy) {
  const auto c = config::read_case_file(std::string(RAILNOISE_SOURCE_DIR) + "/bench/cases/reference_flat.toml",
                                        {"sound.enabled=false", "run.travel_distance=0.1"});
  const auto m = pipeline::build(c);
  EXPECT_EQ(m.resolved.run.scheme, "newmark");
  EXPECT_NE(m.scheme_choice.find("2.5 elements per bending wavelength at max_frequency 5000 Hz"), std::string::npos)
      << m.scheme_choice;
  const std::string toml = config::write_resolved_case(m.resolved, {"run.scheme = \"auto\" chose " + m.scheme_choice});
  EXPECT_NE(toml.find("# run.scheme = \"auto\" chose newmark: the mesh has 2.5 elements"), std::string::npos) << toml;
  EXPECT_NE(toml.find("scheme = \"newmark\""), std::string::npos);

  // A given time step above the stable limit selects Newmark (and is not refused).
  const auto c2 = config::read_case_file(std::string(RAILNOISE_SOURCE_DIR) + "/cases/wheel_flat_150kmh.toml",
                                         {"sound.enabled=false", "run.travel_distance=0.1", "run.time_step=\"5 us\""});
  const auto m2 = pipeline::build(c2);
  EXPECT_EQ(m2.resolved.run.scheme, "newmark");
  EXPECT_EQ(m2.resolved.track.mass_matrix, "consistent");
  EXPECT_NE(m2.scheme_choice.find("run.time_step = 5e-06 s is above the stable limit"), std::string::npos)
      << m2.scheme_choice;
  EXPECT_EQ(m2.stable_time_step_s, 0.0);

  // The explicit schemes are taken as given; the choice is empty.
  const auto c3 = config::read_case_file(std::string(RAILNOISE_SOURCE_DIR) + "/cases/wheel_flat_150kmh.toml",
                                         {"sound.enabled=false", "run.travel_distance=0.1", "run.scheme=\"newmark\""});
  EXPECT_TRUE(pipeline::build(c3).scheme_choice.empty());
}
