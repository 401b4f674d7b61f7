// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/dynamics/setup.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "railnoise/acoustics/bem2d/geometry.hpp"
#include "railnoise/core/csv.hpp"
#include "railnoise/core/error.hpp"
#include "railnoise/excitation/rolling_circle.hpp"
#include "railnoise/roughness/contact_filter.hpp"
#include "railnoise/roughness/spectrum.hpp"
#include "railnoise/roughness/synthesis.hpp"
#include "railnoise/track/rail_section.hpp"

namespace railnoise::dynamics {

namespace an = track::analytic;
using config::Case;

namespace {

Diagnostic at_key(const Case& c, const std::string& key, const std::string& rule,
                  const std::string& value = "") {
  const auto loc = c.locate(key);
  return Diagnostic{loc.file, loc.line, loc.column, key, value.empty() ? loc.text : value, rule};
}

std::string resolve_path(const Case& c, const std::string& p) {
  if (p.empty() || p[0] == '/' || c.source_file.empty()) return p;
  const auto slash = c.source_file.rfind('/');
  return slash == std::string::npos ? p : c.source_file.substr(0, slash + 1) + p;
}

constexpr double kGravity = 9.81;

}  // namespace

an::BeamProperties analytic_beam(const track::RailSection& s) {
  an::BeamProperties b;
  b.youngs_modulus_Pa = s.youngs_modulus_Pa;
  b.shear_modulus_Pa = s.shear_modulus_Pa();
  b.density_kg_per_m3 = s.density_kg_per_m3;
  b.area_m2 = s.area_m2;
  b.second_moment_m4 = s.second_moment_m4;
  b.shear_coefficient = s.shear_coefficient;
  b.loss_factor = 0.0;
  return b;
}

an::SupportProperties analytic_support(const config::SupportOptions& s) {
  an::SupportProperties p;
  p.pad_stiffness_N_per_m = s.pad_stiffness_N_per_m;
  p.pad_damping_N_s_per_m = s.pad_damping_N_s_per_m;
  p.sleeper_mass_kg = s.sleeper_mass_kg;
  p.ballast_stiffness_N_per_m = s.ballast_stiffness_N_per_m;
  p.ballast_damping_N_s_per_m = s.ballast_damping_N_s_per_m;
  return p;
}

std::vector<Diagnostic> validate_case(const Case& c) {
  std::vector<Diagnostic> p;
  const auto& j = c.track.joint;
  if (j.enabled) {
    if (j.fishplate.enabled) {
      if (j.fishplate.length_m <= j.gap_m)
        p.push_back(at_key(c, "track.joint.fishplate.length", "must be longer than the gap"));
      for (std::size_t i = 0; i < j.fishplate.bolt_offsets_m.size(); ++i) {
        const double b = j.fishplate.bolt_offsets_m[i];
        if (std::abs(b) > 0.5 * j.fishplate.length_m)
          p.push_back(at_key(c, "track.joint.fishplate.bolt_offsets",
                             fmt::format("bolt {} at {} m lies outside the fishplate (half-length {} m)", i + 1, b,
                                         0.5 * j.fishplate.length_m)));
        if (std::abs(b) <= 0.5 * j.gap_m)
          p.push_back(at_key(c, "track.joint.fishplate.bolt_offsets",
                             fmt::format("bolt {} at {} m lies in the gap", i + 1, b)));
      }
      bool left = false, right = false;
      for (double b : j.fishplate.bolt_offsets_m) (b < 0 ? left : right) = true;
      if (!left || !right)
        p.push_back(at_key(c, "track.joint.fishplate.bolt_offsets",
                           "the fishplate needs bolts on both sides of the gap"));
    }
    if (j.dip_depth_m > 0 && j.dip_length_m <= j.gap_m)
      p.push_back(at_key(c, "track.joint.dip_length", "must be longer than the gap"));
    // Sleepers inside the gap.
    const double s = c.track.sleeper_spacing_m, o = c.track.sleeper_offset_m;
    const double k = std::round((j.position_m - o) / s);
    if (std::abs(o + k * s - j.position_m) <= 0.5 * j.gap_m)
      p.push_back(at_key(c, "track.joint.position",
                         fmt::format("sleeper {} at x = {} m lies in the joint gap; move the joint or "
                                     "track.sleeper_offset", static_cast<int>(k), o + k * s)));
  }
  // Where the wheels go.
  const double x0 = c.run.start_position_m, x1 = x0 + c.run.travel_distance_m;
  double offset_max = 0.0;
  if (c.vehicle.model == "car") offset_max = c.vehicle.bogie_centre_distance_m + c.vehicle.bogie_wheelbase_m;
  if (j.enabled && (j.position_m < x0 - offset_max || j.position_m > x1))
    p.push_back(at_key(c, "track.joint.position",
                       fmt::format("the joint is outside the stretch the wheels travel, [{:.3f}, {:.3f}] m: "
                                   "no wheel would reach it (change run.start_position or run.travel_distance)",
                                   x0 - offset_max, x1)));
  if (c.vehicle.model == "car" && c.vehicle.bogie_wheelbase_m >= c.vehicle.bogie_centre_distance_m)
    p.push_back(at_key(c, "vehicle.bogie_wheelbase", "must be shorter than vehicle.bogie_centre_distance"));
  const int n_wheels = c.vehicle.model == "car" ? 4 : 1;
  for (std::size_t i = 0; i < c.vehicle.flats.size(); ++i) {
    const auto& f = c.vehicle.flats[i];
    const std::string key = fmt::format("vehicle.flats[{}]", i);
    if (f.wheel > n_wheels)
      p.push_back(at_key(c, key + ".wheel",
                         fmt::format("vehicle model \"{}\" has {} wheel(s)", c.vehicle.model, n_wheels)));
    if (f.length_m.has_value() == f.depth_m.has_value()) {
      const bool both = f.length_m.has_value();
      const auto loc = c.locate(key + (both ? ".depth" : ".shape"));
      p.push_back(Diagnostic{loc.file.empty() ? c.source_file : loc.file, loc.line, loc.column, key,
                             both ? fmt::format("length = {}, depth = {}", c.locate(key + ".length").text, loc.text)
                                  : std::string("neither length nor depth"),
                             "give exactly one of length or depth"});
    }
    const double R = c.vehicle.wheel_radius_m;
    if (f.length_m && *f.length_m >= 2 * R)
      p.push_back(at_key(c, key + ".length", "must be shorter than the wheel diameter"));
    if (f.depth_m && *f.depth_m >= 0.1 * R)
      p.push_back(at_key(c, key + ".depth", "must be below 10 % of the wheel radius"));
  }
  for (std::size_t i = 0; i < c.track.support_overrides.size(); ++i)
    if (c.track.support_overrides[i].sleepers.empty())
      p.push_back(at_key(c, fmt::format("track.support_overrides[{}].sleepers", i), "must list at least one sleeper"));
  for (std::size_t i = 0; i < c.output.probes.size(); ++i) {
    const auto& pr = c.output.probes[i];
    const std::string key = fmt::format("output.probes[{}]", i);
    if (pr.type == "wheel" && pr.wheel > n_wheels)
      p.push_back(at_key(c, key + ".wheel", fmt::format("the vehicle has {} wheel(s)", n_wheels)));
    if (pr.type == "fishplate" && !(j.enabled && j.fishplate.enabled))
      p.push_back(at_key(c, key + ".type", "a fishplate probe needs track.joint with a fishplate"));
    if (pr.type == "fishplate" && std::abs(pr.x_m - j.position_m) > 0.5 * j.fishplate.length_m)
      p.push_back(at_key(c, key + ".x", "lies outside the fishplate"));
    if (pr.type == "rail" && j.enabled && std::abs(pr.x_m - j.position_m) < 0.5 * j.gap_m)
      p.push_back(at_key(c, key + ".x", "lies in the joint gap (there is no rail there)"));
  }
  // Sizes a run can have on this kind of machine.
  const double dt_guess = c.run.time_step_s.value_or(1.0 / (20.0 * c.run.max_frequency_Hz));
  const double steps = c.run.travel_distance_m / (c.run.speed_m_per_s * dt_guess);
  if (steps < 1.0)
    p.push_back(at_key(c, "run.travel_distance", fmt::format("is shorter than one time step at this speed "
                                                            "({:.3g} m): nothing would be simulated",
                                                            c.run.speed_m_per_s * dt_guess)));
  if (steps > 2e7)
    p.push_back(at_key(c, "run.travel_distance",
                       fmt::format("needs {:.3g} time steps (more than 2e7): shorten the travel, raise "
                                   "the speed or lower max_frequency", steps)));
  if (c.frf.f_max_Hz <= c.frf.f_min_Hz) p.push_back(at_key(c, "frf.f_max", "must be above frf.f_min"));
  // A user rail section for the 2D BEM: same number of y and z, a valid polygon.
  const auto& sy = c.sound.rail_section_y_m;
  const auto& sz = c.sound.rail_section_z_m;
  if (sy.size() != sz.size()) {
    p.push_back(at_key(c, "sound.rail_section_z", fmt::format("needs as many values as sound.rail_section_y ({})", sy.size())));
  } else if (!sy.empty()) {
    acoustics::bem2d::Polygon poly;
    for (std::size_t i = 0; i < sy.size(); ++i) poly.push_back({sy[i], sz[i]});
    try {
      (void)acoustics::bem2d::validate_polygon(poly, "sound.rail_section_y");
    } catch (const InputError& e) {
      for (auto d : e.diagnostics()) {
        const auto loc = c.locate("sound.rail_section_y");
        d.file = loc.file;
        d.line = loc.line;
        d.column = loc.column;
        p.push_back(d);
      }
    }
  }
  // Files that must exist.
  for (auto [key, file] : {std::pair{"track.roughness_csv", c.track.roughness_csv},
                           std::pair{"track.joint.profile_csv", c.track.joint.profile_csv},
                           std::pair{"vehicle.wheel_roughness_csv", c.vehicle.wheel_roughness_csv}}) {
    if (file.empty()) continue;
    try {
      (void)read_profile_csv(resolve_path(c, file), key);
    } catch (const InputError& e) {
      for (auto d : e.diagnostics()) p.push_back(d);
    }
  }
  return p;
}

TrackBuild build_track_layout(Case& c, double x_lo, double x_hi, bool lumped) {
  TrackBuild tb;
  tb.rail = track::resolve_rail_section(c);
  track::record_rail_section(tb.rail, c.track.rail);
  const an::BeamProperties beam = analytic_beam(tb.rail);
  const an::SupportProperties sup = analytic_support(c.track.support);
  const double s = c.track.sleeper_spacing_m, o = c.track.sleeper_offset_m;
  const double fmax = c.run.max_frequency_Hz;

  // Element length: the rail's bending wavelength at max_frequency / elements per wavelength.
  const auto waves = an::timoshenko_free_waves(beam, 2 * std::numbers::pi * fmax);
  tb.wavelength_m = 2 * std::numbers::pi / std::abs(waves.kp.real());
  if (c.track.element_length_m) {
    tb.element_length_m = *c.track.element_length_m;
    if (tb.element_length_m > tb.wavelength_m / 6)
      tb.warnings.push_back(fmt::format(
          "element length {:.4f} m gives {:.1f} elements per bending wavelength at max_frequency "
          "{:.0f} Hz (below 6): results above {:.0f} Hz are not resolved",
          tb.element_length_m, tb.wavelength_m / tb.element_length_m, fmax,
          fmax * std::pow(tb.wavelength_m / (6 * tb.element_length_m), 2)));
  } else {
    tb.element_length_m = std::min(tb.wavelength_m / c.track.elements_per_wavelength, 0.5 * s);
    c.track.element_length_m = tb.element_length_m;
  }

  // Track extension: waves going to an end and back must lose at least 40 dB, using the decay
  // rate of the rail on a continuous (smeared) foundation, minimised over 50 Hz .. max_frequency.
  if (c.run.track_extension_m) {
    tb.extension_m = *c.run.track_extension_m;
  } else if (c.track.absorbing_ends) {
    tb.extension_m = 3.0 * s + c.track.absorbing_length_m;
    c.run.track_extension_m = tb.extension_m;
  } else {
    double dr_min = 1e300;
    for (int i = 0; i <= 60; ++i) {
      const double f = 50.0 * std::pow(fmax / 50.0, i / 60.0);
      const double w = 2 * std::numbers::pi * f;
      dr_min = std::min(dr_min, an::eb_decay_rate_dB_per_m(
                                    beam, an::continuous_foundation_stiffness(sup, s, w), w));
    }
    tb.extension_m = std::clamp(40.0 / (2.0 * dr_min), 3.0 * s, 60.0);
    if (40.0 / (2.0 * dr_min) > 60.0)
      tb.warnings.push_back(fmt::format(
          "the track decay rate falls to {:.2f} dB/m; with 60 m of track beyond the travelled "
          "stretch, waves reflected at the ends return attenuated by only {:.0f} dB",
          dr_min, 2 * 60 * dr_min));
    c.run.track_extension_m = tb.extension_m;
  }

  // Sleepers and rail extent.
  const double lo = x_lo - tb.extension_m, hi = x_hi + tb.extension_m;
  const int k_lo = static_cast<int>(std::ceil((lo - o) / s - 1e-9)), k_hi = static_cast<int>(std::floor((hi - o) / s + 1e-9));
  const double rail_lo = o + k_lo * s - 0.5 * s, rail_hi = o + k_hi * s + 0.5 * s;

  auto& L = tb.layout;
  L.rail = tb.rail;
  L.max_element_length_m = tb.element_length_m;
  L.lumped_mass = lumped;
  L.gravity_m_per_s2 = kGravity;
  if (c.track.type == "slab") {
    const auto& so = c.track.slab;
    const double A = so.width_m * so.thickness_m, I = so.width_m * std::pow(so.thickness_m, 3) / 12.0;
    const double G = so.youngs_modulus_Pa / (2 * (1 + so.poisson_ratio));
    track::Slab slab;
    slab.beam = track::BeamElementProperties{so.youngs_modulus_Pa * I, (5.0 / 6.0) * G * A, so.density_kg_per_m3 * A,
                                             so.density_kg_per_m3 * I};
    slab.layer_stiffness_N_per_m2 = so.layer_stiffness_N_per_m2;
    slab.layer_damping_N_s_per_m2 = so.layer_damping_N_s_per_m2;
    L.slab = slab;
  }
  if (c.track.absorbing_ends) {
    L.absorbing_length_m = c.track.absorbing_length_m;
    L.absorbing_damping_N_s_per_m2 = c.track.absorbing_damping_N_s_per_m2;
    if (tb.extension_m < c.track.absorbing_length_m + s)
      tb.warnings.push_back(fmt::format("run.track_extension {:.2f} m leaves less than one span between the "
                                        "travelled stretch and the absorbing zones ({:.2f} m)",
                                        tb.extension_m, c.track.absorbing_length_m));
  }
  std::vector<Diagnostic> problems;
  for (int k = k_lo; k <= k_hi; ++k) {
    track::Support sp;
    sp.sleeper_index = k;
    sp.x_m = o + k * s;
    const auto& d = c.track.support;
    sp.pad_stiffness_N_per_m = d.pad_stiffness_N_per_m;
    sp.pad_damping_N_s_per_m = d.pad_damping_N_s_per_m;
    sp.sleeper_mass_kg = d.sleeper_mass_kg;
    sp.ballast_stiffness_N_per_m = d.ballast_stiffness_N_per_m;
    sp.ballast_damping_N_s_per_m = d.ballast_damping_N_s_per_m;
    L.supports.push_back(sp);
  }
  for (std::size_t i = 0; i < c.track.support_overrides.size(); ++i) {
    const auto& ov = c.track.support_overrides[i];
    for (int k : ov.sleepers) {
      if (k < k_lo || k > k_hi) {
        problems.push_back(at_key(c, fmt::format("track.support_overrides[{}].sleepers", i),
                                  fmt::format("sleeper {} is not on the modelled track (sleepers {} .. {})", k,
                                              k_lo, k_hi)));
        continue;
      }
      auto& sp = L.supports[k - k_lo];
      if (ov.pad_stiffness_N_per_m) sp.pad_stiffness_N_per_m = *ov.pad_stiffness_N_per_m;
      if (ov.pad_damping_N_s_per_m) sp.pad_damping_N_s_per_m = *ov.pad_damping_N_s_per_m;
      if (ov.sleeper_mass_kg) sp.sleeper_mass_kg = *ov.sleeper_mass_kg;
      if (ov.ballast_stiffness_N_per_m) sp.ballast_stiffness_N_per_m = *ov.ballast_stiffness_N_per_m;
      if (ov.ballast_damping_N_s_per_m) sp.ballast_damping_N_s_per_m = *ov.ballast_damping_N_s_per_m;
    }
  }
  const auto& j = c.track.joint;
  if (j.enabled) {
    const double ga = j.position_m - 0.5 * j.gap_m, gb = j.position_m + 0.5 * j.gap_m;
    if (j.gap_m > 0) L.rail_pieces = {{rail_lo, ga}, {gb, rail_hi}};
    else L.rail_pieces = {{rail_lo, rail_hi}};
    if (j.fishplate.enabled && j.gap_m > 0) {
      const auto& f = j.fishplate;
      track::Fishplate fp;
      fp.x_begin_m = j.position_m - 0.5 * f.length_m;
      fp.x_end_m = j.position_m + 0.5 * f.length_m;
      const double G = f.youngs_modulus_Pa / (2 * (1 + f.poisson_ratio));
      fp.beam = track::BeamElementProperties{f.youngs_modulus_Pa * f.second_moment_m4,
                                             f.shear_coefficient * G * f.area_m2,
                                             f.density_kg_per_m3 * f.area_m2,
                                             f.density_kg_per_m3 * f.second_moment_m4};
      for (double b : f.bolt_offsets_m) fp.bolt_x_m.push_back(j.position_m + b);
      fp.bolt_stiffness_N_per_m = f.bolt_stiffness_N_per_m;
      fp.interface_stiffness_N_per_m2 = f.interface_stiffness_N_per_m2;
      L.fishplate = fp;
    }
  } else {
    L.rail_pieces = {{rail_lo, rail_hi}};
  }
  if (!problems.empty()) throw InputError(problems);
  return tb;
}

// Synthesised irregularity + roughness over the travelled stretch (with margins), filtered by the
// contact patch, added to the rail running surface.
std::optional<roughness::Spectrum> case_roughness_spectrum(const Case& c) {
  const auto& t = c.track;
  std::optional<roughness::Spectrum> spec;
  auto add = [&](roughness::Spectrum s) { spec = spec ? roughness::combine(*spec, s) : s; };
  auto levels = [&](const std::string& file, const char* key) {
    if (file.empty()) throw InputError(at_key(c, key, "a roughness given as \"csv\" needs this file of band levels"));
    return roughness::band_spectrum(roughness::read_band_levels_csv(resolve_path(c, file), key));
  };
  if (t.irregularity.rfind("fra", 0) == 0) add(roughness::fra_spectrum(t.irregularity[3] - '0'));
  if (t.irregularity == "german_low") add(roughness::german_spectrum(roughness::Disturbance::low));
  if (t.irregularity == "german_high") add(roughness::german_spectrum(roughness::Disturbance::high));
  if (t.roughness == "sato") add(roughness::sato_spectrum());
  if (t.roughness == "iso3095") add(roughness::iso3095_limit_spectrum(true));
  if (t.roughness == "csv") add(levels(t.roughness_levels_csv, "track.roughness_levels_csv"));
  if (c.vehicle.wheel_roughness == "iso3095") add(roughness::iso3095_limit_spectrum(true));
  if (c.vehicle.wheel_roughness == "csv") add(levels(c.vehicle.wheel_roughness_levels_csv, "vehicle.wheel_roughness_levels_csv"));
  return spec;
}

std::optional<roughness::ContactFilter> case_contact_filter(const PreparedRun& pr) {
  const auto& f = pr.resolved.track.roughness_contact_filter;
  if (f == "none") return std::nullopt;
  const double P0 = pr.vehicle.total_weight_N() / pr.vehicle.wheel_dofs.size();
  const auto patch = contact::hertz_patch(pr.hertz, P0);
  if (f == "dprs")
    return roughness::ContactFilter{roughness::DprsFilter{patch.semi_axis_rolling_m, patch.semi_axis_lateral_m, patch.approach_m}};
  return roughness::ContactFilter{roughness::LineFilter{patch.semi_axis_rolling_m}};
}

// Synthesised irregularity + roughness over the travelled stretch (with margins), filtered by the
// contact patch, added to the rail running surface.
static void add_synthesised_roughness(PreparedRun& pr, Case& c, double x_lo, double x_hi) {
  const auto& t = c.track;
  const auto spec = case_roughness_spectrum(c);
  if (!spec) return;
  const double V = c.run.speed_m_per_s;
  roughness::SynthesisOptions so;
  so.range = roughness::wavelength_range(V, t.roughness_f_min_Hz, c.run.max_frequency_Hz);
  const double margin = 0.2;  // beyond the wheels' stretch: room for the rolling-circle window and the filter
  so.x0 = x_lo - margin;
  so.length = std::max(x_hi - x_lo + 2 * margin, so.range.lambda_max);
  so.seed = static_cast<std::uint64_t>(t.roughness_seed);
  so.method = roughness::SynthesisMethod::inverse_fft;
  Profile prof = roughness::synthesise(*spec, so);
  if (const auto filter = case_contact_filter(pr)) prof = roughness::apply(*filter, prof);
  pr.rail_surface.add_profile(prof.x, prof.z);
  pr.warnings.push_back(fmt::format("synthesised rail roughness: wavelengths {:.4f} .. {:.3f} m (speed / {:.0f} Hz .. "
                                    "speed / {:.0f} Hz), seed {}, contact filter {}",
                                    so.range.lambda_min, so.range.lambda_max, c.run.max_frequency_Hz,
                                    t.roughness_f_min_Hz, t.roughness_seed, t.roughness_contact_filter));
}

PreparedRun prepare_run(const Case& input) {
  if (auto problems = validate_case(input); !problems.empty()) throw InputError(problems);
  PreparedRun pr;
  pr.resolved = input;
  Case& c = pr.resolved;
  const bool explicit_scheme = c.run.scheme == "central_difference";
  if (c.track.mass_matrix == "auto") c.track.mass_matrix = explicit_scheme ? "lumped" : "consistent";
  if (explicit_scheme && c.track.mass_matrix != "lumped")
    throw InputError(at_key(c, "track.mass_matrix", "central_difference needs the lumped mass matrix"));

  // Vehicle and the stretch its wheels cover.
  pr.vehicle = vehicle::build_vehicle(c.vehicle, kGravity);
  const auto& V = pr.vehicle;
  const double offset_max = *std::max_element(V.wheel_offset_m.begin(), V.wheel_offset_m.end());
  const double x_lo = c.run.start_position_m - offset_max;
  const double x_hi = c.run.start_position_m + c.run.travel_distance_m;

  // Track.
  TrackBuild tb = build_track_layout(c, x_lo, x_hi, c.track.mass_matrix == "lumped");
  pr.rail = tb.rail;
  pr.warnings = tb.warnings;
  pr.bending_wavelength_at_max_frequency_m = tb.wavelength_m;
  pr.track = std::make_unique<track::FeTrack>(tb.layout);
  const auto& T = *pr.track;

  // Contact.
  contact::ContactRadii radii;
  radii.wheel_rolling_radius_m = c.vehicle.wheel_radius_m;
  radii.rail_crown_radius_m = c.contact.rail_crown_radius_m;
  if (c.contact.wheel_transverse_radius_m) radii.wheel_transverse_radius_m = *c.contact.wheel_transverse_radius_m;
  pr.hertz = contact::hertz_constants(
      radii, {c.contact.wheel_youngs_modulus_Pa, c.contact.wheel_poisson_ratio},
      {pr.rail.youngs_modulus_Pa, pr.rail.poisson_ratio});
  if (!c.contact.hertz_constant) c.contact.hertz_constant = pr.hertz.C_H;
  pr.model.hertz_constant = *c.contact.hertz_constant;

  // Running surfaces.
  const auto& j = c.track.joint;
  if (j.enabled) {
    if (j.gap_m > 0) pr.rail_surface.add_gap(j.position_m - 0.5 * j.gap_m, j.position_m + 0.5 * j.gap_m);
    pr.rail_surface.add_step(j.position_m, j.step_height_m);
    pr.rail_surface.add_cosine_dip(j.position_m, j.dip_depth_m, j.dip_length_m);
    if (!j.profile_csv.empty()) {
      auto prof = read_profile_csv(resolve_path(c, j.profile_csv), "track.joint.profile_csv");
      for (double& x : prof.x) x += j.position_m;
      pr.rail_surface.add_profile(prof.x, prof.z);
    }
  }
  if (!c.track.roughness_csv.empty()) {
    auto prof = read_profile_csv(resolve_path(c, c.track.roughness_csv), "track.roughness_csv");
    if (prof.x.front() > x_lo || prof.x.back() < x_hi)
      pr.warnings.push_back(fmt::format("track.roughness_csv covers [{:.3f}, {:.3f}] m but the wheels travel "
                                        "over [{:.3f}, {:.3f}] m; the rail is smooth outside the profile",
                                        prof.x.front(), prof.x.back(), x_lo, x_hi));
    pr.rail_surface.add_profile(prof.x, prof.z);
  }
  const bool frequency_domain = c.run.domain == "frequency";
  if (frequency_domain && (!c.vehicle.flats.empty() || c.track.joint.enabled))
    pr.warnings.push_back("run.domain = \"frequency\" is a linear rolling-noise model: the wheel flats and the "
                          "joint are ignored (use the time domain for impacts)");
  if (!frequency_domain) add_synthesised_roughness(pr, c, x_lo, x_hi);
  const double R = c.vehicle.wheel_radius_m;
  for (std::size_t w = 0; w < V.wheel_dofs.size(); ++w) {
    excitation::WheelSurface ws(R);
    for (auto& f : c.vehicle.flats) {
      if (f.wheel != static_cast<int>(w + 1)) continue;
      const double s_c = R * f.angle_rad;
      if (f.shape == "new") {
        const double L = f.length_m ? *f.length_m : excitation::new_flat_length(R, *f.depth_m);
        ws.add_new_flat(s_c, L);
      } else {
        const double L = f.length_m ? *f.length_m : excitation::rounded_flat_length(R, *f.depth_m);
        ws.add_rounded_flat(s_c, L, excitation::rounded_flat_depth(R, L));
      }
    }
    if (!c.vehicle.wheel_roughness_csv.empty()) {
      auto prof = read_profile_csv(resolve_path(c, c.vehicle.wheel_roughness_csv), "vehicle.wheel_roughness_csv");
      ws.add_roughness(prof.x, prof.z);
    }
    pr.wheel_surfaces.push_back(std::move(ws));
  }
  // Record flat length and depth both.
  for (auto& f : c.vehicle.flats) {
    if (f.shape == "new") {
      if (!f.length_m) f.length_m = excitation::new_flat_length(R, *f.depth_m);
      f.depth_m = excitation::new_flat_depth(R, *f.length_m);
    } else {
      if (!f.length_m) f.length_m = excitation::rounded_flat_length(R, *f.depth_m);
      f.depth_m = excitation::rounded_flat_depth(R, *f.length_m);
    }
  }

  // Time step.
  const double fmax = c.run.max_frequency_Hz;
  const double dt_accuracy = 1.0 / (20.0 * fmax);
  double dt = c.run.time_step_s.value_or(dt_accuracy);
  if (explicit_scheme) {
    const double share = V.total_weight_N() / V.wheel_dofs.size();
    const double k_contact = contact::hertz_patch(pr.hertz, 10.0 * share).linear_stiffness_N_per_m;
    pr.stable_time_step_s = 2.0 / highest_natural_frequency(T, k_contact);
    if (c.run.time_step_s && *c.run.time_step_s > pr.stable_time_step_s)
      throw InputError(at_key(c, "run.time_step",
                              fmt::format("is above the stable limit {:.4g} s of the central difference scheme "
                                          "for this mesh (shortest element {:.4f} m, contact stiffness at 10 "
                                          "times the static load included); use a time step <= {:.4g} s or "
                                          "scheme = \"newmark\"",
                                          pr.stable_time_step_s, T.min_element_length(), pr.stable_time_step_s)));
    if (!c.run.time_step_s) dt = std::min(dt_accuracy, 0.9 * pr.stable_time_step_s);
  }
  if (dt > 1.0 / (10.0 * fmax))
    pr.warnings.push_back(fmt::format("time step {:.3g} s gives {:.1f} steps per period at max_frequency "
                                      "{:.0f} Hz (below 10): the period error there exceeds 3 %",
                                      dt, 1.0 / (dt * fmax), fmax));
  c.run.time_step_s = dt;

  // Trajectories of each wheel at every time step.
  auto& S = pr.settings;
  S.scheme = explicit_scheme ? Scheme::CentralDifference : Scheme::Newmark;
  S.dt_s = dt;
  S.speed_m_per_s = c.run.speed_m_per_s;
  S.lead_start_x_m = c.run.start_position_m;
  S.steps = static_cast<std::size_t>(std::ceil(c.run.travel_distance_m / (c.run.speed_m_per_s * dt) - 1e-9));
  S.record_every = c.output.sample_every;
  for (std::size_t w = 0; w < V.wheel_dofs.size() && !frequency_domain; ++w) {
    excitation::RollingCircle rc(pr.rail_surface, pr.wheel_surfaces[w], c.vehicle.flat_reference_x_m);
    pr.model.trajectories.push_back(excitation::sample_trajectory(
        rc, c.run.start_position_m - V.wheel_offset_m[w], c.run.speed_m_per_s * dt, S.steps + 1));
  }

  // Probes.
  std::vector<Diagnostic> problems;
  for (std::size_t i = 0; i < c.output.probes.size(); ++i) {
    auto& po = c.output.probes[i];
    Probe p;
    p.name = po.name.empty() ? fmt::format("{}{}", po.type, i + 1) : po.name;
    po.name = p.name;
    if (po.type == "rail") {
      p.kind = Probe::Kind::Rail;
      p.x_m = po.x_m;
      if (!T.on_rail(po.x_m))
        problems.push_back(at_key(c, fmt::format("output.probes[{}].x", i), "is not on the modelled rail"));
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
      p.vehicle_dof = V.wheel_dofs[po.wheel - 1];
    }
    pr.model.probes.push_back(p);
  }
  if (!problems.empty()) throw InputError(problems);
  // Vibration field for sound radiation: rail points every field_spacing, and every sleeper.
  if (c.sound.enabled || frequency_domain) {
    const double dxf = c.sound.field_spacing_m.value_or(0.5 * c.track.sleeper_spacing_m);
    c.sound.field_spacing_m = dxf;
    for (double x = T.x_min() + 0.5 * dxf; x < T.x_max(); x += dxf)
      if (T.on_rail(x)) pr.model.field_rail_x_m.push_back(x);
    pr.model.field_sleepers = true;
  }
  pr.model.track = pr.track.get();
  pr.model.vehicle = &pr.vehicle;
  return pr;
}

}  // namespace railnoise::dynamics
