// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 1 of a run: from a validated Case to the assembled models. Track layout and mesh,
// vehicle, contact constant, running surfaces and excitation trajectories, probes, time step,
// vibration-field points. Every automatic choice is written back into the resolved case, and
// every numerical caveat becomes a warning.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "railnoise/acoustics/sound_model.hpp"
#include "railnoise/config/case.hpp"
#include "railnoise/signal/fft.hpp"
#include "railnoise/contact/hertz.hpp"
#include "railnoise/core/csv.hpp"
#include "railnoise/core/error.hpp"
#include "railnoise/dynamics/interaction.hpp"
#include "railnoise/excitation/surfaces.hpp"
#include "railnoise/pipeline/resources.hpp"
#include "railnoise/roughness/contact_filter.hpp"
#include "railnoise/roughness/spectrum.hpp"
#include "railnoise/track/fe_lateral.hpp"
#include "railnoise/track/fe_track.hpp"
#include "railnoise/vehicle/vehicle_model.hpp"

namespace railnoise::pipeline {

// The models of a run, built from its case. Move-only (it owns the FE track); the solver's
// InteractionModel points into it and is re-pointed on a move.
struct Model {
  config::Case resolved;  // the case with every "auto" replaced by the value used
  track::RailSection rail;
  std::unique_ptr<track::FeTrack> track;
  std::unique_ptr<track::FeLateralTrack> lateral_track;  // time domain with track.lateral (issue 10)
  vehicle::VehicleModel vehicle;
  contact::HertzConstants hertz;
  excitation::RailSurface rail_surface;
  std::vector<excitation::WheelSurface> wheel_surfaces;
  dynamics::InteractionModel interaction;
  dynamics::SolverSettings settings;
  double stable_time_step_s = 0;  // central difference only (0 for newmark)
  std::string scheme_choice;      // run.scheme = "auto": the scheme it chose and why ("" otherwise)
  std::string spectrum_window_choice;  // output.spectrum_window = "auto": the window and why ("" otherwise)
  std::string lateral_choice;          // track.lateral not given in the time domain: the note ("" otherwise)
  double bending_wavelength_at_max_frequency_m = 0;
  std::vector<std::string> warnings;
  ResourceEstimate estimate;  // memory and time the solve and the sound stage will take
  std::uint64_t id = 0;  // unique per build: a Solution records the model it came from

  Model() = default;
  Model(Model&& other) noexcept;
  Model& operator=(Model&& other) noexcept;
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;

  bool frequency_domain() const { return resolved.run.domain == "frequency"; }
  // The window of the time-domain band spectra (resolved.output.spectrum_window, never "auto").
  signal::Window spectrum_window() const;
  // Static contact force per wheel (N): the vehicle's weight shared by its wheels.
  double static_wheel_load_N() const { return vehicle.total_weight_N() / vehicle.wheel_dofs.size(); }
};

// Builds everything; throws InputError with all problems (file, line, key, value, rule), and a
// ResourceError when the run's estimate exceeds run.max_memory (before anything large is
// allocated). geometry_progress(fraction) follows the rolling-circle precomputation of long runs.
Model build(const config::Case& c, const std::function<void(double)>& geometry_progress = {});

// The time domain's lateral-torsional rail on m.track's mesh and its contact coupling
// (m.interaction.lateral); none for track.lateral = false or the frequency domain.
void build_lateral_track(Model& m);

// Cross-field checks; all problems at once (railnoise check).
std::vector<Diagnostic> validate_case(const config::Case& c);
// Values that are possible but look like a unit mistake (a bare number taken as SI): warnings.
std::vector<std::string> plausibility_warnings(const config::Case& c);
// The wheel revolution the train pass-by simulates (issue 13): wheel centre x from x_start_m to
// x_end_m = x_start_m + 2 pi R, at or after run.start_position; with flats, its ends lie midway in
// the largest gap (impact_gap_m) between the impacts of wheel 1's flats, so none straddles them.
struct RevolutionWindow {
  double x_start_m = 0, x_end_m = 0;
  std::optional<double> impact_gap_m;
};
RevolutionWindow revolution_window(const config::Case& c);

// Keys the user gave that the case's path does not use (no input is silently ignored): warnings.
std::vector<std::string> unused_input_warnings(const config::Case& c);

// The track only (for frf and tests): layout from the case around [x_lo, x_hi] (+ extension);
// writes the element length and the extension it chose into the case.
struct TrackBuild {
  track::RailSection rail;
  track::TrackLayout layout;
  double element_length_m = 0;
  double extension_m = 0;
  double wavelength_m = 0;
  std::vector<std::string> warnings;
};
TrackBuild build_track_layout(config::Case& c, double x_travel_lo, double x_travel_hi, bool lumped);

// The combined roughness spectrum of a case: track.irregularity + track.roughness +
// vehicle.wheel_roughness (energetic sum); nullopt when none is set.
std::optional<roughness::Spectrum> case_roughness_spectrum(const config::Case& c);
// The contact filter of the synthesised/banded roughness at the static load (nullopt: none).
std::optional<roughness::ContactFilter> case_contact_filter(const Model& m);

// Largest |z| of a measured profile (m): plausibility checks of profile files.
double max_height_m(const Profile& profile);

// A data file named in the case, relative to the case file's folder.
std::string resolve_path(const config::Case& c, const std::string& path);
// A diagnostic at a dotted key of the case (file, line, column, the value as written).
Diagnostic at_key(const config::Case& c, const std::string& key, const std::string& rule,
                  const std::string& value = "");

// What the sound stage needs of the track and the vehicle, and the receivers the case asks for.
acoustics::SourceGeometry source_geometry(const Model& m);
std::vector<acoustics::Receiver> receivers(const config::Case& c);

}  // namespace railnoise::pipeline
