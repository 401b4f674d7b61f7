// SPDX-License-Identifier: GPL-3.0-or-later
// Sound from a time-domain run: energy bounds, Parseval of the vibration field, and the seed 001
// finding that a wheel flat raises the noise above ~250 Hz but hardly below.
#include <gtest/gtest.h>

#include <cmath>

#include "railnoise/acoustics/sound_model.hpp"
#include "railnoise/config/case_io.hpp"
#include "railnoise/pipeline/pipeline.hpp"

using namespace railnoise;

namespace {
struct Run {
  pipeline::Model pr;
  dynamics::InteractionResult r;
};
Run run_flat_case(std::vector<std::string> sets, const char* start = "-0.4 m", const char* travel = "0.8 m") {
  sets.insert(sets.end(), {std::string("run.start_position=\"") + start + "\"",
                           std::string("run.travel_distance=\"") + travel + "\"",
                           "run.max_frequency=\"5 kHz\"", "sound.enabled=true", "sound.compare_without_flats=false"});
  const auto c = config::read_case_file(RAILNOISE_SOURCE_DIR "/cases/wheel_flat_150kmh.toml", sets);
  Run out{pipeline::build(c), {}};
  out.r = dynamics::simulate(out.pr.interaction, out.pr.settings);
  return out;
}
double band_level(const acoustics::ReceiverSound& rs, const signal::BandSet& bands, double lo, double hi) {
  double s = 0;
  for (std::size_t b = 0; b < bands.size(); ++b)
    if (bands.bands[b].centre >= lo && bands.bands[b].centre <= hi) s += rs.components.back().p2[b];
  EXPECT_GT(s, 0.0) << "no band between " << lo << " and " << hi << " Hz";
  return 10 * std::log10(s / 4e-10);
}
}  // namespace

TEST(SoundRun, VibrationFieldConservesEnergyBetweenTimeAndBands) {
  const auto run = run_flat_case({});
  const auto vf = pipeline::vibration_field(run.pr, run.r);
  ASSERT_GT(vf.bands.size(), 10u);
  ASSERT_EQ(vf.rail_ms.size(), run.r.field.rail_v.size());
  // The bands hold part of each mean square (the rest lies below 2/T or above max_frequency),
  // never more (Parseval of the periodogram).
  EXPECT_LE(vf.rail_mean_square_in_bands, vf.rail_mean_square_total * (1 + 1e-9));
  EXPECT_GT(vf.rail_mean_square_in_bands, 0.0);
}

TEST(SoundRun, RadiatedPowerStaysBelowTheMechanicalInput) {
  const auto run = run_flat_case({"sound.both_rails=false"});
  const auto s = pipeline::sound(run.pr, run.r);
  double W = 0;
  for (std::size_t b = 0; b < s.bands.size(); ++b) W += s.power_rail_W[b] + s.power_sleepers_W[b];
  EXPECT_GT(W, 0.0);
  EXPECT_GT(s.track_input_power_W, 0.0);
  EXPECT_LT(W, s.track_input_power_W);
  // Every model and receiver gives finite levels; the total is the sum of the components.
  for (const auto& rs : s.receivers) {
    ASSERT_TRUE(std::isfinite(rs.LAeq_dB)) << rs.receiver.name << " " << rs.model;
    for (std::size_t b = 0; b < s.bands.size(); ++b)
      EXPECT_NEAR(rs.components[3].p2[b], rs.components[0].p2[b] + rs.components[1].p2[b] + rs.components[2].p2[b],
                  1e-12 * rs.components[3].p2[b]);
  }
}

// Seed 001 §5.1: the flat's effect is concentrated above 250 Hz; below it the noise is almost
// unaffected.
TEST(SoundRun, FlatRaisesTheNoiseAboveNotBelow250Hz) {
  // 2 m of travel: T = 48 ms, bands from 50 Hz are resolved.
  const auto with = run_flat_case({}, "-1 m", "2 m");
  // The same (rectangular) periodogram for both: without flats "auto" would pick the Hann window.
  const auto without = run_flat_case({"vehicle.flats=[]", "output.spectrum_window=\"rectangular\""}, "-1 m", "2 m");
  const auto a = pipeline::sound(with.pr, with.r), b = pipeline::sound(without.pr, without.r);
  ASSERT_FALSE(a.receivers.empty());
  const auto& ra = a.receivers[0];
  const auto& rb = b.receivers[0];
  EXPECT_LT(std::abs(band_level(ra, a.bands, 50, 125) - band_level(rb, b.bands, 50, 125)), 3.0);
  EXPECT_GT(band_level(ra, a.bands, 500, 2000) - band_level(rb, b.bands, 500, 2000), 10.0);
}

// Rolling noise from synthesised roughness (FRA class 5 + Sato, the same profile: same seed)
// rises close to 30 lg V (physics-and-standards §8: roughness-excited rolling noise ~30 log V):
// between 20 and 40 dB per decade from 80 to 160 km/h.
TEST(SoundRun, RollingNoiseRisesAbout30LogV) {
  auto level = [](const char* speed) {
    const auto c = config::read_case_file(
        RAILNOISE_SOURCE_DIR "/cases/wheel_flat_150kmh.toml",
        {"vehicle.flats=[]", "track.irregularity=\"fra5\"", "track.roughness=\"sato\"", "run.max_frequency=\"5 kHz\"",
         std::string("run.speed=\"") + speed + "\"", "run.start_position=\"-1 m\"", "run.travel_distance=\"2 m\"",
         "sound.enabled=true", "sound.compare_without_flats=false", "sound.passby_model=false"});
    const auto pr = pipeline::build(c);
    const auto r = dynamics::simulate(pr.interaction, pr.settings);
    return pipeline::sound(pr, r).receivers.at(0).LAeq_dB;
  };
  const double slope = (level("160 km/h") - level("80 km/h")) / std::log10(2.0);
  EXPECT_GT(slope, 20.0);
  EXPECT_LT(slope, 40.0);
}

// A user rail section for the 2D BEM is validated with the case (before any run).
TEST(SoundRun, UserRailSectionIsValidated) {
  auto problems = [](std::vector<std::string> sets) {
    const auto r = config::try_read_case_text("name = \"s\"\n[sound]\nenabled = true\n", "s.toml", sets);
    EXPECT_TRUE(r.problems.empty());
    return pipeline::validate_case(r.c);
  };
  const auto bad_size = problems({"sound.rail_section_y=[\"0 mm\", \"35 mm\", \"0 mm\"]", "sound.rail_section_z=[\"0 mm\"]"});
  ASSERT_EQ(bad_size.size(), 1u);
  EXPECT_NE(bad_size[0].rule.find("as many values"), std::string::npos);
  const auto crossing = problems({"sound.rail_section_y=[\"0 mm\", \"35 mm\", \"0 mm\", \"35 mm\"]",
                                  "sound.rail_section_z=[\"0 mm\", \"0 mm\", \"-50 mm\", \"-50 mm\"]"});
  ASSERT_EQ(crossing.size(), 1u);
  EXPECT_NE(crossing[0].rule.find("self-intersecting"), std::string::npos);
  EXPECT_TRUE(problems({"sound.rail_section_y=[\"-35 mm\", \"35 mm\", \"35 mm\", \"-35 mm\"]",
                        "sound.rail_section_z=[\"-172 mm\", \"-172 mm\", \"0 mm\", \"0 mm\"]"})
                  .empty());
}
