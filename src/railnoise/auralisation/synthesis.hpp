// SPDX-License-Identifier: GPL-3.0-or-later
// Signal building blocks of the auralisation (docs/models.md §12): no rails, no case.
//   * band_gain_curve: a smooth gain over frequency through per-band node gains (log-log
//     interpolation between band centres, 24 dB/octave roll-off outside the bands);
//   * filter_sum_resample: y = IDFT[Σ_c H_c(f) X_c(f)] on a grid of another sampling rate (the
//     spectrum is cut or zero-padded at the new Nyquist frequency: filtering and band-limited
//     resampling in one FFT pair, exact for periodic signals);
//   * equalise: a zero-phase FFT equaliser whose node gains are iterated until the record's band
//     mean squares (periodogram, as `railnoise analyze`) equal a target;
//   * moving sources: the emission time of a straight-line, constant-speed source (closed form of
//     t = t_e + r(t_e)/c) and the received pressure p(t) = s(t_e) r_ref / r(t_e) (Doppler shift
//     by the time-varying delay, spherical spreading 1/r).
#pragma once

#include <functional>
#include <vector>

#include "railnoise/signal/bands.hpp"

namespace railnoise::auralisation {

// The gain |H(f_k)| at each frequency: node gain g_b at band centre f_b, interpolated linearly in
// (lg f, lg g); below the lowest band's lower edge and above the highest band's upper edge it
// falls at 24 dB per octave. Nodes of gain 0 count as 1e-6 of the largest (−120 dB). f_k = 0: 0.
std::vector<double> band_gain_curve(const signal::BandSet& bands, const std::vector<double>& node_gain,
                                    const std::vector<double>& frequencies);

// Σ_c H_c X_c of signals x_c (all of n samples at fs_in), resampled to fs_out: the output has
// round(n fs_out / fs_in) samples. gains[c][b]: node gains of signal c (band_gain_curve).
std::vector<double> filter_sum_resample(const std::vector<std::vector<double>>& x, double fs_in,
                                        const signal::BandSet& bands, const std::vector<std::vector<double>>& gains,
                                        double fs_out);

// Equalises x (zero-phase, circular) so that its band mean squares over the whole record equal
// target_ms (bands with a target of 0 are left as the record has them); `iterations` passes.
// Returns the largest remaining band error |10 lg(ms / target)| in dB.
double equalise(std::vector<double>& x, double fs, const signal::BandSet& bands, const std::vector<double>& target_ms,
                int iterations = 8);

// A source moving along x at speed V (x_s(t_e) = x0 + V t_e) at the lateral/vertical distance d
// from the receiver's line (receiver at x = xr): the emission time of the sound received at t,
// the root t_e < t of c (t − t_e) = sqrt((x_s(t_e) − xr)^2 + d^2) (|V| < c).
struct StraightPath {
  double x0_m = 0, speed_m_per_s = 0, receiver_x_m = 0, distance_m = 1, sound_speed_m_per_s = 343.2;
  double emission_time(double t) const;
  double distance_at(double t_e) const;  // r(t_e)
};

// The received pressure p(t_n) = s(t_e) r_ref / r(t_e), t_n = t0 + n/fs (n < samples): `emitted`
// gives the source signal at any emission time (already interpolated).
std::vector<double> moving_source(const StraightPath& path, const std::function<double(double)>& emitted,
                                  double t0_s, double fs, std::size_t samples, double r_ref_m = 1.0);

// A periodic signal e (e[n] at n/fs, period e.size()/fs) at a fractional sample position: cubic
// (Catmull-Rom) interpolation with wrap-around.
double periodic_cubic(const std::vector<double>& e, double position);

// Deterministic signs ±1 (a hash of seed and index): the random-sign sum Σ ε_j x_j of
// uncorrelated-phase signals has the mean square Σ x_j^2 in expectation (the incoherent sum).
double random_sign(unsigned seed, std::size_t index);

}  // namespace railnoise::auralisation
