// SPDX-License-Identifier: GPL-3.0-or-later
// The time domain's lateral-torsional rail (issue 10): the FE lateral track on the vertical track's
// mesh and the contact coupling, from the same keys and with the same choices as the frequency
// domain's lateral_coupling (frequency_path.cpp): the analytic lateral beam and support of the
// case, a laterally rigid slab on slab track, the lateral contact spring (Mindlin) or none, a rigid
// wheel laterally (vehicle.wheel_mass per wheel).
#include <fmt/format.h>

#include "railnoise/frequency/receptance.hpp"
#include "railnoise/pipeline/model.hpp"
#include "railnoise/track/rail_section.hpp"

namespace railnoise::pipeline {

void build_lateral_track(Model& m) {
  config::Case& c = m.resolved;
  m.lateral_track.reset();
  m.interaction.lateral.reset();
  if (!c.track.lateral || m.frequency_domain()) return;
  const track::LateralSection ls = track::resolve_lateral_section(c.track.rail, m.rail);
  track::record_lateral_section(ls, c.track.rail);  // echoed in case.resolved.toml
  const auto& V = m.track->layout();
  track::LateralLayout L;
  L.rail = track::lateral_rail_properties(track::analytic_lateral_beam(m.rail, ls));
  track::analytic::LateralSupportProperties sup = track::analytic_lateral_support(c.track.support, m.rail.foot_width_m);
  if (V.slab) sup.rigid_sleeper = true;  // the slab laterally rigid, as the frequency domain's slab track
  L.support = track::lateral_support_spec(sup);
  L.rail_damping = V.rail_damping;
  L.absorbing_length_m = V.absorbing_length_m;
  L.absorbing_damping_N_s_per_m2 = V.absorbing_damping_N_s_per_m2;
  L.lumped_mass = V.lumped_mass;
  m.lateral_track = std::make_unique<track::FeLateralTrack>(*m.track, L);

  dynamics::LateralContact lc;
  lc.track = m.lateral_track.get();
  lc.offset_m = c.contact.lateral_offset_m;
  lc.height_m = ls.contact_height_m;
  if (c.contact.lateral == "spring") {
    // Mindlin (1949), Johnson (1985) sec. 7.2, as the frequency domain: k_y = 2(1 - nu)/(2 - nu) k_H at the static load.
    contact::HertzConstants hertz = m.hertz;
    hertz.C_H = m.interaction.hertz_constant;
    const double kH = frequency::linearised_contact_stiffness(hertz, m.static_wheel_load_N());
    const double nu = c.contact.wheel_poisson_ratio;
    lc.stiffness_N_per_m = c.contact.lateral_stiffness_N_per_m.value_or(2.0 * (1.0 - nu) / (2.0 - nu) * kH);
  }
  lc.wheel_mass_kg.assign(m.vehicle.wheel_dofs.size(), c.vehicle.wheel_mass_kg);
  m.interaction.lateral = lc;
}

}  // namespace railnoise::pipeline
