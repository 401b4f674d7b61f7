// SPDX-License-Identifier: GPL-3.0-or-later
// The coupled wheel-track solver: static equilibrium under gravity, then time stepping with the
// nonlinear Hertz contact solved consistently inside each step.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "railnoise/excitation/rolling_circle.hpp"
#include "railnoise/field/vibration_field.hpp"
#include "railnoise/track/fe_lateral.hpp"
#include "railnoise/track/fe_track.hpp"
#include "railnoise/vehicle/vehicle_model.hpp"

namespace railnoise::dynamics {

enum class Scheme { Newmark, CentralDifference };

struct Probe {
  enum class Kind { Rail, Sleeper, Wheel, Fishplate };
  std::string name;
  Kind kind = Kind::Rail;
  double x_m = 0;       // rail / fishplate
  int support = -1;     // sleeper: index into the track's supports
  int vehicle_dof = -1; // wheel
};

// The lateral-torsional rail coupled at the contact (issue 10; frequency/lateral.hpp's model in the
// time domain): the vertical contact displacement is w + e phi (the vertical force twists the rail
// by e F_z), the lateral head displacement v + h_c phi, tied by a lateral contact spring k_y to the
// wheel's lateral mass (a rigid wheel laterally) or free (no lateral force).
struct LateralContact {
  const track::FeLateralTrack* track = nullptr;
  double offset_m = 0.01;                   // e: contact from the rail centreline
  double height_m = 0.13;                   // h_c: contact above the shear centre
  std::optional<double> stiffness_N_per_m;  // k_y; nullopt: free
  std::vector<double> wheel_mass_kg;        // per wheel: its lateral (axial) mass
};

// Everything the integrator needs, assembled.
struct InteractionModel {
  const track::FeTrack* track = nullptr;
  const vehicle::VehicleModel* vehicle = nullptr;
  double hertz_constant = 9.41e10;                     // C_H (N/m^1.5)
  std::vector<excitation::Trajectory> trajectories;    // per wheel, at the time steps 0..steps
  std::vector<Probe> probes;
  // Vibration field for sound radiation: rail velocity at these x (empty: none) and, if
  // field_sleepers, every sleeper's velocity, recorded like the probes.
  std::vector<double> field_rail_x_m;
  bool field_sleepers = false;
  std::optional<LateralContact> lateral;  // absent: vertical motion only
};

struct SolverSettings {
  Scheme scheme = Scheme::Newmark;
  double dt_s = 1e-5;
  std::size_t steps = 0;          // number of time steps (steps + 1 states including t = 0)
  double speed_m_per_s = 0;
  double lead_start_x_m = 0;      // leading wheel centre x at t = 0
  int record_every = 1;
};

// Response of one point: displacement, velocity, acceleration histories (SI, downward positive).
struct PointHistory {
  std::vector<double> u, v, a;
};

struct WheelHistory {
  std::string name;
  std::vector<double> x_wheel_m, x_contact_m, drop_m, force_N;
  PointHistory wheel, rail;  // wheel centre and rail at the contact point
  double static_force_N = 0;
  double peak_force_N = 0, min_force_N = 0, x_at_peak_m = 0, t_at_peak_s = 0;
  double contact_loss_s = 0;  // total time with zero contact force
};

struct InteractionResult {
  std::vector<double> t_s;  // recorded instants
  std::vector<WheelHistory> wheels;
  std::vector<std::string> probe_names;
  std::vector<PointHistory> probes;
  // Vibration field (when requested): velocity histories of the field points, for the sound stage.
  field::VelocityHistories field;
  double dt_s = 0;
  std::size_t steps = 0;
  int record_every = 1;  // recorded instants are every record_every-th step
  double wall_time_s = 0;
  Eigen::VectorXd static_track_displacement;  // u at equilibrium
  // Lateral coupling, per wheel at the recorded instants: the lateral contact force (N) and the
  // railhead's lateral velocity at the contact (m/s); empty for a vertical model.
  std::vector<std::vector<double>> lateral_force_N, rail_lateral_v;
};

// Static equilibrium of track + vehicle under gravity with the nonlinear contact at the initial
// positions (Newton; exact Hertz law). Returns track and vehicle displacements and contact forces.
struct StaticState {
  Eigen::VectorXd u, z, force;
  Eigen::VectorXd lateral_u;  // the lateral-torsional rail (static roll under e F_z), when coupled
};
StaticState static_equilibrium(const InteractionModel& m, const std::vector<double>& contact_x,
                               const std::vector<double>& drops);

// Highest natural frequency of the track with lumped mass (rad/s), with the contact spring
// `contact_stiffness` added at the lightest rail node (Weyl bound), for the explicit stable step.
double highest_natural_frequency(const track::FeTrack& track, double contact_stiffness);

using ProgressCallback = std::function<void(double fraction, double simulated_s, double wall_s)>;

InteractionResult simulate(const InteractionModel& m, const SolverSettings& s,
                           const ProgressCallback& progress = {});

// Time mean of F v_rail at the contacts: the power the contact forces deliver to the track (W).
double track_input_power(const InteractionResult& r);

// Solves F = C_H max(delta0 - a F, 0)^{3/2} for F >= 0 (a >= 0): Newton on the penetration,
// delta + a C_H delta^{3/2} = delta0, which is convex and increasing, so it converges monotonically.
double solve_hertz_scalar(double C_H, double delta0, double a, double delta_guess);

}  // namespace railnoise::dynamics
