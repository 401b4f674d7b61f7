// SPDX-License-Identifier: GPL-3.0-or-later
// Track decay rate (EN 15461:2008+A1:2010, Formula 1; physics-and-standards.md §1.5) and the
// exponential rail vibration field of the frequency-domain model:
//   |v(x)|^2 = |v(0)|^2 e^{-2 beta |x|},  DR = 20 lg(e) beta = 8.686 beta dB/m,
//   int_{-inf}^{inf} |v|^2 dx = |v(0)|^2 / beta.
#pragma once

#include <span>
#include <vector>

namespace railnoise::frequency {

// Standard excitation grid, in sleeper bays from the accelerometer at x_0 (29 points, 0 ... 66).
std::vector<double> en15461_standard_grid_bays();

// Delta x_n (m) for ascending positions x_0 < x_1 < ... (distances from the accelerometer):
// x_0 from itself to halfway to x_1; interior points halfway to each neighbour; the last point
// symmetric about itself (x_N - x_{N-1}).
std::vector<double> en15461_delta_x(std::span<const double> x_m);

// DR = 4.343 / sum_n (|A(x_n)|^2/|A(x_0)|^2) Delta x_n  (dB/m), where frf_mean_square[n] is the
// band-averaged |A(x_n)|^2 (mobility or accelerance, one kind throughout).
double en15461_decay_rate_dB_per_m(std::span<const double> frf_mean_square,
                                   std::span<const double> x_m);

// Measurable floor of the grid, DR_min = 4.343 / x_max (dB/m); EN 15461 calls a band unsuitable
// when DR < 2 DR_min.
double en15461_floor_dB_per_m(std::span<const double> x_m);

// dB/m <-> amplitude decay beta (Np/m).
double decay_rate_dB_per_m_from_beta(double beta_per_m);
double beta_from_decay_rate(double decay_rate_dB_per_m);

// e^{-2 beta |x - x_w|}: snapshot factor of the field of a wheel at x_w.
double field_factor(double beta_per_m, double x_m, double wheel_x_m);
// The same averaged over a pass: wheel at x_w + V t for 0 <= t <= T (closed form,
// (1/VT) int e^{-2 beta |s|} ds over the distances covered). T = 0 gives field_factor.
double passby_field_factor(double beta_per_m, double x_m, double wheel_x0_m, double speed_m_per_s,
                           double duration_s);

// Tributary lengths of field points (ascending): halfway to each neighbour; an end point takes
// the half-spacing on its open side too (as acoustics::VibrationField does).
std::vector<double> tributary_lengths(const std::vector<double>& x_m);

}  // namespace railnoise::frequency
