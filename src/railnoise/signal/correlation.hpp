// SPDX-License-Identifier: GPL-3.0-or-later
// Band-limited resampling and alignment of two records by cross-correlation (railnoise compare).
//
// Resampling (FFT method, as e.g. Oppenheim & Schafer, "Discrete-Time Signal Processing", 3rd ed.,
// sec. 4.6, with an ideal low-pass): the record of N samples at fs_in is transformed, its spectrum
// cut at the new Nyquist frequency fs_out/2 (a brick-wall anti-alias filter: nothing above it is
// kept, so nothing folds) or padded with zeros, and transformed back with M = round(N fs_out/fs_in)
// samples. The rate obtained is M fs_in / N, within 0.5/M of fs_out relatively (at most half a
// sample of drift over the record). The record is treated as periodic: a record whose ends differ
// a lot shows Gibbs ripples near its ends.
//
// Alignment: the cross-correlation r[k] = Σ_n a[n + k] b[n] of the mean-removed records (through
// the FFT, zero-padded so that it is linear, not circular) is searched for its largest magnitude
// over the lags at which the records overlap by at least `min_overlap` of the shorter one; a
// negative peak (opposite sign conventions) is found as well as a positive one. The correlation
// coefficient is Pearson's over the overlapping samples at that lag.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace railnoise::signal {

struct Resampled {
  std::vector<double> x;
  double sampling_rate = 0;  // M fs_in / N (Hz), the rate actually obtained
};

// Band-limited resampling of x (N ≥ 2 samples at fs_in) to about fs_out (see above).
Resampled resample_fft(std::span<const double> x, double fs_in, double fs_out);

struct Alignment {
  long lag_samples = 0;       // a[n + lag] lines up with b[n]
  std::size_t a_start = 0;    // first sample of a in the overlap
  std::size_t b_start = 0;    // first sample of b in the overlap
  std::size_t length = 0;     // samples in the overlap
  double correlation = 0;     // Pearson coefficient over the overlap, in [−1, 1]
};

// The lag at which b best matches a (see above); min_overlap in (0, 1].
Alignment align_by_cross_correlation(std::span<const double> a, std::span<const double> b, double min_overlap = 0.5);

// Pearson's correlation coefficient of two equally long records; 0 if either is constant.
double pearson_correlation(std::span<const double> a, std::span<const double> b);

}  // namespace railnoise::signal
