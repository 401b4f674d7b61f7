// SPDX-License-Identifier: GPL-3.0-or-later
// passby.wav of every bundled case, measured as a user would (`railnoise analyze FILE --weighting A
// --calibration FS`, FS from passby_wav.json): L_Aeq within 0.5 dB of the reported figure, the
// third-octave bands 100 Hz – 5 kHz within 1 dB of the run's spectrum; the clack of a flat repeats
// with the wheel's revolution (emission times C / V apart), a joint's with each axle; bad keys.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <cstdio>
#include <sstream>
#include <unistd.h>

#include "railnoise/auralisation/synthesis.hpp"
#include "railnoise/config/case_io.hpp"
#include "railnoise/pipeline/auralise.hpp"
#include "../support/railnoise_cli.hpp"
#include "railnoise/acoustics/sources/air.hpp"

namespace fs = std::filesystem;
using railnoise::test_support::run_railnoise_cli;
using nlohmann::json;

namespace {

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("railnoise_wav_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

std::vector<std::vector<std::string>> csv_rows(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& prefix) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i].rfind(prefix, 0) == 0) return i;
  ADD_FAILURE() << "no column " << prefix;
  return 0;
}

// What `railnoise analyze` measured of one WAV: L_Aeq and the A-weighted band levels.
struct Measured {
  double LAeq = 0;
  std::map<std::string, double> bands_dBA;
};

Measured analyze(const fs::path& wav, double full_scale) {
  const fs::path out = wav.parent_path() / (wav.stem().string() + "-analysis");
  const auto r = run_railnoise_cli({"analyze", wav.string(), "--weighting", "A", "--calibration",
                                    std::to_string(full_scale), "--out", out.string()});
  EXPECT_EQ(r.rc, 0) << r.output;
  Measured m;
  const auto levels = csv_rows(out / "levels.csv");
  m.LAeq = std::stod(levels.at(1).at(column(levels[0], "L_Aeq_dB")));
  const auto bands = csv_rows(out / "bands.csv");
  for (std::size_t i = 1; i < bands.size(); ++i) m.bands_dBA[bands[i][0]] = std::stod(bands[i].back());
  return m;
}

// The run's A-weighted band levels at a receiver: sound.csv (model efficiency, total) or
// passby_spectra.csv (L_pAeq,Tp).
std::map<std::string, double> reported_bands(const fs::path& dir, const std::string& receiver, bool passby) {
  std::map<std::string, double> out;
  const auto rows = csv_rows(dir / (passby ? "passby_spectra.csv" : "sound.csv"));
  const auto& h = rows.at(0);
  const std::size_t rec = column(h, "receiver"), model = column(h, "model"), band = column(h, "band_nominal_Hz");
  const std::size_t level = column(h, passby ? "LpAeq_Tp_dBA" : "LpA_dBA");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i][rec] != receiver || rows[i][model] != "efficiency") continue;
    if (!passby && rows[i][column(h, "component")] != "total") continue;
    out[rows[i][band]] = std::stod(rows[i][level]);
  }
  return out;
}

double reported_LAeq(const fs::path& dir, const std::string& receiver, bool passby) {
  if (passby) {
    const auto rows = csv_rows(dir / "passby.csv");
    for (std::size_t i = 1; i < rows.size(); ++i)
      if (rows[i][column(rows[0], "receiver")] == receiver && rows[i][column(rows[0], "model")] == "efficiency")
        return std::stod(rows[i][column(rows[0], "LpAeq_Tp")]);
    ADD_FAILURE() << "no pass-by row for " << receiver;
    return 0;
  }
  std::ifstream in(dir / "summary.json");
  const json s = json::parse(in);
  for (const auto& r : s["sound"]["receivers"])
    if (r["receiver"] == receiver && r["model"] == "efficiency") return r["LAeq_dB"].get<double>();
  ADD_FAILURE() << "no receiver " << receiver << " in summary.json";
  return 0;
}

// Every WAV of a results folder against the run's figures.
void check_folder(const fs::path& dir, bool passby, std::size_t expected_files) {
  std::ifstream in(dir / "passby_wav.json");
  ASSERT_TRUE(in) << dir;
  const json j = json::parse(in);
  ASSERT_EQ(j["files"].size(), expected_files);
  for (const auto& f : j["files"]) {
    const std::string receiver = f["receiver"];
    const Measured m = analyze(dir / f["file"].get<std::string>(), f["full_scale_Pa"].get<double>());
    const double want = reported_LAeq(dir, receiver, passby);
    EXPECT_NEAR(m.LAeq, want, 0.5) << dir << " " << receiver;
    ::testing::Test::RecordProperty(dir.filename().string() + "_" + receiver + "_LAeq_error_dB", std::to_string(m.LAeq - want));
    double worst = 0;
    for (const auto& [band, level] : reported_bands(dir, receiver, passby)) {
      const double fc = std::stod(band);
      if (fc < 100 || fc > 5000) continue;
      ASSERT_TRUE(m.bands_dBA.count(band)) << band;
      EXPECT_NEAR(m.bands_dBA.at(band), level, 1.0) << dir << " " << receiver << " " << band << " Hz";
      worst = std::max(worst, std::abs(m.bands_dBA.at(band) - level));
    }
    ::testing::Test::RecordProperty(dir.filename().string() + "_" + receiver + "_worst_band_dB", std::to_string(worst));
    std::printf("[measured] %s %s: L_Aeq %.3f dB vs %.3f dB reported (error %+.3f dB), worst band 100 Hz-5 kHz %.3f dB, "
                "peak %.1f dBFS\n", dir.filename().c_str(), receiver.c_str(), m.LAeq, want, m.LAeq - want, worst,
                f["peak_dBFS"].get<double>());
    EXPECT_LT(f["peak_dBFS"].get<double>(), -1.0);
  }
}

void run_case(const std::string& file, const fs::path& out, const std::vector<std::string>& sets = {}) {
  std::vector<std::string> args{"run", file, "--out", out.string()};
  for (const auto& s : sets) args.insert(args.end(), {"--set", s});
  const auto r = run_railnoise_cli(args);
  ASSERT_EQ(r.rc, 0) << r.output;
}

}  // namespace

TEST(PassbyWav, TrainPassbyOfTheFlatCaseReproducesPassbyCsv) {
  const fs::path d = temp_dir("passby");
  run_case("cases/wheel_flat_passby_150kmh.toml", d);
  check_folder(d, true, 1);
  fs::remove_all(d);
}

TEST(PassbyWav, RunWindowsOfTheJointAndFlatCasesReproduceTheSummary) {
  const fs::path joint = temp_dir("joint"), flat = temp_dir("flat");
  run_case("cases/insulated_joint_100kmh.toml", joint);
  check_folder(joint, false, 4);  // seed 000's four receivers: passby_<receiver>.wav
  run_case("cases/wheel_flat_150kmh.toml", flat);
  check_folder(flat, false, 1);
  fs::remove_all(joint);
  fs::remove_all(flat);
}

TEST(PassbyWav, SpeedStudyAndFrequencyDomainReproduceTheSummary) {
  const fs::path study = temp_dir("study"), freq = temp_dir("freq");
  run_case("cases/urban_rolling_noise.toml", study);
  for (const char* v : {"speed_120kmh", "speed_200kmh"}) check_folder(study / v, false, 1);
  run_case("cases/urban_rolling_noise.toml", freq, {"run.domain=frequency", "run.speeds=[]"});
  check_folder(freq, false, 1);
  std::ifstream in(freq / "passby_wav.json");
  const json j = json::parse(in);
  EXPECT_EQ(j["files"][0]["kind"], "stationary");
  EXPECT_NEAR(j["files"][0]["duration_s"].get<double>(), 10.0, 1e-9);  // output.passby_wav_duration
  fs::remove_all(study);
  fs::remove_all(freq);
}

namespace {

// Times (s) of the largest peaks of |p| at least `gap` apart and above half the largest.
std::vector<double> clack_times(const std::vector<double>& p, double fs, double gap) {
  std::vector<std::size_t> order(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return std::abs(p[a]) > std::abs(p[b]); });
  const double top = std::abs(p[order[0]]);
  std::vector<double> t;
  for (auto i : order) {
    if (std::abs(p[i]) < 0.5 * top) break;
    const double ti = static_cast<double>(i) / fs;
    if (std::all_of(t.begin(), t.end(), [&](double x) { return std::abs(x - ti) > gap; })) t.push_back(ti);
  }
  std::sort(t.begin(), t.end());
  return t;
}

}  // namespace

TEST(PassbyWav, FlatClackRepeatsWithTheWheelRevolution) {
  const auto c = railnoise::config::read_case_file("cases/wheel_flat_passby_150kmh.toml");
  const auto r = railnoise::pipeline::run(c);
  const auto recs = railnoise::pipeline::recordings(r.model, r.solution, &*r.sound, &*r.passby);
  ASSERT_EQ(recs.size(), 1u);
  const double V = c.run.speed_m_per_s, C = 2 * std::numbers::pi * c.vehicle.wheel_radius_m;
  const auto t = clack_times(recs[0].p_Pa, railnoise::auralisation::kWavRate_Hz, 0.5 * C / V);
  ASSERT_GE(t.size(), 5u);
  // The flat is on the front axle: back to emission times through its path, then C / V apart.
  const auto& front = r.passby->axles.front();
  const auto& R = r.passby->receivers.front().receiver.position;
  const railnoise::auralisation::StraightPath path{R.x - front.offset_m, V, R.x, std::hypot(R.y - c.sound.rail_y_m, R.z),
                                                   railnoise::acoustics::air_at(c.sound.air_temperature_C).sound_speed};
  for (std::size_t k = 1; k < t.size(); ++k) {
    const double de = path.emission_time(t[k]) - path.emission_time(t[k - 1]);
    EXPECT_NEAR(de / (C / V), std::round(de / (C / V)), 0.01) << k;  // whole revolutions
    EXPECT_NEAR(t[k] - t[k - 1], C / V, 0.15 * C / V);              // received: within the Doppler factor
    std::printf("[measured] flat clack %zu: emission interval %.6f s, C / V = %.6f s\n", k, de, C / V);
  }
}

TEST(PassbyWav, JointClackRepeatsWithEachAxle) {
  // Half a car (four wheels, bogie wheelbase 2.5 m) over the joint: the first two wheels strike it.
  const auto c = railnoise::config::read_case_file(
      "cases/insulated_joint_100kmh.toml",
      {"vehicle.model=car", "run.travel_distance=4.2 m", "sound.seed000_receivers=false", "sound.iso3095_receiver=true"});
  const auto r = railnoise::pipeline::run(c);
  const auto recs = railnoise::pipeline::recordings(r.model, r.solution, &*r.sound, nullptr);
  ASSERT_EQ(recs.size(), 1u);
  const double V = c.run.speed_m_per_s, spacing = c.vehicle.bogie_wheelbase_m;
  const auto t = clack_times(recs[0].p_Pa, railnoise::auralisation::kWavRate_Hz, 0.5 * spacing / V);
  ASSERT_EQ(t.size(), 2u);
  // The loudest instant of each clack lies within the first ms or so of its impact (gap entry,
  // step-up; the wheels' loads differ): 2.5 % of the interval.
  EXPECT_NEAR(t[1] - t[0], spacing / V, 0.025 * spacing / V);
  std::printf("[measured] joint clack interval %.5f s, axle spacing / speed %.5f s\n", t[1] - t[0], spacing / V);
}

TEST(PassbyWav, BadKeysAreNamedWithFileLineValueAndRule) {
  const fs::path d = temp_dir("bad");
  fs::create_directories(d);
  const fs::path file = d / "bad.toml";
  std::ofstream(file) << "name = \"bad\"\n[run]\ndomain = \"frequency\"\n[output]\npassby_wav_duration = \"0.1 s\"\n";
  auto r = run_railnoise_cli({"check", file.string()});
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.output.find("bad.toml"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(":5"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("output.passby_wav_duration"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("0.1 s"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("0.5"), std::string::npos) << r.output;  // the rule: [0.5, 600] s
  std::ofstream(file) << "name = \"bad\"\n[output]\npassby_wav = \"yes\"\n";
  r = run_railnoise_cli({"check", file.string()});
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.output.find("output.passby_wav"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(":3"), std::string::npos) << r.output;
  fs::remove_all(d);
}

TEST(PassbyWav, UnusedKeysAreWarnings) {
  auto c = railnoise::config::read_case_file("cases/wheel_flat_150kmh.toml", {"output.passby_wav_duration=3 s"});
  auto w = railnoise::pipeline::unused_auralisation_warnings(c);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("output.passby_wav_duration"), std::string::npos);
  c = railnoise::config::read_case_file("cases/wheel_flat_150kmh.toml",
                                        {"output.passby_wav=false", "output.passby_wav_duration=3 s"});
  w = railnoise::pipeline::unused_auralisation_warnings(c);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("output.passby_wav = false"), std::string::npos);
  c = railnoise::config::read_case_file("cases/wheel_flat_150kmh.toml", {"output.passby_wav=false"});
  EXPECT_TRUE(railnoise::pipeline::unused_auralisation_warnings(c).empty());
}

TEST(PassbyWav, OffMeansNoFile) {
  const fs::path d = temp_dir("off");
  run_case("cases/wheel_flat_150kmh.toml", d, {"output.passby_wav=false"});
  EXPECT_FALSE(fs::exists(d / "passby.wav"));
  EXPECT_FALSE(fs::exists(d / "passby_wav.json"));
  fs::remove_all(d);
}
