// SPDX-License-Identifier: GPL-3.0-or-later
// Continuous wavelet transform with the Morlet wavelet, computed per scale by FFT
// (Torrence & Compo 1998, "A practical guide to wavelet analysis", BAMS 79, eqs. 1–4, 12).
//
//   ψ̂(sω) ∝ e^{−(sω − ω0)²/2} for ω > 0 (0 for ω ≤ 0), ω0 = 6.
//   W_n(s) = Σ_k x̂_k Ψ(sω_k) e^{iω_k n δt} (inverse FFT), x̂ = FFT/M of the record with its mean
//   removed and zero-padded to M, the next power of two ≥ N.
// Frequency of a scale: f = ω0/(2π s), where ψ̂(sω) peaks; a sine of frequency f has its ridge
// at this scale. Torrence & Compo's Fourier period λ = 4πs/(ω0 + √(2 + ω0²)) is 1.4 % shorter
// than 1/f for ω0 = 6 and is reported as well.
//
// Normalisations (the power map P(s, t)):
//  * mean_square (default): Ψ = 2 e^{−(sω−ω0)²/2}, P = |W|²/2 in signal units². A sine of
//    amplitude a and frequency f gives P = a²/2 (its mean square) on its ridge, independent of
//    the sampling rate, the record length and f, so maps of different signals and
//    different records share one absolute scale. Stationary noise of one-sided PSD S(f) gives
//    E[P] = S(f)·B(s), with the equivalent bandwidth B(s) = 1/(2√π s) = √π f/ω0 (≈ 0.295 f).
//  * variance: Torrence & Compo eq. (6) normalisation Ψ = (2πs/δt)^½ π^{−¼} e^{−(sω−ω0)²/2},
//    P = |W|²/σ². White noise gives E[P] = 1 at every scale, so the map is relative
//    to white noise of the record's own variance σ².
// Cone of influence: the e-folding time of the edge effect at scale s is √2 s (T&C §3g); at a
// time a distance d from the nearer record end, powers at frequencies below
// coi_frequency = ω0/(2π d/√2) are affected by the ends (capped at fs/2).
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

namespace railnoise::signal {

using PowerMap = Eigen::Array<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

enum class WaveletNormalisation { mean_square, variance };

struct WaveletOptions {
  double f_lo = 0;                 // lowest analysis frequency (Hz, > 0)
  double f_hi = 0;                 // highest analysis frequency (Hz, ≤ fs/2)
  std::size_t scales = 60;         // number of log-spaced scales (≥ 2)
  double omega0 = 6.0;             // Morlet non-dimensional frequency
  WaveletNormalisation normalisation = WaveletNormalisation::mean_square;
};

struct WaveletMap {
  std::vector<double> time;            // s, n/fs
  std::vector<double> frequency;       // Hz, ascending, log-spaced from f_lo to f_hi
  std::vector<double> scale;           // s
  std::vector<double> fourier_period;  // s, Torrence & Compo λ(s)
  PowerMap power;                      // rows: scales (as `frequency`), columns: time
  std::vector<double> coi_frequency;   // Hz, per time sample
  double variance = 0;                 // σ² of the record (signal units²)
  WaveletNormalisation normalisation = WaveletNormalisation::mean_square;
};

WaveletMap morlet_wavelet_power(std::span<const double> x, double fs, const WaveletOptions& options);

}  // namespace railnoise::signal
