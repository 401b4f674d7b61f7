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
#include "railnoise/acoustics/radiators.hpp"
#include "railnoise/signal/weighting.hpp"

namespace railnoise::acoustics {

namespace {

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
  // Lateral motion: the rail with the 2D BEM's lateral efficiency on the same perimeter, the wheel's
  // axial velocity with the axial efficiency on both faces (rail power per metre
  // rho c sigma_vert <v_vert^2> + rho c sigma_lat <v_lat^2>; Thompson 2024 ch. 6, TWINS).
  double rail_lateral(std::size_t j, std::size_t b, double ms) const {
    return r.rho_c * out.sigma_rail_lateral[b] * r.perimeter * ms * vf.rail_dx_m[j];
  }
  double wheel_axial(std::size_t b, double ms) const {
    return r.rho_c * out.sigma_wheel_axial[b] * r.wheel.axial_area() * ms;
  }
};

bool has_lateral(const VibrationField& vf) { return !vf.rail_lateral_ms.empty() || !vf.wheel_axial_ms.empty(); }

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
  out.power_rail_lateral_W.assign(nb, 0.0);
  out.power_wheels_axial_W.assign(nb, 0.0);
  for (std::size_t b = 0; b < nb; ++b) {
    for (std::size_t j = 0; j < vf.rail_lateral_ms.size(); ++j)
      out.power_rail_lateral_W[b] += nr * W.rail_lateral(j, b, vf.rail_lateral_ms[j][b]);
    for (const auto& m : vf.wheel_axial_ms) out.power_wheels_axial_W[b] += nr * W.wheel_axial(b, m[b]);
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
    auto seg = [&](const std::vector<double>& v) { return field::band_mean_squares(v, i0, frame_n, fs, vf.bands, vf.spectrum_window); };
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
  rs.components = {rail, sl, wh};
  if (has_lateral(vf)) {
    // The lateral sources sit where the vertical ones do (same transfers).
    auto rl = zero_levels("rail_lateral", nb), wa = zero_levels("wheel_axial", nb);
    for (std::size_t b = 0; b < nb; ++b) {
      for (std::size_t j = 0; j < vf.rail_lateral_ms.size(); ++j)
        rl.p2[b] += W.rail_lateral(j, b, vf.rail_lateral_ms[j][b]) * t.rail[j][b];
      for (std::size_t w = 0; w < vf.wheel_axial_ms.size(); ++w)
        wa.p2[b] += W.wheel_axial(b, vf.wheel_axial_ms[w][b]) * t.wheel[w][b];
      tot.p2[b] += rl.p2[b] + wa.p2[b];
    }
    rs.components.push_back(rl);
    rs.components.push_back(wa);
  }
  rs.components.push_back(tot);
  rs.LAeq_dB = a_weighted_level(tot.p2, vf.bands);
  rs.LAFmax_dB = std::numeric_limits<double>::quiet_NaN();
  if (h) passby_history(vf, *h, t, W, frame_length_s, rs);
  return rs;
}

// Seed 001 eqs. 8 and 10 for the lateral motion: the rail's lateral efficiency on the same radiating
// width, the wheels' axial velocity on the axial area (eq. 10's A_WA term).
void add_seed001_lateral(const VibrationField& vf, const SourceGeometry& g, const Radiators& r,
                         const SoundResult& out, const Receiver& rec, double L, ReceiverSound& rs,
                         ComponentLevels& tot) {
  const std::size_t nb = vf.bands.size();
  const double h = rail_radiating_width(g.rail_head_width_m, g.rail_foot_width_m);
  auto rl = zero_levels("rail_lateral", nb), wa = zero_levels("wheel_axial", nb);
  const double V = g.speed_m_per_s, T = vf.duration_s;
  auto dist = [&](double y, double z) { return std::hypot(rec.position.y - y, rec.position.z - z); };
  for (std::size_t b = 0; b < nb; ++b) {
    double v = 0;
    for (std::size_t j = 0; j < vf.rail_lateral_ms.size(); ++j) v += vf.rail_lateral_ms[j][b] * vf.rail_dx_m[j];
    v /= L;
    const double sigma_r = out.sigma_rail_lateral[b] * r.perimeter / h;
    for (double y : r.rails_y) {
      rl.p2[b] += line_source_passby_mean_square(sigma_r, r.rho_c,
                                                 rail_radiating_area(L, g.rail_head_width_m, g.rail_foot_width_m), v,
                                                 PassbyGeometry{dist(y, -rail_source_depth), V, T});
      std::vector<WheelPassbyTerm> terms;
      for (const auto& m : vf.wheel_axial_ms) terms.push_back(WheelPassbyTerm{r.wheel.axial_area(), 0.0, m[b]});
      wa.p2[b] += wheel_passby_mean_square(out.sigma_wheel_axial[b], r.rho_c, terms,
                                           PassbyGeometry{dist(y, g.wheel_radius_m), V, T});
    }
    tot.p2[b] += rl.p2[b] + wa.p2[b];
  }
  rs.components.push_back(rl);
  rs.components.push_back(wa);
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
  rs.components = {rail, sl, wh};
  if (has_lateral(vf)) add_seed001_lateral(vf, g, r, out, rec, L, rs, tot);
  rs.components.push_back(tot);
  rs.LAeq_dB = a_weighted_level(tot.p2, vf.bands);
  rs.LAFmax_dB = std::numeric_limits<double>::quiet_NaN();
  return rs;
}

// The field's tables must agree with each other and with the histories (a field changed by a
// script, or taken from another run, must not index past them).
void check_consistent(const VibrationField& vf, const field::VelocityHistories* h) {
  const std::size_t nb = vf.bands.size();
  bool ok = vf.rail_x_m.size() == vf.rail_ms.size() && vf.rail_dx_m.size() == vf.rail_ms.size() &&
            vf.sleeper_x_m.size() == vf.sleeper_ms.size();
  ok = ok && (vf.rail_lateral_ms.empty() || vf.rail_lateral_ms.size() == vf.rail_ms.size()) &&
       (vf.wheel_axial_ms.empty() || vf.wheel_axial_ms.size() == vf.wheel_ms.size());
  for (const auto* table : {&vf.rail_ms, &vf.sleeper_ms, &vf.wheel_ms, &vf.rail_lateral_ms, &vf.wheel_axial_ms})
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
  const Radiators r = radiators(vf.bands, g, so, out, bem_progress);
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

}  // namespace railnoise::acoustics
