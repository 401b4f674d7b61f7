// SPDX-License-Identifier: GPL-3.0-or-later
// Frequency weightings A, C and Z to IEC 61672-1:2013 Annex E.
//
//   C(f) = 20 lg[ f4² f² / ((f² + f1²)(f² + f4²)) ] − C1000                        (E.1)
//   A(f) = 20 lg[ f4² f⁴ / ((f² + f1²)(f² + f2²)^½ (f² + f3²)^½ (f² + f4²)) ] − A1000  (E.6)
//   Z(f) = 0
// with the pole frequencies derived from fr = 1 kHz, fL = 10^1.5 Hz, fH = 10^3.9 Hz, D² = ½ and
// fA = 10^2.45 Hz (E.2–E.5, E.7–E.8) and the normalisation constants C1000 = −0.062 dB,
// A1000 = −2.000 dB as printed in the standard (not re-normalised: A(1 kHz) = +0.0003 dB).
#pragma once

#include <span>
#include <vector>

#include "railnoise/signal/filters.hpp"

namespace railnoise::signal {

enum class Weighting { A, C, Z };

struct WeightingConstants {
  double f1, f2, f3, f4;  // Hz
  double a1000_db = -2.000;
  double c1000_db = -0.062;
};

// Pole frequencies computed from the Annex E formulas (f1 = 20.598997…, f2 = 107.65264…,
// f3 = 737.86223…, f4 = 12194.217… Hz).
const WeightingConstants& iec61672_constants();

// The bracket terms of E.1 and E.6 without the normalisation constant (dB).
double a_weighting_bracket_db(double f);
double c_weighting_bracket_db(double f);

// Weighting in dB at frequency f (Hz, f > 0; at f = 0, −∞ for A and C).
double weighting_db(Weighting w, double f);

// Band levels plus the weighting at each band's exact mid-frequency (IEC 61672-1 Table 3 is the
// weighting at the exact mid-frequency rounded to 0.1 dB). Sizes must match.
std::vector<double> weight_band_levels(std::span<const double> levels_db,
                                       std::span<const double> exact_centres, Weighting w);

// Digital weighting filter for sampling rate fs (> 2 kHz). The analog A filter is
// s⁴/((s+ω1)²(s+ω2)(s+ω3)(s+ω4)²), C is s²/((s+ω1)²(s+ω4)²), ω = 2πf. The poles at f1, f2, f3
// go through the bilinear transform (exact enough as they lie far below fs/2). The double pole
// at f4 = 12.2 kHz uses the matched z-transform with a double zero at z = −q, q fitted so the
// response is exact at fs/4: the plain bilinear transform is 2.4 dB low at 12 kHz for
// fs = 48 kHz, this design stays within 0.06 dB of the analytic curve from 10 Hz to fs/4 for
// fs = 16 … 96 kHz. The gain is set to the analytic value at 1 kHz. Z gives an empty cascade.
Sos weighting_filter(Weighting w, double fs);

// Causal weighting of a time history (identity for Z).
std::vector<double> apply_weighting(std::span<const double> x, double fs, Weighting w);

}  // namespace railnoise::signal
