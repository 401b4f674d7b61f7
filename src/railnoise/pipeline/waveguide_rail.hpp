// SPDX-License-Identifier: GPL-3.0-or-later
// The waveguide (SAFE) rail of the frequency-domain rolling path (run.rail_model = "waveguide";
// docs/frequency.md §8, docs/waveguide.md §5.6): the case's section meshed and reduced once, its
// receptances at the contact and on the EN 15461 grid at every frequency interaction_spectra
// samples, handed to the frequency module as a plain frequency::SampledTrack.
#pragma once

#include <string>

#include "railnoise/config/case.hpp"
#include "railnoise/frequency/receptance.hpp"
#include "railnoise/signal/bands.hpp"

namespace railnoise::pipeline {

struct WaveguideRail {
  frequency::SampledTrack track;
  std::string note;        // validity note: mesh, DOFs, support, what the contact point is
  double wall_time_s = 0;  // building the model and all samples
};

// lateral: fill the lateral and cross entries (track.lateral). points_per_band: interaction_spectra's.
WaveguideRail waveguide_rail(const config::Case& c, const signal::BandSet& bands, int points_per_band, bool lateral);

}  // namespace railnoise::pipeline
