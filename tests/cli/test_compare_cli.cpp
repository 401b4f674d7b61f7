// SPDX-License-Identifier: GPL-3.0-or-later
// `railnoise compare` as a user meets it, on real results folders of `railnoise run` and
// `railnoise frf`: a run's wheel acceleration exported as a "measured" CSV gives 0 dB, lag 0 and
// correlation 1; frf.csv's inertance exported as a hammer test gives 0 dB and the same peaks;
// sound.csv's spectrum as a measured spectrum gives 0 dB; bad input exits with 2 and a message,
// an output folder that is not railnoise's with 4.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../support/railnoise_cli.hpp"

#ifndef RAILNOISE_BINARY
#error "RAILNOISE_BINARY must give the path of the railnoise executable"
#endif

namespace fs = std::filesystem;

namespace {

using CliResult = railnoise::test_support::CliOutput;

CliResult railnoise_cli(const std::vector<std::string>& args) { return railnoise::test_support::run_railnoise_cli(args); }

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("railnoise_compare_cli_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
  return out;
}

// A CSV as text cells: header and rows, '#' lines skipped.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  double num(std::size_t row, const std::string& name) const { return std::stod(rows[row][col(name)]); }
};

Csv load(const fs::path& p) {
  std::ifstream in(p);
  Csv t;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (t.header.empty()) t.header = cells_of(line);
    else t.rows.push_back(cells_of(line));
  }
  return t;
}

// A short run with sound (about 0.4 s), shared by the tests.
const fs::path& short_run() {
  static const fs::path dir = [] {
    const fs::path d = scratch("run");
    const auto r = railnoise_cli({"run", "cases/wheel_flat_150kmh.toml", "--set", "run.travel_distance=\"0.3 m\"", "--set",
                              "run.max_frequency=\"3 kHz\"", "--out", d.string(), "--quiet"});
    EXPECT_EQ(r.rc, 0) << r.output;
    return d;
  }();
  return dir;
}

// Two columns of a CSV written as a new CSV with the given header.
void export_columns(const fs::path& from, const std::string& a, const std::string& b, const fs::path& to,
                    const std::string& header, const std::string& filter_column = "", const std::string& filter_value = "") {
  const Csv t = load(from);
  std::ofstream out(to);
  out << "# exported from " << from.string() << "\n" << header << "\n";
  for (const auto& r : t.rows)
    if (filter_column.empty() || r[t.col(filter_column)] == filter_value) out << r[t.col(a)] << ',' << r[t.col(b)] << '\n';
}

}  // namespace

TEST(CompareCli, RunAgainstItsOwnWheelAccelerationGivesZeroLagZeroAndCorrelationOne) {
  const fs::path d = scratch("self");
  export_columns(short_run() / "time_history.csv", "t_s", "wheel_acceleration_m_per_s2[wheel1]", d / "aba.csv",
                 "time_s,axlebox_acceleration_m_per_s2");
  const auto r = railnoise_cli({"compare", (d / "aba.csv").string(), short_run().string(), "--out", (d / "out").string()});
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("(axlebox): 1 pair"), std::string::npos) << r.output;
  for (const char* f : {"compare_bands.csv", "compare_summary.csv", "compare_time.csv", "compare.json"})
    EXPECT_TRUE(fs::exists(d / "out" / f)) << f;
  const Csv s = load(d / "out" / "compare_summary.csv");
  ASSERT_EQ(s.rows.size(), 1u);
  EXPECT_EQ(s.rows[0][s.col("computed")], "wheel_acceleration_m_per_s2[wheel1]");
  EXPECT_EQ(s.num(0, "lag_s"), 0.0);
  EXPECT_EQ(s.num(0, "correlation"), 1.0);
  EXPECT_EQ(s.num(0, "overall_difference_dB"), 0.0);
  const Csv b = load(d / "out" / "compare_bands.csv");
  ASSERT_GE(b.rows.size(), 8u);  // 0.007 s of run: 2/T = 280 Hz .. run.max_frequency = 3 kHz
  for (std::size_t i = 0; i < b.rows.size(); ++i) EXPECT_EQ(b.num(i, "difference_dB"), 0.0) << b.rows[i][3];
  std::ifstream js(d / "out" / "compare.json");
  const auto j = nlohmann::json::parse(js);
  EXPECT_EQ(j["kind"], "axlebox");
  EXPECT_EQ(j["pairs"][0]["time"]["lag_samples"], 0);
}

TEST(CompareCli, HammerTestExportedFromFrfCsvGivesZeroDecibelsAndTheSamePeaks) {
  const fs::path d = scratch("frf");
  const auto f = railnoise_cli({"frf", "cases/wheel_flat_150kmh.toml", "--out", (d / "frf").string()});
  ASSERT_EQ(f.rc, 0) << f.output;
  export_columns(d / "frf" / "frf.csv", "f_Hz", "inertance_abs_m_per_s2_per_N", d / "hammer.csv",
                 "f_Hz,inertance_abs_m_per_s2_per_N", "point", "above_sleeper");
  const auto ambiguous = railnoise_cli({"compare", (d / "hammer.csv").string(), (d / "frf").string(), "--out", (d / "out").string()});
  EXPECT_EQ(ambiguous.rc, 2);
  EXPECT_NE(ambiguous.output.find("--run-column: has 4 points (above_sleeper, mid_span"), std::string::npos) << ambiguous.output;
  const auto r = railnoise_cli({"compare", (d / "hammer.csv").string(), (d / "frf").string(), "--run-column", "above_sleeper",
                            "--out", (d / "out").string()});
  ASSERT_EQ(r.rc, 0) << r.output;
  const Csv b = load(d / "out" / "compare_bands.csv");
  ASSERT_GT(b.rows.size(), 20u);
  for (std::size_t i = 0; i < b.rows.size(); ++i) EXPECT_NEAR(b.num(i, "difference_dB"), 0.0, 1e-4) << b.rows[i][3];
  const Csv p = load(d / "out" / "compare_peaks.csv");
  ASSERT_GE(p.rows.size(), 3u);
  for (std::size_t i = 0; i < p.rows.size(); ++i) EXPECT_EQ(p.num(i, "difference_Hz"), 0.0);
}

TEST(CompareCli, SoundSpectrumAsMeasuredGivesZeroDecibels) {
  const fs::path d = scratch("passby");
  {  // the efficiency model's total as a measured spectrum
    const Csv t = load(short_run() / "sound.csv");
    std::ofstream out(d / "mic.csv");
    out << "band_nominal_Hz,Lp_dB\n";
    for (const auto& row : t.rows)
      if (row[t.col("model")] == "efficiency" && row[t.col("component")] == "total")
        out << row[t.col("band_nominal_Hz")] << ',' << row[t.col("Lp_dB_re_20uPa")] << '\n';
  }
  const auto no_model = railnoise_cli({"compare", (d / "mic.csv").string(), short_run().string(), "--out", (d / "out").string()});
  EXPECT_EQ(no_model.rc, 2);
  EXPECT_NE(no_model.output.find("--model: receiver iso3095_7.5m_1.2m has 2 sound models (efficiency, seed001_passby)"),
            std::string::npos) << no_model.output;
  const auto r = railnoise_cli({"compare", (d / "mic.csv").string(), short_run().string(), "--model", "efficiency", "--out",
                            (d / "out").string()});
  ASSERT_EQ(r.rc, 0) << r.output;
  const Csv s = load(d / "out" / "compare_summary.csv");
  ASSERT_EQ(s.rows.size(), 1u);
  EXPECT_EQ(s.num(0, "overall_A_difference_dB"), 0.0);
  EXPECT_EQ(s.num(0, "max_abs_band_difference_dB"), 0.0);
}

TEST(CompareCli, BadInputExitsWithTwoAndAnUnusableOutputFolderWithFour) {
  const fs::path d = scratch("bad");
  auto r = railnoise_cli({"compare", (d / "missing.csv").string(), short_run().string()});
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.output.find("missing.csv: no such file"), std::string::npos) << r.output;
  r = railnoise_cli({"compare", (short_run() / "time_history.csv").string(), short_run().string(), "--kind", "hammer"});
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.output.find("--kind = hammer: must be frf, axlebox, rail or passby"), std::string::npos) << r.output;
  r = railnoise_cli({"compare", (short_run() / "time_history.csv").string(), short_run().string(), "--column",
                 "velocity_m_per_s[nowhere]"});
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.output.find("--column = velocity_m_per_s[nowhere]: unknown column"), std::string::npos) << r.output;
  fs::create_directories(d / "mine");
  std::ofstream(d / "mine" / "notes.txt") << "not railnoise's\n";
  r = railnoise_cli({"compare", (short_run() / "time_history.csv").string(), short_run().string(), "--column",
                 "wheel_acceleration_m_per_s2[wheel1]", "--out", (d / "mine").string()});
  EXPECT_EQ(r.rc, 4) << r.output;
  EXPECT_NE(r.output.find("does not look like a railnoise results folder"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(d / "mine" / "notes.txt"));
}

TEST(CompareCli, NpyTimeHistoryOfARunReadsAsItsCsv) {
  // The same run written as time_history/*.npy (exact doubles) against its time_history.csv (ten
  // significant digits): the measured column of the same name is taken; differences are round-off.
  const fs::path d = scratch("npy");
  const auto run = railnoise_cli({"run", "cases/wheel_flat_150kmh.toml", "--set", "run.travel_distance=\"0.3 m\"", "--set",
                              "run.max_frequency=\"3 kHz\"", "--set", "output.time_history_format=\"npy\"", "--out",
                              (d / "run").string(), "--quiet"});
  ASSERT_EQ(run.rc, 0) << run.output;
  ASSERT_FALSE(fs::exists(d / "run" / "time_history.csv"));
  const auto r = railnoise_cli({"compare", (short_run() / "time_history.csv").string(), (d / "run").string(), "--column",
                            "rail_velocity_m_per_s[wheel1]", "--out", (d / "out").string()});
  ASSERT_EQ(r.rc, 0) << r.output;
  const Csv s = load(d / "out" / "compare_summary.csv");
  ASSERT_EQ(s.rows.size(), 1u);
  EXPECT_EQ(s.rows[0][s.col("computed")], "rail_velocity_m_per_s[wheel1]");
  EXPECT_EQ(s.num(0, "lag_samples"), 0.0);
  EXPECT_NEAR(s.num(0, "correlation"), 1.0, 1e-6);
  EXPECT_NEAR(s.num(0, "max_abs_band_difference_dB"), 0.0, 1e-4);
}
