// SPDX-License-Identifier: GPL-3.0-or-later
// The options of `railnoise analyze` as text (command line, Python keywords) and their parsing,
// with errors that name the option, the value and the rule.
#pragma once

#include <string>
#include <vector>

#include "railnoise/analysis/analyze.hpp"

namespace railnoise::analysis {

struct AnalyzeTextOptions {
  std::vector<std::string> columns;
  std::string quantity;                    // "" : from the column names
  std::string bands = "third-octave";      // third-octave | octave
  std::string weighting = "Z";             // A | C | Z
  std::string method = "fft";              // fft | filter-bank
  std::string lowpass;                     // "" or a frequency with unit, e.g. "2 kHz"
  bool wavelet = false;
  double calibration = 1.0;
};

// InputError with key = the option name (prefix "--" for the command line, "" for Python).
AnalyzeOptions parse_options(const AnalyzeTextOptions& text, const std::string& prefix = "--");

}  // namespace railnoise::analysis
