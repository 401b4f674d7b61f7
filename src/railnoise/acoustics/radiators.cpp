// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/acoustics/radiators.hpp"

#include <fmt/format.h>

#include <cmath>

#include "railnoise/acoustics/bem2d/bands.hpp"
#include "railnoise/acoustics/propagation/propagate.hpp"
#include "railnoise/acoustics/sources/piston.hpp"
#include "railnoise/acoustics/sources/wheel.hpp"
#include "railnoise/core/error.hpp"
#include "railnoise/signal/levels.hpp"
#include "railnoise/signal/weighting.hpp"

namespace railnoise::acoustics {

// Band average of the point-source transfer: 8-point Gauss-Legendre rule in frequency over the
// band (resolves the ground-interference ripple within a band for the distances used here at far
// lower cost than adaptive quadrature).
double band_transfer(const PointSource& src, const Point3& rec, const signal::Band& band,
                     const PropagationSettings& s) {
  static constexpr double x[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                                  0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
  static constexpr double w[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                                  0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  const double mid = 0.5 * (band.lower + band.upper), half = 0.5 * (band.upper - band.lower);
  double sum = 0;
  for (int i = 0; i < 8; ++i) sum += w[i] * point_source_transfer(src, rec, mid + half * x[i], s);
  return 0.5 * sum;
}

double a_weighted_level(const std::vector<double>& p2, const signal::BandSet& bands) {
  double s = 0;
  for (std::size_t b = 0; b < p2.size(); ++b)
    s += p2[b] * std::pow(10.0, signal::weighting_db(signal::Weighting::A, bands.bands[b].centre) / 10.0);
  return signal::level_db(s, signal::reference::pressure);
}


// The rail's section for the 2D BEM: the user's polygon, or the built-in section of the rail.
bem2d::Polygon rail_polygon(const std::string& rail_section, const SoundOptions& so, std::string& section,
                            std::vector<std::string>& warnings) {
  bem2d::Polygon polygon;
  section = rail_section;
  if (!so.rail_section_y_m.empty() || !so.rail_section_z_m.empty()) {
    if (so.rail_section_y_m.size() != so.rail_section_z_m.size())
      throw_input_error("sound.rail_section_z", fmt::format("{} values", so.rail_section_z_m.size()),
                        fmt::format("needs as many values as sound.rail_section_y ({})", so.rail_section_y_m.size()));
    for (std::size_t i = 0; i < so.rail_section_y_m.size(); ++i)
      polygon.push_back(bem2d::Point{so.rail_section_y_m[i], so.rail_section_z_m[i]});
    section = "user";
    return bem2d::validate_polygon(polygon, "sound.rail_section_y");
  }
  if (section != "54E1" && section != "60E1") {
    warnings.push_back(fmt::format("no 2D BEM section for rail \"{}\": the 54E1 section is used for the rail's "
                                   "radiation efficiency (give sound.rail_section_y/z for your own)", section));
    section = "54E1";
  }
  return bem2d::rail_section(section);
}

PropagationSettings sound_propagation_settings(const SoundOptions& so) {
  const Atmosphere atm{so.air_temperature_C, so.relative_humidity_percent, 101.325};
  Ground ground = so.ground == "porous" ? Ground::porous(so.flow_resistivity_Pa_s_per_m2, so.ground_height_m)
                                        : Ground::rigid(so.ground_height_m);
  return propagation_settings(atm, ground, so.ground != "none", true);
}

namespace {

// What the rail's 2D BEM is solved for: the section, the bands, the fluid and the ground.
struct RailBem {
  std::string section;
  bem2d::Polygon polygon;
  std::vector<int> bands;
  bem2d::BandOptions options;
};

RailBem rail_bem(const SourceGeometry& g, const SoundOptions& so, const signal::BandSet& bands,
                 const PropagationSettings& settings, std::vector<std::string>& warnings) {
  RailBem b;
  b.polygon = rail_polygon(g.rail_section, so, b.section, warnings);
  for (const auto& band : bands.bands) b.bands.push_back(band.index);
  b.options.cache_dir = so.bem_cache_dir;
  b.options.solver.fluid = bem2d::Fluid{settings.air.density, settings.air.sound_speed};
  if (so.rail_ground_distance_m) b.options.solver.ground = bem2d::ground_below(b.polygon, *so.rail_ground_distance_m);
  return b;
}

std::vector<bem2d::BandEfficiency> rail_efficiencies(const RailBem& b) {
  return bem2d::band_radiation_efficiency(b.polygon, {bem2d::Motion::vertical, bem2d::Motion::lateral}, b.bands,
                                          b.options);
}

}  // namespace

// Radiation efficiencies per band: 2D BEM rail, baffled pistons (sleepers or slab strips), wheel.
Radiators radiators(const signal::BandSet& bands, const SourceGeometry& g, const SoundOptions& so, SoundResult& out,
                    const std::function<void(double)>& bem_progress) {
  Radiators r;
  r.settings = sound_propagation_settings(so);
  r.free_settings = r.settings;
  r.free_settings.ground_reflection = false;
  r.rho_c = r.settings.air.impedance();

  RailBem bem = rail_bem(g, so, bands, r.settings, out.warnings);
  const std::string& section = bem.section;
  const bem2d::Polygon& polygon = bem.polygon;
  r.perimeter = bem2d::polygon_perimeter(polygon);
  bem.options.progress = bem_progress;
  const auto eff = rail_efficiencies(bem);
  out.sigma_rail = eff[0].sigma_unit_amplitude;  // W' = rho c sigma P <v^2> for rigid vertical motion
  out.sigma_rail_lateral = eff[1].sigma_unit_amplitude;
  out.rail_sigma_source = fmt::format(
      "2D BEM of the {} section (perimeter {:.3f} m), rigid motion, normalised by the rigid-body velocity, {}, "
      "mean of 3 frequencies per band",
      section, r.perimeter,
      so.rail_ground_distance_m ? fmt::format("rigid ground {:.3f} m below the foot", *so.rail_ground_distance_m)
                                : std::string("no ground plane"));
  // Slab track: the slab radiates, one strip (fastening spacing x half the slab width) per
  // fastening, with the slab's velocity under the fastening; ballasted: half sleepers.
  r.piston = g.slab_track ? RectangularPiston{g.slab_width_m, g.support_spacing_m}
                          : RectangularPiston{so.sleeper_length_m, so.sleeper_width_m};
  r.sleeper_component = g.slab_track ? "slab" : "sleepers";
  out.sigma_sleeper = rectangular_piston_band_efficiencies(r.piston, bands, r.settings.air);
  r.wheel = WheelGeometry{g.wheel_radius_m, so.wheel_tread_width_m};
  out.sigma_wheel = wheel_band_efficiencies(r.wheel, WheelModeFamily::radial, bands, r.settings.air);
  out.sigma_wheel_axial = wheel_band_efficiencies(r.wheel, WheelModeFamily::axial, bands, r.settings.air);
  r.rails_y = so.both_rails ? std::vector<double>{so.rail_y_m, -so.rail_y_m} : std::vector<double>{so.rail_y_m};
  return r;
}

void precompute_rail_radiation(const SourceGeometry& geometry, const SoundOptions& options,
                               const signal::BandSet& bands, int threads) {
  if (bands.size() == 0) return;
  std::vector<std::string> warnings;  // compute_sound gives them
  RailBem bem = rail_bem(geometry, options, bands, sound_propagation_settings(options), warnings);
  bem.options.solver.threads = threads;  // not in the cache key: the same entry
  rail_efficiencies(bem);
}

}  // namespace railnoise::acoustics
