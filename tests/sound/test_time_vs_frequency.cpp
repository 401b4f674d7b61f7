// SPDX-License-Identifier: GPL-3.0-or-later
// The two rolling-noise paths against each other (issue 5): the nonlinear time-domain engine on a
// synthesised FRA 5 + Sato profile and the linear frequency-domain model on the same spectrum, for
// a wheel on the ballasted track of the wheel-flat case (flat removed), where contact never opens.
// One realisation over 2 m is a short random record: a band's level scatters by about
// 4.34/sqrt(B T) dB (1.3 dB at 1 kHz, 4 dB at 100 Hz), so this test asserts the A-weighted total
// (2 dB) and the contact force per band from 200 Hz to 2 kHz (3 dB); the 1 dB per band of issue 5
// needs averaging over seeds and longer runs (docs/validation.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "railnoise/acoustics/sound_model.hpp"
#include "railnoise/config/case_io.hpp"
#include "railnoise/pipeline/pipeline.hpp"
#include "railnoise/output/spectra.hpp"

using namespace railnoise;

TEST(TimeVsFrequency, RollingNoiseAgrees) {
  const std::vector<std::string> sets = {"vehicle.flats=[]", "track.irregularity=\"fra5\"", "track.roughness=\"sato\"",
                                         "run.max_frequency=\"5 kHz\"", "sound.compare_without_flats=false",
                                         "sound.passby_model=false"};
  const auto ct = config::read_case_file(RAILNOISE_SOURCE_DIR "/cases/wheel_flat_150kmh.toml", sets);
  auto sf = sets;
  sf.push_back("run.domain=\"frequency\"");
  const auto cf = config::read_case_file(RAILNOISE_SOURCE_DIR "/cases/wheel_flat_150kmh.toml", sf);

  const auto pt = pipeline::build(ct);
  const auto rt = dynamics::simulate(pt.interaction, pt.settings);
  const auto st = pipeline::sound(pt, rt);
  const auto pf = pipeline::build(cf);
  const auto cs = pipeline::case_spectra(pf);
  const auto fdv = pipeline::case_vibration(pf, cs);
  const auto sfr = pipeline::sound(pf, frequency::vibration_field(fdv));
  EXPECT_NEAR(st.receivers.at(0).LAeq_dB, sfr.receivers.at(0).LAeq_dB, 2.0);

  // Contact force per band, from the rectangular-window periodogram: the longest effective record of
  // one realisation (the Hann window's shorter effective length scatters a band by about 1 dB more;
  // the seed-averaged test below uses the default window).
  const auto table = output::run_band_table(rt, pt.resolved.run.max_frequency_Hz, signal::Window::rectangular);
  const auto& force = table.signals.at(0);  // contact_force_N[wheel1]
  ASSERT_NE(force.name.find("contact_force"), std::string::npos);
  int compared = 0;
  for (std::size_t b = 0; b < table.bands.size(); ++b) {
    const double f = table.bands.bands[b].centre;
    if (f < 190 || f > 2100) continue;
    for (std::size_t q = 0; q < fdv.bands.size(); ++q)
      if (fdv.bands.bands[q].index == table.bands.bands[b].index) {
        EXPECT_NEAR(10 * std::log10(force.mean_squares[b]), 10 * std::log10(fdv.contact_force_ms[q]), 3.0) << f << " Hz";
        ++compared;
      }
  }
  EXPECT_GE(compared, 10);

  // Issue 10: the time domain runs vertical only unless track.lateral is given (cost, and the
  // joint's lateral model: docs/validation.md); the frequency domain couples the lateral rail.
  EXPECT_TRUE(st.power_rail_lateral_W.empty() ||
              std::all_of(st.power_rail_lateral_W.begin(), st.power_rail_lateral_W.end(), [](double w) { return w == 0.0; }));
  EXPECT_FALSE(pt.resolved.track.lateral);
  EXPECT_TRUE(pf.resolved.track.lateral);
}

// Issue 5's check: averaged over 4 seeds of 12 m at 100 km/h (band scatter about 0.5 dB at
// 100 Hz), the time-domain contact force and rail velocity at the contact agree with the
// frequency-domain model within 1 dB per band from 100 Hz to 1.6 kHz, except the bands around the
// pinned-pinned frequency (60E1, 0.6 m: ~1070 Hz; the 1 and 1.25 kHz bands), where a
// load moving over discrete supports differs from the span-averaged stationary receptance. Above
// about 2 kHz the Hertzian filter pushes the roughness-driven force down to the parametric floor of
// the moving load on discrete supports (a smooth-track run gives 20-25 dB re 1 N there), so the
// time domain is higher: reported in docs/validation.md, not asserted.
TEST(TimeVsFrequency, BandsAgreeWithin1dBAveragedOverSeeds) {
  std::vector<std::string> base = {"vehicle.flats=[]", "track.irregularity=\"fra5\"", "track.roughness=\"sato\"",
                                   "run.max_frequency=\"5 kHz\"", "sound.enabled=false", "run.speed=\"100 km/h\"",
                                   "run.start_position=\"-6 m\"", "run.travel_distance=\"12 m\"",
                                   "run.scheme=\"central_difference\""};
  std::map<int, std::pair<double, double>> time_ms;  // band index -> (force, rail velocity) mean squares
  const int seeds = 4;
  for (int seed = 1; seed <= seeds; ++seed) {
    auto sets = base;
    sets.push_back("track.roughness_seed=" + std::to_string(seed));
    const auto c = config::read_case_file(RAILNOISE_SOURCE_DIR "/cases/wheel_flat_150kmh.toml", sets);
    const auto pr = pipeline::build(c);
    const auto r = dynamics::simulate(pr.interaction, pr.settings);
    const auto table = output::run_band_table(r, pr.resolved.run.max_frequency_Hz, pr.spectrum_window());
    const auto find = [&](const char* what) {
      for (const auto& s : table.signals)
        if (s.name.find(what) == 0) return &s;
      return static_cast<const output::SignalBands*>(nullptr);
    };
    const auto* F = find("contact_force_N[wheel1]");
    const auto* v = find("rail_velocity_m_per_s[wheel1]");
    ASSERT_TRUE(F && v);
    for (std::size_t b = 0; b < table.bands.size(); ++b) {
      auto& acc = time_ms[table.bands.bands[b].index];
      acc.first += F->mean_squares[b] / seeds;
      acc.second += v->mean_squares[b] / seeds;
    }
  }
  auto sets = base;
  sets.push_back("run.domain=\"frequency\"");
  const auto pf = pipeline::build(config::read_case_file(RAILNOISE_SOURCE_DIR "/cases/wheel_flat_150kmh.toml", sets));
  const auto fdv = pipeline::case_vibration(pf, pipeline::case_spectra(pf));
  int compared = 0;
  for (std::size_t q = 0; q < fdv.bands.size(); ++q) {
    const auto& band = fdv.bands.bands[q];
    if (band.centre < 90 || band.centre > 1700 || !time_ms.count(band.index)) continue;
    const auto [Ft, vt] = time_ms[band.index];
    const bool pinned_pinned = band.centre > 890 && band.centre < 1410;
    if (pinned_pinned) continue;
    EXPECT_NEAR(10 * std::log10(Ft / fdv.contact_force_ms[q]), 0.0, 1.0) << "contact force, " << band.label << " Hz";
    EXPECT_NEAR(10 * std::log10(vt / fdv.rail_contact_ms[q]), 0.0, 1.0) << "rail velocity, " << band.label << " Hz";
    ++compared;
  }
  EXPECT_GE(compared, 10);
}

// Issue 10, item 4, on slab track: the urban case as shipped (4 wheels, 160 km/h, 3 m of travel),
// 4 roughness seeds averaged (energies) in the time domain against the frequency domain's slab with
// discrete fastenings. Asserted: L_Aeq within 1 dB(A) (the issue); per band 100 Hz - 2 kHz the rail's
// sound power within 2 dB, the total within 2.5 dB, the slab's and the wheels' within 4.5 dB (a 68 ms
// record: one seed scatters by 1-4 dB per band, 4 seeds by half that; docs/validation.md has the
// 8-seed table of bench/domains.py).
TEST(TimeVsFrequency, SlabTrackAgreesAveragedOverSeeds) {
  const std::string file = RAILNOISE_SOURCE_DIR "/cases/urban_rolling_noise.toml";
  const int seeds = 4;
  std::map<int, std::array<double, 4>> time_W;  // band index -> rail, slab, wheels, total
  double laeq = 0.0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const auto pr = pipeline::build(config::read_case_file(
        file, {"run.speeds=[]", "track.roughness_seed=" + std::to_string(seed), "sound.passby_model=false"}));
    const auto r = dynamics::simulate(pr.interaction, pr.settings);
    const auto s = pipeline::sound(pr, r);
    laeq += std::pow(10.0, s.receivers.at(0).LAeq_dB / 10) / seeds;
    for (std::size_t b = 0; b < s.bands.size(); ++b) {
      auto& w = time_W[s.bands.bands[b].index];
      const std::array<double, 4> x{s.power_rail_W[b], s.power_sleepers_W[b], s.power_wheels_W[b],
                                    s.power_rail_W[b] + s.power_sleepers_W[b] + s.power_wheels_W[b]};
      for (int k = 0; k < 4; ++k) w[k] += x[k] / seeds;
    }
  }
  const auto pf = pipeline::build(config::read_case_file(
      file, {"run.speeds=[]", "run.domain=\"frequency\"", "sound.passby_model=false"}));
  const auto sf = pipeline::sound(pf, frequency::vibration_field(pipeline::case_vibration(pf, pipeline::case_spectra(pf))));
  EXPECT_NEAR(10 * std::log10(laeq), sf.receivers.at(0).LAeq_dB, 1.0);
  const std::array<double, 4> tolerance{2.0, 4.5, 4.5, 2.5};
  const std::array<const char*, 4> name{"rail", "slab", "wheels", "total"};
  int compared = 0;
  for (std::size_t q = 0; q < sf.bands.size(); ++q) {
    const double f = sf.bands.bands[q].centre;
    const auto it = time_W.find(sf.bands.bands[q].index);
    if (f < 90 || f > 2100 || it == time_W.end()) continue;
    const std::array<double, 4> y{sf.power_rail_W[q], sf.power_sleepers_W[q], sf.power_wheels_W[q],
                                  sf.power_rail_W[q] + sf.power_sleepers_W[q] + sf.power_wheels_W[q]};
    for (int k = 0; k < 4; ++k)
      EXPECT_NEAR(10 * std::log10(it->second[k]), 10 * std::log10(y[k]), tolerance[k]) << name[k] << " at " << f << " Hz";
    ++compared;
  }
  EXPECT_GE(compared, 13);
}

// Issue 10, item 2: the lateral-torsional rail in both domains. The wheel-flat case's ballasted track
// (flat removed, FRA 5 + Sato), 6 m at 150 km/h, the time domain with track.lateral = true over 2
// seeds against the frequency domain (whose lateral field comes from the coupled forces through the
// discrete receptances): the rail's lateral sound power per band 315 Hz - 2 kHz within 3 dB (8 seeds
// give 1.3 dB: bench/domains.py --lateral, docs/validation.md).
TEST(TimeVsFrequency, LateralRailAgreesOnBallastedTrack) {
  const std::string file = RAILNOISE_SOURCE_DIR "/cases/wheel_flat_150kmh.toml";
  const std::vector<std::string> base = {"vehicle.flats=[]", "track.irregularity=\"fra5\"", "track.roughness=\"sato\"",
                                         "run.travel_distance=\"6 m\"", "run.start_position=\"-3 m\"",
                                         "sound.compare_without_flats=false", "sound.passby_model=false"};
  const int seeds = 2;
  std::map<int, double> time_W;
  for (int seed = 1; seed <= seeds; ++seed) {
    auto sets = base;
    sets.push_back("track.lateral=true");
    sets.push_back("track.roughness_seed=" + std::to_string(seed));
    const auto pr = pipeline::build(config::read_case_file(file, sets));
    const auto s = pipeline::sound(pr, dynamics::simulate(pr.interaction, pr.settings));
    ASSERT_EQ(s.power_rail_lateral_W.size(), s.bands.size());
    for (std::size_t b = 0; b < s.bands.size(); ++b) time_W[s.bands.bands[b].index] += s.power_rail_lateral_W[b] / seeds;
  }
  auto sf = base;
  sf.push_back("run.domain=\"frequency\"");
  const auto pf = pipeline::build(config::read_case_file(file, sf));
  const auto fs = pipeline::sound(pf, frequency::vibration_field(pipeline::case_vibration(pf, pipeline::case_spectra(pf))));
  int compared = 0;
  for (std::size_t q = 0; q < fs.bands.size(); ++q) {
    const double f = fs.bands.bands[q].centre;
    const auto it = time_W.find(fs.bands.bands[q].index);
    if (f < 300 || f > 2100 || it == time_W.end()) continue;
    EXPECT_NEAR(10 * std::log10(it->second), 10 * std::log10(fs.power_rail_lateral_W[q]), 3.0) << f << " Hz";
    ++compared;
  }
  EXPECT_GE(compared, 9);
}
