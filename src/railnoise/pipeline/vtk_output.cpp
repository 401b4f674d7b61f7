// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/pipeline/vtk_output.hpp"

#include <algorithm>

namespace railnoise::pipeline {

namespace {

// The rail section the sound stage uses (its 2D BEM polygon), moved so that the head's top is at
// z = 0.
acoustics::bem2d::Polygon drawn_rail_section(const Model& m) {
  std::string section;
  std::vector<std::string> warnings;  // the sound stage reports them
  auto polygon = acoustics::rail_polygon(m.rail.name, m.resolved.sound, section, warnings);
  double top = polygon.front().z;
  for (const auto& p : polygon) top = std::max(top, p.z);
  for (auto& p : polygon) p.z -= top;
  return polygon;
}

}  // namespace

bool writes_vtk(const Model& m) {
  return m.resolved.output.vtk != "none" && (m.frequency_domain() || !m.interaction.field_rail_x_m.empty());
}

output::vtk::Scene vtk_scene(const Model& m, const field::VibrationField& f) {
  const config::Case& c = m.resolved;
  output::vtk::Scene s;
  s.rail_section = drawn_rail_section(m);
  s.rail_y_m = {c.sound.rail_y_m};
  if (c.sound.both_rails) s.rail_y_m.push_back(-c.sound.rail_y_m);
  s.rail_x_m = f.rail_x_m;
  if (c.track.type != "slab") s.sleeper_x_m = f.sleeper_x_m;
  s.sleeper_length_m = c.sound.sleeper_length_m;
  s.sleeper_width_m = c.sound.sleeper_width_m;
  s.wheel_radius_m = c.vehicle.wheel_radius_m;
  s.wheel_width_m = c.sound.wheel_tread_width_m;
  return s;
}

std::vector<std::string> write_vtk(const Model& m, const Solution& s, const std::string& dir) {
  if (!writes_vtk(m)) return {};
  const field::VibrationField f = vibration_field(m, s);
  const acoustics::SourceGeometry g = source_geometry(m);
  const bool animation = m.resolved.output.vtk == "animation" && s.time;
  return output::vtk::write_vibration_vtk(dir, vtk_scene(m, f), {g.wheel_start_x_m, g.speed_m_per_s}, f,
                                          animation ? &s.time->field : nullptr, m.resolved.output.vtk_frames);
}

}  // namespace railnoise::pipeline
