// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/acoustics/sound_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "railnoise/acoustics/bem2d/bands.hpp"
#include "railnoise/acoustics/propagation/propagate.hpp"
#include "railnoise/acoustics/sources/passby.hpp"
#include "railnoise/acoustics/sources/piston.hpp"
#include "railnoise/acoustics/sources/wheel.hpp"
#include "railnoise/core/error.hpp"
#include "railnoise/signal/levels.hpp"
#include "railnoise/signal/weighting.hpp"

namespace railnoise::acoustics {

namespace {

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

// The radiators of a run: efficiencies per band, areas and the propagation settings.
struct Radiators {
  PropagationSettings settings, free_settings;  // with the ground image; free field (baffled sleepers)
  double rho_c = 0;
  double perimeter = 0;                         // of the rail section (2D BEM)
  RectangularPiston piston{0, 0};               // one half sleeper, or one slab strip per fastening
  WheelGeometry wheel{0, 0};
  const char* sleeper_component = "sleepers";
  std::vector<double> rails_y;                  // the radiating rails
};

}  // namespace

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

namespace {

PropagationSettings sound_propagation_settings(const SoundOptions& so) {
  const Atmosphere atm{so.air_temperature_C, so.relative_humidity_percent, 101.325};
  Ground ground = so.ground == "porous" ? Ground::porous(so.flow_resistivity_Pa_s_per_m2, so.ground_height_m)
                                        : Ground::rigid(so.ground_height_m);
  return propagation_settings(atm, ground, so.ground != "none", true);
}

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

// Radiation efficiencies per band: 2D BEM rail, baffled pistons (sleepers or slab strips), wheel.
Radiators radiators(const VibrationField& vf, const SourceGeometry& g, const SoundOptions& so, SoundResult& out,
                    const std::function<void(double)>& bem_progress) {
  Radiators r;
  r.settings = sound_propagation_settings(so);
  r.free_settings = r.settings;
  r.free_settings.ground_reflection = false;
  r.rho_c = r.settings.air.impedance();

  RailBem bem = rail_bem(g, so, vf.bands, r.settings, out.warnings);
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
  out.sigma_sleeper = rectangular_piston_band_efficiencies(r.piston, vf.bands, r.settings.air);
  r.wheel = WheelGeometry{g.wheel_radius_m, so.wheel_tread_width_m};
  out.sigma_wheel = wheel_band_efficiencies(r.wheel, WheelModeFamily::radial, vf.bands, r.settings.air);
  out.sigma_wheel_axial = wheel_band_efficiencies(r.wheel, WheelModeFamily::axial, vf.bands, r.settings.air);
  r.rails_y = so.both_rails ? std::vector<double>{so.rail_y_m, -so.rail_y_m} : std::vector<double>{so.rail_y_m};
  return r;
}

// Sound power of one source in one band, W = rho c sigma S <v^2>, from its band mean square.
struct SourcePowers {
  const Radiators& r;
  const SoundResult& out;
  const VibrationField& vf;
  double rail(std::size_t j, std::size_t b, double ms) const {
    return r.rho_c * out.sigma_rail[b] * r.perimeter * ms * vf.rail_dx_m[j];
  }
  double sleeper(std::size_t b, double ms) const { return r.rho_c * out.sigma_sleeper[b] * r.piston.area() * ms; }
  double wheel(std::size_t b, double ms) const { return r.rho_c * out.sigma_wheel[b] * r.wheel.radial_area() * ms; }
};

void total_powers(const VibrationField& vf, const Radiators& r, const SourcePowers& W, SoundResult& out) {
  const std::size_t nb = vf.bands.size();
  const double nr = static_cast<double>(r.rails_y.size());
  out.power_rail_W.assign(nb, 0.0);
  out.power_sleepers_W.assign(nb, 0.0);
  out.power_wheels_W.assign(nb, 0.0);
  for (std::size_t b = 0; b < nb; ++b) {
    for (std::size_t j = 0; j < vf.rail_ms.size(); ++j) out.power_rail_W[b] += nr * W.rail(j, b, vf.rail_ms[j][b]);
    for (std::size_t k = 0; k < vf.sleeper_ms.size(); ++k)
      out.power_sleepers_W[b] += nr * W.sleeper(b, vf.sleeper_ms[k][b]);
    for (std::size_t w = 0; w < vf.wheel_ms.size(); ++w) out.power_wheels_W[b] += nr * W.wheel(b, vf.wheel_ms[w][b]);
  }
}

// Point-source transfers (Pa^2 per W) per band from every source to one receiver.
struct Transfers {
  static constexpr int kPath = 16;                       // wheel positions along each wheel's path
  std::vector<std::vector<double>> rail, sleeper;        // [source][band]
  std::vector<std::vector<double>> wheel;                // [wheel][band]: mean over the path
  std::vector<std::vector<std::vector<double>>> wheel_path;  // [wheel][position][band]
};

Transfers transfers(const VibrationField& vf, const SourceGeometry& g, const Radiators& r, const Point3& rec) {
  const std::size_t nb = vf.bands.size();
  Transfers t;
  t.rail.assign(vf.rail_ms.size(), std::vector<double>(nb, 0.0));
  t.sleeper.assign(vf.sleeper_ms.size(), std::vector<double>(nb, 0.0));
  for (double y : r.rails_y) {
    for (std::size_t j = 0; j < vf.rail_ms.size(); ++j)
      for (std::size_t b = 0; b < nb; ++b)
        t.rail[j][b] += band_transfer(PointSource{rail_source_position(vf.rail_x_m[j], y)}, rec, vf.bands.bands[b],
                                      r.settings);
    // Sleepers are baffled: half space, no image.
    for (std::size_t k = 0; k < vf.sleeper_ms.size(); ++k)
      for (std::size_t b = 0; b < nb; ++b)
        t.sleeper[k][b] += 2.0 * band_transfer(PointSource{sleeper_source_position(vf.sleeper_x_m[k], y)}, rec,
                                               vf.bands.bands[b], r.free_settings);
  }
  // The wheels move: transfers at 16 positions along each wheel's path, their mean for the time
  // average, the nearest one for each frame of the history.
  const std::size_t nwheels = vf.wheel_ms.size();
  t.wheel.assign(nwheels, std::vector<double>(nb, 0.0));
  t.wheel_path.resize(nwheels);
  for (std::size_t w = 0; w < nwheels; ++w) {
    for (int q = 0; q < Transfers::kPath; ++q) {
      const double x = g.wheel_start_x_m[w] + g.speed_m_per_s * vf.duration_s * (q + 0.5) / Transfers::kPath;
      std::vector<double> tq(nb);
      for (std::size_t b = 0; b < nb; ++b) {
        tq[b] = 0;
        for (double y : r.rails_y)
          tq[b] += band_transfer(PointSource{wheel_source_position(x, g.wheel_radius_m, y)}, rec, vf.bands.bands[b],
                                 r.settings);
        t.wheel[w][b] += tq[b] / Transfers::kPath;
      }
      t.wheel_path[w].push_back(std::move(tq));
    }
  }
  return t;
}

// Pass-by history: the receiver's sums with the band powers of each frame; Fast time weighting of
// the frame mean squares gives L_AFmax.
void passby_history(const VibrationField& vf, const field::VelocityHistories& h, const Transfers& t,
                    const SourcePowers& W, double frame_length_s, ReceiverSound& rs) {
  const std::size_t nb = vf.bands.size();
  const double fs = h.sampling_rate_Hz;
  const std::size_t frame_n = std::max<std::size_t>(8, static_cast<std::size_t>(std::round(frame_length_s * fs)));
  const std::size_t frames = h.samples() / frame_n;
  const double tau = 0.125, decay = std::exp(-frame_length_s / tau);
  double fast = 0, lafmax = -std::numeric_limits<double>::infinity();
  for (std::size_t fr = 0; fr < frames; ++fr) {
    const std::size_t i0 = fr * frame_n;
    auto seg = [&](const std::vector<double>& v) { return field::band_mean_squares(v, i0, frame_n, fs, vf.bands); };
    std::vector<double> p2(nb, 0.0);
    for (std::size_t j = 0; j < vf.rail_ms.size(); ++j) {
      const auto ms = seg(h.rail_v[j]);
      for (std::size_t b = 0; b < nb; ++b) p2[b] += W.rail(j, b, ms[b]) * t.rail[j][b];
    }
    for (std::size_t k = 0; k < vf.sleeper_ms.size(); ++k) {
      const auto ms = seg(h.sleeper_v[k]);
      for (std::size_t b = 0; b < nb; ++b) p2[b] += W.sleeper(b, ms[b]) * t.sleeper[k][b];
    }
    for (std::size_t w = 0; w < h.wheel_v.size(); ++w) {
      const auto ms = seg(h.wheel_v[w]);
      const std::size_t q = std::min<std::size_t>(Transfers::kPath - 1,
                                                  (i0 + frame_n / 2) * Transfers::kPath / std::max<std::size_t>(1, h.samples()));
      for (std::size_t b = 0; b < nb; ++b) p2[b] += W.wheel(b, ms[b]) * t.wheel_path[w][q][b];
    }
    double pa = 0;
    for (std::size_t b = 0; b < nb; ++b)
      pa += p2[b] * std::pow(10.0, signal::weighting_db(signal::Weighting::A, vf.bands.bands[b].centre) / 10.0);
    fast = decay * fast + (1 - decay) * pa;
    lafmax = std::max(lafmax, signal::level_db(fast, signal::reference::pressure));
    rs.history_t_s.push_back(h.t_s[i0 + frame_n / 2]);
    rs.history_LA_dB.push_back(signal::level_db(pa, signal::reference::pressure));
  }
  rs.LAFmax_dB = lafmax;
}

ComponentLevels zero_levels(const char* name, std::size_t nb) { return {name, std::vector<double>(nb, 0.0)}; }

// The efficiency model: incoherent point sources with ground reflection and air absorption.
ReceiverSound efficiency_receiver(const VibrationField& vf, const SourceGeometry& g, const Radiators& r,
                                  const SourcePowers& W, const Receiver& rec, const field::VelocityHistories* h,
                                  double frame_length_s) {
  const std::size_t nb = vf.bands.size();
  const Transfers t = transfers(vf, g, r, rec.position);
  ReceiverSound rs;
  rs.receiver = rec;
  rs.model = "efficiency";
  auto rail = zero_levels("rail", nb), sl = zero_levels(r.sleeper_component, nb), wh = zero_levels("wheel", nb),
       tot = zero_levels("total", nb);
  for (std::size_t b = 0; b < nb; ++b) {
    for (std::size_t j = 0; j < vf.rail_ms.size(); ++j) rail.p2[b] += W.rail(j, b, vf.rail_ms[j][b]) * t.rail[j][b];
    for (std::size_t k = 0; k < vf.sleeper_ms.size(); ++k)
      sl.p2[b] += W.sleeper(b, vf.sleeper_ms[k][b]) * t.sleeper[k][b];
    for (std::size_t w = 0; w < vf.wheel_ms.size(); ++w) wh.p2[b] += W.wheel(b, vf.wheel_ms[w][b]) * t.wheel[w][b];
    tot.p2[b] = rail.p2[b] + sl.p2[b] + wh.p2[b];
  }
  rs.LAeq_dB = a_weighted_level(tot.p2, vf.bands);
  rs.components = {rail, sl, wh, tot};
  rs.LAFmax_dB = std::numeric_limits<double>::quiet_NaN();
  if (h) passby_history(vf, *h, t, W, frame_length_s, rs);
  return rs;
}

// Seed 001 eqs. 8-10 with the same band powers per metre: sigma_r h = sigma P.
ReceiverSound seed001_receiver(const VibrationField& vf, const SourceGeometry& g, const SoundOptions& so,
                               const Radiators& r, const SoundResult& out, const Receiver& rec) {
  const std::size_t nb = vf.bands.size();
  ReceiverSound rs;
  rs.receiver = rec;
  rs.model = "seed001_passby";
  const double h = rail_radiating_width(g.rail_head_width_m, g.rail_foot_width_m);
  double L = 0;
  for (double d : vf.rail_dx_m) L += d;
  auto rail = zero_levels("rail", nb), sl = zero_levels(r.sleeper_component, nb), wh = zero_levels("wheel", nb),
       tot = zero_levels("total", nb);
  const double V = g.speed_m_per_s, T = vf.duration_s;
  auto dist = [&](double y, double z) { return std::hypot(rec.position.y - y, rec.position.z - z); };
  for (std::size_t b = 0; b < nb; ++b) {
    double v_rail = 0;
    for (std::size_t j = 0; j < vf.rail_ms.size(); ++j) v_rail += vf.rail_ms[j][b] * vf.rail_dx_m[j];
    v_rail /= L;
    double v_sl = 0;
    for (const auto& m : vf.sleeper_ms) v_sl += m[b];
    v_sl /= std::max<std::size_t>(1, vf.sleeper_ms.size());
    const double sigma_r = out.sigma_rail[b] * r.perimeter / h;
    for (double y : r.rails_y) {
      rail.p2[b] += line_source_passby_mean_square(sigma_r, r.rho_c,
                                                   rail_radiating_area(L, g.rail_head_width_m, g.rail_foot_width_m),
                                                   v_rail, PassbyGeometry{dist(y, -rail_source_depth), V, T});
      std::vector<WheelPassbyTerm> terms;
      for (const auto& m : vf.wheel_ms) terms.push_back(WheelPassbyTerm{r.wheel.radial_area(), 0.0, m[b]});
      wh.p2[b] += wheel_passby_mean_square(out.sigma_wheel[b], r.rho_c, terms,
                                           PassbyGeometry{dist(y, g.wheel_radius_m), V, T});
    }
    // A_s = 2 n l_b l_e covers both rail seats of the n sleepers.
    const int n_sleepers = static_cast<int>(vf.sleeper_ms.size());
    sl.p2[b] = line_source_passby_mean_square(
        out.sigma_sleeper[b], r.rho_c,
        g.slab_track ? 2.0 * n_sleepers * r.piston.area()  // both halves of the slab
                     : sleeper_radiating_area(n_sleepers, so.sleeper_width_m, so.sleeper_length_m),
        v_sl, PassbyGeometry{dist(so.rail_y_m, -sleeper_source_depth), V, T});
    tot.p2[b] = rail.p2[b] + sl.p2[b] + wh.p2[b];
  }
  rs.LAeq_dB = a_weighted_level(tot.p2, vf.bands);
  rs.LAFmax_dB = std::numeric_limits<double>::quiet_NaN();
  rs.components = {rail, sl, wh, tot};
  return rs;
}

// The field's tables must agree with each other and with the histories (a field changed by a
// script, or taken from another run, must not index past them).
void check_consistent(const VibrationField& vf, const field::VelocityHistories* h) {
  const std::size_t nb = vf.bands.size();
  bool ok = vf.rail_x_m.size() == vf.rail_ms.size() && vf.rail_dx_m.size() == vf.rail_ms.size() &&
            vf.sleeper_x_m.size() == vf.sleeper_ms.size();
  for (const auto* table : {&vf.rail_ms, &vf.sleeper_ms, &vf.wheel_ms})
    for (const auto& row : *table) ok = ok && row.size() == nb;
  if (h) ok = ok && h->rail_v.size() == vf.rail_ms.size() && h->sleeper_v.size() == vf.sleeper_ms.size() &&
              h->wheel_v.size() == vf.wheel_ms.size();
  if (!ok)
    throw_input_error("field", fmt::format("{} rail points, {} sleepers, {} wheels, {} bands", vf.rail_ms.size(),
                                           vf.sleeper_ms.size(), vf.wheel_ms.size(), nb),
                      "the vibration field's tables do not agree with its points, bands or velocity histories");
}

}  // namespace

std::vector<Receiver> receivers(const SoundOptions& s, double joint_x_m) {
  std::vector<Receiver> out;
  if (s.iso3095_receiver) out.push_back(iso3095_receiver(0.0, +1));
  if (s.seed000_receivers) {
    Seed000ReceiverLayout L;
    L.joint_x = joint_x_m;
    L.wheel_x = L.joint_x;
    L.rail_y = s.rail_y_m;
    L.wheel_plane_y = s.rail_y_m;
    for (auto& r : seed000_receivers(L)) out.push_back(r);
  }
  for (std::size_t i = 0; i < s.receivers.size(); ++i) {
    const auto& r = s.receivers[i];
    out.push_back(Receiver{r.name.empty() ? fmt::format("receiver{}", i + 1) : r.name, Point3{r.x_m, r.y_m, r.z_m}});
  }
  return out;
}

SoundResult compute_sound(const VibrationField& vf, const SourceGeometry& g, const SoundOptions& so,
                          const std::vector<Receiver>& receivers, const field::VelocityHistories* histories,
                          const std::function<void(double)>& bem_progress) {
  SoundResult out;
  out.bands = vf.bands;
  if (vf.bands.size() == 0) {
    out.warnings.push_back("the run is too short for any third-octave band up to run.max_frequency: no sound");
    return out;
  }
  check_consistent(vf, histories);
  if (g.wheel_start_x_m.size() < vf.wheel_ms.size())
    throw_input_error("wheel_start_x_m", fmt::format("{} positions", g.wheel_start_x_m.size()),
                      fmt::format("the source geometry needs one start position per wheel of the field ({})",
                                  vf.wheel_ms.size()));
  const Radiators r = radiators(vf, g, so, out, bem_progress);
  const SourcePowers W{r, out, vf};
  total_powers(vf, r, W, out);
  out.frame_length_s = so.frame_length_s.value_or(std::max(0.01, vf.duration_s / 40.0));
  if (histories) {
    const std::size_t frame_n = std::max<std::size_t>(
        8, static_cast<std::size_t>(std::round(out.frame_length_s * histories->sampling_rate_Hz)));
    if (histories->samples() / frame_n == 0) out.warnings.push_back("the run is shorter than one frame of the pass-by history");
  }
  for (const auto& rec : receivers) {
    if (so.efficiency_model)
      out.receivers.push_back(efficiency_receiver(vf, g, r, W, rec, histories, out.frame_length_s));
    if (so.passby_model) out.receivers.push_back(seed001_receiver(vf, g, so, r, out, rec));
  }
  return out;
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
