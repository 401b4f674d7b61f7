// SPDX-License-Identifier: GPL-3.0-or-later
// Study files: the messages of bad input (file, line, key, value, rule), the points of each
// sampling method against their definitions, the catalogue of case keys.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "railnoise/config/keys.hpp"
#include "railnoise/sweep/points.hpp"
#include "railnoise/sweep/study.hpp"

using namespace railnoise;
using namespace railnoise::sweep;

namespace {

const std::string kCase = std::string(RAILNOISE_SOURCE_DIR) + "/bench/cases/reference_flat.toml";

Study read(const std::string& body) { return read_study_text("case = \"" + kCase + "\"\n" + body, "s.toml"); }

// The formatted diagnostics of a study that must not read.
std::vector<std::string> problems(const std::string& body) {
  try {
    read(body);
  } catch (const InputError& e) {
    std::vector<std::string> out;
    for (const auto& d : e.diagnostics()) out.push_back(d.format());
    return out;
  }
  ADD_FAILURE() << "the study was accepted:\n" << body;
  return {};
}

bool any_contains(const std::vector<std::string>& v, const std::string& needle) {
  return std::any_of(v.begin(), v.end(), [&](const std::string& s) { return s.find(needle) != std::string::npos; });
}

}  // namespace

TEST(CaseKeys, CatalogueNamesKindsAndDimensions) {
  const auto speed = config::find_case_key("run.speed");
  ASSERT_TRUE(speed);
  EXPECT_EQ(speed->kind, config::KeyInfo::Kind::quantity);
  EXPECT_EQ(speed->dimension, units::kSpeed);
  const auto flat = config::find_case_key("vehicle.flats[2].length");
  ASSERT_TRUE(flat);
  EXPECT_EQ(flat->key, "vehicle.flats[].length");
  EXPECT_EQ(flat->dimension, units::kLength);
  EXPECT_EQ(config::find_case_key("track.roughness_seed")->kind, config::KeyInfo::Kind::integer);
  EXPECT_EQ(config::find_case_key("vehicle.flats")->kind, config::KeyInfo::Kind::table_array);
  EXPECT_FALSE(config::find_case_key("run.sped"));
}

TEST(StudyFile, BadInputNamesLineKeyValueAndRule) {
  auto p = problems("nmae = \"x\"\n[[vary]]\nkey = \"run.sped\"\nvalues = [1]\n");
  EXPECT_TRUE(any_contains(p, "s.toml:2:8: nmae = x: unknown key; did you mean name?")) << p.front();
  EXPECT_TRUE(any_contains(p, "s.toml:4:7: vary[0].key = run.sped: not a key of the case format; did you mean "
                              "run.speed?"));
  p = problems("[[vary]]\nkey = \"run.speed\"\nvalues = [\"100 km/h\", \"3 kg\"]\n");
  EXPECT_TRUE(any_contains(p, "s.toml:4:23: vary[0].values = 3 kg: expected a speed")) << p.front();
  p = problems("[[vary]]\nkey = \"run.speed\"\nvalues = [1, 2]\n[[vary]]\nkey = \"track.roughness_seed\"\n"
               "values = [1]\n[sampling]\nmethod = \"zip\"\n");
  EXPECT_TRUE(any_contains(p, "zip pairs the i-th values: track.roughness_seed has 1 values, run.speed has 2"));
  p = problems("[[vary]]\nkey = \"run.speed\"\nvalues = [1, 2]\n[sampling]\nmethod = \"latin_hypercube\"\n"
               "samples = 4\n");
  EXPECT_TRUE(any_contains(p, "run.speed: sampling.method = latin_hypercube samples ranges: give min and max"));
  p = problems("[[vary]]\nkey = \"run.speed\"\nvalues = [1, 2]\n[[fit]]\nparameter = \"run.time_step\"\n");
  EXPECT_TRUE(any_contains(p, "run.time_step is not varied (varied: run.speed)"));
  p = problems("[set]\n\"run.sped\" = 3\n[[vary]]\nkey = \"run.speed\"\nvalues = [1]\n");
  EXPECT_TRUE(any_contains(p, "s.toml:3:14: set.run.sped = 3: not a key of the case format; did you mean run.speed?"))
      << p.front();
  p = problems("[monte_carlo]\nkey = \"run.speed\"\nrealisations = 4\n");
  EXPECT_TRUE(any_contains(p, "monte_carlo.key = run.speed: must be a whole-number key of the case (a seed)"));
  try {
    read_study_text("case = \"no_such_case\"\n[[vary]]\nkey = \"run.speed\"\nvalues = [1]\n", "s.toml");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(e.diagnostics().front().format().find("s.toml:1:8: case = no_such_case: no such case file"),
              std::string::npos)
        << e.diagnostics().front().format();
  }
}

TEST(StudyPoints, GridIsEveryCombinationFirstKeySlowest) {
  const Study s = read("[[vary]]\nkey = \"run.speed\"\nvalues = [\"50 km/h\", \"100 km/h\"]\n"
                       "[[vary]]\nkey = \"vehicle.flats[0].length\"\nvalues = [\"20 mm\", \"40 mm\", \"60 mm\"]\n");
  const auto pts = make_points(s);
  ASSERT_EQ(pts.size(), 6u);
  EXPECT_EQ(pts[0].id, "point_0001");
  EXPECT_EQ(pts[2].describe(), "run.speed = 50 km/h, vehicle.flats[0].length = 60 mm");
  EXPECT_EQ(pts[3].describe(), "run.speed = 100 km/h, vehicle.flats[0].length = 20 mm");
  EXPECT_DOUBLE_EQ(*pts[3].inputs[0].value.si, 100 / 3.6);
  EXPECT_DOUBLE_EQ(*pts[3].inputs[1].value.si, 0.02);
  EXPECT_EQ(pts[5].overrides(s).back(), "vehicle.flats[0].length=\"60 mm\"");
}

TEST(StudyPoints, StepsAreEvenlySpacedLinearOrLogarithmic) {
  Study s = read("[[vary]]\nkey = \"vehicle.flats[0].length\"\nfrom = \"20 mm\"\nto = \"60 mm\"\ncount = 5\n");
  auto pts = make_points(s);
  ASSERT_EQ(pts.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(*pts[i].inputs[0].value.si, 0.02 + 0.01 * i, 1e-15);
  EXPECT_EQ(pts[1].inputs[0].value.literal, "\"0.03 m\"");
  s = read("[[vary]]\nkey = \"run.speed\"\nfrom = 10\nto = 1000\ncount = 3\nspacing = \"log\"\n");
  pts = make_points(s);
  EXPECT_NEAR(*pts[1].inputs[0].value.si, 100.0, 1e-12);
}

TEST(StudyPoints, LatinHypercubeHasOneSamplePerStratumOfEveryKey) {
  const Study s = read("[[vary]]\nkey = \"run.speed\"\nmin = \"50 km/h\"\nmax = \"150 km/h\"\n"
                       "[[vary]]\nkey = \"track.support.pad_stiffness\"\nmin = \"100 MN/m\"\nmax = \"1000 MN/m\"\n"
                       "distribution = \"log_uniform\"\n[sampling]\nmethod = \"latin_hypercube\"\nsamples = 20\nseed = 7\n");
  const auto pts = make_points(s);
  ASSERT_EQ(pts.size(), 20u);
  // McKay, Beckman & Conover (1979): each of the n equal-probability strata holds exactly one sample.
  std::set<int> speed_strata, pad_strata;
  for (const auto& p : pts) {
    const double u = (*p.inputs[0].value.si - 50 / 3.6) / (100 / 3.6);
    const double w = std::log10(*p.inputs[1].value.si / 1e8);  // log-uniform: equal strata in lg
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    speed_strata.insert(static_cast<int>(std::floor(u * 20)));
    pad_strata.insert(static_cast<int>(std::floor(w * 20)));
  }
  EXPECT_EQ(speed_strata.size(), 20u);
  EXPECT_EQ(pad_strata.size(), 20u);
  // Reproducible from the seed, different for another.
  const auto again = make_points(s);
  EXPECT_EQ(again[3].inputs[0].value.literal, pts[3].inputs[0].value.literal);
  Study other = s;
  other.seed = 8;
  EXPECT_NE(make_points(other)[3].inputs[0].value.literal, pts[3].inputs[0].value.literal);
}

TEST(StudyPoints, MonteCarloRepeatsEveryPointOverConsecutiveSeeds) {
  const Study s = read("[[vary]]\nkey = \"run.speed\"\nvalues = [10, 20]\n[monte_carlo]\nrealisations = 3\n"
                       "first_seed = 11\n");
  const auto pts = make_points(s);
  ASSERT_EQ(pts.size(), 6u);
  EXPECT_EQ(pts[0].describe(), "run.speed = 10, track.roughness_seed = 11");
  EXPECT_EQ(pts[2].describe(), "run.speed = 10, track.roughness_seed = 13");
  EXPECT_EQ(pts[3].describe(), "run.speed = 20, track.roughness_seed = 11");
  EXPECT_EQ(pts[4].overrides(s).back(), "track.roughness_seed=12");
}

TEST(StudyPoints, TablesOfValuesPassAsTomlLiterals) {
  const Study s = read("[[vary]]\nkey = \"vehicle.flats\"\nlabels = [\"one flat\", \"two flats\"]\nvalues = [\n"
                       "  [{ wheel = 1, length = \"40 mm\" }],\n"
                       "  [{ wheel = 1, length = \"40 mm\" }, { wheel = 1, length = \"40 mm\", angle = \"180 deg\" }],\n]\n");
  const auto pts = make_points(s);
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(pts[1].inputs[0].value.label, "two flats");
  EXPECT_FALSE(pts[1].inputs[0].value.si);
  EXPECT_EQ(pts[1].overrides(s).back(),
            "vehicle.flats=[ { length = \"40 mm\", wheel = 1 }, { angle = \"180 deg\", length = \"40 mm\", wheel = 1 } ]");
}
