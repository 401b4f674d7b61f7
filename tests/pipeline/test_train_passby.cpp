// SPDX-License-Identifier: GPL-3.0-or-later
// The train pass-by of a case (issue 13, items 6 and 7): its figures do not depend on the
// simulated travel window (the old window average does), the baseline without flats keeps the
// case's roughness, and bad [train] input is refused at its key with file, line, value and rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "railnoise/config/case_io.hpp"
#include "railnoise/pipeline/pipeline.hpp"

using namespace railnoise;

namespace {

const std::string kPassbyCase = RAILNOISE_SOURCE_DIR "/cases/wheel_flat_passby_150kmh.toml";

const acoustics::PassbyAtReceiver& row(const acoustics::TrainPassby& p, const std::string& model) {
  const auto it = std::find_if(p.receivers.begin(), p.receivers.end(), [&](const auto& r) { return r.model == model; });
  EXPECT_NE(it, p.receivers.end()) << model;
  return *it;
}

pipeline::RunResult run_passby(std::vector<std::string> sets) {
  sets.push_back("run.max_frequency=\"5 kHz\"");
  return pipeline::run(config::read_case_file(kPassbyCase, sets));
}

// The case text with the [train] table replaced by `train` (the lines after "[train]").
std::string case_with_train(const std::string& train) {
  std::string text = config::read_case_file_text(kPassbyCase);
  return text.substr(0, text.find("[train]")) + "[train]\n" + train;
}

int line_of(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  return pos == std::string::npos ? -1 : 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
}

// The one problem the case has at `key` (build runs the cross-field checks).
Diagnostic problem_at(const std::string& text, const std::string& key, std::vector<std::string> sets = {}) {
  try {
    (void)pipeline::build(config::read_case_text(text, "train.toml", sets));
  } catch (const InputError& e) {
    for (const auto& d : e.diagnostics())
      if (d.key == key) return d;
    ADD_FAILURE() << "no problem at " << key << ": " << e.what();
    return {};
  }
  ADD_FAILURE() << "the case was accepted";
  return {};
}

}  // namespace

TEST(TrainPassbyRun, FiguresDoNotDependOnTheTravelWindow) {
  // No roughness here: a synthesised roughness is drawn over the travelled stretch, so another
  // window would roll the revolution over another realisation of it.
  const auto a = run_passby({"track.roughness=\"none\"", "run.travel_distance=\"3.3 m\""});
  const auto b = run_passby({"track.roughness=\"none\"", "run.travel_distance=\"5.0 m\""});
  ASSERT_TRUE(a.passby && b.passby);
  const auto &pa = row(*a.passby, "efficiency"), &pb = row(*b.passby, "efficiency");
  EXPECT_NEAR(pa.LpAeq_Tp_dB, pb.LpAeq_Tp_dB, 0.05);
  EXPECT_NEAR(pa.TEL_dB, pb.TEL_dB, 0.05);
  EXPECT_NEAR(pa.LpAFmax_dB, pb.LpAFmax_dB, 0.05);
  // The window average holds one impact in 3.3 m and two in 5.0 m.
  EXPECT_GT(std::abs(a.sound->receivers.front().LAeq_dB - b.sound->receivers.front().LAeq_dB), 0.5);
  EXPECT_NEAR(a.passby->Tp_s, 19.74 / (150 / 3.6), 1e-12);
  EXPECT_EQ(a.passby->axles.size(), 4u);
  // Item 7: without roughness the baseline is a smooth rail; the bundled case's is rough.
  const auto rough = run_passby({});
  ASSERT_TRUE(rough.passby);
  const double smooth_baseline = row(*a.passby, "efficiency_without_flats").LpAeq_Tp_dB;
  const double rough_baseline = row(*rough.passby, "efficiency_without_flats").LpAeq_Tp_dB;
  EXPECT_GT(rough_baseline, smooth_baseline + 5.0);
  EXPECT_GT(row(*rough.passby, "efficiency").LpAeq_Tp_dB, rough_baseline);
}

TEST(TrainPassbyRun, OutputsStateTheBaselineAndTheAssumptions) {
  const auto r = run_passby({"run.travel_distance=\"2.9 m\"", "sound.compare_without_flats=true"});
  ASSERT_TRUE(r.passby && r.sound_without_defects);
  const std::string summary = pipeline::summary_json(r.model, r.solution, &*r.sound, &*r.sound_without_defects,
                                                     &*r.passby);
  EXPECT_NE(summary.find("keeping its roughness (track.roughness = \\\"iso3095\\\")"), std::string::npos);
  EXPECT_NE(summary.find("\"LpAeq_Tp_dBA\""), std::string::npos);
  EXPECT_NE(summary.find("incoherently"), std::string::npos);
  EXPECT_NE(pipeline::without_flats_baseline_note(r.resolved()).find("iso3095"), std::string::npos);
  auto smooth = r.resolved();
  smooth.track.roughness = "none";
  EXPECT_NE(pipeline::without_flats_baseline_note(smooth).find("smooth"), std::string::npos);
}

TEST(TrainPassbyRun, BadTrainInputIsRefusedAtItsKey) {
  {
    const std::string text = case_with_train("enabled = true\nflat_axles = [2, 9]\n");
    const auto d = problem_at(text, "train.flat_axles");
    EXPECT_EQ(d.file, "train.toml");
    EXPECT_EQ(d.line, line_of(text, "flat_axles = [2, 9]"));
    EXPECT_NE(d.value.find("9"), std::string::npos) << d.value;
    EXPECT_NE(d.rule.find("axle 9 is not on the train: it has 4 axles"), std::string::npos) << d.rule;
  }
  {
    const std::string text = case_with_train("enabled = true\naxle_spacing = \"15 m\"\n");
    const auto d = problem_at(text, "train.axle_spacing");
    EXPECT_EQ(d.line, line_of(text, "axle_spacing"));
    EXPECT_EQ(d.value, "\"15 m\"");
    EXPECT_NE(d.rule.find("the bogies would overlap"), std::string::npos) << d.rule;
  }
  {
    const std::string text = case_with_train("enabled = true\n");
    const auto d = problem_at(text, "run.travel_distance", {"run.travel_distance=\"2 m\""});
    EXPECT_NE(d.rule.find("set run.travel_distance >= 2.8195 m"), std::string::npos) << d.rule;
    EXPECT_NE(problem_at(text, "train.enabled", {"sound.enabled=false"}).rule.find("needs sound.enabled = true"),
              std::string::npos);
    EXPECT_NE(problem_at(text, "train.enabled", {"vehicle.model=\"car\"", "vehicle.flats=[]"})
                  .rule.find("vehicle.model = \"wheel\""),
              std::string::npos);
  }
  {
    const std::string text = case_with_train("enabled = true\ncars = 0\n");
    try {
      (void)config::read_case_text(text, "train.toml");
      ADD_FAILURE() << "cars = 0 was accepted";
    } catch (const InputError& e) {
      ASSERT_FALSE(e.diagnostics().empty());
      EXPECT_EQ(e.diagnostics().front().key, "train.cars");
      EXPECT_EQ(e.diagnostics().front().line, line_of(text, "cars = 0"));
    }
  }
}

TEST(TrainPassbyRun, UnusedTrainKeysAreNamed) {
  const auto off = config::read_case_text(case_with_train("enabled = false\ncars = 3\n"), "train.toml");
  const auto w = pipeline::unused_input_warnings(off);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("train.cars"), std::string::npos) << w[0];
  const auto no_flats = config::read_case_text(case_with_train("enabled = true\nflat_axles = [2]\n"), "train.toml",
                                               {"vehicle.flats=[]"});
  const auto w2 = pipeline::unused_input_warnings(no_flats);
  ASSERT_EQ(w2.size(), 1u);
  EXPECT_NE(w2[0].find("train.flat_axles"), std::string::npos) << w2[0];
  const auto freq = config::read_case_file(kPassbyCase, {"run.domain=\"frequency\""});
  bool named = false;
  for (const auto& s : pipeline::unused_input_warnings(freq)) named = named || s.find("train") != std::string::npos;
  EXPECT_TRUE(named);
}
