// SPDX-License-Identifier: GPL-3.0-or-later
// The points of a speed study on several threads (run.threads): the same study and the same files
// as one point after the other, the callbacks one at a time with the progress in speed order, the
// error of the first failing point with the points before it kept, and run.threads checked.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "railnoise/config/case_io.hpp"
#include "railnoise/pipeline/pipeline.hpp"

namespace fs = std::filesystem;
using namespace railnoise;

namespace {

struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / ("railnoise_threads_" + std::to_string(::getpid()) + "_" + name)) {
    clear();
  }
  ~TempDir() { clear(); }
  void clear() const {
    std::error_code ec;
    fs::remove_all(path, ec);
    fs::remove_all(path.string() + ".incomplete", ec);
  }
};

// The urban study, short (0.6 m, valid to 2 kHz: about a second a point), at four speeds.
config::Case short_study(const std::string& threads) {
  return config::read_case_file(
      std::string(RAILNOISE_SOURCE_DIR) + "/cases/urban_rolling_noise.toml",
      {"run.travel_distance=\"0.6 m\"", "run.max_frequency=\"2 kHz\"", "run.threads=" + threads});
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every file under root by its relative path; the lines that legitimately differ dropped: the
// wall times, and the echo of run.threads itself.
std::map<std::string, std::string> files_of(const fs::path& root) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file()) continue;
    std::istringstream in(read_text(e.path()));
    std::string line, kept;
    while (std::getline(in, line))
      if (line.find("wall_time_s") == std::string::npos && line.rfind("threads = ", 0) != 0) kept += line + "\n";
    out[fs::relative(e.path(), root).string()] = kept;
  }
  return out;
}

}  // namespace

TEST(SpeedStudyThreads, TheParallelStudyIsTheSerialOne) {
  const TempDir serial("serial"), parallel("parallel");
  const auto one = pipeline::run_speed_study(short_study("1"), serial.path.string());
  const auto four = pipeline::run_speed_study(short_study("4"), parallel.path.string());
  EXPECT_EQ(study::speed_study_csv(one), study::speed_study_csv(four));
  EXPECT_EQ(study::speed_study_json(one), study::speed_study_json(four));
  ASSERT_EQ(one.points.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(one.points[i].peak_force_N, four.points[i].peak_force_N);
  const auto a = files_of(serial.path), b = files_of(parallel.path);
  EXPECT_GE(a.size(), 4u * 5u);
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, text] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    // report.html is made from the files compared here; it names its folder and the wall time.
    if (fs::path(name).filename() == "report.html") continue;
    EXPECT_TRUE(text == b.at(name)) << name << " differs between run.threads = 1 and 4";
  }
}

TEST(SpeedStudyThreads, CallbacksComeOneAtATimeAndTheProgressInSpeedOrder) {
  std::atomic<int> inside{0};
  int most = 0;
  std::vector<std::pair<double, double>> reports;  // (fraction, simulated time)
  std::vector<std::string> messages;
  pipeline::RunOptions o;
  auto enter = [&] {
    most = std::max(most, ++inside);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));  // room for an overlap, were there one
  };
  o.progress = [&](double f, double t, double) {
    enter();
    reports.emplace_back(f, t);
    --inside;
  };
  o.message = [&](const std::string& m) {
    enter();
    messages.push_back(m);
    --inside;
  };
  o.geometry_progress = [&](double) {
    enter();
    --inside;
  };
  const auto st = pipeline::run_speed_study(short_study("2"), "", o);
  EXPECT_EQ(most, 1) << "two callbacks at once";
  // Each point announced once, and how many run at a time.
  const std::regex point(R"(speed study: \d+\.\d km/h)");
  EXPECT_EQ(std::count_if(messages.begin(), messages.end(),
                          [&](const std::string& m) { return std::regex_match(m, point); }),
            4);
  EXPECT_NE(std::find(messages.begin(), messages.end(), "speed study: 4 points, 2 at a time (run.threads = 2)"),
            messages.end());
  // Each point's reports rise to 1.0, the points one after the other: 120, 140, 160, 200 km/h,
  // whose runs simulate 0.6 m / V.
  std::vector<double> ends;
  for (std::size_t k = 0; k < reports.size(); ++k) {
    if (k > 0 && reports[k - 1].first < 1.0) {
      EXPECT_GT(reports[k].first, reports[k - 1].first) << k;
    }
    if (reports[k].first == 1.0) ends.push_back(reports[k].second);
  }
  ASSERT_EQ(ends.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_NEAR(ends[i], 0.6 / st.points[i].speed_m_per_s, 3e-5) << "point " << i;
}

TEST(SpeedStudyThreads, TheFirstFailingPointIsReportedAndThePointsBeforeItKept) {
  // 160 km/h fails once built (while 140 or 200 km/h may be running): the error is its own, the
  // 120 and 140 km/h points are kept, 200 km/h is not (it would not have run one after the other).
  const TempDir dir("failing");
  pipeline::RunOptions o;
  o.built = [](const pipeline::Model& m) {
    if (std::abs(m.resolved.run.speed_m_per_s * 3.6 - 160) < 1e-9)
      throw InputError(Diagnostic{"", 0, 0, "vehicle", "", "made to fail by the test"});
  };
  try {
    pipeline::run_speed_study(short_study("2"), dir.path.string(), o);
    FAIL() << "the study did not fail";
  } catch (const ResourceError&) {
    FAIL() << "an InputError became a ResourceError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("speed study, point 160 km/h: made to fail by the test"), std::string::npos) << what;
    EXPECT_NE(what.find("the 2 finished point(s) are kept in"), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(dir.path));
  const fs::path kept = dir.path.string() + ".incomplete";
  EXPECT_TRUE(fs::exists(kept / "speed_120kmh" / "summary.json"));
  EXPECT_TRUE(fs::exists(kept / "speed_140kmh" / "summary.json"));
  EXPECT_FALSE(fs::exists(kept / "speed_160kmh"));
  EXPECT_FALSE(fs::exists(kept / "speed_200kmh"));
  const auto status = nlohmann::json::parse(read_text(kept / "study_status.json"));
  EXPECT_EQ(status["finished_km_per_h"], nlohmann::json::array({120.0, 140.0}));
  EXPECT_EQ(status["failed_km_per_h"].get<double>(), 160.0);
  EXPECT_EQ(status["rerun_the_rest"].get<std::string>(), "--set 'run.speeds=[\"160 km/h\", \"200 km/h\"]'");
}

TEST(SpeedStudyThreads, AnExceptionFromACallbackLeavesTheStudy) {
  pipeline::RunOptions o;
  o.progress = [](double f, double, double) {
    if (f > 0.3) throw std::runtime_error("stopped by the caller");
  };
  EXPECT_THROW(
      {
        try {
          pipeline::run_speed_study(short_study("2"), "", o);
        } catch (const std::runtime_error& e) {
          EXPECT_STREQ(e.what(), "stopped by the caller");
          throw;
        }
      },
      std::runtime_error);
}

TEST(SpeedStudyThreads, TheMemoryBudgetLimitsThePointsAtATime) {
  // A budget for one and a half of the largest point (120 km/h): one point at a time, and a note.
  config::Case slowest = short_study("auto");
  slowest.run.speeds_m_per_s.clear();
  slowest.run.speed_m_per_s = 120 / 3.6;
  const double each = pipeline::build(slowest).estimate.memory_bytes;
  config::Case c = short_study("2");
  c.run.max_memory = fmt::format("{:.0f} B", 1.5 * each);
  std::vector<std::string> messages;
  pipeline::RunOptions o;
  o.message = [&](const std::string& m) { messages.push_back(m); };
  EXPECT_EQ(pipeline::run_speed_study(c, "", o).points.size(), 4u);
  EXPECT_TRUE(std::any_of(messages.begin(), messages.end(), [](const std::string& m) {
    return m.find("speed study: 1 point(s) at a time, not 2") != std::string::npos &&
           m.find("run.max_memory") != std::string::npos;
  })) << fmt::format("{}", fmt::join(messages, "\n"));
}

TEST(SpeedStudyThreads, RunThreadsIsAWholeNumberFromOneOrAuto) {
  const std::string file = std::string(RAILNOISE_SOURCE_DIR) + "/cases/urban_rolling_noise.toml";
  for (const std::string bad : {"0", "-2", "2000", "\"many\"", "true"}) {
    try {
      config::read_case_file(file, {"run.threads=" + bad});
      ADD_FAILURE() << "run.threads = " << bad << " was read";
    } catch (const InputError& e) {
      ASSERT_FALSE(e.diagnostics().empty());
      EXPECT_EQ(e.diagnostics()[0].key, "run.threads") << bad << ": " << e.what();
    }
  }
  try {
    pipeline::run_speed_study(short_study("2.5"), "");
    ADD_FAILURE() << "run.threads = 2.5 ran";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().at(0).key, "run.threads") << e.what();
    EXPECT_NE(std::string(e.what()).find("whole number"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(short_study("auto").run.threads.has_value());
  EXPECT_EQ(short_study("3").run.threads.value_or(0), 3.0);
}

// railnoise check finds a fractional run.threads before anything runs; a single run warns that
// it does not use run.threads.
TEST(SpeedStudyThreads, CheckRefusesAFractionAndASingleRunWarnsThatItIgnoresThreads) {
  const auto problems = pipeline::check(short_study("2.5"));
  ASSERT_FALSE(problems.empty());
  EXPECT_EQ(problems[0].key, "run.threads");
  EXPECT_NE(problems[0].rule.find("whole number"), std::string::npos) << problems[0].rule;

  const std::string file = std::string(RAILNOISE_SOURCE_DIR) + "/cases/wheel_flat_150kmh.toml";
  std::vector<std::string> warnings;
  EXPECT_TRUE(pipeline::check(config::read_case_file(file, {"run.threads=2", "run.travel_distance=0.05"}), &warnings)
                  .empty());
  const bool named = std::any_of(warnings.begin(), warnings.end(), [](const std::string& w) {
    return w.find("run.threads is used by a speed study (run.speeds) only") != std::string::npos;
  });
  EXPECT_TRUE(named) << fmt::format("{}", fmt::join(warnings, "\n"));
}
