// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/pipeline/frequency_path.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "railnoise/core/csv.hpp"
#include "railnoise/core/error.hpp"
#include "railnoise/roughness/bands.hpp"
#include "railnoise/roughness/contact_filter.hpp"
#include "railnoise/roughness/spectrum.hpp"
#include "railnoise/pipeline/waveguide_rail.hpp"
#include "railnoise/track/rail_section.hpp"

namespace railnoise::pipeline {

using namespace railnoise::frequency;

namespace {

// The FE track's model in closed form: the Timoshenko rail on discrete supports (ballasted: pad,
// sleeper, ballast; slab: pads at the fastener spacing on a Timoshenko slab beam on the resilient
// layer), span-averaged load positions. The dashpots enter as i w c at every frequency.
RailModel rail_model(const Model& pr) {
  const auto& c = pr.resolved;
  DiscreteTrack t;
  t.rail = track::analytic_beam(pr.rail);
  t.support = track::analytic_support(c.track.support);
  t.sleeper_spacing_m = c.track.sleeper_spacing_m;
  t.position = LoadPosition::span_averaged;
  if (c.track.type == "slab") {
    // As the FE slab (pipeline/track_build.cpp slab_of): a rectangular strip, shear coefficient 5/6.
    const auto& so = c.track.slab;
    SlabFoundation f;
    f.slab.youngs_modulus_Pa = so.youngs_modulus_Pa;
    f.slab.shear_modulus_Pa = so.youngs_modulus_Pa / (2.0 * (1.0 + so.poisson_ratio));
    f.slab.density_kg_per_m3 = so.density_kg_per_m3;
    f.slab.area_m2 = so.width_m * so.thickness_m;
    f.slab.second_moment_m4 = so.width_m * std::pow(so.thickness_m, 3) / 12.0;
    f.slab.shear_coefficient = 5.0 / 6.0;
    f.layer_stiffness_N_per_m2 = so.layer_stiffness_N_per_m2;
    f.layer_damping_N_s_per_m2 = so.layer_damping_N_s_per_m2;
    t.slab = f;
    t.support.single_layer = true;  // the pad's other end is the slab, not a sleeper on ballast
  }
  return t;
}

// The lateral-torsional rail under the same supports (issue 10): discrete supports; on slab track
// the lateral and roll pads sit on a slab that is rigid laterally and in roll.
std::optional<LateralCoupling> lateral_coupling(const Model& pr, double kH) {
  const auto& c = pr.resolved;
  if (!c.track.lateral) return std::nullopt;
  const track::LateralSection ls = track::resolve_lateral_section(c.track.rail, pr.rail);
  LateralCoupling lc;
  lc.rail = track::analytic_lateral_beam(pr.rail, ls);
  lc.support = track::analytic_lateral_support(c.track.support, pr.rail.foot_width_m);
  lc.sleeper_spacing_m = c.track.sleeper_spacing_m;
  lc.discrete = true;
  if (c.track.type == "slab") lc.support.rigid_sleeper = true;
  lc.contact_offset_m = c.contact.lateral_offset_m;
  lc.contact_height_m = ls.contact_height_m;
  if (c.contact.lateral == "spring") {
    // Mindlin (1949), Johnson (1985) sec. 7.2: tangential/normal stiffness of a circular no-slip
    // contact of like materials is 2(1 - nu)/(2 - nu) (0.82 for nu = 0.3).
    const double nu = c.contact.wheel_poisson_ratio;
    lc.contact_stiffness_N_per_m = c.contact.lateral_stiffness_N_per_m.value_or(2.0 * (1.0 - nu) / (2.0 - nu) * kH);
  }
  return lc;
}

}  // namespace

CaseSpectra case_spectra(const Model& pr) {
  const auto& c = pr.resolved;
  CaseSpectra cs;
  cs.bands = signal::make_band_set(signal::BandKind::third_octave, 50.0, c.run.max_frequency_Hz);
  WheelModel wheel{c.vehicle.wheel_mass_kg, {}};
  for (const auto& m : c.vehicle.wheel_modes) wheel.modes.push_back(WheelMode{m.frequency_Hz, m.modal_mass_kg, m.damping_ratio});
  const double P0 = pr.vehicle.total_weight_N() / pr.vehicle.wheel_dofs.size();
  contact::HertzConstants hertz = pr.hertz;
  hertz.C_H = pr.interaction.hertz_constant;  // contact.hertz_constant when the case gives one
  const double kH = linearised_contact_stiffness(hertz, P0);
  InteractionOptions opt;
  opt.lateral = lateral_coupling(pr, kH);
  if (c.run.rail_model == "waveguide") {
    // The SAFE rail at the frequencies interaction_spectra samples (docs/frequency.md §8).
    const WaveguideRail wr = waveguide_rail(c, cs.bands, opt.points_per_band, opt.lateral.has_value());
    cs.rail_note = wr.note, cs.rail_wall_time_s = wr.wall_time_s;
    cs.spectra = interaction_spectra(wheel, kH, wr.track, cs.bands, opt);
    return cs;
  }
  cs.spectra = interaction_spectra(wheel, kH, rail_model(pr), cs.bands, opt);
  return cs;
}

FrequencyDomainVibration case_vibration(const Model& pr, const CaseSpectra& s) {
  const auto& c = pr.resolved;
  const double V = c.run.speed_m_per_s;
  const auto spec = case_roughness_spectrum(c);
  if (!spec) {
    const auto loc = c.locate("track.roughness");
    throw InputError(Diagnostic{loc.file, loc.line, loc.column, "track.roughness", "\"none\"",
                                "the frequency-domain model is excited by roughness: set track.irregularity, "
                                "track.roughness and/or vehicle.wheel_roughness"});
  }
  std::vector<double> r2 = roughness_ms_from_psd([&](double W) { return spec->psd(W); }, V, s.bands);
  if (const auto filter = case_contact_filter(pr)) {
    // Band average of |H|^2 over the wavenumbers k = 2 pi f / V of each band (5 points; the DPRS
    // filter at the band's rms amplitude, its describing-function approximation).
    for (std::size_t b = 0; b < s.bands.size(); ++b) {
      const double k1 = 2 * std::numbers::pi * s.bands.bands[b].lower / V;
      const double k2 = 2 * std::numbers::pi * s.bands.bands[b].upper / V;
      if (const auto* line = std::get_if<roughness::LineFilter>(&*filter)) {
        r2[b] *= roughness::hertz_line_power_gain(k1, k2, line->a);
      } else {
        double g = 0;
        for (int q = 0; q < 5; ++q) g += roughness::power_gain(*filter, k1 + (q + 0.5) * (k2 - k1) / 5, std::sqrt(2 * r2[b])) / 5;
        r2[b] *= g;
      }
    }
  }
  FieldLayout L;
  L.rail_x_m = pr.interaction.field_rail_x_m;
  for (const auto& sp : pr.track->layout().supports) L.sleeper_x_m.push_back(sp.x_m);
  L.wheel_x_m.clear();
  for (double off : pr.vehicle.wheel_offset_m) L.wheel_x_m.push_back(c.run.start_position_m - off);
  L.speed_m_per_s = V;
  L.duration_s = c.run.travel_distance_m / V;
  return frequency_domain_vibration(s.spectra, r2, L);
}

}  // namespace railnoise::pipeline
