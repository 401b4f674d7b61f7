// SPDX-License-Identifier: GPL-3.0-or-later
// A train passing the receivers (issue 13, item 6): ISO 3095 pass-by quantities that do not
// depend on the simulated travel window.
//
// Each axle is a moving source group: its wheel (a point source at the axle) and the rail and
// sleeper vibration it excites, which travels with the contact (sources at fixed offsets xi from
// the axle). The band powers of a group repeat with the wheel revolution: one simulated
// revolution per distinct wheel state (with the case's flats, without them) is cut into K frames,
// and axle a at time t radiates the powers of frame floor(K u_a(t)), u_a its revolution phase.
// The receiver's band mean-square pressure (axles and sources incoherent; point-source transfers
// with ground reflection and air absorption, propagate.hpp):
//   p_b^2(t) = sum_a sum_i W_{s(a),i,b}(u_a(t)) G_b(x_a(t) + xi_i - x_R)
// t = 0 when the front of the train passes the receiver, x_a(t) = x_R + V t - s_a (s_a: the axle's
// distance behind the front). ISO 3095 quantities (A-weighting at the exact band centres):
//   L_pAeq,Tp = 10 lg[(1/T_p) int_0^{T_p} p_A^2 dt / p0^2],  T_p = l / V (front to rear passing)
//   TEL  = 10 lg[(1/T_p) int p_A^2 dt / p0^2] over the whole passage (ISO 3095:2005 transit
//          exposure level, = L_pAeq,T + 10 lg(T/T_p) for a window T holding the passage)
//   L_AE = 10 lg[(1/1 s) int p_A^2 dt / p0^2] (sound exposure level) = TEL + 10 lg(T_p / 1 s)
//   L_pAFmax: maximum of the Fast-weighted level, tau = 0.125 s (IEC 61672-1 exponential averaging
//          of p_A^2, exact for the frames' piecewise-constant power).
// The history runs from the front at D before the receiver to the rear at D after it
// (D = max(20 d, 50 m), d the largest source-line distance); the energy outside it is added as
// p_b^2(edge) |x_a| / V per axle (the 1/x^2 tail of each axle at distance |x_a|).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "railnoise/acoustics/options.hpp"
#include "railnoise/acoustics/propagation/propagate.hpp"
#include "railnoise/acoustics/sound_model.hpp"
#include "railnoise/field/vibration_field.hpp"
#include "railnoise/signal/bands.hpp"

namespace railnoise::acoustics {

// One wheel state: one wheel revolution of a time-domain run (its samples only; the wheel is
// wheel_v[0]) whose contact (the wheel centre) is at contact_x0_m at t_s[0] and moves at the
// source geometry's speed.
struct WheelRevolution {
  std::string state;                   // "with_flats", "without_flats" or "case"
  field::VelocityHistories histories;
  double contact_x0_m = 0;
};

struct TrainAxle {
  double offset_m = 0;    // distance behind the train's front
  std::size_t state = 0;  // index of its wheel state (WheelRevolution / SourceGroup)
  double phase = 0;       // fraction of a turn added to the simulated wheel's phase, [0, 1)
};

struct TrainLayout {
  double length_m = 0;  // front to rear: T_p = length / speed
  std::vector<TrainAxle> axles;
};

// The axles of `cars` identical cars, two bogies each, symmetric about each car's centre. With
// flats, the axles of o.flat_axles are state 0 and the others state 1; without, all are state 0.
TrainLayout train_layout(const TrainOptions& o, bool flats);

// Source families of a group: how each radiates (rail, sleepers, wheel).
enum Family : std::size_t { kRailFamily = 0, kSleeperFamily = 1, kWheelFamily = 2 };

// A moving source group: sources at offsets xi (m, ahead of the axle positive) with their band
// powers in each of the K frames of one revolution (W, the whole power of one source point).
struct SourceGroup {
  std::string state;
  double start_x_m = 0;     // track x of the axle at the start of the revolution (phase 0)
  double revolution_s = 0;  // duration of one wheel revolution at the speed
  std::size_t frames = 1;   // K
  std::array<std::vector<double>, 3> xi_m;                              // [family][source]
  std::array<std::vector<std::vector<std::vector<double>>>, 3> power_W;  // [family][source][frame][band]
};

// How one family reaches a receiver: a point source at (x, y, z) for each (y, z, factor, settings)
// path (both rails; the baffled sleepers radiate into a half space: factor 2 and no image).
struct FamilyPath {
  double y_m = 0, z_m = 0, factor = 1;
  PropagationSettings settings;
};
using PassbyPaths = std::array<std::vector<FamilyPath>, 3>;

struct PassbyAtReceiver {
  Receiver receiver;
  std::string model = "efficiency";
  double LpAeq_Tp_dB = 0, TEL_dB = 0, LAE_dB = 0, LpAFmax_dB = 0;
  double t_at_LpAFmax_s = 0;         // end of the frame of the maximum (t = 0: the front passes)
  double tail_fraction = 0;          // share of the A-weighted exposure outside the history
  std::vector<double> Leq_Tp_p2;     // band mean square over T_p (Pa^2)
  std::vector<double> exposure_Pa2s; // band sound exposure of the whole passage (Pa^2 s)
  std::vector<double> Fmax_p2;       // band Fast-weighted mean squares at the instant of L_pAFmax
  std::vector<double> history_t_s, history_LpA_dB, history_LpAF_dB;  // frame centres
};

// The pass-by at one receiver of the groups' train moving at `speed` (the core of
// compute_train_passby, exposed for the checks against closed forms).
PassbyAtReceiver passby_at_receiver(const std::vector<SourceGroup>& groups, const TrainLayout& train, double speed,
                                    const PassbyPaths& paths, const Receiver& receiver,
                                    const signal::BandSet& bands);

struct TrainPassby {
  signal::BandSet bands;
  double speed_m_per_s = 0, train_length_m = 0, Tp_s = 0, revolution_s = 0, frame_s = 0;
  std::vector<TrainAxle> axles;
  std::vector<std::string> states;
  std::vector<std::vector<double>> state_power_W;  // [state][band]: mean power of one axle group, both rails
  std::vector<PassbyAtReceiver> receivers;
  std::vector<std::string> notes;     // the assumptions, for the outputs
  std::vector<std::string> warnings;
  std::vector<WheelRevolution> revolutions;  // [state]: the simulated revolutions (the auralisation's sources)
};

// The pass-by of the train at every receiver (efficiency model). Each revolution becomes a source
// group: band powers W = rho c sigma S <v^2> of its rail points (binned by their offset from the
// contact at the field spacing), sleepers and wheel, in K frames of about 5 ms (each band's frame
// powers scaled so that their mean is the whole revolution's).
// With `baseline` (e.g. the same train with every axle in the state without flats), each receiver
// also gets a row of model `baseline_model` for it.
TrainPassby compute_train_passby(const std::vector<WheelRevolution>& revolutions, const TrainLayout& train,
                                 const SourceGeometry& g, const SoundOptions& so,
                                 const std::vector<Receiver>& receivers, const signal::BandSet& bands,
                                 const TrainLayout* baseline = nullptr, const std::string& baseline_model = "");

}  // namespace railnoise::acoustics
