// SPDX-License-Identifier: GPL-3.0-or-later
// railnoise waveguide: the case's section meshed, the SAFE model reduced, the responses at the
// band frequencies, the EN 15461 decay rates, the dispersion of the propagating waves.
#include "railnoise/pipeline/waveguide.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <numbers>

#include "railnoise/acoustics/bem2d/geometry.hpp"
#include "railnoise/frequency/decay.hpp"
#include "railnoise/pipeline/pipeline.hpp"
#include "railnoise/signal/bands.hpp"
#include "railnoise/track/rail_section.hpp"

namespace railnoise::pipeline {
namespace {

std::vector<WaveguideBandDecay> band_decay(const WaveguideRun& r, const signal::BandSet& bands, int per_band) {
  std::vector<WaveguideBandDecay> out;
  std::size_t k = 0;
  for (const auto& band : bands.bands) {
    std::vector<double> ms_v(r.x_m.size(), 0.0), ms_l(r.x_m.size(), 0.0);
    for (int j = 0; j < per_band; ++j, ++k) {
      const auto& fr = r.responses[k];
      const double w2 = std::pow(2 * std::numbers::pi * fr.f_Hz, 2);  // accelerance |w^2 alpha|^2
      for (std::size_t i = 0; i < r.x_m.size(); ++i)
        ms_v[i] += std::norm(w2 * fr.vertical[i]) / per_band, ms_l[i] += std::norm(w2 * fr.lateral[i]) / per_band;
    }
    out.push_back({band.nominal, band.centre, frequency::en15461_decay_rate_dB_per_m(ms_v, r.x_m),
                   frequency::en15461_decay_rate_dB_per_m(ms_l, r.x_m)});
  }
  return out;
}

// Keys of the discrete supports that a continuous or free rail does not use: a warning when set.
std::vector<std::string> unused_key_warnings(const config::Case& c) {
  std::vector<std::string> out;
  if (c.waveguide.support == "discrete") return out;
  for (const char* key : {"waveguide.pad_length", "waveguide.load_position"})
    if (c.sources.count(key))
      out.push_back(fmt::format("{} is set but not used: it applies to waveguide.support = \"discrete\" only (the support is "
                                "\"{}\")", key, c.waveguide.support));
  return out;
}

std::string validity_note(const WaveguideRun& r) {
  return fmt::format(
      "SAFE model of the section ({} nodes, {} DOF, Ritz basis {} DOF; longest element edge {:.3g} mm, {:.3g} quadratic "
      "elements per shear wavelength at f_max). Valid up to f_max = {:g} Hz for the section's own waves; the support is "
      "{} (docs/waveguide.md §5); lateral pad stiffness = {:g} x vertical (assumed).",
      r.mesh.nodes.size(), r.full_dofs, r.reduced_dofs, r.mesh.max_edge_m * 1e3, r.mesh.elements_per_shear_wavelength,
      r.resolved.waveguide.f_max_Hz, r.resolved.waveguide.support, r.resolved.waveguide.lateral_stiffness_ratio);
}

}  // namespace

waveguide::Polygon waveguide_case_polygon(const config::Case& c) {
  const auto& sy = c.sound.rail_section_y_m;
  const auto& sz = c.sound.rail_section_z_m;
  if (!sy.empty()) {
    if (sz.size() != sy.size())
      throw_input_error("sound.rail_section_z", fmt::format("{} values", sz.size()),
                        fmt::format("needs as many values as sound.rail_section_y ({})", sy.size()));
    waveguide::Polygon p;
    for (std::size_t i = 0; i < sy.size(); ++i) p.push_back({sy[i], sz[i]});
    return acoustics::bem2d::validate_polygon(p, "sound.rail_section_y");
  }
  if (c.track.rail.section == "custom")
    throw_input_error("track.rail.section", "custom",
                      "railnoise waveguide needs the section's shape: give sound.rail_section_y and sound.rail_section_z");
  return acoustics::bem2d::rail_section(c.track.rail.section, "track.rail.section");
}

waveguide::SupportModel waveguide_support_model(const config::Case& c) {
  const auto& w = c.waveguide;
  waveguide::SupportModel s;
  s.type = w.support;
  s.support = track::analytic_support(c.track.support);
  s.sleeper_spacing_m = c.track.sleeper_spacing_m;
  s.lateral_stiffness_ratio = w.lateral_stiffness_ratio;
  s.pad_length_m = w.pad_length_m;
  s.load_offset_m = w.load_position == "mid_span" ? 0.5 * s.sleeper_spacing_m : 0.0;
  return s;
}


WaveguideModel waveguide_section_model(const config::Case& input) {
  const auto& w = input.waveguide;
  const track::RailSection rail = track::resolve_rail_section(input.track.rail);
  WaveguideModel m;
  m.material = {rail.youngs_modulus_Pa, rail.poisson_ratio, rail.density_kg_per_m3, rail.loss_factor};
  const double cs = std::sqrt(m.material.shear_modulus_Pa() / m.material.density_kg_per_m3);
  const waveguide::MeshSizing sizing{w.f_max_Hz, w.elements_per_wavelength, w.elements_through_thickness, w.max_element_size_m, cs};
  m.mesh = waveguide::mesh_section(waveguide_case_polygon(input), sizing, "sound.rail_section_y");
  m.full = waveguide::assemble_safe(m.mesh, m.material);
  // Slowest wave at f_max: the shear wave (bending is faster at these frequencies); margin 1.5.
  m.reduction = {w.f_max_Hz, 1.5 * 2 * std::numbers::pi * w.f_max_Hz / cs, w.mode_frequency_factor, 40};
  return m;
}

std::vector<double> waveguide_band_frequencies(double fc, int per_band) {
  std::vector<double> f;
  for (int j = 0; j < per_band; ++j) f.push_back(fc * std::pow(2.0, (-0.5 + (j + 0.5) / per_band) / 3.0));
  return f;
}

static WaveguideRun run_waveguide_located(const config::Case& input) {
  if (auto problems = validate_case(input); !problems.empty()) throw InputError(problems);
  const auto t0 = std::chrono::steady_clock::now();
  WaveguideRun r;
  r.resolved = input;
  const auto& w = input.waveguide;
  if (!(w.f_min_Hz < w.f_max_Hz))
    throw_input_error("waveguide.f_min", fmt::format("{:g} Hz", w.f_min_Hz), fmt::format("must be below waveguide.f_max ({:g} Hz)", w.f_max_Hz));
  const WaveguideModel wm = waveguide_section_model(input);
  r.mesh = wm.mesh;
  r.warnings = r.mesh.warnings;
  for (auto& wmsg : unused_key_warnings(input)) r.warnings.push_back(wmsg);
  const waveguide::SafeMatrices& full = wm.full;
  const waveguide::SectionPatches p = waveguide::section_patches(r.mesh, w.load_width_m);
  const waveguide::SafeMatrices model = waveguide::reduce_safe(
      full, wm.reduction,
      {p.head_vertical, p.head_lateral, p.foot_vertical, p.foot_rocking, p.foot_lateral, p.section_vertical, p.section_lateral});
  r.full_dofs = full.dofs(), r.reduced_dofs = model.dofs();
  const auto patch = w.receptance_point == "head" ? waveguide::ResponsePatch::head : waveguide::ResponsePatch::section_mean;
  const waveguide::WaveguideTrack t(r.mesh, full, model, wm.material.loss_factor, waveguide_support_model(input), w.load_width_m,
                                    patch);
  r.head_point = t.patches().head_point, r.side_point = t.patches().side_point;
  for (double bays : frequency::en15461_standard_grid_bays()) r.x_m.push_back(bays * input.track.sleeper_spacing_m);
  const signal::BandSet bands = signal::make_band_set(signal::BandKind::third_octave, w.f_min_Hz, w.f_max_Hz);
  for (const auto& band : bands.bands)
    for (double f : waveguide_band_frequencies(band.centre, w.frequencies_per_band)) {
      std::vector<waveguide::WaveResult> waves;
      r.responses.push_back(t.response(f, r.x_m, &waves));
      for (const auto& wave : waves)
        if (wave.propagating) r.dispersion.push_back({f, wave.label, wave.kappa, wave.decay_dB_per_m});
    }
  r.decay = band_decay(r, bands, w.frequencies_per_band);
  r.note = validity_note(r);
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

WaveguideRun run_waveguide(const config::Case& c) {
  try {
    return run_waveguide_located(c);
  } catch (const InputError& e) {
    throw config::with_locations(c, e);
  }
}

}  // namespace railnoise::pipeline
