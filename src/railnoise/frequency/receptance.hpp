// SPDX-License-Identifier: GPL-3.0-or-later
// Vertical receptances at the wheel/rail contact for the frequency-domain rolling-noise model
// (Remington 1987; Thompson 1993, "Wheel-rail noise generation", JSV 161; the TWINS approach,
// seed 004). See docs/frequency.md for the derivations.
//
// Conventions: time dependence e^{i omega t} (as track/analytic.hpp); receptance alpha = u/F with
// the displacement positive in the direction of the force acting on that body; mobility
// Y = i omega alpha. A wave e^{-i kappa |x|} travels/decays away from the load, so Im kappa <= 0.
#pragma once

#include <array>
#include <complex>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "railnoise/contact/hertz.hpp"
#include "railnoise/track/analytic.hpp"

namespace railnoise::frequency {

using cplx = std::complex<double>;
using track::analytic::BeamProperties;
using track::analytic::SupportProperties;

// ---------------------------------------------------------------------------------------------
// Wheel
// ---------------------------------------------------------------------------------------------
// One wheel(set) mode seen at the contact: natural frequency, modal mass referred to the contact
// point in the vertical direction (the mode shape normalised to 1 there) and viscous damping ratio.
struct WheelMode {
  double frequency_Hz = 0.0;
  double modal_mass_kg = 0.0;
  double damping_ratio = 0.0;
};

// Unsprung mass (rigid-body term, the primary suspension is neglected above a few Hz) plus any
// number of modes. No modes: the rigid wheel.
struct WheelModel {
  double unsprung_mass_kg = 0.0;
  std::vector<WheelMode> modes;
};

// alpha_W = -1/(M w^2) + sum_n 1/(m_n (w_n^2 - w^2 + 2 i zeta_n w_n w)).
cplx wheel_receptance(const WheelModel& wheel, double omega);

// Seed 002 (Jia et al., Modelling 6 (2025) 133), Table 1: wheelset modes (FE modal analysis).
// Modal masses and damping are not given there: the caller supplies them.
struct TabulatedWheelsetMode {
  double frequency_Hz;
  int multiplicity;   // repeated (symmetric pair / quadruple) modes in the table
  const char* shape;
};
std::span<const TabulatedWheelsetMode> seed002_wheelset_modes();

// ---------------------------------------------------------------------------------------------
// Contact spring
// ---------------------------------------------------------------------------------------------
// Linearised Hertz stiffness k_H = 1.5 C_H^{2/3} P0^{1/3} at the static load P0 > 0 (contact/hertz).
double linearised_contact_stiffness(const contact::HertzConstants& hertz, double static_load_N);
// alpha_C = 1/k_H.
cplx contact_receptance(double contact_stiffness_N_per_m);

// ---------------------------------------------------------------------------------------------
// Rail on a continuous support, as a sum of waves
// ---------------------------------------------------------------------------------------------
// u(x)/F = sum_j a_j e^{-i kappa_j |x|} (Im kappa_j <= 0): the closed-form Fourier inversion of a
// continuously supported rail. Gives point and transfer receptances, the exact line integral of
// |u|^2 and the decay of the wave that carries most of it.
struct WaveSum {
  std::vector<cplx> wavenumbers;  // kappa_j (rad/m)
  std::vector<cplx> amplitudes;   // a_j (m/N)
  cplx receptance(double x_m) const;
  // int_0^inf |u/F|^2 dx = sum_ij a_i conj(a_j) / (i (kappa_i - conj kappa_j))   (m^3/N^2).
  double squared_integral_one_side() const;
  // The "propagating" wave: the one with the largest own share |a_j|^2 / (2 |Im kappa_j|) of the
  // integral. Returns its index.
  std::size_t propagating_index() const;
  // beta = |Im kappa| of that wave (amplitude decay, Np/m); DR = 8.686 beta dB/m.
  double propagating_decay_per_m() const;
  // Energy-equivalent decay: beta_E = |u(0)|^2 / (2 int_0^inf |u|^2 dx), so that an exponential
  // field |u(0)|^2 e^{-2 beta_E |x|} has the exact integral. The continuum limit of EN 15461.
  double energy_decay_per_m() const;
};

enum class RailBeam { euler_bernoulli, timoshenko };

// Rail on a continuous one- or two-layer support smeared from discrete supports of the given
// spacing (SupportProperties::single_layer selects one layer: pad on a rigid base).
struct ContinuousTrack {
  BeamProperties rail;
  SupportProperties support;
  double sleeper_spacing_m = 0.6;
  RailBeam beam = RailBeam::timoshenko;
};

// Slab track, per rail: rail (EB) on continuous pads on a flexible slab strip (EB beam, the slab's
// share per rail) on a continuous resilient layer:
//   E_r*I_r u_r'''' - m_r w^2 u_r + s_p (u_r - u_s) = F delta(x)
//   E_s*I_s u_s'''' - m_s w^2 u_s + s_p (u_s - u_r) + s_l u_s = 0
// with s_p = pad stiffness per metre (1 + i eta_p) + i w c_p, s_l = layer stiffness per metre
// (1 + i eta_l) + i w c_l (the dashpots as the time-domain FE track has them, at every frequency).
struct SlabTrack {
  BeamProperties rail;
  double pad_stiffness_N_per_m2 = 0.0;       // per metre of rail (pad stiffness / fastener spacing)
  double pad_loss_factor = 0.0;
  double pad_damping_N_s_per_m2 = 0.0;       // viscous, per metre of rail: s_p = k(1 + i eta) + i w c
  double slab_bending_stiffness_N_m2 = 0.0;  // E_s I_s per rail (0: no bending stiffness)
  double slab_loss_factor = 0.0;
  double slab_mass_per_m_kg = 0.0;           // per rail
  double layer_stiffness_N_per_m2 = 0.0;     // resilient layer per metre per rail
  double layer_loss_factor = 0.0;
  double layer_damping_N_s_per_m2 = 0.0;     // viscous, per metre per rail
  double fastener_spacing_m = 0.6;           // only for the EN 15461 grid
};

// Rail waves of the continuous models.
WaveSum continuous_track_waves(const ContinuousTrack& t, double omega);
// Timoshenko rail on a continuous foundation of dynamic stiffness s(omega) per metre
// (s = 0: the free rail). Derivation: docs/frequency.md §2.3.
WaveSum timoshenko_on_foundation_waves(const BeamProperties& rail, cplx foundation_stiffness_per_m,
                                       double omega);
// EB rail on a continuous foundation: kappa = k, -ik with a = -i/(4EIk^3), -1/(4EIk^3).
WaveSum euler_bernoulli_on_foundation_waves(const BeamProperties& rail,
                                            cplx foundation_stiffness_per_m, double omega);
// Slab track: the quadratic in q = xi^4 of the coupled system gives two k^4 roots; four waves.
// With slab_bending_stiffness 0 the system reduces exactly to the two-layer EB model.
WaveSum slab_track_waves(const SlabTrack& t, double omega);
// The two roots q_1, q_2 = k^4 (rad^4/m^4) of
//   (E_r I_r q + s_p - m_r w^2)(E_s I_s q + s_p + s_l - m_s w^2) - s_p^2 = 0   (one when E_s I_s = 0).
std::vector<cplx> slab_track_k4_roots(const SlabTrack& t, double omega);
// Slab displacement per unit rail force at distance x (u_s/F), and its waves (the same
// wavenumbers as the rail's, other amplitudes: the slab field decays at its own rate).
cplx slab_track_slab_receptance(const SlabTrack& t, double omega, double x_m);
WaveSum slab_track_slab_waves(const SlabTrack& t, double omega);

// ---------------------------------------------------------------------------------------------
// Rail on discrete supports (Timoshenko, track/analytic: Heckl's Green's-function model)
// ---------------------------------------------------------------------------------------------
enum class LoadPosition { above_sleeper, mid_span, span_averaged };

// Supports at x = n L, n = -supports_each_side ... +supports_each_side (and further on the side of
// an EN 15461 grid). Beyond the last support the rail continues free (infinite), so truncation
// only removes far supports; it does not reflect.
//
// Slab track with discrete fastenings (`slab` set; issue 10, the FE track's model): the supports'
// pads (support.pad_*, per fastening; the sleeper and ballast are not used) join the rail to a
// continuous slab beam (Timoshenko, the slab's share per rail) on a continuous resilient layer.
struct SlabFoundation {
  BeamProperties slab;                        // per rail
  double layer_stiffness_N_per_m2 = 0.0;      // per metre of slab
  double layer_damping_N_s_per_m2 = 0.0;
  double layer_loss_factor = 0.0;
};

struct DiscreteTrack {
  BeamProperties rail;
  SupportProperties support;
  double sleeper_spacing_m = 0.6;
  int supports_each_side = 40;
  LoadPosition position = LoadPosition::span_averaged;
  int span_points = 5;  // load positions for span_averaged: midpoints of equal parts of one bay
  std::optional<SlabFoundation> slab;  // slab track: the pads sit on this slab
};

// Load positions (m from a support) the model evaluates: 0, L/2, or (j + 1/2) L / span_points.
std::vector<double> discrete_load_positions(const DiscreteTrack& t);
// Point receptance for a load at x_F (m from support 0).
cplx discrete_point_receptance(const DiscreteTrack& t, double omega, double x_force_m);
// Transfer receptances u(x_r)/F for a load at x_F, supports extended to cover the response points.
std::vector<cplx> discrete_transfer_receptances(const DiscreteTrack& t, double omega,
                                                double x_force_m, const std::vector<double>& x_r);
// Slab track (t.slab), for each load position x_F: the rail's and the slab's displacement per unit
// rail force under the load and the slab's under each fastening x_n (the fastenings the solve used,
// supports_each_side beyond the load positions on each side). One factorisation for all loads.
struct DiscreteSlabField {
  cplx rail_under_load;  // u_r(x_F)/F
  cplx slab_under_load;  // u_s(x_F)/F
  std::vector<double> fastening_x_m;
  std::vector<cplx> slab_at_fastenings;
};
std::vector<DiscreteSlabField> discrete_slab_fields(const DiscreteTrack& t, double omega,
                                                    const std::vector<double>& x_force_m);

// ---------------------------------------------------------------------------------------------
// Sleepers
// ---------------------------------------------------------------------------------------------
// Two-layer transmissibility rail -> sleeper: T = kp*/(kp* + kb* - Ms w^2) (per rail seat).
// Single layer (rigid base): 0.
cplx sleeper_transmissibility(const SupportProperties& s, double omega);

// ---------------------------------------------------------------------------------------------
// Rail receptances computed by another model (the waveguide FE of the section, in pipeline)
// ---------------------------------------------------------------------------------------------
using Mat2c = std::array<std::array<cplx, 2>, 2>;  // [row][column], index 0 vertical, 1 lateral

// One sampled frequency. Force directions: vertical downwards (as the wheel pushes), lateral +y;
// displacements positive along the forces.
struct RailSample {
  double f_Hz = 0.0;
  // Per load position (SampledTrack::load_x_m): the 2 x 2 receptance of the contact point (the rail's
  // contact displacement per contact force), and the radiating vertical displacement of the section
  // per (F_z, F_y) at the contact.
  std::vector<Mat2c> contact;
  std::vector<std::array<cplx, 2>> radiating;
  // EN 15461 grid (SampledTrack::grid_m from grid_load_x_m): radiating vertical per vertical force,
  // lateral contact displacement per lateral force.
  std::vector<cplx> transfer_vertical, transfer_lateral;
};

// The receptances at exactly the frequencies interaction_spectra samples (interaction_sample_frequencies).
struct SampledTrack {
  std::string name;                  // rail_model_name
  SupportProperties support;         // sleeper transmissibility (single_layer: no sleepers)
  double sleeper_spacing_m = 0.6;    // bay length of the grid
  bool discrete = false;             // discrete supports (decay: EN 15461 only either way)
  bool lateral = false;              // the contact matrices' lateral entries are filled
  std::vector<double> load_x_m;      // load positions (m from a support), averaged with equal weights
  double grid_load_x_m = 0.0;        // the EN 15461 grid's force position
  std::vector<double> grid_m;        // grid offsets from it (m)
  std::vector<RailSample> samples;   // ascending f
  // The sample at f (relative tolerance 1e-9); NumericalError when there is none.
  const RailSample& at(double f_Hz) const;
};

// Any of the rail models.
using RailModel = std::variant<ContinuousTrack, DiscreteTrack, SlabTrack, SampledTrack>;
std::string rail_model_name(const RailModel& m);
// Bay length for the EN 15461 grid (sleeper / fastener spacing).
double bay_length_m(const RailModel& m);

}  // namespace railnoise::frequency
