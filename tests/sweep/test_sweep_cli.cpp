// SPDX-License-Identifier: GPL-3.0-or-later
// railnoise sweep and railnoise dakota as a user runs them: the table against the same points run
// one by one with railnoise run, threads, MPI ranks and job-array scripts against the serial
// sweep, a sweep killed (SIGKILL) again and again and resumed, two sweeps into one folder, the
// Dakota driver, and the messages of bad input.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "railnoise/sweep/table.hpp"
#include "../support/railnoise_cli.hpp"

#ifndef RAILNOISE_BINARY
#error "RAILNOISE_BINARY must give the path of the railnoise executable"
#endif

namespace fs = std::filesystem;

namespace {

const std::string kCase = std::string(RAILNOISE_SOURCE_DIR) + "/bench/cases/reference_flat.toml";

using CliResult = railnoise::test_support::CliOutput;
using railnoise::test_support::shell_quote;

CliResult shell(const std::string& cmd) { return railnoise::test_support::run_shell(cmd); }

CliResult run_railnoise(const std::vector<std::string>& args, const std::string& prefix = "") {
  return railnoise::test_support::run_railnoise_cli(args, prefix);
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_text(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / fmt::format("railnoise-sweep-{}-{}", name, getpid());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A study of the benchmark flat case on a short stretch: 2 speeds x 2 flat lengths.
const char* kStudy = R"(name = "flat_speed"
case = "{case}"
[set]
"run.travel_distance" = "{travel}"
"run.start_position" = "-0.6 m"
[[vary]]
key = "run.speed"
values = {speeds}
[[vary]]
key = "vehicle.flats[0].length"
values = ["20 mm", "40 mm"]
[[fit]]
parameter = "run.speed"
unit = "km/h"
)";

fs::path write_study(const fs::path& dir, const std::string& travel = "1.2 m",
                     const std::string& speeds = R"(["80 km/h", "120 km/h"])") {
  std::string s = kStudy;
  s.replace(s.find("{case}"), 6, kCase);
  s.replace(s.find("{travel}"), 8, travel);
  s.replace(s.find("{speeds}"), 8, speeds);
  write_text(dir / "study.toml", s);
  return dir / "study.toml";
}

// A tidy table: one header line, then rows of as many cells as the header (RFC 4180 quoting),
// no comments, no blank lines.
void expect_tidy(const std::string& csv, const std::string& name) {
  std::istringstream in(csv);
  std::size_t width = 0, rows = 0;
  for (std::string line; std::getline(in, line); ++rows) {
    ASSERT_FALSE(line.empty() || line[0] == '#') << name << " line " << rows + 1 << ": " << line;
    std::size_t cells = 1;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      if (c == ',' && !quoted) ++cells;
    }
    if (rows == 0) width = cells;
    EXPECT_EQ(cells, width) << name << " line " << rows + 1 << ": " << line;
  }
  EXPECT_GE(rows, 2u) << name;
}

// `railnoise sweep STUDY --out OUT --jobs 1` in a child process (output to /dev/null); its pid.
pid_t start_sweep(const fs::path& study, const fs::path& out) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int devnull = open("/dev/null", O_WRONLY);
    dup2(devnull, 1);
    dup2(devnull, 2);
    execl(RAILNOISE_BINARY, RAILNOISE_BINARY, "sweep", study.c_str(), "--out", out.c_str(), "--jobs", "1",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// summary.json without the wall times (the one thing that differs between two runs).
nlohmann::json summary_without_times(const fs::path& p) {
  auto j = nlohmann::json::parse(read_text(p));
  j["run"].erase("wall_time_s");
  return j;
}

}  // namespace

TEST(SweepCli, TableEqualsThePointsRunOneByOne) {
  const fs::path d = fresh_dir("one-by-one");
  const fs::path study = write_study(d);
  const auto r = run_railnoise({"sweep", study.string(), "--out", (d / "sweep").string(), "--jobs", "2"});
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("sweep: 4 point(s): 4 ran, 0 reused, 0 failed"), std::string::npos) << r.output;
  const auto manifest = nlohmann::json::parse(read_text(d / "sweep" / "sweep_manifest.json"));
  ASSERT_EQ(manifest["points"].size(), 4u);
  for (const auto& p : manifest["points"]) {
    std::vector<std::string> args = {"run", kCase, "--quiet", "--out", (d / "run").string(), "--set"};
    for (const auto& o : p["overrides"]) args.push_back(o.get<std::string>());
    const auto run = run_railnoise(args);
    ASSERT_EQ(run.rc, 0) << run.output;
    const fs::path point = d / "sweep" / "points" / p["id"].get<std::string>();
    EXPECT_EQ(summary_without_times(point / "summary.json"), summary_without_times(d / "run" / "summary.json"))
        << p["id"];
    EXPECT_EQ(read_text(point / "spectra.csv"), read_text(d / "run" / "spectra.csv"));
    // The table's row holds the run's figures, bit for bit (shortest round-trip decimal).
    const auto figures = railnoise::sweep::summary_figures(read_text(d / "run" / "summary.json"), "summary.json");
    const std::string table = read_text(d / "sweep" / "sweep.csv");
    const std::string id = p["id"].get<std::string>();
    const std::string line = table.substr(table.find(id + ","), table.find('\n', table.find(id + ",")) - table.find(id + ","));
    for (const auto& [name, value] : figures) EXPECT_NE(line.find(fmt::format(",{}", value)), std::string::npos) << name;
  }
  expect_tidy(read_text(d / "sweep" / "sweep.csv"), "sweep.csv");
  expect_tidy(read_text(d / "sweep" / "sweep_fits.csv"), "sweep_fits.csv");
  // One thread gives the same table as two.
  const auto serial = run_railnoise({"sweep", study.string(), "--out", (d / "serial").string(), "--jobs", "1", "--quiet"});
  ASSERT_EQ(serial.rc, 0) << serial.output;
  EXPECT_EQ(read_text(d / "serial" / "sweep.csv"), read_text(d / "sweep" / "sweep.csv"));
  EXPECT_EQ(read_text(d / "serial" / "sweep_fits.csv"), read_text(d / "sweep" / "sweep_fits.csv"));
  fs::remove_all(d);
}

TEST(SweepCli, KilledAgainAndAgainTheResumedSweepEqualsAnUninterruptedOne) {
  const fs::path d = fresh_dir("killed");
  const fs::path study = write_study(d, "8 m", R"(["60 km/h", "80 km/h", "100 km/h", "120 km/h"])");
  const auto whole = run_railnoise({"sweep", study.string(), "--out", (d / "whole").string(), "--jobs", "1", "--quiet"});
  ASSERT_EQ(whole.rc, 0) << whole.output;
  const fs::path out = d / "killed";
  // SIGKILL at fixed, uneven moments (ms): inside a point's run, while it writes, between points.
  int kills = 0;
  for (int delay_ms : {150, 380, 90, 620, 260, 510}) {
    const pid_t pid = start_sweep(study, out);
    ASSERT_GE(pid, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    kills += kill(pid, SIGKILL) == 0;
    int status = 0;
    waitpid(pid, &status, 0);
  }
  EXPECT_GE(kills, 3);
  const auto resumed = run_railnoise({"sweep", study.string(), "--out", out.string(), "--jobs", "1"});
  ASSERT_EQ(resumed.rc, 0) << resumed.output;
  EXPECT_EQ(read_text(out / "sweep.csv"), read_text(d / "whole" / "sweep.csv"));
  EXPECT_EQ(read_text(out / "sweep_fits.csv"), read_text(d / "whole" / "sweep_fits.csv"));
  // No staging folder of a killed write is taken for a point.
  for (const auto& e : fs::directory_iterator(out / "points"))
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << e.path();
  fs::remove_all(d);
}

TEST(SweepCli, DamagedOrChangedPointsRunAgain) {
  const fs::path d = fresh_dir("damaged");
  const fs::path study = write_study(d);
  const std::string out = (d / "s").string();
  ASSERT_EQ(run_railnoise({"sweep", study.string(), "--out", out, "--quiet"}).rc, 0);
  const std::string table = read_text(d / "s" / "sweep.csv");
  write_text(d / "s" / "points" / "point_0002" / "summary.json", "{}");
  fs::remove(d / "s" / "points" / "point_0003.json");
  const auto r = run_railnoise({"sweep", study.string(), "--out", out});
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("point_0002 runs again: its files do not match their checksums"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("2 ran, 2 reused"), std::string::npos) << r.output;
  EXPECT_EQ(read_text(d / "s" / "sweep.csv"), table);
  fs::remove_all(d);
}

TEST(SweepCli, TwoSweepsIntoOneFolderRefuse) {
  const fs::path d = fresh_dir("two");
  const fs::path study = write_study(d, "8 m", R"(["60 km/h", "80 km/h"])");
  const pid_t pid = start_sweep(study, d / "s");
  ASSERT_GE(pid, 0);
  // Wait until the first sweep holds its folder (its points folder exists), then start a second.
  for (int i = 0; i < 200 && !fs::exists(d / "s" / "points"); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const auto second = run_railnoise({"sweep", study.string(), "--out", (d / "s").string()});
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  EXPECT_EQ(second.rc, 4) << second.output;
  EXPECT_NE(second.output.find("another railnoise run (process "), std::string::npos) << second.output;
  fs::remove_all(d);
}

TEST(SweepCli, MpiRanksGiveTheSerialTable) {
  if (shell("command -v mpirun").rc != 0) GTEST_SKIP() << "mpirun not installed (scripts/install-deps.sh installs it)";
  const fs::path d = fresh_dir("mpi");
  const fs::path study = write_study(d);
  ASSERT_EQ(run_railnoise({"sweep", study.string(), "--out", (d / "serial").string(), "--jobs", "1", "--quiet"}).rc, 0);
  const auto r = run_railnoise({"sweep", study.string(), "--out", (d / "mpi").string()},
                           "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 "
                           "mpirun --oversubscribe -np 3 ");
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("sweep over 3 MPI ranks"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("done on rank"), std::string::npos) << r.output;  // the workers ran points
  EXPECT_EQ(read_text(d / "mpi" / "sweep.csv"), read_text(d / "serial" / "sweep.csv"));
  fs::remove_all(d);
}

TEST(SweepCli, SlurmArrayScriptsRunTaskByTaskThenCollect) {
  const fs::path d = fresh_dir("slurm");
  const fs::path study = write_study(d);
  const std::string out = (d / "s").string();
  const auto e = run_railnoise({"sweep", study.string(), "--out", out, "--emit", "slurm-array"});
  ASSERT_EQ(e.rc, 0) << e.output;
  EXPECT_NE(e.output.find("sbatch --dependency=afterany:$jid sweep_collect.slurm"), std::string::npos) << e.output;
  const std::string script = read_text(d / "s" / "sweep.slurm");
  EXPECT_NE(script.find("#SBATCH --array=1-4"), std::string::npos) << script;
  // What Slurm does: each task with its SLURM_ARRAY_TASK_ID (here one after the other), then the
  // collecting job, which reuses all four points.
  for (int task = 1; task <= 4; ++task) {
    const auto t = shell(fmt::format("SLURM_ARRAY_TASK_ID={} bash {}", task, shell_quote(out + "/sweep.slurm")));
    ASSERT_EQ(t.rc, 0) << t.output;
  }
  EXPECT_FALSE(fs::exists(d / "s" / "sweep.csv"));  // tasks write no tables
  const auto c = shell("bash " + shell_quote(out + "/sweep_collect.slurm"));
  ASSERT_EQ(c.rc, 0) << c.output;
  EXPECT_NE(c.output.find("0 ran, 4 reused"), std::string::npos) << c.output;
  ASSERT_EQ(run_railnoise({"sweep", study.string(), "--out", (d / "serial").string(), "--quiet"}).rc, 0);
  EXPECT_EQ(read_text(d / "s" / "sweep.csv"), read_text(d / "serial" / "sweep.csv"));
  fs::remove_all(d);
}

TEST(SweepCli, DakotaDriverWritesTheRunsFigures) {
  const fs::path d = fresh_dir("dakota");
  write_text(d / "study.toml", "case = \"" + kCase + "\"\ndirectory = \"" + (d / "evals").string() +
                                   "\"\n[set]\n\"run.travel_distance\" = \"1.2 m\"\n\"run.start_position\" = \"-0.6 m\"\n"
                                   "[dakota.variables]\nflat = { key = \"vehicle.flats[0].length\", unit = \"mm\" }\n"
                                   "[dakota.responses]\npeak = \"peak_contact_force_N[wheel1]\"\n");
  write_text(d / "params.in", "   1 variables\n   2.500000000000000e+01 flat\n   1 functions\n   1 ASV_1:peak\n"
                              "   1 derivative_variables\n   1 DVV_1:flat\n   0 analysis_components\n   3 eval_id\n");
  const auto r = run_railnoise({"dakota", (d / "study.toml").string(), (d / "params.in").string(), (d / "results.out").string()});
  ASSERT_EQ(r.rc, 0) << r.output;
  const auto run = run_railnoise({"run", kCase, "--quiet", "--out", (d / "run").string(), "--set",
                              "run.travel_distance=\"1.2 m\"", "run.start_position=\"-0.6 m\"",
                              "vehicle.flats[0].length=\"2.500000000000000e+01 mm\""});
  ASSERT_EQ(run.rc, 0) << run.output;
  const auto j = nlohmann::json::parse(read_text(d / "run" / "summary.json"));
  EXPECT_EQ(read_text(d / "results.out"),
            fmt::format("{:.17e} peak\n", j["wheels"][0]["peak_contact_force_N"].get<double>()));
  EXPECT_TRUE(fs::exists(d / "evals" / "points" / "dakota_3" / "summary.json"));
  // Gradients are Dakota's to estimate; an unmapped variable is named.
  write_text(d / "grad.in", "1 variables\n25 flat\n1 functions\n3 ASV_1:peak\n0 derivative_variables\n"
                            "0 analysis_components\n4 eval_id\n");
  auto g = run_railnoise({"dakota", (d / "study.toml").string(), (d / "grad.in").string(), (d / "r2.out").string()});
  EXPECT_EQ(g.rc, 2);
  EXPECT_NE(g.output.find("railnoise gives function values only"), std::string::npos) << g.output;
  write_text(d / "bad.in", "1 variables\n25 flat_len\n1 functions\n1 ASV_1:peak\n0 derivative_variables\n"
                           "0 analysis_components\n5 eval_id\n");
  g = run_railnoise({"dakota", (d / "study.toml").string(), (d / "bad.in").string(), (d / "r3.out").string()});
  EXPECT_EQ(g.rc, 2);
  EXPECT_NE(g.output.find("Dakota variable flat_len is not mapped"), std::string::npos) << g.output;
  fs::remove_all(d);
}

TEST(SweepCli, BadPointsAreFoundBeforeAnythingRuns) {
  const fs::path d = fresh_dir("bad");
  write_text(d / "study.toml", "case = \"" + kCase + "\"\n[[vary]]\nkey = \"vehicle.flats[0].length\"\n"
                                   "values = [\"20 mm\", \"-5 mm\", \"-6 mm\"]\n");
  const auto r = run_railnoise({"sweep", (d / "study.toml").string(), "--out", (d / "s").string()});
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_NE(r.output.find("point_0002 (vehicle.flats[0].length = -5 mm): "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("point_0003 (vehicle.flats[0].length = -6 mm): "), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "s" / "points"));
  write_text(d / "other" / "notes.txt", "");
  fs::create_directories(d / "other");
  write_text(d / "other" / "notes.txt", "mine");
  write_text(d / "ok.toml", "case = \"" + kCase + "\"\n[[vary]]\nkey = \"run.speed\"\nvalues = [\"50 km/h\"]\n");
  const auto o = run_railnoise({"sweep", (d / "ok.toml").string(), "--out", (d / "other").string()});
  EXPECT_EQ(o.rc, 4);
  EXPECT_NE(o.output.find("holds files that are not a railnoise sweep's"), std::string::npos) << o.output;
  fs::remove_all(d);
}

namespace {

// mean, ci_low, ci_high of a figure in sweep_statistics.csv.
std::array<double, 3> statistic(const fs::path& csv, const std::string& figure) {
  std::istringstream in(read_text(csv));
  for (std::string line; std::getline(in, line);) {
    if (line.find("," + figure + ",") == std::string::npos) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    return {std::stod(cells[3]), std::stod(cells[5]), std::stod(cells[6])};
  }
  ADD_FAILURE() << figure << " not in " << csv;
  return {0, 0, 0};
}

}  // namespace

TEST(SweepCli, MonteCarloMeanOf16SeedsHoldsThe64SeedMeanInItsInterval) {
  const fs::path d = fresh_dir("monte-carlo");
  const std::string body = "case = \"wheel_flat_150kmh\"\n[set]\n\"run.travel_distance\" = \"1.2 m\"\n"
                           "\"vehicle.flats\" = []\n\"track.roughness\" = \"iso3095\"\n"
                           "\"sound.compare_without_flats\" = false\n[monte_carlo]\nrealisations = ";
  write_text(d / "mc16.toml", body + "16\n");
  write_text(d / "mc64.toml", body + "64\n");
  const std::string out = (d / "mc").string();
  const auto r16 = run_railnoise({"sweep", (d / "mc16.toml").string(), "--out", out, "--quiet"});
  ASSERT_EQ(r16.rc, 0) << r16.output;
  const std::string figure = "LAeq_dBA[iso3095_7.5m_1.2m/efficiency]";
  const auto s16 = statistic(d / "mc" / "sweep_statistics.csv", figure);
  // The 64-seed study shares its first 16 points (seeds 1..16) with the 16-seed one: reused.
  const auto r64 = run_railnoise({"sweep", (d / "mc64.toml").string(), "--out", out, "--quiet"});
  ASSERT_EQ(r64.rc, 0) << r64.output;
  EXPECT_NE(r64.output.find("48 ran, 16 reused"), std::string::npos) << r64.output;
  const auto s64 = statistic(d / "mc" / "sweep_statistics.csv", figure);
  // The seeds spread L_Aeq (roughness phases differ), and the 16-seed 95 % interval of the mean
  // holds the 64-seed mean; the 64-seed interval is about half as wide (1/sqrt(n)).
  EXPECT_GT(s16[2] - s16[1], 0.05);
  EXPECT_GE(s64[0], s16[1]);
  EXPECT_LE(s64[0], s16[2]);
  EXPECT_NEAR((s64[2] - s64[1]) / (s16[2] - s16[1]), 0.5, 0.2);
  std::printf("L_Aeq over 16 seeds: %.2f dB(A), 95 %% CI [%.2f, %.2f]; over 64: %.2f [%.2f, %.2f]\n", s16[0], s16[1],
              s16[2], s64[0], s64[1], s64[2]);
  fs::remove_all(d);
}

TEST(SweepCli, SpeedStudyTablesAreTidy) {
  const fs::path d = fresh_dir("speed-study");
  const auto r = run_railnoise({"run", "urban_rolling_noise", "--quiet", "--out", (d / "s").string(), "--set",
                                "run.domain=\"frequency\""});
  ASSERT_EQ(r.rc, 0) << r.output;
  expect_tidy(read_text(d / "s" / "speed_study.csv"), "speed_study.csv");
  expect_tidy(read_text(d / "s" / "speed_study_fits.csv"), "speed_study_fits.csv");
  EXPECT_EQ(read_text(d / "s" / "speed_study_fits.csv").rfind("receiver,model,fit,a_dB,slope,rms_residual_dB\n", 0), 0u);
  fs::remove_all(d);
}

TEST(SweepCli, EveryBundledStudyChecks) {
  int studies = 0;
  for (const auto& e : fs::directory_iterator(fs::path(RAILNOISE_SOURCE_DIR) / "studies")) {
    if (e.path().extension() != ".toml") continue;
    ++studies;
    const auto r = run_railnoise({"sweep", e.path().stem().string(), "--check"});
    EXPECT_EQ(r.rc, 0) << e.path() << "\n" << r.output;
    EXPECT_NE(r.output.find(": ok ("), std::string::npos) << r.output;
  }
  EXPECT_GE(studies, 6);
}

// Found while writing the Monte-Carlo check: the benchmark case's custom rail with sound on failed
// at the sound stage, after the whole time loop. check (and so a sweep's point check) finds it.
TEST(SweepCli, CustomRailWithSoundNeedsItsWidthsBeforeTheRun) {
  const auto r = run_railnoise({"check", kCase, "--set", "sound.enabled=true"});
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_NE(r.output.find("track.rail.head_width: a custom rail section with sound.enabled needs the rail's "
                          "head and foot width"), std::string::npos) << r.output;
  const auto ok = run_railnoise({"check", kCase, "--set", "sound.enabled=true", "track.rail.head_width=\"70 mm\"",
                                 "track.rail.foot_width=\"140 mm\""});
  EXPECT_EQ(ok.rc, 0) << ok.output;
}

// run.speeds is a sweep of run.speed: the speed study's folders and the sweep's points agree.
TEST(SweepCli, SpeedStudyEqualsTheSweepOfRunSpeed) {
  const fs::path d = fresh_dir("speeds");
  const auto st = run_railnoise({"run", "urban_rolling_noise", "--quiet", "--out", (d / "study").string(), "--set",
                                 "run.domain=\"frequency\""});
  ASSERT_EQ(st.rc, 0) << st.output;
  write_text(d / "s.toml", "case = \"urban_rolling_noise\"\n[set]\n\"run.speeds\" = []\n\"run.domain\" = \"frequency\"\n"
                           "[[vary]]\nkey = \"run.speed\"\nvalues = [\"120 km/h\", \"140 km/h\", \"160 km/h\", \"200 km/h\"]\n");
  const auto sw = run_railnoise({"sweep", (d / "s.toml").string(), "--out", (d / "sweep").string(), "--quiet"});
  ASSERT_EQ(sw.rc, 0) << sw.output;
  const char* folders[] = {"speed_120kmh", "speed_140kmh", "speed_160kmh", "speed_200kmh"};
  for (int i = 0; i < 4; ++i)
    EXPECT_EQ(summary_without_times(d / "study" / folders[i] / "summary.json"),
              summary_without_times(d / "sweep" / "points" / fmt::format("point_{:04d}", i + 1) / "summary.json"))
        << folders[i];
  fs::remove_all(d);
}

// A bundled study as shipped: seed 001's number of flats on the wagon's pass-by. n equal impacts
// per revolution, each dying out before the next, add energetically: L(n) = L(1) + 10 lg n.
TEST(SweepCli, NumberOfFlatsStudyAddsTheImpactsEnergetically) {
  const fs::path d = fresh_dir("number-of-flats");
  const auto r = run_railnoise({"sweep", "number_of_flats", "--out", (d / "s").string(), "--quiet"});
  ASSERT_EQ(r.rc, 0) << r.output;
  std::istringstream in(read_text(d / "s" / "sweep.csv"));
  std::string header;
  std::getline(in, header);
  std::vector<std::string> names;
  std::stringstream hs(header);
  for (std::string c; std::getline(hs, c, ',');) names.push_back(c);
  const auto col = std::find(names.begin(), names.end(), "passby_LpAeq_Tp_dBA[iso3095_7.5m_1.2m/efficiency]");
  ASSERT_NE(col, names.end()) << header;
  std::vector<double> L;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    L.push_back(std::stod(cells[static_cast<std::size_t>(col - names.begin())]));
  }
  ASSERT_EQ(L.size(), 4u);
  for (int n = 2; n <= 4; ++n) {
    EXPECT_GT(L[n - 1], L[n - 2]) << n << " flats";  // seed 001 §5.3: louder with more flats
    EXPECT_NEAR(L[n - 1] - L[0], 10 * std::log10(n), 1.0) << n << " flats";
  }
  std::printf("pass-by L_pAeq,Tp for 1..4 flats: %.2f %.2f %.2f %.2f dB(A)\n", L[0], L[1], L[2], L[3]);
  fs::remove_all(d);
}

// No input is silently ignored: the study's tables a command does not use, and the options a form
// of railnoise sweep does not use, are named in a warning.
TEST(SweepCli, UnusedTablesAndOptionsAreNamed) {
  const fs::path d = fresh_dir("unused");
  write_text(d / "s.toml", "case = \"" + kCase + "\"\n[[vary]]\nkey = \"run.speed\"\nvalues = [\"50 km/h\"]\n"
                           "[dakota.variables]\nv = { key = \"run.speed\" }\n[dakota.responses]\nr = \"x\"\n");
  auto r = run_railnoise({"sweep", (d / "s.toml").string(), "--check", "--jobs", "2"});
  EXPECT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("warning: --check does not use --jobs"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[dakota] is used by railnoise dakota only"), std::string::npos) << r.output;
  write_text(d / "p.in", "1 variables\n60 v\n1 functions\n1 ASV_1:r\n0 derivative_variables\n"
                         "0 analysis_components\n1 eval_id\n");
  r = run_railnoise({"dakota", (d / "s.toml").string(), (d / "p.in").string(), (d / "r.out").string()});
  EXPECT_NE(r.output.find("railnoise dakota runs the point Dakota gives and does not use [[vary]]"),
            std::string::npos) << r.output;
  fs::remove_all(d);
}

// A sweep's points leave out report.html, the VTK files and the WAVs (7 MB a point otherwise)
// unless the study asks for them; the sweep's own folder has its report, and the sweep says so.
TEST(SweepCli, PointsLeaveOutTheReportVtkAndWavUnlessTheStudyAsks) {
  const fs::path d = fresh_dir("point-outputs");
  const fs::path study = write_study(d, "0.6 m", R"(["80 km/h"])");
  auto r = run_railnoise({"sweep", study.string(), "--out", (d / "out").string(), "--jobs", "1"});
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_TRUE(fs::exists(d / "out" / "report.html"));
  EXPECT_FALSE(fs::exists(d / "out" / "points" / "point_0001" / "report.html"));
  EXPECT_NE(r.output.find("the points have no report.html, VTK or WAV files (output.report, output.vtk, "
                          "output.passby_wav off in every point; ask for them in the study's [set]"),
            std::string::npos)
      << r.output;
  std::string text = read_text(study);
  text.replace(text.find("[set]\n"), 6, "[set]\n\"output.report\" = true\n");
  write_text(study, text);
  r = run_railnoise({"sweep", study.string(), "--out", (d / "asked").string(), "--jobs", "1"});
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_TRUE(fs::exists(d / "asked" / "points" / "point_0001" / "report.html"));
  EXPECT_NE(r.output.find("(output.vtk, output.passby_wav off in every point"), std::string::npos) << r.output;
}
