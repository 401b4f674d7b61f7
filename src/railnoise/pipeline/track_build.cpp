// SPDX-License-Identifier: GPL-3.0-or-later
// The FE track of a case: element length and track extension from the case's frequency range,
// the supports (with per-sleeper overrides), the slab, the joint's rail pieces and fishplates.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "railnoise/pipeline/model.hpp"
#include "railnoise/track/material_damping.hpp"
#include "railnoise/track/rail_section.hpp"

namespace railnoise::pipeline {

namespace an = track::analytic;
using config::Case;

namespace {

constexpr double kGravity = 9.81;
// Lowest frequency of the material-damping fit (the highest is run.max_frequency): below it the
// fitted loss factor falls off, which only the quasi-static track response sees.
constexpr double kDampingFitMin_Hz = 20.0;

// Element length: the rail's bending wavelength at max_frequency / elements per wavelength.
void choose_element_length(Case& c, TrackBuild& tb, const an::BeamProperties& beam) {
  const double fmax = c.run.max_frequency_Hz;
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
    tb.element_length_m = std::min(tb.wavelength_m / c.track.elements_per_wavelength, 0.5 * c.track.sleeper_spacing_m);
    c.track.element_length_m = tb.element_length_m;
  }
}

// Track extension: waves going to an end and back must lose at least 40 dB, using the decay
// rate of the rail on a continuous (smeared) foundation, minimised over 50 Hz .. max_frequency.
void choose_extension(Case& c, TrackBuild& tb, const an::BeamProperties& beam) {
  const double s = c.track.sleeper_spacing_m, fmax = c.run.max_frequency_Hz;
  if (c.run.track_extension_m) {
    tb.extension_m = *c.run.track_extension_m;
    return;
  }
  if (c.track.absorbing_ends) {
    tb.extension_m = 3.0 * s + c.track.absorbing_length_m;
    c.run.track_extension_m = tb.extension_m;
    return;
  }
  const an::SupportProperties sup = track::analytic_support(c.track.support);
  double dr_min = 1e300;
  for (int i = 0; i <= 60; ++i) {
    const double f = 50.0 * std::pow(fmax / 50.0, i / 60.0);
    const double w = 2 * std::numbers::pi * f;
    dr_min = std::min(dr_min, an::eb_decay_rate_dB_per_m(beam, an::continuous_foundation_stiffness(sup, s, w), w));
  }
  tb.extension_m = std::clamp(40.0 / (2.0 * dr_min), 3.0 * s, 60.0);
  if (40.0 / (2.0 * dr_min) > 60.0)
    tb.warnings.push_back(fmt::format(
        "the track decay rate falls to {:.2f} dB/m; with 60 m of track beyond the travelled "
        "stretch, waves reflected at the ends return attenuated by only {:.0f} dB",
        dr_min, 2 * 60 * dr_min));
  c.run.track_extension_m = tb.extension_m;
}

track::Slab slab_of(const track::SlabOptions& so) {
  const double A = so.width_m * so.thickness_m, I = so.width_m * std::pow(so.thickness_m, 3) / 12.0;
  const double G = so.youngs_modulus_Pa / (2 * (1 + so.poisson_ratio));
  track::Slab slab;
  slab.beam = track::BeamElementProperties{so.youngs_modulus_Pa * I, (5.0 / 6.0) * G * A, so.density_kg_per_m3 * A,
                                           so.density_kg_per_m3 * I};
  slab.layer_stiffness_N_per_m2 = so.layer_stiffness_N_per_m2;
  slab.layer_damping_N_s_per_m2 = so.layer_damping_N_s_per_m2;
  return slab;
}

// Supports k_lo .. k_hi with the default properties, then the overrides.
void add_supports(const Case& c, int k_lo, int k_hi, track::TrackLayout& L) {
  const double s = c.track.sleeper_spacing_m, o = c.track.sleeper_offset_m;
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
  std::vector<Diagnostic> problems;
  for (std::size_t i = 0; i < c.track.support_overrides.size(); ++i) {
    const auto& ov = c.track.support_overrides[i];
    for (int k : ov.sleepers) {
      if (k < k_lo || k > k_hi) {
        problems.push_back(at_key(c, fmt::format("track.support_overrides[{}].sleepers", i),
                                  fmt::format("sleeper {} is not on the modelled track (sleepers {} .. {})", k, k_lo, k_hi)));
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
  if (!problems.empty()) throw InputError(problems);
}

track::Fishplate fishplate_of(const track::JointOptions& j) {
  const auto& f = j.fishplate;
  track::Fishplate fp;
  fp.x_begin_m = j.position_m - 0.5 * f.length_m;
  fp.x_end_m = j.position_m + 0.5 * f.length_m;
  const double G = f.youngs_modulus_Pa / (2 * (1 + f.poisson_ratio));
  fp.beam = track::BeamElementProperties{f.youngs_modulus_Pa * f.second_moment_m4, f.shear_coefficient * G * f.area_m2,
                                         f.density_kg_per_m3 * f.area_m2, f.density_kg_per_m3 * f.second_moment_m4};
  for (double b : f.bolt_offsets_m) fp.bolt_x_m.push_back(j.position_m + b);
  fp.bolt_stiffness_N_per_m = f.bolt_stiffness_N_per_m;
  fp.interface_stiffness_N_per_m2 = f.interface_stiffness_N_per_m2;
  return fp;
}

// The rail from rail_lo to rail_hi, cut by the joint's gap and bridged by its fishplates.
void add_rail_pieces(const track::JointOptions& j, double rail_lo, double rail_hi, track::TrackLayout& L) {
  if (!j.enabled) {
    L.rail_pieces = {{rail_lo, rail_hi}};
    return;
  }
  const double ga = j.position_m - 0.5 * j.gap_m, gb = j.position_m + 0.5 * j.gap_m;
  if (j.gap_m > 0) L.rail_pieces = {{rail_lo, ga}, {gb, rail_hi}};
  else L.rail_pieces = {{rail_lo, rail_hi}};
  if (j.fishplate.enabled && j.gap_m > 0) L.fishplate = fishplate_of(j);
}

// Material damping of the rail and (where track.support.pad_loss_factor is given) the pads:
// generalised Maxwell fits of the constant loss factor over kDampingFitMin_Hz .. max_frequency.
void add_material_damping(const Case& c, track::TrackLayout& L) {
  const double fmax = c.run.max_frequency_Hz, fmin = std::min(kDampingFitMin_Hz, fmax / 10.0);
  if (L.rail.loss_factor > 0) L.rail_damping = track::fit_constant_loss_factor(L.rail.loss_factor, fmin, fmax);
  if (c.track.support.pad_loss_factor > 0)
    L.pad_damping = track::fit_constant_loss_factor(c.track.support.pad_loss_factor, fmin, fmax,
                                                    "track.support.pad_loss_factor");
}

}  // namespace

TrackBuild build_track_layout(Case& c, double x_lo, double x_hi, bool lumped) {
  TrackBuild tb;
  tb.rail = track::resolve_rail_section(c.track.rail);
  track::record_rail_section(tb.rail, c.track.rail);
  // Issue 10: the lateral properties used by the frequency domain, echoed in case.resolved.toml (the
  // time domain records them in build_lateral_track).
  if (c.track.lateral && c.run.domain == "frequency")
    track::record_lateral_section(track::resolve_lateral_section(c.track.rail, tb.rail), c.track.rail);
  const an::BeamProperties beam = track::analytic_beam(tb.rail);
  const double s = c.track.sleeper_spacing_m, o = c.track.sleeper_offset_m;
  choose_element_length(c, tb, beam);
  choose_extension(c, tb, beam);

  // Sleepers and rail extent.
  const double lo = x_lo - tb.extension_m, hi = x_hi + tb.extension_m;
  const int k_lo = static_cast<int>(std::ceil((lo - o) / s - 1e-9)), k_hi = static_cast<int>(std::floor((hi - o) / s + 1e-9));
  const double rail_lo = o + k_lo * s - 0.5 * s, rail_hi = o + k_hi * s + 0.5 * s;

  auto& L = tb.layout;
  L.rail = tb.rail;
  L.max_element_length_m = tb.element_length_m;
  L.lumped_mass = lumped;
  L.gravity_m_per_s2 = kGravity;
  if (c.track.type == "slab") L.slab = slab_of(c.track.slab);
  if (c.track.absorbing_ends) {
    L.absorbing_length_m = c.track.absorbing_length_m;
    L.absorbing_damping_N_s_per_m2 = c.track.absorbing_damping_N_s_per_m2;
    if (tb.extension_m < c.track.absorbing_length_m + s)
      tb.warnings.push_back(fmt::format("run.track_extension {:.2f} m leaves less than one span between the "
                                        "travelled stretch and the absorbing zones ({:.2f} m)",
                                        tb.extension_m, c.track.absorbing_length_m));
  }
  add_supports(c, k_lo, k_hi, L);
  add_rail_pieces(c.track.joint, rail_lo, rail_hi, L);
  add_material_damping(c, L);
  return tb;
}

}  // namespace railnoise::pipeline
