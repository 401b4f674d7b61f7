// SPDX-License-Identifier: GPL-3.0-or-later
// A small RIFF/WAVE reader for measured signals: PCM 16, 24 and 32 bit, IEEE float 32 and 64 bit,
// plain (format tag 1 / 3) or WAVE_FORMAT_EXTENSIBLE with a PCM or float sub-format.
// Samples are returned in full-scale units: PCM divided by 2^(bits−1) (so −1 ≤ x < 1), float as
// stored. Anything else (8-bit, compressed formats, truncated or malformed files, NaN/∞ float
// samples) throws railnoise::InputError naming the file and the problem.
#pragma once

#include <string>
#include <vector>

namespace railnoise::analysis {

struct WavData {
  std::string path;
  double sample_rate = 0;   // Hz
  int bits_per_sample = 0;
  bool is_float = false;
  std::vector<std::vector<double>> channels;  // channels[c][n], full-scale units
  std::size_t frames() const { return channels.empty() ? 0 : channels[0].size(); }
};

WavData read_wav(const std::string& path);

// True if the file starts with "RIFF....WAVE".
bool looks_like_wav(const std::string& path);

// Writes a PCM (16/24/32 bit) or float (32 bit) WAV file from samples in full-scale units
// (PCM clipped to [−1, 1)). For tests, for exporting filtered signals and for the auralisation.
// A non-empty `comment` is written as a LIST/INFO chunk with ICMT (after the samples; readers
// that do not know it skip it).
void write_wav(const std::string& path, double sample_rate, const std::vector<std::vector<double>>& channels,
               int bits_per_sample, bool is_float, const std::string& comment = "");

}  // namespace railnoise::analysis
