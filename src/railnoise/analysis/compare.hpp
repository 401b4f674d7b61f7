// SPDX-License-Identifier: GPL-3.0-or-later
// `railnoise compare MEASURED RESULTS`: measured data against a railnoise results folder.
//
// Kinds (docs/compare.md):
//   frf      a measured FRF (CSV: a frequency column and |H|, |H| in dB, or real and imaginary
//            parts) against frf.csv of `railnoise frf`, interpolated onto the measured frequencies;
//            per third-octave band level of |H| (the power mean over the measured frequencies in
//            the band), overall difference, peak frequencies matched.
//   axlebox  a measured acceleration (or velocity) record (CSV/WAV, read as by `analyze`) against
//   rail     the run's wheel (axlebox) or rail/probe (rail) time history: common rate (FFT
//            resampling of the faster one), alignment by cross-correlation (lag in s), correlation
//            coefficient over the aligned overlap, third-octave band and overall levels of both
//            over that overlap through the band code of `analyze` and spectra.csv.
//   passby   a calibrated microphone record (WAV/CSV) or a third-octave spectrum (CSV) against a
//            receiver's total sound pressure in sound.csv; per-band and A-weighted overall
//            differences.
// Differences are measured − computed (dB). Bad input throws InputError naming the file, the
// column or key, the value and the rule.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "railnoise/signal/bands.hpp"

namespace railnoise::analysis {

enum class CompareKind { frf, axlebox, rail, passby };
std::string compare_kind_name(CompareKind k);  // "frf", "axlebox", "rail", "passby"
std::optional<CompareKind> parse_compare_kind(const std::string& text);

struct CompareOptions {
  std::optional<CompareKind> kind;       // empty: told from the files (InputError where ambiguous)
  std::vector<std::string> columns;      // measured columns; empty: the ones the kind can tell
  std::vector<std::string> run_columns;  // the run's: time-history column, frf point, receiver;
                                         // none: the only candidate; one: for every measured
                                         // column; else one per measured column
  std::string quantity;                  // measured: acceleration|velocity|pressure (time series),
                                         // inertance|mobility|receptance (frf); "": from the names
  std::string model;                     // passby: the sound model of sound.csv; "": the only one
  double calibration = 1.0;              // multiplies the measured samples (WAV: units per full scale)
  double lowpass_Hz = 0;                 // axlebox, rail: zero-phase Butterworth low-pass (order 4 per
                                         // pass) of both records before alignment and correlation, as
                                         // seed 000's 2 kHz comparison; the bands are unfiltered; 0: none
};

// "--lowpass" as text with a unit ("2 kHz"); InputError naming the option otherwise.
double parse_lowpass(const std::string& text);

struct BandComparison {
  signal::Band band;
  double measured_db = 0, computed_db = 0, difference_db = 0;
  std::size_t points = 0;  // frf: measured frequencies in the band; 0 otherwise
};

// FRF peaks (local maxima of 20 lg|H| standing kPeakProminenceDb above their surroundings) and
// their match: the nearest computed peak within a third octave (|lg(f_c/f_m)| ≤ 0.1).
inline constexpr double kPeakProminenceDb = 3.0;
struct PeakMatch {
  double measured_Hz = 0, computed_Hz = 0;
  double measured_db = 0, computed_db = 0;  // 20 lg|H| re 1 unit at the peaks
};

struct TimeAlignment {
  double sampling_rate_Hz = 0;  // the common rate
  std::string resampled;        // "measured", "computed" or "none"
  long lag_samples = 0;
  double lag_s = 0;             // measured time − run time of the aligned samples
  double correlation = 0;       // Pearson, over the overlap (of the low-passed records with --lowpass)
  double lowpass_Hz = 0;        // 0: none
  double overlap_s = 0;
  double measured_leq_db = 0, computed_leq_db = 0;  // over the overlap, broadband
  std::vector<double> t_s, measured, computed;      // the overlap, on the run's clock (low-passed)
};

struct PairComparison {
  std::string measured, computed;  // measured column; run column, frf point or receiver/model
  std::string quantity;            // acceleration, velocity, pressure, inertance, mobility, receptance
  std::string unit;                // m_per_s2, m_per_s, Pa, m_per_s2_per_N, m_per_s_per_N, m_per_N
  std::string reference;           // label of the level reference, e.g. "1e-6_m_per_s2"
  std::string weighting = "Z";     // of the band levels: "Z", or "A" (an A-weighted measured spectrum)
  std::vector<BandComparison> bands;
  double overall_measured_db = 0, overall_computed_db = 0, overall_difference_db = 0;  // band sums
  double mean_difference_db = 0, rms_difference_db = 0, max_abs_difference_db = 0;     // over bands
  std::optional<TimeAlignment> time;  // axlebox, rail, passby from a record
  // frf: the curves on the measured frequencies in the overlap, and the peaks.
  std::vector<double> f_Hz, measured_abs, computed_abs;
  std::vector<PeakMatch> peaks;
  std::size_t measured_peaks = 0, computed_peaks = 0;
  // passby: A-weighted band sums
  double overall_a_measured_db = 0, overall_a_computed_db = 0, overall_a_difference_db = 0;
};

struct Comparison {
  CompareKind kind = CompareKind::frf;
  std::string measured_path, measured_format, results_path;
  double calibration = 1.0;
  std::vector<std::string> run_files;  // what was read from the results folder
  std::vector<PairComparison> pairs;
  std::vector<std::string> notes;      // columns left out, limits applied
};

Comparison compare(const std::string& measured_path, const std::string& results_dir, const CompareOptions& options);

// The tables (one header, one kind of row each) and the summary.
std::string compare_bands_csv(const Comparison& c);    // pair × band
std::string compare_summary_csv(const Comparison& c);  // pair
std::string compare_peaks_csv(const Comparison& c);    // frf: matched peak
std::string compare_frf_csv(const Comparison& c);      // frf: pair × measured frequency
std::string compare_time_csv(const Comparison& c);     // time series: pair × aligned sample
nlohmann::json compare_json(const Comparison& c, const std::vector<std::string>& files);

// Writes compare_bands.csv, compare_summary.csv, the kind's curve table and compare.json into dir
// (replaced as a whole); returns the names written.
std::vector<std::string> write_comparison(const std::string& dir, const Comparison& c);

// results/<measured stem>-compare
std::string default_compare_directory(const std::string& measured_path);

}  // namespace railnoise::analysis
