// SPDX-License-Identifier: GPL-3.0-or-later
// The auralisation of a run (issue 15): which recording each results folder gets, from the case.
#pragma once

#include <string>
#include <vector>

#include "railnoise/auralisation/auralise.hpp"
#include "railnoise/pipeline/pipeline.hpp"

namespace railnoise::pipeline {

// The recordings of a run (output.passby_wav; none without sound or without the efficiency
// model): the train pass-by at each receiver (time domain with [train]), else the run's window
// (time domain) or stationary noise (frequency domain).
std::vector<auralisation::Recording> recordings(const Model& m, const Solution& s, const acoustics::SoundResult* sound,
                                                const acoustics::TrainPassby* passby);

// Writes them into dir (the WAV files and passby_wav.json); returns the names written.
std::vector<std::string> write_auralisation(const Model& m, const Solution& s, const acoustics::SoundResult* sound,
                                            const acoustics::TrainPassby* passby, const std::string& dir);

// The output.passby_wav keys this case does not use, as warnings naming them.
std::vector<std::string> unused_auralisation_warnings(const config::Case& c);

}  // namespace railnoise::pipeline
