// SPDX-License-Identifier: GPL-3.0-or-later
// Octave and one-third-octave bands to IEC 61260-1:2014, base 10, and band levels.
//
// Band number x (integer, x = 0 ↔ 1 kHz):
//   third-octave  f_m = 1000·10^(x/10) Hz,  edges f_m·10^(±1/20)
//   octave        f_m = 1000·10^(3x/10) Hz, edges f_m·10^(±3/20)
// Computations use the exact f_m and edges; the ISO 266 R10 preferred numbers (…, 800, 1000,
// 1250, …; octaves 31.5, 63, 125, …) are labels only.
//
// Two ways to band levels (both return mean squares in signal units², per band):
//  * band_mean_squares_from_psd — integrates a one-sided PSD between the exact band edges with
//    partial-bin redistribution (linear interpolation of the cumulative power; EN 15610 Annex C
//    style). Used for spectra of simulated responses and of long stationary records: the result
//    is an ideal (brick-wall) band, limited by the frequency resolution Δf at low bands.
//  * FilterBank — 6th-order Butterworth band-pass filters (order-3 prototype, bilinear transform
//    with pre-warped edges) in a multirate structure: each band is filtered at the rate
//    fs/2^k at which 1/16 < f_m/(fs/2^k) ≤ 1/8, after k halvings through a 6th-order Butterworth
//    anti-alias low-pass at 0.2 × the current rate. Bands above fs/8 (only at the full rate) use
//    an 8th-order band-pass (order-4 prototype) because the bilinear warping near fs/2 flattens
//    the lower skirt. Meets the class-1 attenuation limits (IEC 61260:1995 / ANSI S1.11 values,
//    see tests) for bands whose upper edge is below fs/2. Used for time signals where a standard
//    filter bank is wanted (measured pass-by and axle-box signals, `railnoise analyze`).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "railnoise/signal/fft.hpp"
#include "railnoise/signal/filters.hpp"

namespace railnoise::signal {

enum class BandKind { octave, third_octave };

struct Band {
  int index = 0;        // band number x
  double centre = 0;    // exact mid-band frequency f_m (Hz)
  double lower = 0;     // lower edge f_1 (Hz)
  double upper = 0;     // upper edge f_2 (Hz)
  double nominal = 0;   // ISO 266 nominal frequency (Hz), label only
  std::string label;    // nominal frequency as text: "31.5", "1000", "12500"
};

Band make_band(BandKind kind, int index);
// Nominal (R10 preferred) frequency of band x.
double nominal_frequency(BandKind kind, int index);
// Number of the band whose [f_1, f_2) contains f (> 0).
int band_index_containing(BandKind kind, double f);

struct BandSet {
  BandKind kind = BandKind::third_octave;
  std::vector<Band> bands;
  std::size_t size() const { return bands.size(); }
  std::vector<double> centres() const;
  std::vector<double> nominals() const;
};

// All bands from the one containing f_lo to the one containing f_hi (Hz, 0 < f_lo ≤ f_hi).
BandSet make_band_set(BandKind kind, double f_lo, double f_hi);

// Mean square per band from a one-sided PSD (see fft.hpp for the bin intervals). Every band's
// upper edge must not exceed fs/2.
std::vector<double> band_mean_squares_from_psd(const Spectrum& psd, const BandSet& bands);

// Convenience: periodogram (rectangular window, Parseval-exact) of x, then the PSD method.
std::vector<double> band_mean_squares_fft(std::span<const double> x, double fs,
                                          const BandSet& bands);

class FilterBank {
 public:
  // Every band's upper edge must lie below fs/2.
  FilterBank(BandSet bands, double fs);
  // Mean square of each band-filtered signal. The filters start at rest; the first
  // `discard_seconds` of every band output (its start-up transient lasts a few 1/(f_2 − f_1))
  // are left out of the average. With 0 the whole record is averaged.
  std::vector<double> mean_squares(std::span<const double> x, double discard_seconds = 0.0) const;
  // Magnitude of the effective response of band i to a stationary sine at f (0 ≤ f ≤ fs/2),
  // including the anti-alias stages and the folding of f at each halving.
  double response(std::size_t band, double f) const;
  // Number of halvings before band i is filtered.
  int stage(std::size_t band) const { return stages_[band]; }
  const BandSet& bands() const { return bands_; }
  double sampling_rate() const { return fs_; }

 private:
  BandSet bands_;
  double fs_;
  Sos anti_alias_;               // designed for a normalised rate; identical at every stage
  std::vector<Sos> band_filters_;
  std::vector<int> stages_;
};

// Convenience: FilterBank(bands, fs).mean_squares(x).
std::vector<double> band_mean_squares_filter_bank(std::span<const double> x, double fs,
                                                  const BandSet& bands);

}  // namespace railnoise::signal
