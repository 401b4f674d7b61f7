// SPDX-License-Identifier: GPL-3.0-or-later
// The auralisation's files: one 24-bit 48 kHz WAV per receiver (auralise.hpp names them) and
// passby_wav.json with each file's calibration (Pa per full-scale unit), its target L_Aeq and
// how to measure it (`railnoise analyze FILE --weighting A --calibration FS`).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "railnoise/auralisation/auralise.hpp"

namespace railnoise::auralisation {

// What passby_wav.json says of one file.
struct WrittenFile {
  std::string file;
  double full_scale_Pa = 0, peak_Pa = 0, LAeq_dB = 0, duration_s = 0;
};

// Writes the recordings into dir (WAV files and passby_wav.json); returns the names written.
std::vector<std::string> write_recordings(const std::string& dir, const std::vector<Recording>& recordings);

// passby_wav.json of these recordings and their files.
nlohmann::json recordings_json(const std::vector<Recording>& recordings, const std::vector<WrittenFile>& files);

}  // namespace railnoise::auralisation
