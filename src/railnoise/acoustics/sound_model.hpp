// SPDX-License-Identifier: GPL-3.0-or-later
// From the vibration of a time-domain run to sound at receivers (issue 4):
//   vibration field (band mean-square velocities of rail points, sleepers, wheels)
//   -> radiation efficiencies (2D BEM rail section, baffled-piston sleepers, sphere-equivalent wheel)
//   -> sound power per component and band, W = rho c sigma S <v^2>
//   -> receivers: (a) the efficiency model: point sources with ground reflection and ISO 9613-1 air
//      absorption; (b) the seed 001 pass-by formulas, eqs. 2-11.
// Coordinates: x along the track, y lateral from the track centre (the modelled rail at +rail_y),
// z up from the rail head.
#pragma once

#include <string>
#include <vector>

#include "railnoise/acoustics/propagation/geometry.hpp"
#include "railnoise/dynamics/interaction.hpp"
#include "railnoise/dynamics/setup.hpp"
#include "railnoise/frequency/rolling.hpp"
#include "railnoise/signal/bands.hpp"

namespace railnoise::acoustics {

// Band mean squares of the surface velocities over the whole run (rectangular window, T = run
// time; Parseval: the bands plus the power outside them equal the mean square of each signal).
struct VibrationField {
  signal::BandSet bands;
  double duration_s = 0, sampling_rate_Hz = 0;
  std::vector<double> rail_x_m, rail_dx_m;           // field points and their tributary lengths
  std::vector<std::vector<double>> rail_ms;          // [point][band], (m/s)^2
  std::vector<double> sleeper_x_m;
  std::vector<std::vector<double>> sleeper_ms;       // [sleeper][band]
  std::vector<std::vector<double>> wheel_ms;         // [wheel][band], radial (= vertical) velocity
  double rail_mean_square_total = 0;                 // sum over points of dx * whole-record mean square
  double rail_mean_square_in_bands = 0;              // the same, summed over the bands
};
VibrationField vibration_field(const dynamics::PreparedRun& pr, const dynamics::InteractionResult& r);
// The same field from the frequency-domain model.
VibrationField vibration_field(const frequency::FrequencyDomainVibration& f);

struct ComponentLevels {
  std::string component;          // rail, sleepers, wheel, total
  std::vector<double> p2;         // band mean-square pressure, Pa^2
};

struct ReceiverSound {
  Receiver receiver;
  std::string model;              // efficiency | seed001_passby
  std::vector<ComponentLevels> components;  // rail, sleepers, wheel, total
  double LAeq_dB = 0;
  double LAFmax_dB = 0;           // efficiency model: from the pass-by history (NaN for seed001)
  std::vector<double> history_t_s, history_LA_dB;  // pass-by level history (efficiency model)
};

struct SoundResult {
  signal::BandSet bands;
  std::vector<double> sigma_rail, sigma_sleeper, sigma_wheel;  // per band (the ones used)
  std::vector<double> sigma_rail_lateral, sigma_wheel_axial;     // for reference (not excited: vertical model)
  std::string rail_sigma_source;
  std::vector<double> power_rail_W, power_sleepers_W, power_wheels_W;  // all rails, per band
  std::vector<ReceiverSound> receivers;
  double track_input_power_W = 0;  // time mean of F v_rail at the contacts (modelled rail)
  double frame_length_s = 0;
  std::vector<std::string> warnings;
};

SoundResult compute_sound(const dynamics::PreparedRun& pr, const dynamics::InteractionResult& r);
// From a vibration field alone (e.g. the frequency-domain model): no pass-by history, no L_AFmax,
// no input power. The wheels move from their start positions at the run's speed for T.
SoundResult compute_sound(const dynamics::PreparedRun& pr, const VibrationField& vf);

// The receivers a case asks for (presets and its own list).
std::vector<Receiver> case_receivers(const config::Case& c);

}  // namespace railnoise::acoustics
