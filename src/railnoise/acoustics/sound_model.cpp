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
#include "railnoise/output/spectra.hpp"
#include "railnoise/signal/fft.hpp"
#include "railnoise/signal/levels.hpp"
#include "railnoise/signal/weighting.hpp"

namespace railnoise::acoustics {

namespace {

std::vector<double> band_ms(const std::vector<double>& x, double fs, const signal::BandSet& bands) {
  return signal::band_mean_squares_from_psd(signal::power_spectral_density(x, fs), bands);
}

double mean_square(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v * v;
  return x.empty() ? 0.0 : s / static_cast<double>(x.size());
}

std::vector<double> tributary(const std::vector<double>& x) {
  std::vector<double> dx(x.size(), 0.0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double left = i > 0 ? 0.5 * (x[i] - x[i - 1]) : (x.size() > 1 ? 0.5 * (x[1] - x[0]) : 1.0);
    const double right = i + 1 < x.size() ? 0.5 * (x[i + 1] - x[i]) : left;
    dx[i] = left + right;
  }
  return dx;
}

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

}  // namespace

SoundResult compute_sound_impl(const dynamics::PreparedRun& pr, const VibrationField& vf,
                               const dynamics::InteractionResult* run);

std::vector<Receiver> case_receivers(const config::Case& c) {
  std::vector<Receiver> out;
  const auto& s = c.sound;
  if (s.iso3095_receiver) out.push_back(iso3095_receiver(0.0, +1));
  if (s.seed000_receivers) {
    Seed000ReceiverLayout L;
    L.joint_x = c.track.joint.enabled ? c.track.joint.position_m : 0.0;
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

VibrationField vibration_field(const dynamics::PreparedRun& pr, const dynamics::InteractionResult& r) {
  VibrationField f;
  const double fs = 1.0 / (r.dt_s * pr.settings.record_every);
  const std::size_t N = r.t_s.size();
  f.sampling_rate_Hz = fs;
  f.duration_s = static_cast<double>(N) / fs;
  f.bands = output::valid_bands(signal::BandKind::third_octave, 2.0 / f.duration_s,
                                pr.resolved.run.max_frequency_Hz, fs, false);
  f.rail_x_m = r.field_rail_x_m;
  f.rail_dx_m = tributary(f.rail_x_m);
  for (std::size_t j = 0; j < r.field_rail_v.size(); ++j) {
    f.rail_ms.push_back(band_ms(r.field_rail_v[j], fs, f.bands));
    f.rail_mean_square_total += f.rail_dx_m[j] * mean_square(r.field_rail_v[j]);
    for (double v : f.rail_ms.back()) f.rail_mean_square_in_bands += f.rail_dx_m[j] * v;
  }
  f.sleeper_x_m = r.field_sleeper_x_m;
  for (const auto& v : r.field_sleeper_v) f.sleeper_ms.push_back(band_ms(v, fs, f.bands));
  for (const auto& w : r.wheels) f.wheel_ms.push_back(band_ms(w.wheel.v, fs, f.bands));
  return f;
}

VibrationField vibration_field(const frequency::FrequencyDomainVibration& f) {
  VibrationField v;
  v.bands = f.bands;
  v.duration_s = f.duration_s;
  v.rail_x_m = f.rail_x_m;
  v.rail_dx_m = f.rail_dx_m;
  v.rail_ms = f.rail_ms;
  v.sleeper_x_m = f.sleeper_x_m;
  v.sleeper_ms = f.sleeper_ms;
  v.wheel_ms = f.wheel_ms;
  v.rail_mean_square_in_bands = f.rail_mean_square_in_bands;
  v.rail_mean_square_total = f.rail_mean_square_in_bands;
  return v;
}

SoundResult compute_sound(const dynamics::PreparedRun& pr, const dynamics::InteractionResult& r) {
  return compute_sound_impl(pr, vibration_field(pr, r), &r);
}

SoundResult compute_sound(const dynamics::PreparedRun& pr, const VibrationField& vf) {
  return compute_sound_impl(pr, vf, nullptr);
}

SoundResult compute_sound_impl(const dynamics::PreparedRun& pr, const VibrationField& vf,
                               const dynamics::InteractionResult* run) {
  const auto& c = pr.resolved;
  const auto& so = c.sound;
  SoundResult out;
  out.bands = vf.bands;
  const std::size_t nb = vf.bands.size();
  if (nb == 0) {
    out.warnings.push_back("the run is too short for any third-octave band up to run.max_frequency: no sound");
    return out;
  }
  const Atmosphere atm{so.air_temperature_C, so.relative_humidity_percent, 101.325};
  Ground ground = so.ground == "porous" ? Ground::porous(so.flow_resistivity_Pa_s_per_m2, so.ground_height_m)
                                        : Ground::rigid(so.ground_height_m);
  const PropagationSettings settings = propagation_settings(atm, ground, so.ground != "none", true);
  PropagationSettings free_settings = settings;
  free_settings.ground_reflection = false;
  const double rho_c = settings.air.impedance();

  // Radiation efficiencies.
  std::string section = pr.rail.name;
  bem2d::Polygon polygon;
  if (!so.rail_section_y_m.empty() || !so.rail_section_z_m.empty()) {
    if (so.rail_section_y_m.size() != so.rail_section_z_m.size()) {
      const auto loc = c.locate("sound.rail_section_z");
      throw InputError(Diagnostic{loc.file, loc.line, loc.column, "sound.rail_section_z", loc.text,
                                  fmt::format("needs as many values as sound.rail_section_y ({})", so.rail_section_y_m.size())});
    }
    for (std::size_t i = 0; i < so.rail_section_y_m.size(); ++i)
      polygon.push_back(bem2d::Point{so.rail_section_y_m[i], so.rail_section_z_m[i]});
    polygon = bem2d::validate_polygon(polygon, "sound.rail_section_y");
    section = "user";
  } else {
    if (section != "54E1" && section != "60E1") {
      out.warnings.push_back(fmt::format("no 2D BEM section for rail \"{}\": the 54E1 section is used for the rail's "
                                         "radiation efficiency (give sound.rail_section_y/z for your own)", section));
      section = "54E1";
    }
    polygon = bem2d::rail_section(section);
  }
  const double perimeter = bem2d::polygon_perimeter(polygon);
  std::vector<int> band_index;
  for (const auto& b : vf.bands.bands) band_index.push_back(b.index);
  bem2d::BandOptions bo;
  bo.cache_dir = so.bem_cache_dir;
  bo.solver.fluid = bem2d::Fluid{settings.air.density, settings.air.sound_speed};
  if (so.rail_ground_distance_m) bo.solver.ground = bem2d::ground_below(polygon, *so.rail_ground_distance_m);
  const auto eff = bem2d::band_radiation_efficiency(polygon, {bem2d::Motion::vertical, bem2d::Motion::lateral},
                                                    band_index, bo);
  out.sigma_rail = eff[0].sigma_unit_amplitude;  // W' = rho c sigma P <v^2> for rigid vertical motion
  out.sigma_rail_lateral = eff[1].sigma_unit_amplitude;
  out.rail_sigma_source = fmt::format(
      "2D BEM of the {} section (perimeter {:.3f} m), rigid motion, normalised by the rigid-body velocity, {}, "
      "mean of 3 frequencies per band",
      section, perimeter,
      so.rail_ground_distance_m ? fmt::format("rigid ground {:.3f} m below the foot", *so.rail_ground_distance_m)
                                : std::string("no ground plane"));
  // Slab track: the slab radiates, one strip (fastening spacing x half the slab width) per
  // fastening, with the slab's velocity under the fastening; ballasted: half sleepers.
  const bool slab = c.track.type == "slab";
  const RectangularPiston piston = slab ? RectangularPiston{c.track.slab.width_m, c.track.sleeper_spacing_m}
                                        : RectangularPiston{so.sleeper_length_m, so.sleeper_width_m};
  const char* sleeper_component = slab ? "slab" : "sleepers";
  out.sigma_sleeper = rectangular_piston_band_efficiencies(piston, vf.bands, settings.air);
  const WheelGeometry wheel_geo{pr.resolved.vehicle.wheel_radius_m, so.wheel_tread_width_m};
  out.sigma_wheel = wheel_band_efficiencies(wheel_geo, WheelModeFamily::radial, vf.bands, settings.air);
  out.sigma_wheel_axial = wheel_band_efficiencies(wheel_geo, WheelModeFamily::axial, vf.bands, settings.air);

  // Sound power per source and band.
  const std::vector<double> rails = so.both_rails ? std::vector<double>{so.rail_y_m, -so.rail_y_m}
                                                  : std::vector<double>{so.rail_y_m};
  const double nr = static_cast<double>(rails.size());
  auto W_rail = [&](std::size_t j, std::size_t b) {
    return rho_c * out.sigma_rail[b] * perimeter * vf.rail_ms[j][b] * vf.rail_dx_m[j];
  };
  const double S_sleeper = piston.area();
  auto W_sleeper = [&](std::size_t k, std::size_t b) { return rho_c * out.sigma_sleeper[b] * S_sleeper * vf.sleeper_ms[k][b]; };
  const double A_wheel = wheel_geo.radial_area();
  auto W_wheel = [&](std::size_t w, std::size_t b) { return rho_c * out.sigma_wheel[b] * A_wheel * vf.wheel_ms[w][b]; };
  out.power_rail_W.assign(nb, 0.0);
  out.power_sleepers_W.assign(nb, 0.0);
  out.power_wheels_W.assign(nb, 0.0);
  for (std::size_t b = 0; b < nb; ++b) {
    for (std::size_t j = 0; j < vf.rail_ms.size(); ++j) out.power_rail_W[b] += nr * W_rail(j, b);
    for (std::size_t k = 0; k < vf.sleeper_ms.size(); ++k) out.power_sleepers_W[b] += nr * W_sleeper(k, b);
    for (std::size_t w = 0; w < vf.wheel_ms.size(); ++w) out.power_wheels_W[b] += nr * W_wheel(w, b);
  }

  // Power delivered to the track by the contact forces.
  for (const auto& w : run ? run->wheels : std::vector<dynamics::WheelHistory>{}) {
    double s = 0;
    for (std::size_t i = 0; i < w.force_N.size(); ++i) s += w.force_N[i] * w.rail.v[i];
    out.track_input_power_W += s / static_cast<double>(std::max<std::size_t>(1, w.force_N.size()));
  }

  const double T = vf.duration_s;
  const double R = pr.resolved.vehicle.wheel_radius_m;
  const auto receivers = case_receivers(c);

  // Frames for the pass-by history.
  out.frame_length_s = so.frame_length_s.value_or(std::max(0.01, T / 40.0));
  const double fs = vf.sampling_rate_Hz;
  const std::size_t frame_n = std::max<std::size_t>(8, static_cast<std::size_t>(std::round(out.frame_length_s * fs)));
  const std::size_t frames = run ? run->t_s.size() / frame_n : 0;
  if (run && frames == 0) out.warnings.push_back("the run is shorter than one frame of the pass-by history");

  for (const auto& rec : receivers) {
    if (so.efficiency_model) {
      // Transfers (Pa^2 per W) per band: rail points, sleepers (baffled: half space, no image), wheels.
      std::vector<std::vector<double>> Tr(vf.rail_ms.size(), std::vector<double>(nb, 0.0));
      std::vector<std::vector<double>> Ts(vf.sleeper_ms.size(), std::vector<double>(nb, 0.0));
      for (double y : rails) {
        for (std::size_t j = 0; j < vf.rail_ms.size(); ++j)
          for (std::size_t b = 0; b < nb; ++b)
            Tr[j][b] += band_transfer(PointSource{rail_source_position(vf.rail_x_m[j], y)}, rec.position,
                                                   vf.bands.bands[b], settings);
        for (std::size_t k = 0; k < vf.sleeper_ms.size(); ++k)
          for (std::size_t b = 0; b < nb; ++b)
            Ts[k][b] += 2.0 * band_transfer(PointSource{sleeper_source_position(vf.sleeper_x_m[k], y)},
                                                         rec.position, vf.bands.bands[b], free_settings);
      }
      // Wheel: transfer averaged over its path during the run (it moves; 16 positions).
      auto wheel_transfer = [&](double x, std::size_t b) {
        double t = 0;
        for (double y : rails)
          t += band_transfer(PointSource{wheel_source_position(x, R, y)}, rec.position, vf.bands.bands[b], settings);
        return t;
      };
      // Wheel transfers at 16 positions along each wheel's path: their mean for the time average,
      // the nearest one for each frame of the history.
      constexpr int kPath = 16;
      const std::size_t nwheels = vf.wheel_ms.size();
      std::vector<std::vector<double>> Tw(nwheels, std::vector<double>(nb, 0.0));
      std::vector<std::vector<std::vector<double>>> Tw_path(nwheels);
      for (std::size_t w = 0; w < nwheels; ++w) {
        for (int q = 0; q < kPath; ++q) {
          const double x = pr.settings.lead_start_x_m - pr.vehicle.wheel_offset_m[w] +
                           pr.settings.speed_m_per_s * T * (q + 0.5) / kPath;
          std::vector<double> tq(nb);
          for (std::size_t b = 0; b < nb; ++b) {
            tq[b] = wheel_transfer(x, b);
            Tw[w][b] += tq[b] / kPath;
          }
          Tw_path[w].push_back(std::move(tq));
        }
      }
      ReceiverSound rs;
      rs.receiver = rec;
      rs.model = "efficiency";
      ComponentLevels rail{"rail", std::vector<double>(nb, 0.0)}, sl{sleeper_component, std::vector<double>(nb, 0.0)},
          wh{"wheel", std::vector<double>(nb, 0.0)}, tot{"total", std::vector<double>(nb, 0.0)};
      for (std::size_t b = 0; b < nb; ++b) {
        for (std::size_t j = 0; j < vf.rail_ms.size(); ++j) rail.p2[b] += W_rail(j, b) * Tr[j][b];
        for (std::size_t k = 0; k < vf.sleeper_ms.size(); ++k) sl.p2[b] += W_sleeper(k, b) * Ts[k][b];
        for (std::size_t w = 0; w < vf.wheel_ms.size(); ++w) wh.p2[b] += W_wheel(w, b) * Tw[w][b];
        tot.p2[b] = rail.p2[b] + sl.p2[b] + wh.p2[b];
      }
      rs.LAeq_dB = a_weighted_level(tot.p2, vf.bands);
      rs.components = {rail, sl, wh, tot};

      // Pass-by history: the same sums with the band powers of each frame; Fast time weighting of
      // the frame mean squares gives L_AFmax.
      const double tau = 0.125, decay = std::exp(-out.frame_length_s / tau);
      double fast = 0, lafmax = -std::numeric_limits<double>::infinity();
      for (std::size_t fr = 0; run && fr < frames; ++fr) {
        const auto& r = *run;
        const std::size_t i0 = fr * frame_n;
        auto seg = [&](const std::vector<double>& v) {
          return band_ms(std::vector<double>(v.begin() + i0, v.begin() + i0 + frame_n), fs, vf.bands);
        };
        std::vector<double> p2(nb, 0.0);
        for (std::size_t j = 0; j < vf.rail_ms.size(); ++j) {
          const auto ms = seg(r.field_rail_v[j]);
          for (std::size_t b = 0; b < nb; ++b)
            p2[b] += rho_c * out.sigma_rail[b] * perimeter * ms[b] * vf.rail_dx_m[j] * Tr[j][b];
        }
        for (std::size_t k = 0; k < vf.sleeper_ms.size(); ++k) {
          const auto ms = seg(r.field_sleeper_v[k]);
          for (std::size_t b = 0; b < nb; ++b) p2[b] += rho_c * out.sigma_sleeper[b] * S_sleeper * ms[b] * Ts[k][b];
        }
        for (std::size_t w = 0; w < r.wheels.size(); ++w) {
          const auto ms = seg(r.wheels[w].wheel.v);
          const std::size_t q = std::min<std::size_t>(
              kPath - 1, (i0 + frame_n / 2) * kPath / std::max<std::size_t>(1, r.wheels[w].x_wheel_m.size()));
          for (std::size_t b = 0; b < nb; ++b) p2[b] += rho_c * out.sigma_wheel[b] * A_wheel * ms[b] * Tw_path[w][q][b];
        }
        double pa = 0;
        for (std::size_t b = 0; b < nb; ++b)
          pa += p2[b] * std::pow(10.0, signal::weighting_db(signal::Weighting::A, vf.bands.bands[b].centre) / 10.0);
        fast = decay * fast + (1 - decay) * pa;
        lafmax = std::max(lafmax, signal::level_db(fast, signal::reference::pressure));
        rs.history_t_s.push_back(r.t_s[i0 + frame_n / 2]);
        rs.history_LA_dB.push_back(signal::level_db(pa, signal::reference::pressure));
      }
      rs.LAFmax_dB = run ? lafmax : std::numeric_limits<double>::quiet_NaN();
      out.receivers.push_back(std::move(rs));
    }
    if (so.passby_model) {
      // Seed 001 eqs. 8-10 with the same band powers per metre: sigma_r h = sigma P.
      ReceiverSound rs;
      rs.receiver = rec;
      rs.model = "seed001_passby";
      const double h = rail_radiating_width(pr.rail.head_width_m, pr.rail.foot_width_m);
      double L = 0;
      for (double d : vf.rail_dx_m) L += d;
      ComponentLevels rail{"rail", std::vector<double>(nb, 0.0)}, sl{sleeper_component, std::vector<double>(nb, 0.0)},
          wh{"wheel", std::vector<double>(nb, 0.0)}, tot{"total", std::vector<double>(nb, 0.0)};
      const double V = c.run.speed_m_per_s;
      auto dist = [&](double y, double z) { return std::hypot(rec.position.y - y, rec.position.z - z); };
      for (std::size_t b = 0; b < nb; ++b) {
        double v_rail = 0;
        for (std::size_t j = 0; j < vf.rail_ms.size(); ++j) v_rail += vf.rail_ms[j][b] * vf.rail_dx_m[j];
        v_rail /= L;
        double v_sl = 0;
        for (const auto& m : vf.sleeper_ms) v_sl += m[b];
        v_sl /= std::max<std::size_t>(1, vf.sleeper_ms.size());
        const double sigma_r = out.sigma_rail[b] * perimeter / h;
        for (double y : rails) {
          rail.p2[b] += line_source_passby_mean_square(sigma_r, rho_c, rail_radiating_area(L, pr.rail.head_width_m, pr.rail.foot_width_m),
                                                       v_rail, PassbyGeometry{dist(y, -rail_source_depth), V, T});
          std::vector<WheelPassbyTerm> terms;
          for (const auto& m : vf.wheel_ms) terms.push_back(WheelPassbyTerm{A_wheel, 0.0, m[b]});
          wh.p2[b] += wheel_passby_mean_square(out.sigma_wheel[b], rho_c, terms, PassbyGeometry{dist(y, R), V, T});
        }
        // A_s = 2 n l_b l_e covers both rail seats of the n sleepers.
        sl.p2[b] = line_source_passby_mean_square(
            out.sigma_sleeper[b], rho_c,
            slab ? 2.0 * static_cast<double>(vf.sleeper_ms.size()) * piston.area()  // both halves of the slab
                 : sleeper_radiating_area(static_cast<int>(vf.sleeper_ms.size()), so.sleeper_width_m, so.sleeper_length_m),
            v_sl,
            PassbyGeometry{dist(so.rail_y_m, -sleeper_source_depth), V, T});
        tot.p2[b] = rail.p2[b] + sl.p2[b] + wh.p2[b];
      }
      rs.LAeq_dB = a_weighted_level(tot.p2, vf.bands);
      rs.LAFmax_dB = std::numeric_limits<double>::quiet_NaN();
      rs.components = {rail, sl, wh, tot};
      out.receivers.push_back(std::move(rs));
    }
  }
  return out;
}

}  // namespace railnoise::acoustics
