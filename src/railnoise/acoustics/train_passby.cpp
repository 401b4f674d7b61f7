// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/acoustics/train_passby.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "railnoise/acoustics/radiators.hpp"
#include "railnoise/core/error.hpp"
#include "railnoise/signal/levels.hpp"
#include "railnoise/signal/weighting.hpp"

namespace railnoise::acoustics {

TrainLayout train_layout(const TrainOptions& o, bool flats) {
  TrainLayout t;
  t.length_m = o.cars * o.car_length_m;
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);  // 0.618...: phases that never repeat
  int index = 0;
  for (int car = 0; car < o.cars; ++car) {
    const double centre = (car + 0.5) * o.car_length_m;
    for (int bogie = 0; bogie < 2; ++bogie) {
      const double bogie_centre = centre + (bogie - 0.5) * o.bogie_spacing_m;  // bogie 0 is the leading one
      for (int k = 0; k < o.axles_per_bogie; ++k) {
        TrainAxle a;
        a.offset_m = bogie_centre + (k - 0.5 * (o.axles_per_bogie - 1)) * o.axle_spacing_m;
        ++index;
        const bool flat = std::find(o.flat_axles.begin(), o.flat_axles.end(), index) != o.flat_axles.end();
        a.state = flats && !flat ? 1 : 0;
        a.phase = o.flat_phases == "aligned" ? 0.0 : std::fmod((index - 1) * golden, 1.0);
        t.axles.push_back(a);
      }
    }
  }
  return t;
}

namespace {

constexpr double kFastTimeConstant_s = 0.125;  // IEC 61672-1 time weighting F

// Frames of a revolution: about 5 ms each (well below the Fast time constant), at least 4, and
// at least 16 samples each.
std::size_t frame_count(std::size_t samples, double revolution_s) {
  const auto wanted = std::max<std::size_t>(4, static_cast<std::size_t>(std::ceil(revolution_s / 0.005)));
  return std::max<std::size_t>(1, std::min(wanted, samples / 16));
}

// Band mean squares of one signal in each of K frames, each band scaled so that the frames' mean
// is the whole revolution's (a short frame resolves the low bands poorly; the energy per band is
// that of the revolution).
std::vector<std::vector<double>> frame_mean_squares(const std::vector<double>& v, std::size_t frames,
                                                    std::size_t frame_n, double fs, const signal::BandSet& bands) {
  const std::size_t nb = bands.size();
  const auto whole = field::band_mean_squares(v, 0, v.size(), fs, bands);
  std::vector<std::vector<double>> out;
  std::vector<double> mean(nb, 0.0);
  for (std::size_t k = 0; k < frames; ++k) {
    out.push_back(field::band_mean_squares(v, k * frame_n, frame_n, fs, bands));
    for (std::size_t b = 0; b < nb; ++b) mean[b] += out.back()[b] / static_cast<double>(frames);
  }
  for (auto& f : out)
    for (std::size_t b = 0; b < nb; ++b) f[b] = mean[b] > 0 ? f[b] * whole[b] / mean[b] : whole[b];
  return out;
}

// Sources of one family at fixed points (rail points, sleepers) in the frame moving with the
// contact: offset bins of width `spacing`, [bin][frame][band] powers.
using Bins = std::map<long, std::vector<std::vector<double>>>;

struct FamilyInput {
  const std::vector<std::vector<double>>* signals;
  const std::vector<double>* x_m;
  std::vector<double> power_per_ms;  // [source * nb + band]: W per (m/s)^2
};

void add_family(const FamilyInput& in, const WheelRevolution& rev, const SourceGroup& grp, double speed,
                double spacing, const signal::BandSet& bands, Bins& bins) {
  const auto& h = rev.histories;
  const std::size_t nb = bands.size(), frame_n = h.samples() / grp.frames;
  const double frame_s = grp.revolution_s / static_cast<double>(grp.frames);
  for (std::size_t j = 0; j < in.signals->size(); ++j) {
    auto ms = frame_mean_squares((*in.signals)[j], grp.frames, frame_n, h.sampling_rate_Hz, bands);
    for (std::size_t k = 0; k < grp.frames; ++k) {
      const double contact = rev.contact_x0_m + speed * (static_cast<double>(k) + 0.5) * frame_s;
      auto& bin = bins[std::lround(((*in.x_m)[j] - contact) / spacing)];
      if (bin.empty()) bin.assign(grp.frames, std::vector<double>(nb, 0.0));
      for (std::size_t b = 0; b < nb; ++b) bin[k][b] += ms[k][b] * in.power_per_ms[j * nb + b];
    }
  }
}

// The bins as sources; bins holding less than 1e-9 of the family's power are left out.
void bins_to_sources(const Bins& bins, double spacing, std::size_t family, SourceGroup& grp) {
  auto total_of = [](const std::vector<std::vector<double>>& p) {
    double s = 0;
    for (const auto& f : p)
      for (double w : f) s += w;
    return s;
  };
  double total = 0;
  for (const auto& [bin, p] : bins) total += total_of(p);
  for (const auto& [bin, p] : bins) {
    if (total_of(p) <= 1e-9 * total) continue;
    grp.xi_m[family].push_back(static_cast<double>(bin) * spacing);
    grp.power_W[family].push_back(p);
  }
}

SourceGroup group_of(const WheelRevolution& rev, double speed, double spacing, const Radiators& r,
                     const SoundResult& sig, const signal::BandSet& bands) {
  const auto& h = rev.histories;
  const std::size_t nb = bands.size();
  SourceGroup grp;
  grp.state = rev.state;
  grp.start_x_m = rev.contact_x0_m;
  grp.revolution_s = static_cast<double>(h.samples()) / h.sampling_rate_Hz;
  grp.frames = frame_count(h.samples(), grp.revolution_s);
  // W = rho c sigma S <v^2> per source (sound_model.cpp's powers, one rail).
  const auto dx = field::tributary_lengths(h.rail_x_m);
  FamilyInput rail{&h.rail_v, &h.rail_x_m, {}}, sleepers{&h.sleeper_v, &h.sleeper_x_m, {}};
  for (std::size_t j = 0; j < h.rail_v.size(); ++j)
    for (std::size_t b = 0; b < nb; ++b) rail.power_per_ms.push_back(r.rho_c * sig.sigma_rail[b] * r.perimeter * dx[j]);
  for (std::size_t k = 0; k < h.sleeper_v.size(); ++k)
    for (std::size_t b = 0; b < nb; ++b) sleepers.power_per_ms.push_back(r.rho_c * sig.sigma_sleeper[b] * r.piston.area());
  Bins rail_bins, sleeper_bins;
  add_family(rail, rev, grp, speed, spacing, bands, rail_bins);
  add_family(sleepers, rev, grp, speed, spacing, bands, sleeper_bins);
  bins_to_sources(rail_bins, spacing, kRailFamily, grp);
  bins_to_sources(sleeper_bins, spacing, kSleeperFamily, grp);
  auto wheel = frame_mean_squares(h.wheel_v.at(0), grp.frames, h.samples() / grp.frames, h.sampling_rate_Hz, bands);
  for (auto& f : wheel)
    for (std::size_t b = 0; b < nb; ++b) f[b] *= r.rho_c * sig.sigma_wheel[b] * r.wheel.radial_area();
  grp.xi_m[kWheelFamily] = {0.0};
  grp.power_W[kWheelFamily] = {wheel};
  return grp;
}

// Band transfers G_b(dx) (Pa^2 per W) of one family to one receiver, tabulated at
// dx = sinh(s) metres, s uniform in steps of 0.01 (1 cm near the receiver, 1 % of the distance
// far from it), linear in s in between.
class TransferTable {
 public:
  TransferTable(const std::vector<FamilyPath>& paths, const Point3& rec, const signal::BandSet& bands, double x_max)
      : nb_(bands.size()), s_max_(std::asinh(x_max)) {
    const auto nodes = static_cast<std::size_t>(std::ceil(2 * s_max_ / kStep)) + 1;
    g_.assign(nodes * nb_, 0.0);
    for (std::size_t i = 0; i < nodes; ++i) {
      const double dx = std::sinh(-s_max_ + kStep * static_cast<double>(i));
      for (const auto& p : paths)
        for (std::size_t b = 0; b < nb_; ++b)
          g_[i * nb_ + b] += p.factor * band_transfer(PointSource{Point3{rec.x + dx, p.y_m, p.z_m}}, rec,
                                                      bands.bands[b], p.settings);
    }
  }
  // p2[b] += power[b] G_b(dx)
  void add(double dx, const double* power, double* p2) const {
    const double u = std::clamp((std::asinh(dx) + s_max_) / kStep, 0.0, static_cast<double>(g_.size() / nb_ - 1));
    const auto i = std::min(static_cast<std::size_t>(u), g_.size() / nb_ - 2);
    const double w = u - static_cast<double>(i);
    const double* g0 = &g_[i * nb_];
    const double* g1 = g0 + nb_;
    for (std::size_t b = 0; b < nb_; ++b) p2[b] += power[b] * ((1 - w) * g0[b] + w * g1[b]);
  }

 private:
  static constexpr double kStep = 0.01;
  std::size_t nb_;
  double s_max_;
  std::vector<double> g_;  // [node][band]
};

using Tables = std::vector<TransferTable>;  // one per family

// Band powers of every source of a group averaged over the revolution: [family][source][band].
using MeanPowers = std::array<std::vector<std::vector<double>>, 3>;
MeanPowers mean_powers(const SourceGroup& g) {
  MeanPowers m;
  for (std::size_t f = 0; f < 3; ++f)
    for (const auto& src : g.power_W[f]) {
      std::vector<double> mean(src.front().size(), 0.0);
      for (const auto& frame : src)
        for (std::size_t b = 0; b < mean.size(); ++b) mean[b] += frame[b] / static_cast<double>(src.size());
      m[f].push_back(std::move(mean));
    }
  return m;
}

// What the history loop needs: the groups, the axles, the tables and the times.
struct PassbyGrid {
  const std::vector<SourceGroup>& groups;
  const TrainLayout& train;
  const Tables& tables;
  double speed = 0, receiver_x = 0, step_s = 0, t0_s = 0;
  std::size_t steps = 0;
};

// Band p^2 at the receiver from all axles at time t (frame powers by each axle's phase).
void p2_at(const PassbyGrid& g, double t, std::vector<double>& p2) {
  std::fill(p2.begin(), p2.end(), 0.0);
  for (const auto& axle : g.train.axles) {
    const SourceGroup& grp = g.groups[axle.state];
    const double x_rel = g.speed * t - axle.offset_m;  // axle x minus the receiver's
    const double turns = (g.receiver_x + x_rel - grp.start_x_m) / (g.speed * grp.revolution_s) + axle.phase;
    const double u = turns - std::floor(turns);
    const auto k = std::min(grp.frames - 1, static_cast<std::size_t>(u * static_cast<double>(grp.frames)));
    for (std::size_t f = 0; f < 3; ++f)
      for (std::size_t i = 0; i < grp.xi_m[f].size(); ++i)
        g.tables[f].add(x_rel + grp.xi_m[f][i], grp.power_W[f][i][k].data(), p2.data());
  }
}

// Exposure beyond the history's ends: each axle's p_b^2 at the edge (revolution-mean powers)
// times |x_a| / V, the integral of its 1/x^2 tail.
std::vector<double> tail_exposure(const PassbyGrid& g, std::size_t nb) {
  std::vector<MeanPowers> means;
  for (const auto& grp : g.groups) means.push_back(mean_powers(grp));
  std::vector<double> tail(nb, 0.0), p2(nb);
  for (double t : {g.t0_s, g.t0_s + g.step_s * static_cast<double>(g.steps)})
    for (const auto& axle : g.train.axles) {
      const double x_rel = g.speed * t - axle.offset_m;
      std::fill(p2.begin(), p2.end(), 0.0);
      for (std::size_t f = 0; f < 3; ++f)
        for (std::size_t i = 0; i < g.groups[axle.state].xi_m[f].size(); ++i)
          g.tables[f].add(x_rel + g.groups[axle.state].xi_m[f][i], means[axle.state][f][i].data(), p2.data());
      for (std::size_t b = 0; b < nb; ++b) tail[b] += p2[b] * std::abs(x_rel) / g.speed;
    }
  return tail;
}

std::vector<double> a_weights(const signal::BandSet& bands) {
  std::vector<double> w;
  for (const auto& b : bands.bands) w.push_back(std::pow(10.0, signal::weighting_db(signal::Weighting::A, b.centre) / 10.0));
  return w;
}

double weighted_sum(const std::vector<double>& p2, const std::vector<double>& w) {
  double s = 0;
  for (std::size_t b = 0; b < p2.size(); ++b) s += p2[b] * w[b];
  return s;
}

double db(double p2) { return signal::level_db(p2, signal::reference::pressure); }

// The history loop: band exposure, the T_p average, the Fast-weighted maximum and the history.
void integrate_history(const PassbyGrid& g, double Tp, const std::vector<double>& wA, PassbyAtReceiver& out) {
  const std::size_t nb = wA.size();
  const double dt = g.step_s, decay = std::exp(-dt / kFastTimeConstant_s);
  out.exposure_Pa2s.assign(nb, 0.0);
  out.Leq_Tp_p2.assign(nb, 0.0);
  std::vector<double> p2(nb), fast(nb, 0.0);
  double fast_max = -1;
  for (std::size_t n = 0; n < g.steps; ++n) {
    const double t_lo = g.t0_s + dt * static_cast<double>(n), t_hi = t_lo + dt;
    p2_at(g, t_lo + 0.5 * dt, p2);
    const double in_Tp = std::max(0.0, std::min(t_hi, Tp) - std::max(t_lo, 0.0));
    for (std::size_t b = 0; b < nb; ++b) {
      out.exposure_Pa2s[b] += p2[b] * dt;
      out.Leq_Tp_p2[b] += p2[b] * in_Tp / Tp;
      // Exponential averaging, exact for a power constant over the frame; starts settled.
      fast[b] = n == 0 ? p2[b] : decay * fast[b] + (1 - decay) * p2[b];
    }
    const double fast_A = weighted_sum(fast, wA);
    if (fast_A > fast_max) {
      fast_max = fast_A;
      out.Fmax_p2 = fast;
      out.t_at_LpAFmax_s = t_hi;
    }
    out.history_t_s.push_back(t_lo + 0.5 * dt);
    out.history_LpA_dB.push_back(db(weighted_sum(p2, wA)));
    out.history_LpAF_dB.push_back(db(fast_A));
  }
  out.LpAFmax_dB = db(fast_max);
}

// Largest distance from the receiver to a source line (the y-z distance of a path).
double largest_source_distance(const PassbyPaths& paths, const Point3& rec) {
  double d = 0;
  for (const auto& family : paths)
    for (const auto& p : family) d = std::max(d, std::hypot(rec.y - p.y_m, rec.z - p.z_m));
  return d;
}

void require_valid(const std::vector<SourceGroup>& groups, const TrainLayout& train, double speed,
                   const signal::BandSet& bands) {
  if (!(speed > 0)) throw_input_error("speed", fmt::format("{} m/s", speed), "the train pass-by needs a speed > 0");
  if (!(train.length_m > 0) || train.axles.empty())
    throw_input_error("train", fmt::format("{} m, {} axles", train.length_m, train.axles.size()),
                      "the train needs a length > 0 and at least one axle");
  for (const auto& a : train.axles)
    if (a.state >= groups.size())
      throw_input_error("train", fmt::format("axle state {}", a.state),
                        fmt::format("there are {} wheel states", groups.size()));
  for (const auto& g : groups) {
    if (!(g.revolution_s > 0) || g.frames == 0)
      throw_input_error("train", g.state, "a wheel state needs a revolution of positive duration and frames");
    for (const auto& family : g.power_W)
      for (const auto& src : family)
        if (src.size() != g.frames || (!src.empty() && src.front().size() != bands.size()))
          throw_input_error("train", g.state, "the source powers do not match the frames and bands");
  }
}

}  // namespace

PassbyAtReceiver passby_at_receiver(const std::vector<SourceGroup>& groups, const TrainLayout& train, double speed,
                                    const PassbyPaths& paths, const Receiver& receiver,
                                    const signal::BandSet& bands) {
  require_valid(groups, train, speed, bands);
  const double D = std::max(20.0 * largest_source_distance(paths, receiver.position), 50.0);
  const double step = groups.front().revolution_s / static_cast<double>(groups.front().frames);
  double xi_max = 0;
  for (const auto& g : groups)
    for (const auto& family : g.xi_m)
      for (double xi : family) xi_max = std::max(xi_max, std::abs(xi));
  Tables tables;
  for (const auto& family : paths)
    tables.emplace_back(family, receiver.position, bands, D + train.length_m + xi_max + speed * step + 1.0);
  const auto pre = static_cast<std::size_t>(std::ceil(D / (speed * step)));
  const auto post = static_cast<std::size_t>(std::ceil((train.length_m + D) / (speed * step)));
  const PassbyGrid grid{groups, train, tables, speed, receiver.position.x, step, -step * static_cast<double>(pre),
                        pre + post};
  PassbyAtReceiver out;
  out.receiver = receiver;
  const double Tp = train.length_m / speed;
  const auto wA = a_weights(bands);
  integrate_history(grid, Tp, wA, out);
  const auto tail = tail_exposure(grid, bands.size());
  const double inside = weighted_sum(out.exposure_Pa2s, wA);
  for (std::size_t b = 0; b < bands.size(); ++b) out.exposure_Pa2s[b] += tail[b];
  const double exposure_A = weighted_sum(out.exposure_Pa2s, wA);
  out.tail_fraction = exposure_A > 0 ? 1.0 - inside / exposure_A : 0.0;
  out.LpAeq_Tp_dB = db(weighted_sum(out.Leq_Tp_p2, wA));
  out.TEL_dB = db(exposure_A / Tp);
  out.LAE_dB = db(exposure_A / 1.0);
  return out;
}

namespace {

// Both rails (as the efficiency model): rail and wheel with the ground image, the baffled
// sleepers into the half space above the ground (factor 2, no image).
PassbyPaths passby_paths(const Radiators& r, const SourceGeometry& g) {
  PassbyPaths paths;
  for (double y : r.rails_y) {
    paths[kRailFamily].push_back(FamilyPath{y, rail_source_position(0, y).z, 1.0, r.settings});
    paths[kSleeperFamily].push_back(FamilyPath{y, sleeper_source_position(0, y).z, 2.0, r.free_settings});
    paths[kWheelFamily].push_back(FamilyPath{y, wheel_source_position(0, g.wheel_radius_m, y).z, 1.0, r.settings});
  }
  return paths;
}

std::vector<double> group_power(const SourceGroup& grp, std::size_t nb, std::size_t rails) {
  std::vector<double> w(nb, 0.0);
  for (const auto& family : mean_powers(grp))
    for (const auto& src : family)
      for (std::size_t b = 0; b < nb; ++b) w[b] += static_cast<double>(rails) * src[b];
  return w;
}

std::vector<std::string> passby_notes(const TrainPassby& p, std::size_t frames) {
  return {
      "each axle is a moving source group: its wheel (point source at the axle, both rails) and the rail and "
      "sleeper vibration it excites, which travels with the contact at the offsets from the contact found in the "
      "simulated revolution",
      fmt::format("one simulated wheel revolution ({:.4f} s) per wheel state ({}); its band powers repeat every "
                  "revolution, in {} frames of {:.2f} ms (each band's frame powers scaled to the revolution's mean)",
                  p.revolution_s, fmt::join(p.states, ", "), frames, 1e3 * p.frame_s),
      "axles, sources and rails add incoherently (energy sum); the axles do not interact through the rail",
      "an impact of every revolution strikes where it struck in the simulation relative to the sleepers; the "
      "impact response is assumed to die out before the next impact (the revolution's ends lie midway between "
      "impacts)",
      "the other rail, its sleeper ends and wheel vibrate like the modelled one (sound.both_rails)",
      "T_p = train length / speed (front to rear passing the receiver, ISO 3095); TEL: the whole passage's "
      "A-weighted exposure over T_p (ISO 3095:2005); L_AE: the same over 1 s; L_pAFmax: Fast, tau = 0.125 s; "
      "the Fmax spectrum: the Fast-weighted band levels at the instant of L_pAFmax",
      "the history spans the front at D = max(20 d, 50 m) before to the rear at D after the receiver; the energy "
      "outside it is each axle's 1/x^2 tail (tail_fraction in the outputs)"};
}

}  // namespace

TrainPassby compute_train_passby(const std::vector<WheelRevolution>& revolutions, const TrainLayout& train,
                                 const SourceGeometry& g, const SoundOptions& so,
                                 const std::vector<Receiver>& receivers, const signal::BandSet& bands,
                                 const TrainLayout* baseline, const std::string& baseline_model) {
  if (revolutions.empty() || bands.size() == 0)
    throw_input_error("train", fmt::format("{} revolutions, {} bands", revolutions.size(), bands.size()),
                      "the train pass-by needs a simulated wheel revolution and at least one band");
  TrainPassby out;
  out.bands = bands;
  SoundResult radiation;
  const Radiators r = radiators(bands, g, so, radiation, {});
  out.warnings = radiation.warnings;
  const double spacing = so.field_spacing_m.value_or(0.5 * g.support_spacing_m);
  std::vector<SourceGroup> groups;
  for (const auto& rev : revolutions) {
    groups.push_back(group_of(rev, g.speed_m_per_s, spacing, r, radiation, bands));
    out.states.push_back(rev.state);
    out.state_power_W.push_back(group_power(groups.back(), bands.size(), r.rails_y.size()));
  }
  out.speed_m_per_s = g.speed_m_per_s;
  out.train_length_m = train.length_m;
  out.Tp_s = train.length_m / g.speed_m_per_s;
  out.revolution_s = groups.front().revolution_s;
  out.frame_s = out.revolution_s / static_cast<double>(groups.front().frames);
  out.axles = train.axles;
  const PassbyPaths paths = passby_paths(r, g);
  for (const auto& rec : receivers) {
    out.receivers.push_back(passby_at_receiver(groups, train, g.speed_m_per_s, paths, rec, bands));
    if (!baseline) continue;
    out.receivers.push_back(passby_at_receiver(groups, *baseline, g.speed_m_per_s, paths, rec, bands));
    out.receivers.back().model = baseline_model;
  }
  out.notes = passby_notes(out, groups.front().frames);
  return out;
}

}  // namespace railnoise::acoustics
