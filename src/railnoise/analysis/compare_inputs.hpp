// SPDX-License-Identifier: GPL-3.0-or-later
// The inputs of `railnoise compare` (compare.hpp): the results folder's files (time_history.csv or
// time_history/*.npy, summary.json, frf.csv, sound.csv) and the measured FRF and spectrum tables.
// Every problem is an InputError naming the file, the column or key, the value and the rule.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "railnoise/analysis/analyze.hpp"
#include "railnoise/analysis/compare.hpp"

namespace railnoise::analysis::compare_detail {

// A CSV of text cells: the header and the rows ('#' comment lines and blank lines skipped).
struct TextTable {
  std::string path;
  std::vector<std::string> names;
  std::vector<std::vector<std::string>> rows;
  int column(const std::string& name) const;  // -1 if absent
  // The column's index; InputError naming the file and the column if absent.
  std::size_t required(const std::string& name) const;
  // The cell as a number; InputError naming the file, data row, column and cell if it is not one.
  double number(std::size_t row, std::size_t column) const;
};
TextTable read_text_table(const std::string& path);

// A 1-D little-endian float64 NumPy array (.npy version 1.0 – 3.0, C order).
std::vector<double> read_npy(const std::string& path);

// The run's time history (time_history.csv, else time_history/ with columns.json) and its valid
// frequency limit run.max_frequency_Hz from summary.json.
struct RunTimeHistory {
  TimeSeries series;
  std::string file;  // relative to the results folder
  double max_frequency_Hz = 0;
};
RunTimeHistory read_run_time_history(const std::string& dir);

// frf.csv: |receptance| per point (m/N) on the run's frequencies.
struct RunFrfCurve {
  std::string point;
  std::vector<double> f_Hz, receptance_abs;
};
std::vector<RunFrfCurve> read_run_frf(const std::string& dir);

// sound.csv: the total sound pressure level per receiver and model.
struct RunSoundSpectrum {
  std::string receiver, model;
  std::vector<int> band_index;  // third-octave band numbers
  std::vector<double> lp_db;    // Lp re 20 µPa, Z-weighted, time average over the run
};
std::vector<RunSoundSpectrum> read_run_sound(const std::string& dir);

enum class FrfQuantity { inertance, mobility, receptance };
std::string frf_quantity_name(FrfQuantity q);
std::string frf_quantity_unit(FrfQuantity q);  // m_per_s2_per_N, m_per_s_per_N, m_per_N
std::optional<FrfQuantity> frf_quantity_from_name(const std::string& name);

// How a measured CSV is laid out, from its header: a frequency column (f, f_Hz, freq, frequency,
// frequency_Hz; "[Hz]" or "(Hz)" allowed) makes an FRF, a band column (band, band_Hz,
// band_nominal_Hz, band_centre_Hz) a spectrum, anything else is a time series.
enum class MeasuredLayout { time_series, frequency, bands };
MeasuredLayout measured_layout(const std::string& path);

struct MeasuredFrf {
  std::string column;          // the magnitude, dB or real-part column
  FrfQuantity quantity = FrfQuantity::inertance;
  std::vector<double> f_Hz, abs;  // |H| in SI units
};
struct MeasuredFrfs {
  std::vector<MeasuredFrf> curves;
  std::vector<std::string> left_out;  // columns not used
};
// columns: magnitude columns, "dB" columns (20 lg|H| re 1 unit) or real-part columns whose
// imaginary part is the same name with re/real → im/imag; quantity: "" or inertance|mobility|
// receptance. Frequencies strictly increasing and > 0.
MeasuredFrfs read_measured_frf(const std::string& path, const std::vector<std::string>& columns,
                               const std::string& quantity);

struct MeasuredSpectrum {
  std::string column;
  bool a_weighted = false;      // the column's name says dBA, LpA or LAeq
  std::vector<int> band_index;  // third-octave band numbers (IEC 61260-1)
  std::vector<double> level_db;
};
struct MeasuredSpectra {
  std::vector<MeasuredSpectrum> spectra;
  std::vector<std::string> left_out;
};
MeasuredSpectra read_measured_spectrum(const std::string& path, const std::vector<std::string>& columns);

// Shared by the compare*.cpp files.
// Fills the band sums and the mean, rms and largest band differences of a pair.
void summarise_bands(PairComparison& p);
// Adds a band where both levels are finite; notes a band without power in either signal.
void add_band(PairComparison& p, const signal::Band& band, double measured_db, double computed_db,
              std::vector<std::string>& notes, std::size_t points);
// (measured, run) pairs: run empty → auto_run for each, one → for each, else one per measured.
std::vector<std::pair<std::string, std::string>> pair_up(const std::vector<std::string>& measured,
                                                         const std::vector<std::string>& run,
                                                         const std::string& auto_run);
// The kinds (compare_frf.cpp, compare_time.cpp).
void compare_frf(Comparison& c, const CompareOptions& o);
void compare_time_series(Comparison& c, const CompareOptions& o);
void compare_passby(Comparison& c, const CompareOptions& o);

}  // namespace railnoise::analysis::compare_detail
