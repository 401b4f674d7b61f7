// SPDX-License-Identifier: GPL-3.0-or-later
// The frequency-domain rolling-noise model of a case (run.domain = "frequency"): wheel, contact
// spring and rail receptances from the case's vehicle and track, the combined roughness from
// track.irregularity / track.roughness with the Hertzian line filter, and the vibration field on
// the same points as the time-domain run.
#pragma once

#include "railnoise/frequency/rolling.hpp"
#include "railnoise/pipeline/model.hpp"

namespace railnoise::pipeline {

struct CaseSpectra {
  frequency::InteractionSpectra spectra;   // speed independent (reuse over a speed study)
  signal::BandSet bands;
  // run.rail_model = "waveguide": the waveguide rail's validity note and the wall time of its
  // receptances (computed here, once per case); empty / 0 for the beam.
  std::string rail_note;
  double rail_wall_time_s = 0;
};

// Receptances of the case (bands: third octaves from 50 Hz to run.max_frequency).
CaseSpectra case_spectra(const Model& m);

// Vibration at the case's speed over its travel time, with the case's roughness.
frequency::FrequencyDomainVibration case_vibration(const Model& m, const CaseSpectra& s);

}  // namespace railnoise::pipeline
