// SPDX-License-Identifier: GPL-3.0-or-later
// Band-level tables of time signals: the one code path behind `spectra.csv` of `railnoise run`
// and the band levels of `railnoise analyze` (see docs/signal.md, "Spectra and railnoise analyze").
//
// Method (default): FFT/PSD. The whole record (N samples at fs, T = N/fs) gives one
// rectangular-window periodogram (Parseval-exact, signal::power_spectral_density; or the Hann
// window's power-corrected one, BandTableOptions::window), which is integrated between the exact IEC 61260-1 band edges (signal::band_mean_squares_from_psd).
// The alternative is the multirate Butterworth filter bank (signal::FilterBank).
//
// Bands written: every band whose exact mid-frequency lies in the valid range [f_lo, f_hi]
// and whose upper edge lies below fs/2. f_lo defaults to 2/T (resolution Δf = 1/T: a band lower
// than that holds less than half an FFT bin), f_hi to fs/2 (`railnoise run`: run.max_frequency,
// where the time step and mesh stop being adequate).
#pragma once

#include <limits>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "railnoise/dynamics/interaction.hpp"
#include "railnoise/signal/bands.hpp"
#include "railnoise/signal/levels.hpp"
#include "railnoise/signal/weighting.hpp"

namespace railnoise::output {

enum class BandMethod { fft, filter_bank };

// Reference values of the levels (ISO 1683 defaults).
struct LevelReferences {
  double pressure = signal::reference::pressure;          // Pa
  double velocity = signal::reference::velocity;          // m/s
  double acceleration = signal::reference::acceleration;  // m/s²
  double force = signal::reference::force;                // N
  double of(signal::Quantity q) const;
};

// "Pa", "m_per_s", "m_per_s2", "N" (the unit spelling of the CSV column names).
std::string quantity_unit(signal::Quantity q);
// "pressure", "velocity", "acceleration", "force".
std::string quantity_name(signal::Quantity q);
// The square of the unit: "Pa2", "m2_per_s2", "m2_per_s4", "N2".
std::string quantity_unit_squared(signal::Quantity q);
// "20e-6_Pa", "1e-9_m_per_s", "1e-6_m_per_s2", "1_N" (other values as {:g}).
std::string reference_label(signal::Quantity q, double reference);
// "", "A", "C" (Z is unweighted, written as plain dB).
std::string weighting_letter(signal::Weighting w);

struct BandSignal {
  std::string name;  // as in time_history.csv, e.g. "contact_force_N[wheel1]"
  signal::Quantity quantity = signal::Quantity::force;
  std::span<const double> x;
};

struct BandTableOptions {
  signal::BandKind kind = signal::BandKind::third_octave;
  BandMethod method = BandMethod::fft;
  // The FFT method's periodogram window: rectangular (Parseval-exact, for records with impacts) or
  // Hann (power-corrected, for stationary rolling noise: no leakage of the low-frequency motion).
  signal::Window window = signal::Window::rectangular;
  double f_lo = 0;                       // lowest valid frequency (Hz); 0: 2/T
  double f_hi = 0;                       // highest valid frequency (Hz); 0: fs/2
  std::string f_hi_source = "fs/2";      // what limits f_hi, for the file headers
  signal::Weighting weighting = signal::Weighting::Z;  // added at each band's exact centre
  LevelReferences references;
  std::string time_span = "the whole record";
};

struct SignalBands {
  std::string name;
  signal::Quantity quantity = signal::Quantity::force;
  double reference = 1;
  std::vector<double> mean_squares;  // per band, unweighted (units²)
  std::vector<double> levels_db;     // per band, weighted, dB re reference (−∞ for zero power)
  double band_sum_db = -std::numeric_limits<double>::infinity();  // energetic sum of levels_db
  double mean_square = 0;            // whole record, mean included (units²)
  // FFT method: periodogram power below the first band's lower edge (DC included) and above
  // the last band's upper edge, so that Σ bands + below + above = mean_square (Parseval).
  // NaN for the filter bank.
  double mean_square_below = std::numeric_limits<double>::quiet_NaN();
  double mean_square_above = std::numeric_limits<double>::quiet_NaN();
  // "level_dB_re_1_N[contact_force_N[wheel1]]" ("level_dBA_re_…" when A-weighted).
  std::string column_name(signal::Weighting w) const;
};

struct BandTable {
  signal::BandSet bands;  // may be empty when the record is too short for the valid range
  BandMethod method = BandMethod::fft;
  signal::Window window = signal::Window::rectangular;
  signal::Weighting weighting = signal::Weighting::Z;
  LevelReferences references;
  double sampling_rate = 0;  // Hz
  std::size_t samples = 0;
  double duration_s = 0;     // T = N/fs
  double f_lo = 0, f_hi = 0; // valid range used (Hz)
  std::string f_hi_source;
  std::string time_span;
  std::vector<SignalBands> signals;
};

// The bands of the valid range (see the header comment); empty if none fits.
signal::BandSet valid_bands(signal::BandKind kind, double f_lo, double f_hi, double fs, bool strict_nyquist);

// Band levels of signals sampled at fs (all of the same length ≥ 2).
BandTable compute_band_table(const std::vector<BandSignal>& signals, double fs, const BandTableOptions& options);

// Wide CSV: "# " comment lines (title, method, window, time span, references, valid range),
// then band_nominal_Hz,band_centre_Hz,lower_Hz,upper_Hz and one level column per signal.
std::string band_table_csv(const BandTable& t, const std::string& title);
// {"kind", "method", "window", "time_span", "sampling_rate_Hz", "duration_s", "valid_range_Hz",
//  "bands_Hz" (nominal), "band_centre_Hz", "lower_Hz", "upper_Hz", "reference", "signals"
//  {name: [levels]}, "overall_dB" {name: band sum}, "parseval" {name: {mean_square, below, above}}}
nlohmann::json band_table_json(const BandTable& t);
std::string method_description(const BandTable& t);

// The simulation's signals: contact force, wheel and rail acceleration and velocity at each
// contact, velocity and acceleration at every probe (names as in time_history.csv).
std::vector<BandSignal> run_band_signals(const dynamics::InteractionResult& r);
// Third-octave table of a run: fs = 1/(dt·record_every), whole run, valid up to run.max_frequency.
BandTable run_band_table(const dynamics::InteractionResult& r, double max_frequency_Hz,
                         signal::Window window = signal::Window::rectangular);
std::string spectra_csv(const dynamics::InteractionResult& r, double max_frequency_Hz, const std::string& case_name);
std::string spectra_csv(const BandTable& run_table, const std::string& case_name);
nlohmann::json spectra_json(const dynamics::InteractionResult& r, double max_frequency_Hz,
                            signal::Window window = signal::Window::rectangular);

}  // namespace railnoise::output
