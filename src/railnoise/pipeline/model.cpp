// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/pipeline/model.hpp"
#include "railnoise/pipeline/pipeline.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "railnoise/excitation/rolling_circle.hpp"
#include "railnoise/pipeline/surfaces.hpp"
#include "railnoise/signal/bands.hpp"
#include "railnoise/dynamics/lateral_step.hpp"
#include "railnoise/track/rail_section.hpp"

namespace railnoise::pipeline {

using config::Case;
using dynamics::Probe;

namespace {

constexpr double kGravity = 9.81;

// The exact elliptic Hertz constant from the radii and materials (unless the case gives one).
void build_contact(Model& m) {
  Case& c = m.resolved;
  contact::ContactRadii radii;
  radii.wheel_rolling_radius_m = c.vehicle.wheel_radius_m;
  radii.rail_crown_radius_m = c.contact.rail_crown_radius_m;
  if (c.contact.wheel_transverse_radius_m) radii.wheel_transverse_radius_m = *c.contact.wheel_transverse_radius_m;
  m.hertz = contact::hertz_constants(radii, {c.contact.wheel_youngs_modulus_Pa, c.contact.wheel_poisson_ratio},
                                     {m.rail.youngs_modulus_Pa, m.rail.poisson_ratio});
  if (!c.contact.hertz_constant) c.contact.hertz_constant = m.hertz.C_H;
  m.interaction.hertz_constant = *c.contact.hertz_constant;
}

// Lumped-mass accuracy: with at least this many rail elements per bending wavelength at
// max_frequency the central difference scheme's peak contact force is within 1 % of the
// mesh-converged one (convergence study in docs/performance.md: 2.5 elements per wavelength give
// +0.8 % and +3.5 %, 3.75 give +0.3 %, 5 give 0.0 %, on the flats of bench/cases/reference_flat.toml
// and cases/wheel_flat_150kmh.toml).
constexpr double kLumpedElementsPerWavelength = 6.0;

// 20 steps per period at max_frequency (Newmark's period error there 0.8 %).
double accuracy_time_step(const Case& c) { return 1.0 / (20.0 * c.run.max_frequency_Hz); }

// Stable limit of the central difference scheme on the lumped-mass track, with the contact
// stiffness at 10 times the static load.
double stable_time_step(const Model& m) {
  const double k_contact = contact::hertz_patch(m.hertz, 10.0 * m.static_wheel_load_N()).linear_stiffness_N_per_m;
  double w = dynamics::highest_natural_frequency(*m.track, k_contact);
  if (m.interaction.lateral) w = std::max(w, dynamics::highest_lateral_frequency(*m.interaction.lateral, k_contact));
  return 2.0 / w;
}

struct SchemeChoice {
  bool explicit_scheme = false;
  std::string reason;
};

// run.scheme = "auto": central difference where it is accurate (lumped mass on a fine enough
// mesh, a given time step stable) and estimated faster than Newmark; Newmark otherwise. The track
// has been built with the lumped mass (unless track.mass_matrix = "consistent").
SchemeChoice choose_scheme(Model& m, const TrackBuild& tb) {
  const Case& c = m.resolved;
  if (c.track.mass_matrix == "consistent")
    return {false, "newmark: track.mass_matrix = \"consistent\" (central difference needs the lumped mass)"};
  const double fmax = c.run.max_frequency_Hz;
  const double per_wavelength = tb.wavelength_m / m.track->max_element_length();
  if (per_wavelength < kLumpedElementsPerWavelength)
    return {false, fmt::format("newmark: the mesh has {:.1f} elements per bending wavelength at max_frequency {:.0f} Hz; "
                               "central difference's lumped mass needs at least {:g} to keep the peak force within 1 %",
                               per_wavelength, fmax, kLumpedElementsPerWavelength)};
  m.stable_time_step_s = stable_time_step(m);
  if (c.run.time_step_s && *c.run.time_step_s > m.stable_time_step_s)
    return {false, fmt::format("newmark: run.time_step = {:.4g} s is above the stable limit {:.4g} s of central difference",
                               *c.run.time_step_s, m.stable_time_step_s)};
  const double dt_nm = c.run.time_step_s.value_or(accuracy_time_step(c));
  const double dt_cd = c.run.time_step_s ? dt_nm : std::min(dt_nm, 0.9 * m.stable_time_step_s);
  const double speedup = (seconds_per_dof_step(false) / dt_nm) / (seconds_per_dof_step(true) / dt_cd);
  if (speedup < 1.0)
    return {false, fmt::format("newmark: central difference would need time steps of {:.3g} s (stable limit) and is "
                               "estimated {:.1f} times slower", dt_cd, 1.0 / speedup)};
  return {true, fmt::format("central_difference: {:.1f} elements per bending wavelength at max_frequency {:.0f} Hz "
                            "(at least {:g} keep its lumped mass within 1 %), stable limit {:.3g} s, estimated {:.1f} "
                            "times faster than newmark",
                            per_wavelength, fmax, kLumpedElementsPerWavelength, m.stable_time_step_s, speedup)};
}

// Time step: 20 steps per period at max_frequency, and for central difference at most 0.9 times
// the stable limit (the contact stiffness at 10 times the static load included).
double choose_time_step(Model& m, bool explicit_scheme) {
  Case& c = m.resolved;
  const double fmax = c.run.max_frequency_Hz;
  const double dt_accuracy = accuracy_time_step(c);
  double dt = c.run.time_step_s.value_or(dt_accuracy);
  if (explicit_scheme) {
    const auto& T = *m.track;
    if (m.stable_time_step_s == 0) m.stable_time_step_s = stable_time_step(m);
    if (c.run.time_step_s && *c.run.time_step_s > m.stable_time_step_s)
      throw InputError(at_key(c, "run.time_step",
                              fmt::format("is above the stable limit {:.4g} s of the central difference scheme "
                                          "for this mesh (shortest element {:.4f} m, contact stiffness at 10 "
                                          "times the static load included); use a time step <= {:.4g} s or "
                                          "scheme = \"newmark\"",
                                          m.stable_time_step_s, T.min_element_length(), m.stable_time_step_s)));
    if (!c.run.time_step_s) dt = std::min(dt_accuracy, 0.9 * m.stable_time_step_s);
  } else {
    m.stable_time_step_s = 0;  // not a limit of newmark (auto may have computed it)
  }
  if (dt > 1.0 / (10.0 * fmax))
    m.warnings.push_back(fmt::format("time step {:.3g} s gives {:.1f} steps per period at max_frequency "
                                     "{:.0f} Hz (below 10): the period error there exceeds 3 %",
                                     dt, 1.0 / (dt * fmax), fmax));
  c.run.time_step_s = dt;
  return dt;
}

// Solver settings and the trajectory of each wheel at every time step (time domain).
void build_settings_and_trajectories(Model& m, bool explicit_scheme, double dt,
                                     const std::function<void(double)>& progress) {
  const Case& c = m.resolved;
  auto& S = m.settings;
  S.scheme = explicit_scheme ? dynamics::Scheme::CentralDifference : dynamics::Scheme::Newmark;
  S.dt_s = dt;
  S.speed_m_per_s = c.run.speed_m_per_s;
  S.lead_start_x_m = c.run.start_position_m;
  S.steps = static_cast<std::size_t>(std::ceil(c.run.travel_distance_m / (c.run.speed_m_per_s * dt) - 1e-9));
  S.record_every = c.output.sample_every;
  if (m.frequency_domain()) return;
  // All wheels at once: they read one table of the rail's heights (excitation::sample_trajectories).
  std::vector<excitation::RollingCircle> circles;
  std::vector<double> starts;
  for (std::size_t w = 0; w < m.vehicle.wheel_dofs.size(); ++w) {
    circles.emplace_back(m.rail_surface, m.wheel_surfaces[w], c.vehicle.flat_reference_x_m);
    starts.push_back(c.run.start_position_m - m.vehicle.wheel_offset_m[w]);
  }
  m.interaction.trajectories =
      excitation::sample_trajectories(circles, starts, c.run.speed_m_per_s * dt, S.steps + 1, progress);
}

Probe probe_of(Model& m, std::size_t i, std::vector<Diagnostic>& problems) {
  Case& c = m.resolved;
  const auto& T = *m.track;
  auto& po = c.output.probes[i];
  Probe p;
  p.name = po.name.empty() ? fmt::format("{}{}", po.type, i + 1) : po.name;
  po.name = p.name;
  if (po.type == "rail") {
    p.kind = Probe::Kind::Rail;
    p.x_m = po.x_m;
    if (!T.on_rail(po.x_m)) problems.push_back(at_key(c, fmt::format("output.probes[{}].x", i), "is not on the modelled rail"));
  } else if (po.type == "fishplate") {
    p.kind = Probe::Kind::Fishplate;
    p.x_m = po.x_m;
  } else if (po.type == "sleeper") {
    p.kind = Probe::Kind::Sleeper;
    p.support = T.support_of_sleeper(po.sleeper);
    if (p.support < 0)
      problems.push_back(at_key(c, fmt::format("output.probes[{}].sleeper", i),
                                fmt::format("sleeper {} is not on the modelled track", po.sleeper)));
  } else {
    p.kind = Probe::Kind::Wheel;
    p.vehicle_dof = m.vehicle.wheel_dofs[po.wheel - 1];
  }
  return p;
}

// Probes, and the vibration field for sound radiation: rail points every field_spacing, every sleeper.
void build_probes_and_field(Model& m) {
  Case& c = m.resolved;
  std::vector<Diagnostic> problems;
  for (std::size_t i = 0; i < c.output.probes.size(); ++i) m.interaction.probes.push_back(probe_of(m, i, problems));
  if (!problems.empty()) throw InputError(problems);
  if (c.sound.enabled || m.frequency_domain()) {
    const auto& T = *m.track;
    const double dxf = c.sound.field_spacing_m.value_or(0.5 * c.track.sleeper_spacing_m);
    c.sound.field_spacing_m = dxf;
    for (double x = T.x_min() + 0.5 * dxf; x < T.x_max(); x += dxf)
      if (T.on_rail(x)) m.interaction.field_rail_x_m.push_back(x);
    m.interaction.field_sleepers = true;
  }
}

// The run's size, before the trajectories and the recorder allocate anything.
ResourceEstimate estimate_resources(const Model& m, bool explicit_scheme, double dt) {
  const Case& c = m.resolved;
  const auto& T = *m.track;
  const std::size_t sleepers = T.layout().supports.size();
  if (m.frequency_domain()) {
    FrequencyDomainSize n;
    n.dofs = T.dof_count();
    n.half_bandwidth = T.stiffness().half_bandwidth();
    n.bands = signal::make_band_set(signal::BandKind::third_octave, 50.0, c.run.max_frequency_Hz).size();
    n.field_points = m.interaction.field_rail_x_m.size() + sleepers + m.vehicle.wheel_dofs.size();
    return estimate_frequency_domain(c, n);
  }
  TimeDomainSize n;
  n.steps = std::ceil(c.run.travel_distance_m / (c.run.speed_m_per_s * dt) - 1e-9);
  n.record_every = c.output.sample_every;
  n.time_step_s = dt;
  n.explicit_scheme = explicit_scheme;
  n.dofs = T.dof_count();
  n.half_bandwidth = T.stiffness().half_bandwidth();
  n.wheels = m.vehicle.wheel_dofs.size();
  n.probes = m.interaction.probes.size();
  n.field_rail_points = m.interaction.field_rail_x_m.size();
  n.field_sleepers = m.interaction.field_sleepers ? sleepers : 0;
  n.second_run = c.sound.enabled && !c.vehicle.flats.empty() &&
                 (c.sound.compare_without_flats || passby_needs_run_without_flats(c));
  n.sound = c.sound.enabled;
  return estimate_time_domain(c, n);
}

// output.spectrum_window = "auto": Hann for a stationary rolling-noise record, rectangular
// (Parseval-exact) where wheel flats or a joint put impacts into it. Returns the reason.
std::string resolve_spectrum_window(Case& c) {
  if (c.output.spectrum_window != "auto" || c.run.domain == "frequency") return {};
  const bool impacts = !c.vehicle.flats.empty() || c.track.joint.enabled;
  c.output.spectrum_window = impacts ? "rectangular" : "hann";
  return impacts ? "rectangular: the record has impacts (wheel flats or a joint), whose energy the rectangular "
                   "window keeps wherever they fall in the record"
                 : "hann: rolling noise without impacts is stationary, and the Hann window keeps the leakage of "
                   "the large low-frequency motion out of the high bands";
}

// track.lateral not given: the frequency domain couples the lateral-torsional rail, the time domain
// runs vertical only. Its lateral rail agrees with the frequency domain's on rolling noise
// (docs/validation.md), but it costs about 3.4 times the run time and at a joint its rail ends are
// free laterally (no lateral fishplate), which is not validated; so it is on only when asked for.
// Returns the note for case.resolved.toml ("" when the user chose).
std::string resolve_time_domain_lateral(Case& c) {
  if (c.run.domain == "frequency" || !c.locate("track.lateral").text.empty() || !c.track.lateral) return {};
  c.track.lateral = false;
  return "track.lateral not given: false in the time domain (vertical motion only; the time-domain lateral-torsional "
         "rail costs about 3.4 times the run time, and at a joint its rail ends are free laterally, which is not "
         "validated: docs/validation.md); set track.lateral = true to include it";
}

Model build_located(const Case& input, const std::function<void(double)>& geometry_progress) {
  if (auto problems = validate_case(input); !problems.empty()) throw InputError(problems);
  Model m;
  m.resolved = input;
  Case& c = m.resolved;
  m.spectrum_window_choice = resolve_spectrum_window(c);
  m.lateral_choice = resolve_time_domain_lateral(c);
  // scheme = "auto" (time domain) builds the lumped-mass track first and decides once it is meshed.
  const bool choose = c.run.scheme == "auto" && !m.frequency_domain();
  bool explicit_scheme = c.run.scheme == "central_difference";
  if (c.track.mass_matrix == "auto")
    c.track.mass_matrix = explicit_scheme || choose ? "lumped" : "consistent";
  if (explicit_scheme && c.track.mass_matrix != "lumped")
    throw InputError(at_key(c, "track.mass_matrix", "central_difference needs the lumped mass matrix"));

  // Vehicle and the stretch its wheels cover.
  m.vehicle = vehicle::build_vehicle(c.vehicle, kGravity);
  const double offset_max = *std::max_element(m.vehicle.wheel_offset_m.begin(), m.vehicle.wheel_offset_m.end());
  const double x_lo = c.run.start_position_m - offset_max;
  const double x_hi = c.run.start_position_m + c.run.travel_distance_m;

  TrackBuild tb = build_track_layout(c, x_lo, x_hi, c.track.mass_matrix == "lumped");
  m.rail = tb.rail;
  m.warnings = plausibility_warnings(c);
  for (auto& w : unused_input_warnings(c)) m.warnings.push_back(std::move(w));
  m.warnings.insert(m.warnings.end(), tb.warnings.begin(), tb.warnings.end());
  m.bending_wavelength_at_max_frequency_m = tb.wavelength_m;
  m.track = std::make_unique<track::FeTrack>(tb.layout);
  build_contact(m);
  build_lateral_track(m);
  if (choose) {
    const SchemeChoice choice = choose_scheme(m, tb);
    explicit_scheme = choice.explicit_scheme;
    m.scheme_choice = choice.reason;
    c.run.scheme = explicit_scheme ? "central_difference" : "newmark";
    if (!explicit_scheme && c.track.mass_matrix == "lumped" && input.track.mass_matrix == "auto") {
      c.track.mass_matrix = "consistent";  // newmark's default: the track again with the consistent mass
      m.track = std::make_unique<track::FeTrack>(build_track_layout(c, x_lo, x_hi, false).layout);
      build_lateral_track(m);
    }
  }

  add_rail_geometry(m, x_lo, x_hi);
  if (m.frequency_domain() && (!c.vehicle.flats.empty() || c.track.joint.enabled))
    m.warnings.push_back("run.domain = \"frequency\" is a linear rolling-noise model: the wheel flats and the "
                         "joint are ignored (use the time domain for impacts)");
  // The running surfaces come after the budget check (synthesising the roughness of a long run
  // takes seconds: a run that does not fit is refused first); their notes keep their place.
  const std::size_t surface_notes_at = m.warnings.size();
  const double dt = choose_time_step(m, explicit_scheme);
  build_probes_and_field(m);
  m.estimate = estimate_resources(m, explicit_scheme, dt);
  check_budget(c, m.estimate);
  const std::vector<std::string> later(m.warnings.begin() + static_cast<std::ptrdiff_t>(surface_notes_at),
                                       m.warnings.end());
  m.warnings.resize(surface_notes_at);
  if (!m.frequency_domain()) add_synthesised_roughness(m, x_lo, x_hi);
  add_wheel_surfaces(m);
  m.warnings.insert(m.warnings.end(), later.begin(), later.end());
  build_settings_and_trajectories(m, explicit_scheme, dt, geometry_progress);
  m.interaction.track = m.track.get();
  m.interaction.vehicle = &m.vehicle;
  return m;
}

}  // namespace

Model::Model(Model&& o) noexcept { *this = std::move(o); }

Model& Model::operator=(Model&& o) noexcept {
  resolved = std::move(o.resolved);
  rail = std::move(o.rail);
  track = std::move(o.track);
  lateral_track = std::move(o.lateral_track);
  vehicle = std::move(o.vehicle);
  hertz = o.hertz;
  rail_surface = std::move(o.rail_surface);
  wheel_surfaces = std::move(o.wheel_surfaces);
  interaction = std::move(o.interaction);
  settings = o.settings;
  stable_time_step_s = o.stable_time_step_s;
  scheme_choice = std::move(o.scheme_choice);
  spectrum_window_choice = std::move(o.spectrum_window_choice);
  lateral_choice = std::move(o.lateral_choice);
  bending_wavelength_at_max_frequency_m = o.bending_wavelength_at_max_frequency_m;
  warnings = std::move(o.warnings);
  estimate = std::move(o.estimate);
  id = o.id;
  interaction.track = track.get();
  interaction.vehicle = &vehicle;
  if (interaction.lateral) interaction.lateral->track = lateral_track.get();
  return *this;
}

signal::Window Model::spectrum_window() const {
  return resolved.output.spectrum_window == "hann" ? signal::Window::hann : signal::Window::rectangular;
}

Model build(const Case& c, const std::function<void(double)>& geometry_progress) {
  static std::atomic<std::uint64_t> next_id{1};
  try {
    Model m = build_located(c, geometry_progress);
    m.id = next_id++;
    return m;
  } catch (const ResourceError& e) {
    throw ResourceError(config::with_locations(c, e).diagnostics());
  } catch (const InputError& e) {
    throw config::with_locations(c, e);
  }
}

Diagnostic at_key(const Case& c, const std::string& key, const std::string& rule, const std::string& value) {
  const auto loc = c.locate(key);
  return Diagnostic{loc.file, loc.line, loc.column, key, value.empty() ? loc.text : value, rule};
}

std::string resolve_path(const Case& c, const std::string& p) {
  if (p.empty() || p[0] == '/' || c.source_file.empty()) return p;
  const auto slash = c.source_file.rfind('/');
  return slash == std::string::npos ? p : c.source_file.substr(0, slash + 1) + p;
}

acoustics::SourceGeometry source_geometry(const Model& m) {
  const Case& c = m.resolved;
  acoustics::SourceGeometry g;
  g.rail_section = m.rail.name;
  g.rail_head_width_m = m.rail.head_width_m;
  g.rail_foot_width_m = m.rail.foot_width_m;
  g.slab_track = c.track.type == "slab";
  g.slab_width_m = c.track.slab.width_m;
  g.support_spacing_m = c.track.sleeper_spacing_m;
  g.wheel_radius_m = c.vehicle.wheel_radius_m;
  for (double off : m.vehicle.wheel_offset_m) g.wheel_start_x_m.push_back(m.settings.lead_start_x_m - off);
  g.speed_m_per_s = m.settings.speed_m_per_s;
  return g;
}

std::vector<acoustics::Receiver> receivers(const Case& c) {
  return acoustics::receivers(c.sound, c.track.joint.enabled ? c.track.joint.position_m : 0.0);
}

}  // namespace railnoise::pipeline
