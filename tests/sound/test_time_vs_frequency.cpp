// SPDX-License-Identifier: GPL-3.0-or-later
// The two rolling-noise paths against each other (issue 5): the nonlinear time-domain engine on a
// synthesised FRA 5 + Sato profile and the linear frequency-domain model on the same spectrum, for
// a wheel on the ballasted track of the wheel-flat case (flat removed), where contact never opens.
// One realisation over 2 m is a short random record: a band's level scatters by about
// 4.34/sqrt(B T) dB (1.3 dB at 1 kHz, 4 dB at 100 Hz), so this test asserts the A-weighted total
// (2 dB) and the contact force per band from 200 Hz to 2 kHz (3 dB); the 1 dB per band of issue 5
// needs averaging over seeds and longer runs (docs/validation.md).
#include <gtest/gtest.h>

#include <cmath>

#include "railnoise/acoustics/sound_model.hpp"
#include "railnoise/config/case_io.hpp"
#include "railnoise/frequency/case_model.hpp"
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

  const auto pt = dynamics::prepare_run(ct);
  const auto rt = dynamics::simulate(pt.model, pt.settings);
  const auto st = acoustics::compute_sound(pt, rt);
  const auto pf = dynamics::prepare_run(cf);
  const auto cs = frequency::case_spectra(pf);
  const auto fdv = frequency::case_vibration(pf, cs);
  const auto sfr = acoustics::compute_sound(pf, acoustics::vibration_field(fdv));
  EXPECT_NEAR(st.receivers.at(0).LAeq_dB, sfr.receivers.at(0).LAeq_dB, 2.0);

  // Contact force per band.
  const auto table = output::run_band_table(pt, rt);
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
}
