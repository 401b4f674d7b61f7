// SPDX-License-Identifier: GPL-3.0-or-later
// IIR filters in second-order-section (SOS) form: Butterworth design by the bilinear transform
// with pre-warping, causal filtering, zero-phase (forward–backward) filtering.
//
// Each section is H(z) = (b0 + b1 z⁻¹ + b2 z⁻²) / (1 + a1 z⁻¹ + a2 z⁻²), run in transposed
// direct form II in double precision. Analog prototypes are mapped with s = 2fs (z−1)/(z+1);
// the band-defining frequencies are pre-warped, Ω = 2fs tan(πf/fs), so that they keep their
// analog gain exactly (−3.01 dB for Butterworth corners).
#pragma once

#include <complex>
#include <span>
#include <vector>

namespace railnoise::signal {

struct Biquad {
  double b0 = 1, b1 = 0, b2 = 0;
  double a1 = 0, a2 = 0;
};
using Sos = std::vector<Biquad>;

// One analog section with ≤ 2 poles and ≤ (number of poles) finite zeros, in rad/s. Zeros
// missing relative to the poles lie at s = ∞ and map to z = −1.
struct AnalogSection {
  std::vector<std::complex<double>> zeros;
  std::vector<std::complex<double>> poles;
};

// Bilinear transform of a cascade of analog sections; the result is scaled so that
// |H(e^{i2πf_ref/fs})| = gain_at_ref (the scaling is spread evenly over the sections).
Sos bilinear_sos(const std::vector<AnalogSection>& sections, double fs, double f_ref,
                 double gain_at_ref = 1.0);

// Pre-warped analog angular frequency 2fs tan(πf/fs) (rad/s).
double prewarp(double f, double fs);

// Butterworth designs (order n ≥ 1). Band-pass: n is the prototype order, the filter has order
// 2n and −3.01 dB at f_lower and f_upper; unit gain at the digital image of √(Ω₁Ω₂).
Sos butterworth_lowpass(int order, double cutoff, double fs);
Sos butterworth_highpass(int order, double cutoff, double fs);
Sos butterworth_bandpass(int order, double f_lower, double f_upper, double fs);

// H(e^{i2πf/fs}) of the cascade.
std::complex<double> frequency_response(const Sos& sos, double f, double fs);

// Causal filtering from rest.
std::vector<double> sos_filter(const Sos& sos, std::span<const double> x);
// Mean square of the causal filter output over samples skip … N−1, without storing the output
// (filter banks). 0 if skip ≥ N.
double sos_filter_mean_square(const Sos& sos, std::span<const double> x, std::size_t skip = 0);

// Zero-phase filtering: forward, then backward through the same cascade, so the magnitude is
// |H|² (−6.02 dB at a Butterworth corner, effective order 2n) and the phase is zero. The ends
// are extended by odd reflection over three time constants of the slowest pole (at least
// 3(2·sections + 1) samples, at most N − 1) and the states start in steady state for the end
// value (as scipy's sosfiltfilt), which suppresses start-up transients. Where an end sample
// lies away from the local mean (a tone ending mid-cycle), the odd reflection shifts that mean
// by up to twice the distance, and a residual end effect decays over a few time constants of
// the slowest pole.
std::vector<double> zero_phase_filter(const Sos& sos, std::span<const double> x);

// Zero-phase Butterworth filtering of a time history (checked input; order n per pass).
std::vector<double> lowpass_zero_phase(std::span<const double> x, double fs, double cutoff,
                                       int order = 4);
std::vector<double> highpass_zero_phase(std::span<const double> x, double fs, double cutoff,
                                        int order = 4);
std::vector<double> bandpass_zero_phase(std::span<const double> x, double fs, double f_lower,
                                        double f_upper, int order = 4);

}  // namespace railnoise::signal
