// SPDX-License-Identifier: GPL-3.0-or-later
// `railnoise analyze` and the spectra of `railnoise run` as a user meets them: a measured CSV end
// to end, the time history of a short run analysed again (same band levels as the run's
// spectra.csv: one code path), Parseval on the run's spectra, and bad input exiting with code 2.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "../support/railnoise_cli.hpp"

#ifndef RAILNOISE_BINARY
#error "RAILNOISE_BINARY must give the path of the railnoise executable"
#endif

namespace fs = std::filesystem;

namespace {

using AnalyzeCliResult = railnoise::test_support::CliOutput;

AnalyzeCliResult run_railnoise(const std::vector<std::string>& args) {
  return railnoise::test_support::run_railnoise_cli(args);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path scratch_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("railnoise_analyze_cli_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A CSV as header + columns (comment lines skipped); cells parsed as doubles ("-inf" allowed).
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> cols;
  std::vector<std::string> comments;
  int col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    return -1;
  }
};

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
  return out;
}

Table load_table(const fs::path& p) {
  Table t;
  std::stringstream ss(slurp(p));
  for (std::string line; std::getline(ss, line);) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      t.comments.push_back(line);
      continue;
    }
    auto cells = split_commas(line);
    if (t.header.empty()) {
      t.header = cells;
      t.cols.assign(cells.size(), {});
      continue;
    }
    for (std::size_t i = 0; i < cells.size() && i < t.cols.size(); ++i) t.cols[i].push_back(std::strtod(cells[i].c_str(), nullptr));
  }
  return t;
}

// The short run shared by the tests below (about 0.1 s).
const fs::path& short_run() {
  static const fs::path dir = [] {
    const fs::path d = scratch_dir("run");
    const auto r = run_railnoise({"run", "cases/wheel_flat_150kmh.toml", "--set", "run.travel_distance=\"0.3 m\"", "--set",
                                  "run.max_frequency=\"3 kHz\"", "--out", d.string(), "--quiet"});
    EXPECT_EQ(r.rc, 0) << r.output;
    return d;
  }();
  return dir;
}

}  // namespace

TEST(AnalyzeCli, MeasuredCsvEndToEnd) {
  const auto dir = scratch_dir("csv");
  const double fs = 25600, a = 3.0;  // 3 m/s² at 1 kHz: 126.5 dB re 1e-6 m/s²
  {
    std::ofstream out(dir / "axlebox.csv");
    out << "time,axlebox_acceleration,tacho\n";
    for (int n = 0; n < 12800; ++n)
      out << n / fs << ',' << a * std::sin(2 * std::numbers::pi * 1000 * n / fs) << ",0\n";
  }
  const auto out = dir / "out";
  const auto r = run_railnoise({"analyze", (dir / "axlebox.csv").string(), "--column", "axlebox_acceleration", "--quantity",
                                "acceleration", "--lowpass", "2 kHz", "--out", out.string()});
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("12800 samples at 25600 Hz"), std::string::npos) << r.output;
  for (const char* f : {"bands.csv", "levels.csv", "levels_fast.csv", "lowpass.csv", "summary.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const Table bands = load_table(out / "bands.csv");
  ASSERT_GE(bands.header.size(), 5u);
  EXPECT_EQ(bands.header[0], "band_nominal_Hz");
  EXPECT_EQ(bands.header[1], "band_centre_Hz");
  EXPECT_EQ(bands.header[2], "lower_Hz");
  EXPECT_EQ(bands.header[3], "upper_Hz");
  const int c = bands.col("level_dB_re_1e-6_m_per_s2[axlebox_acceleration]");
  ASSERT_GE(c, 0);
  const double expected = 20 * std::log10(a / std::sqrt(2.0) / 1e-6);
  bool found = false;
  for (std::size_t i = 0; i < bands.cols[0].size(); ++i)
    if (bands.cols[0][i] == 1000) {
      EXPECT_NEAR(bands.cols[c][i], expected, 0.01);
      found = true;
    }
  EXPECT_TRUE(found);
  const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_NEAR(summary["levels"]["axlebox_acceleration"]["Leq_dB"].get<double>(), expected, 0.01);
  EXPECT_EQ(summary["input"]["time_column"], "time");
  EXPECT_TRUE(slurp(out / "lowpass.csv").find("t_s,lowpass_2000Hz_m_per_s2[axlebox_acceleration]") != std::string::npos);
}

TEST(AnalyzeCli, RunWritesSpectraWithTheDocumentedHeader) {
  const auto& dir = short_run();
  ASSERT_TRUE(fs::exists(dir / "spectra.csv"));
  const Table t = load_table(dir / "spectra.csv");
  ASSERT_GE(t.header.size(), 4u);
  EXPECT_EQ(t.header[0], "band_nominal_Hz");
  EXPECT_EQ(t.header[3], "upper_Hz");
  for (const char* name :
       {"level_dB_re_1_N[contact_force_N[wheel1]]", "level_dB_re_1e-9_m_per_s[wheel_velocity_m_per_s[wheel1]]",
        "level_dB_re_1e-6_m_per_s2[wheel_acceleration_m_per_s2[wheel1]]",
        "level_dB_re_1e-9_m_per_s[rail_velocity_m_per_s[wheel1]]",
        "level_dB_re_1e-6_m_per_s2[rail_acceleration_m_per_s2[wheel1]]",
        "level_dB_re_1e-9_m_per_s[velocity_m_per_s[rail_mid_span]]",
        "level_dB_re_1e-6_m_per_s2[acceleration_m_per_s2[rail_mid_span]]"})
    EXPECT_GE(t.col(name), 0) << name;
  const std::string all = slurp(dir / "spectra.csv");
  EXPECT_NE(all.find("rectangular-window periodogram"), std::string::npos);
  EXPECT_NE(all.find("run.max_frequency"), std::string::npos);
  // Bands from 2/T to max_frequency only.
  const auto summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  const auto& sp = summary["spectra"];
  const double T = sp["duration_s"].get<double>();
  ASSERT_FALSE(t.cols[1].empty());
  EXPECT_GE(t.cols[1].front(), 2.0 / T);
  EXPECT_LE(t.cols[1].back(), 3000.0);
  EXPECT_EQ(sp["bands_Hz"].size(), t.cols[0].size());
  EXPECT_EQ(sp["signals"]["contact_force_N[wheel1]"].size(), t.cols[0].size());
  EXPECT_NEAR(sp["sampling_rate_Hz"].get<double>(), 1.0 / summary["run"]["dt_s"].get<double>(), 1e-6);
}

TEST(AnalyzeCli, AnalyzeOfTheTimeHistoryReproducesTheRunSpectra) {
  const auto& dir = short_run();
  const auto out = scratch_dir("reanalysis");
  const auto r = run_railnoise({"analyze", (dir / "time_history.csv").string(), "--column", "contact_force_N[wheel1]",
                                "--column", "rail_acceleration_m_per_s2[wheel1]", "--out", out.string()});
  ASSERT_EQ(r.rc, 0) << r.output;
  const Table run = load_table(dir / "spectra.csv");
  const Table ana = load_table(out / "bands.csv");
  for (const std::string name : {"level_dB_re_1_N[contact_force_N[wheel1]]",
                                 "level_dB_re_1e-6_m_per_s2[rail_acceleration_m_per_s2[wheel1]]"}) {
    const int cr = run.col(name), ca = ana.col(name);
    ASSERT_GE(cr, 0) << name;
    ASSERT_GE(ca, 0) << name;
    std::size_t compared = 0;
    for (std::size_t i = 0; i < run.cols[0].size(); ++i)
      for (std::size_t j = 0; j < ana.cols[0].size(); ++j)
        if (run.cols[0][i] == ana.cols[0][j]) {
          EXPECT_NEAR(run.cols[cr][i], ana.cols[ca][j], 0.01) << name << " band " << run.cols[0][i];
          ++compared;
        }
    EXPECT_EQ(compared, run.cols[0].size()) << "every band of spectra.csv is in analyze's table";
    EXPECT_GT(compared, 5u);
  }
}

TEST(AnalyzeCli, ParsevalOnTheRunSpectra) {
  // Independent of the band code: the mean square of the column straight from time_history.csv
  // equals the energetic sum of the spectra.csv bands plus the periodogram power outside them.
  const auto& dir = short_run();
  const Table th = load_table(dir / "time_history.csv");
  const Table sp = load_table(dir / "spectra.csv");
  const auto summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  for (const std::string signal : {"rail_acceleration_m_per_s2[wheel1]", "wheel_velocity_m_per_s[wheel1]",
                                   "contact_force_N[wheel1]"}) {
    const int c = th.col(signal);
    ASSERT_GE(c, 0) << signal;
    double ms = 0;
    for (double v : th.cols[c]) ms += v * v;
    ms /= static_cast<double>(th.cols[c].size());
    const auto& pv = summary["spectra"]["parseval"][signal];
    const std::string unit_ref = signal.starts_with("rail_acc") ? "1e-6_m_per_s2" : signal.starts_with("wheel_vel") ? "1e-9_m_per_s" : "1_N";
    const double ref = signal.starts_with("rail_acc") ? 1e-6 : signal.starts_with("wheel_vel") ? 1e-9 : 1.0;
    const int l = sp.col("level_dB_re_" + unit_ref + "[" + signal + "]");
    ASSERT_GE(l, 0) << signal;
    double bands = 0;
    for (double level : sp.cols[l]) bands += ref * ref * std::pow(10.0, level / 10.0);
    const double total = bands + pv["below_bands"].get<double>() + pv["above_bands"].get<double>();
    EXPECT_NEAR(total / ms, 1.0, 1e-4) << signal;  // levels are written to 1e-4 dB
    EXPECT_NEAR(pv["mean_square"].get<double>() / ms, 1.0, 1e-8) << signal;
    EXPECT_GT(bands, 0.0);
  }
}

TEST(AnalyzeCli, BadInputExitsWithCodeTwoAndNamesTheFile) {
  const auto dir = scratch_dir("bad");
  const auto csv = dir / "signal.csv";
  {
    std::ofstream out(csv);
    out << "t_s,a_m_per_s2\n0,1\n0.001,0\n0.002,-1\n0.003,0\n";
  }
  auto r = run_railnoise({"analyze", csv.string(), "--column", "nope", "--out", (dir / "o").string()});
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_NE(r.output.find(csv.string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("unknown column"), std::string::npos) << r.output;
  r = run_railnoise({"analyze", csv.string(), "--lowpass", "2 kg", "--out", (dir / "o").string()});
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_NE(r.output.find("--lowpass"), std::string::npos) << r.output;
  r = run_railnoise({"analyze", csv.string(), "--weighting", "B", "--out", (dir / "o").string()});
  EXPECT_EQ(r.rc, 2) << r.output;
  const auto jitter = dir / "jitter.csv";
  {
    std::ofstream out(jitter);
    out << "t_s,a_m_per_s2\n0,1\n0.001,0\n0.0025,-1\n0.003,0\n";
  }
  r = run_railnoise({"analyze", jitter.string(), "--out", (dir / "o").string()});
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_NE(r.output.find(jitter.string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("non-uniform sampling"), std::string::npos) << r.output;
  const auto wav = dir / "bad.wav";
  {
    std::ofstream out(wav, std::ios::binary);
    out << std::string("RIFF\x24\0\0\0WAVEfmt ", 16);
  }
  r = run_railnoise({"analyze", wav.string(), "--out", (dir / "o").string()});
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_NE(r.output.find(wav.string()), std::string::npos) << r.output;
}

TEST(AnalyzeCli, TwoInputsOfTheSameNameNeverShareAResultsFolder) {
  const auto dir = scratch_dir("collide");
  for (const char* sub : {"a", "b"}) {
    fs::create_directories(dir / sub);
    std::ofstream out(dir / sub / "x.csv");
    out << "t_s,a_m_per_s2\n";
    for (int i = 0; i < 64; ++i) out << i * 1e-3 << "," << (sub[0] == 'a' ? 1.0 : 2.0) * std::sin(0.3 * i) << "\n";
  }
  const fs::path here = fs::current_path();
  fs::current_path(dir);  // the default folder is results/<stem>-analysis, relative to where it runs
  const auto ra = run_railnoise({"analyze", "a/x.csv"});
  const auto rb = run_railnoise({"analyze", "b/x.csv"});
  const auto ra2 = run_railnoise({"analyze", "a/x.csv"});
  fs::current_path(here);
  EXPECT_EQ(ra.rc, 0) << ra.output;
  EXPECT_NE(ra.output.find("results in results/x-analysis/"), std::string::npos) << ra.output;
  EXPECT_EQ(rb.rc, 0) << rb.output;
  EXPECT_NE(rb.output.find("results in results/x-analysis-2/"), std::string::npos) << rb.output;
  EXPECT_NE(ra2.output.find("results in results/x-analysis/"), std::string::npos) << "the same input replaces its own";
  EXPECT_NE(slurp(dir / "results/x-analysis/summary.json").find("\"a/x.csv\""), std::string::npos);
  EXPECT_NE(slurp(dir / "results/x-analysis-2/summary.json").find("\"b/x.csv\""), std::string::npos);
}
