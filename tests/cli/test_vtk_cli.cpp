// SPDX-License-Identifier: GPL-3.0-or-later
// output.vtk and output.vtk_frames on the command line: a bad value is a problem naming the file,
// line, column, key, value and rule (exit code 2); a VTK key the run does not use is a warning
// that names it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../support/railnoise_cli.hpp"

namespace fs = std::filesystem;
using railnoise::test_support::run_railnoise_cli;

namespace {

// A case file of a name and these [output] lines; its path.
fs::path case_with_output(const std::string& name, const std::string& output_lines) {
  const fs::path p = fs::temp_directory_path() / ("railnoise_vtk_cli_" + std::to_string(getpid()) + "_" + name);
  std::ofstream(p) << "name = \"vtk_cli\"\n[output]\n" << output_lines;
  return p;
}

bool contains(const std::string& hay, const std::string& needle) { return hay.find(needle) != std::string::npos; }

}  // namespace

TEST(VtkCli, UnknownVtkValueNamesFileLineKeyValueAndRule) {
  const fs::path p = case_with_output("movie.toml", "vtk = \"movie\"\n");
  const auto r = run_railnoise_cli({"check", p.string()});
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_TRUE(contains(r.output, p.string() + ":3:7: output.vtk = \"movie\": must be one of: animation, bands, none"))
      << r.output;
  fs::remove(p);
}

TEST(VtkCli, TooFewFramesNamesFileLineKeyValueAndRule) {
  const fs::path p = case_with_output("frames.toml", "vtk_frames = 1\n");
  const auto r = run_railnoise_cli({"check", p.string()});
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_TRUE(contains(r.output, p.string() + ":3:14: output.vtk_frames = 1: must be in [2, 1000]")) << r.output;
  fs::remove(p);
}

TEST(VtkCli, FramesWithoutTheAnimationAreAWarning) {
  const fs::path p = case_with_output("bands.toml", "vtk = \"bands\"\nvtk_frames = 20\n[sound]\nenabled = true\n");
  const auto r = run_railnoise_cli({"check", p.string()});
  EXPECT_EQ(r.rc, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "warning: output.vtk = \"bands\" writes no animation: output.vtk_frames is not used"))
      << r.output;
  fs::remove(p);
}

TEST(VtkCli, VtkWithoutAVibrationFieldIsAWarning) {
  const fs::path p = case_with_output("no_sound.toml", "vtk = \"animation\"\n");
  const auto r = run_railnoise_cli({"check", p.string()});
  EXPECT_EQ(r.rc, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "warning: sound.enabled = false: the run records no vibration field, so no VTK "
                                 "files are written; output.vtk not used"))
      << r.output;
  fs::remove(p);
}

TEST(VtkCli, FramesOfAFrequencyDomainRunAreAWarning) {
  const fs::path p = case_with_output("frequency.toml", "vtk_frames = 20\n[run]\ndomain = \"frequency\"\n");
  const auto r = run_railnoise_cli({"check", p.string()});
  EXPECT_TRUE(contains(r.output, "run.domain = \"frequency\" has no velocity histories, so the VTK output is "
                                 "vibration.vtu without an animation: output.vtk_frames is not used"))
      << r.output;
  fs::remove(p);
}
