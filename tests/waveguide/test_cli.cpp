// SPDX-License-Identifier: GPL-3.0-or-later
// railnoise waveguide CASE: the files, their tidy columns, a user section (sound.rail_section_y/z),
// and bad inputs naming their keys.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../support/railnoise_cli.hpp"

namespace fs = std::filesystem;

namespace {

using CliResult = railnoise::test_support::CliOutput;

// railnoise with an argument string already quoted for the shell.
CliResult run_cli(const std::string& args) {
  return railnoise::test_support::run_shell(railnoise::test_support::shell_quote(RAILNOISE_BINARY) + " " + args);
}

std::vector<std::string> lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(WaveguideCli, WritesTidyFilesFor54E1To10kHz) {
  const fs::path dir = fs::temp_directory_path() / "railnoise_waveguide_cli";
  fs::remove_all(dir);
  const CliResult r = run_cli("waveguide insulated_joint_100kmh --out '" + dir.string() + "'");
  ASSERT_EQ(r.rc, 0) << r.output;
  for (const char* f : {"dispersion.csv", "waveguide_receptance.csv", "waveguide_decay_rate.csv", "waveguide.json",
                        "case.resolved.toml"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  const auto decay = lines(dir / "waveguide_decay_rate.csv");
  ASSERT_FALSE(decay.empty());
  EXPECT_EQ(decay[0], "f_Hz,direction,decay_rate_dB_per_m");
  EXPECT_EQ(decay.size(), 1u + 2u * 24u);  // 50 Hz .. 10 kHz, vertical and lateral
  EXPECT_EQ(decay[1].rfind("50,vertical,", 0), 0u);
  EXPECT_EQ(decay.back().rfind("10000,lateral,", 0), 0u);
  const auto rec = lines(dir / "waveguide_receptance.csv");
  EXPECT_EQ(rec[0], "f_Hz,direction,x_m,receptance_abs_m_per_N,receptance_phase_rad");
  EXPECT_EQ(rec.size(), 1u + 24u * 3u * 2u * 29u);  // bands x frequencies per band x directions x EN 15461 grid
  const auto disp = lines(dir / "dispersion.csv");
  EXPECT_EQ(disp[0].rfind("f_Hz,wave,wavenumber_rad_per_m", 0), 0u);
  EXPECT_GT(disp.size(), 100u);
  std::ifstream js(dir / "waveguide.json");
  std::stringstream ss;
  ss << js.rdbuf();
  EXPECT_NE(ss.str().find("\"triangles\""), std::string::npos);
  fs::remove_all(dir);
}

TEST(WaveguideCli, AUserPolygonIsMeshed) {
  const fs::path dir = fs::temp_directory_path() / "railnoise_waveguide_cli_user";
  fs::remove_all(dir);
  // A 60 x 150 mm rectangular bar as the section (counter-clockwise).
  const CliResult r = run_cli("waveguide insulated_joint_100kmh --set 'sound.rail_section_y=[-0.03, 0.03, 0.03, -0.03]' "
                              "--set 'sound.rail_section_z=[0, 0, 0.15, 0.15]' --set waveguide.f_max=2000 --out '" +
                              dir.string() + "'");
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_EQ(lines(dir / "waveguide_decay_rate.csv").size(), 1u + 2u * 17u);  // 50 Hz .. 2 kHz
  fs::remove_all(dir);
}

TEST(WaveguideCli, BadInputsNameTheirKeys) {
  CliResult r = run_cli("waveguide insulated_joint_100kmh --set waveguide.support=elastic --out /tmp/railnoise_wg_bad");
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.output.find("waveguide.support"), std::string::npos) << r.output;
  r = run_cli("waveguide insulated_joint_100kmh --set 'waveguide.f_min=\"20 kHz\"' --out /tmp/railnoise_wg_bad");
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.output.find("waveguide.f_min"), std::string::npos) << r.output;
  r = run_cli("waveguide insulated_joint_100kmh --set 'sound.rail_section_y=[0, 0.03, 0.03]' "
              "--set 'sound.rail_section_z=[0, 0, 0.15, 0.15]' --out /tmp/railnoise_wg_bad");
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.output.find("sound.rail_section_z"), std::string::npos) << r.output;
}

}  // namespace

namespace {

// run.rail_model = "waveguide" (docs/frequency.md §8): the frequency-domain path only, ballasted track
// only, a supported rail; unused keys are named.
TEST(WaveguideRollingCli, RailModelRulesNameTheirKeys) {
  const std::string base = "check cases/wheel_flat_150kmh.toml --set run.rail_model=waveguide ";
  const CliResult time = run_cli(base);
  EXPECT_NE(time.rc, 0);
  EXPECT_NE(time.output.find("run.rail_model"), std::string::npos) << time.output;
  EXPECT_NE(time.output.find("it needs run.domain = \"frequency\""), std::string::npos) << time.output;
  const CliResult slab = run_cli(base + "--set run.domain=frequency --set track.type=slab");
  EXPECT_NE(slab.rc, 0);
  EXPECT_NE(slab.output.find("not yet by a slab"), std::string::npos) << slab.output;
  const CliResult free = run_cli(base + "--set run.domain=frequency --set waveguide.support=free");
  EXPECT_NE(free.rc, 0);
  EXPECT_NE(free.output.find("waveguide.support"), std::string::npos) << free.output;
  const CliResult unused = run_cli(base + "--set run.domain=frequency --set waveguide.f_min=100 --set track.rail.second_moment=2e-5");
  EXPECT_NE(unused.output.find("these settings are not used: waveguide.f_min, track.rail.second_moment"), std::string::npos)
      << unused.output;
  const CliResult beam = run_cli("check cases/wheel_flat_150kmh.toml --set run.domain=frequency --set waveguide.load_width=0.03");
  EXPECT_NE(beam.output.find("this run's rail is the beam, so these are not used: waveguide.load_width"), std::string::npos)
      << beam.output;
}

}  // namespace
