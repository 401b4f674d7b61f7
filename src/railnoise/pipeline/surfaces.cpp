// SPDX-License-Identifier: GPL-3.0-or-later
// The running surfaces of a case: the rail's (joint gap, step, dip, measured profiles, synthesised
// irregularity and roughness through the contact filter) and each wheel's (flats, roughness).
#include <fmt/format.h>

#include "railnoise/core/csv.hpp"
#include "railnoise/excitation/rolling_circle.hpp"
#include "railnoise/pipeline/model.hpp"
#include "railnoise/pipeline/surfaces.hpp"
#include "railnoise/roughness/synthesis.hpp"

namespace railnoise::pipeline {

using config::Case;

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

std::optional<roughness::ContactFilter> case_contact_filter(const Model& m) {
  const auto& f = m.resolved.track.roughness_contact_filter;
  if (f == "none") return std::nullopt;
  const auto patch = contact::hertz_patch(m.hertz, m.static_wheel_load_N());
  if (f == "dprs")
    return roughness::ContactFilter{roughness::DprsFilter{patch.semi_axis_rolling_m, patch.semi_axis_lateral_m, patch.approach_m}};
  return roughness::ContactFilter{roughness::LineFilter{patch.semi_axis_rolling_m}};
}

// Synthesised irregularity + roughness over the travelled stretch (with margins), filtered by the
// contact patch, added to the rail running surface.
void add_synthesised_roughness(Model& m, double x_lo, double x_hi) {
  const Case& c = m.resolved;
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
  if (const auto filter = case_contact_filter(m)) prof = roughness::apply(*filter, prof);
  m.rail_surface.add_profile(prof.x, prof.z);
  m.warnings.push_back(fmt::format("synthesised rail roughness: wavelengths {:.4f} .. {:.3f} m (speed / {:.0f} Hz .. "
                                   "speed / {:.0f} Hz), seed {}, contact filter {}",
                                   so.range.lambda_min, so.range.lambda_max, c.run.max_frequency_Hz,
                                   t.roughness_f_min_Hz, t.roughness_seed, t.roughness_contact_filter));
}

namespace {

// Profiles above 10 mm are possible (a large dip, a step) but rare for roughness: say how they
// were read.
void warn_if_tall(Model& m, const Profile& prof, const char* key) {
  const double z = max_height_m(prof);
  if (z > 0.01)
    m.warnings.push_back(fmt::format("{}: heights up to {:.4g} m ({:.1f} mm) were read in metres; is that meant?",
                                     key, z, 1e3 * z));
}

}  // namespace

// The joint's gap, step, dip and profile, and the measured rail profile over the track.
void add_rail_geometry(Model& m, double x_lo, double x_hi) {
  const Case& c = m.resolved;
  const auto& j = c.track.joint;
  if (j.enabled) {
    if (j.gap_m > 0) m.rail_surface.add_gap(j.position_m - 0.5 * j.gap_m, j.position_m + 0.5 * j.gap_m);
    m.rail_surface.add_step(j.position_m, j.step_height_m);
    m.rail_surface.add_cosine_dip(j.position_m, j.dip_depth_m, j.dip_length_m);
    if (!j.profile_csv.empty()) {
      auto prof = read_profile_csv(resolve_path(c, j.profile_csv), "track.joint.profile_csv");
      warn_if_tall(m, prof, "track.joint.profile_csv");
      for (double& x : prof.x) x += j.position_m;
      m.rail_surface.add_profile(prof.x, prof.z);
    }
  }
  if (!c.track.roughness_csv.empty()) {
    auto prof = read_profile_csv(resolve_path(c, c.track.roughness_csv), "track.roughness_csv");
    warn_if_tall(m, prof, "track.roughness_csv");
    if (prof.x.front() > x_lo || prof.x.back() < x_hi)
      m.warnings.push_back(fmt::format("track.roughness_csv covers [{:.3f}, {:.3f}] m but the wheels travel "
                                       "over [{:.3f}, {:.3f}] m; the rail is smooth outside the profile",
                                       prof.x.front(), prof.x.back(), x_lo, x_hi));
    m.rail_surface.add_profile(prof.x, prof.z);
  }
}

// Each wheel's flats and measured roughness; then every flat's length and depth recorded both.
void add_wheel_surfaces(Model& m) {
  Case& c = m.resolved;
  const double R = c.vehicle.wheel_radius_m;
  for (std::size_t w = 0; w < m.vehicle.wheel_dofs.size(); ++w) {
    excitation::WheelSurface ws(R);
    for (auto& f : c.vehicle.flats) {
      if (f.wheel != static_cast<int>(w + 1)) continue;
      const double s_c = R * f.angle_rad;
      if (f.shape == "new") {
        ws.add_new_flat(s_c, f.length_m ? *f.length_m : excitation::new_flat_length(R, *f.depth_m));
      } else {
        const double L = f.length_m ? *f.length_m : excitation::rounded_flat_length(R, *f.depth_m);
        ws.add_rounded_flat(s_c, L, excitation::rounded_flat_depth(R, L));
      }
    }
    if (!c.vehicle.wheel_roughness_csv.empty()) {
      auto prof = read_profile_csv(resolve_path(c, c.vehicle.wheel_roughness_csv), "vehicle.wheel_roughness_csv");
      if (w == 0) warn_if_tall(m, prof, "vehicle.wheel_roughness_csv");
      ws.add_roughness(prof.x, prof.z);
    }
    m.wheel_surfaces.push_back(std::move(ws));
  }
  for (auto& f : c.vehicle.flats) {
    if (f.shape == "new") {
      if (!f.length_m) f.length_m = excitation::new_flat_length(R, *f.depth_m);
      f.depth_m = excitation::new_flat_depth(R, *f.length_m);
    } else {
      if (!f.length_m) f.length_m = excitation::rounded_flat_length(R, *f.depth_m);
      f.depth_m = excitation::rounded_flat_depth(R, *f.length_m);
    }
  }
}

}  // namespace railnoise::pipeline
