// SPDX-License-Identifier: GPL-3.0-or-later
// From a validated Case to an assembled run: track layout and mesh, vehicle, contact constant,
// excitation trajectories, probes, time step. Every automatic choice is written back into the
// resolved case, and every numerical caveat becomes a warning.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "railnoise/config/case.hpp"
#include "railnoise/contact/hertz.hpp"
#include "railnoise/core/error.hpp"
#include "railnoise/dynamics/interaction.hpp"
#include "railnoise/excitation/surfaces.hpp"
#include "railnoise/roughness/contact_filter.hpp"
#include "railnoise/roughness/spectrum.hpp"
#include "railnoise/track/analytic.hpp"
#include "railnoise/track/fe_track.hpp"
#include "railnoise/vehicle/vehicle_model.hpp"

namespace railnoise::dynamics {

struct PreparedRun {
  config::Case resolved;  // the case with every "auto" replaced by the value used
  track::RailSection rail;
  std::unique_ptr<track::FeTrack> track;
  vehicle::VehicleModel vehicle;
  contact::HertzConstants hertz;
  excitation::RailSurface rail_surface;
  std::vector<excitation::WheelSurface> wheel_surfaces;
  InteractionModel model;
  SolverSettings settings;
  double stable_time_step_s = 0;  // central difference only (0 for newmark)
  double bending_wavelength_at_max_frequency_m = 0;
  std::vector<std::string> warnings;
};

// The track only (for frf and tests): layout from the case around [x_lo, x_hi] (+ extension).
struct TrackBuild {
  track::RailSection rail;
  track::TrackLayout layout;
  double element_length_m = 0;
  double extension_m = 0;
  double wavelength_m = 0;
  std::vector<std::string> warnings;
};
TrackBuild build_track_layout(config::Case& c, double x_travel_lo, double x_travel_hi, bool lumped);

// Cross-field checks; all problems at once (railnoise check).
std::vector<Diagnostic> validate_case(const config::Case& c);

// Builds everything; throws InputError with all problems.
PreparedRun prepare_run(const config::Case& c);

// The combined roughness spectrum of a case: track.irregularity + track.roughness +
// vehicle.wheel_roughness (energetic sum); nullopt when none is set.
std::optional<roughness::Spectrum> case_roughness_spectrum(const config::Case& c);
// The contact filter of the synthesised/banded roughness at the static load (nullopt: none).
std::optional<roughness::ContactFilter> case_contact_filter(const PreparedRun& pr);

// Analytic beam and mean support of the case (for sizing and references).
track::analytic::BeamProperties analytic_beam(const track::RailSection& s);
track::analytic::SupportProperties analytic_support(const config::SupportOptions& s);

}  // namespace railnoise::dynamics
