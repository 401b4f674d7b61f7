// SPDX-License-Identifier: GPL-3.0-or-later
// The vibration field: what the solvers hand to the sound stage. Both paths produce it, the time
// domain (dynamics/, from recorded velocity histories) and the frequency domain (frequency/, from
// receptances and roughness), so acoustics/ needs neither solver.
#pragma once

#include <vector>

#include "railnoise/signal/bands.hpp"
#include "railnoise/signal/fft.hpp"

namespace railnoise::field {

// Band mean squares of the surface velocities over the whole run (rectangular window, T = run
// time; Parseval: the bands plus the power outside them equal the mean square of each signal).
struct VibrationField {
  signal::BandSet bands;
  double duration_s = 0, sampling_rate_Hz = 0;       // sampling rate: 0 for the frequency domain
  std::vector<double> rail_x_m, rail_dx_m;           // field points and their tributary lengths
  std::vector<std::vector<double>> rail_ms;          // [point][band], (m/s)^2
  std::vector<double> sleeper_x_m;
  std::vector<std::vector<double>> sleeper_ms;       // [sleeper][band]
  std::vector<std::vector<double>> wheel_ms;         // [wheel][band], radial (= vertical) velocity
  double rail_mean_square_total = 0;                 // sum over points of dx * whole-record mean square
  double rail_mean_square_in_bands = 0;              // the same, summed over the bands
  // Lateral motion (issue 10; empty when the model is vertical only): the rail head's lateral
  // velocity at the rail field points and the wheels' axial velocity.
  std::vector<std::vector<double>> rail_lateral_ms;  // [point][band]
  std::vector<std::vector<double>> wheel_axial_ms;   // [wheel][band]
  // Time domain: the window of the periodograms the band mean squares came from (frames of a
  // pass-by history use the same one). Rectangular: Parseval-exact, for records with impacts;
  // Hann (power-corrected): for stationary rolling noise, where the rectangular window's leakage
  // from the large low-frequency motion would fill the high bands (docs/signal.md).
  signal::Window spectrum_window = signal::Window::rectangular;
};

// Velocity histories recorded by a time-domain run at the field points (vertical, m/s, downward
// positive), sampled uniformly at sampling_rate_Hz from t_s[0].
struct VelocityHistories {
  double sampling_rate_Hz = 0;
  std::vector<double> t_s;
  std::vector<double> rail_x_m;
  std::vector<std::vector<double>> rail_v;     // [point][sample]
  std::vector<double> sleeper_x_m;
  std::vector<std::vector<double>> sleeper_v;  // [sleeper][sample]
  std::vector<std::vector<double>> wheel_v;    // [wheel][sample], wheel centre
  std::vector<std::vector<double>> rail_lateral_v;  // [point][sample], rail head (empty: vertical model)
  std::vector<std::vector<double>> wheel_axial_v;   // [wheel][sample] (empty: vertical model)
  std::size_t samples() const { return t_s.size(); }
};

// Band mean squares of recorded histories (the window's power-corrected periodogram integrated
// over each band).
VibrationField from_histories(const VelocityHistories& h, const signal::BandSet& bands,
                              signal::Window window = signal::Window::rectangular);

// Band mean squares of samples [first, first + count) of one signal (a frame of a pass-by history).
std::vector<double> band_mean_squares(const std::vector<double>& v, std::size_t first, std::size_t count,
                                      double sampling_rate_Hz, const signal::BandSet& bands,
                                      signal::Window window = signal::Window::rectangular);

// Tributary length of each point of a line of points (half the distance to each neighbour; the
// end points mirror their inner half).
std::vector<double> tributary_lengths(const std::vector<double>& x);

}  // namespace railnoise::field
