// SPDX-License-Identifier: GPL-3.0-or-later
// `railnoise analyze`: acoustic and vibration metrics of measured (or simulated) time series,
// through the same band-level code as the simulation's spectra.csv (output/spectra.hpp).
//
// Input: a CSV table (a time column plus signal columns) or a WAV file (channels ch1, ch2, …).
// Output: band levels, overall levels (Leq, L_Fmax; L_Aeq and L_AFmax for pressure),
// Fast-weighted level histories, zero-phase low-pass filtered signals and, on request, Morlet
// wavelet power maps. See docs/signal.md, "Spectra and railnoise analyze".
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "railnoise/output/spectra.hpp"
#include "railnoise/signal/levels.hpp"
#include "railnoise/signal/wavelet.hpp"

namespace railnoise::analysis {

// A uniformly sampled multichannel record.
struct TimeSeries {
  std::string path;
  std::string format;        // "CSV" or e.g. "WAV, 24-bit PCM"
  std::string time_column;   // CSV: the time column's name; WAV: ""
  double t0 = 0;             // time of the first sample (s)
  double sampling_rate = 0;  // Hz
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;  // columns[c][n]
  std::size_t samples() const { return columns.empty() ? 0 : columns[0].size(); }
};

// Tolerance on the time column of a CSV record: every sample lies within 10 % of the mean step of
// the uniform grid through the first and the last sample (printed times may be rounded).
inline constexpr double kSamplingTolerance = 0.1;

// Reads a CSV table or a WAV file (recognised by its RIFF header, else by the .wav extension).
// CSV: the time column is the one named t, t_s, time or time_s (case-insensitive, a " [s]" or
// " (s)" suffix allowed), else the first column if it increases. The sampling must be uniform.
// `calibration` multiplies every sample (WAV: pascals, or the quantity's unit, per full-scale
// unit). Bad input throws InputError naming the file and the problem.
TimeSeries read_time_series(const std::string& path, double calibration = 1.0);

// The quantity a column name announces: "..._m_per_s2", "acceleration" → acceleration;
// "..._m_per_s", "velocity" → velocity; "..._Pa", "pressure" → pressure; "..._N", "force" → force.
std::optional<signal::Quantity> quantity_from_name(const std::string& name);
std::optional<signal::Quantity> parse_quantity(const std::string& text);

struct AnalyzeOptions {
  std::vector<std::string> columns;           // empty: every signal column of known quantity
  std::optional<signal::Quantity> quantity;   // empty: from the column names (WAV: pressure)
  signal::BandKind bands = signal::BandKind::third_octave;
  signal::Weighting weighting = signal::Weighting::Z;
  output::BandMethod method = output::BandMethod::fft;
  double lowpass_Hz = 0;                      // 0: no filtered signals
  int lowpass_order = 4;                      // Butterworth order per pass (zero-phase: 2×)
  bool wavelet = false;
  std::size_t wavelet_scales = 60;
  double calibration = 1.0;
  output::LevelReferences references;
  double level_interval_s = 1e-3;             // output step of the Fast level histories
};

// Wavelet maps are limited to records of this many samples (memory: scales × samples doubles).
inline constexpr std::size_t kMaxWaveletSamples = 500000;

struct SignalLevels {
  std::string name;
  signal::Quantity quantity = signal::Quantity::pressure;
  double reference = 1;
  double rms = 0;             // unweighted, mean included (signal units)
  double leq_db = 0;          // Leq with the chosen weighting (L_Aeq if A), whole record
  double lfmax_db = 0;        // maximum of the Fast level with the chosen weighting
  double laeq_db = std::numeric_limits<double>::quiet_NaN();    // pressure only
  double lafmax_db = std::numeric_limits<double>::quiet_NaN();  // pressure only
};

struct Analysis {
  TimeSeries input;                         // the selected columns only
  std::vector<signal::Quantity> quantities; // per selected column
  AnalyzeOptions options;
  output::BandTable bands;
  std::vector<SignalLevels> levels;
  std::vector<signal::LevelHistory> fast;   // per column, chosen weighting, Fast
  std::vector<std::vector<double>> lowpassed;
  std::vector<signal::WaveletMap> wavelets;
  std::vector<std::string> notes;           // e.g. columns left out
};

Analysis analyze(TimeSeries input, const AnalyzeOptions& options);
Analysis analyze_file(const std::string& path, const AnalyzeOptions& options);

// The files of an analysis (names as written by write_analysis).
std::string bands_csv(const Analysis& a);
std::string levels_csv(const Analysis& a);
std::string fast_levels_csv(const Analysis& a);
std::string lowpass_csv(const Analysis& a);
std::string wavelet_csv(const Analysis& a);
nlohmann::json analysis_summary(const Analysis& a, const std::vector<std::string>& files);

// Writes bands.csv, levels.csv, levels_fast.csv, [lowpass.csv], [wavelet.csv] and summary.json
// into dir; returns the names written.
std::vector<std::string> write_analysis(const std::string& dir, const Analysis& a);

// results/<input file stem>-analysis, or -analysis-2, -3, ... when that folder holds the analysis
// of another file of the same name: two inputs never overwrite each other's results.
std::string default_analysis_directory(const std::string& input_path);

}  // namespace railnoise::analysis
