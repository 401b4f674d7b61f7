// SPDX-License-Identifier: GPL-3.0-or-later
// Frequency-domain rolling-noise interaction (docs/frequency.md §3-§5).
#include "railnoise/frequency/rolling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "railnoise/core/error.hpp"
#include "railnoise/frequency/checks.hpp"
#include "railnoise/frequency/decay.hpp"

namespace railnoise::frequency {
using detail::input_error;
using detail::require_positive;

namespace {
constexpr cplx kI{0.0, 1.0};
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool is_discrete(const RailModel& m) { return std::holds_alternative<DiscreteTrack>(m); }

const SupportProperties* sleeper_support(const RailModel& m) {
  if (const auto* c = std::get_if<ContinuousTrack>(&m)) return c->support.single_layer ? nullptr : &c->support;
  if (const auto* d = std::get_if<DiscreteTrack>(&m)) return d->support.single_layer ? nullptr : &d->support;
  if (const auto* d = std::get_if<SampledTrack>(&m)) return d->support.single_layer ? nullptr : &d->support;
  return nullptr;
}

const DiscreteTrack* discrete_slab_of(const RailModel& m) {
  const auto* d = std::get_if<DiscreteTrack>(&m);
  return d && d->slab ? d : nullptr;
}

WaveSum continuous_waves(const RailModel& m, double omega) {
  if (const auto* c = std::get_if<ContinuousTrack>(&m)) return continuous_track_waves(*c, omega);
  return slab_track_waves(std::get<SlabTrack>(m), omega);
}

void check_bands(const signal::BandSet& bands) {
  if (bands.size() == 0) input_error("frequency.bands", 0.0, "at least one frequency band is needed");
  for (const auto& b : bands.bands)
    if (!(b.lower > 0.0) || !(b.upper > b.lower))
      input_error("frequency.bands", b.centre, "band edges must satisfy 0 < f_1 < f_2");
}
}  // namespace

double band_sample_frequency(const signal::Band& band, int i, int points_per_band) {
  return band.lower + (i + 0.5) * (band.upper - band.lower) / points_per_band;
}

std::vector<double> interaction_sample_frequencies(const signal::BandSet& bands, int points_per_band) {
  std::vector<double> f;
  for (const auto& band : bands.bands)
    for (int i = 0; i < points_per_band; ++i) f.push_back(band_sample_frequency(band, i, points_per_band));
  return f;
}

ContactResponse contact_response(cplx aW, cplx aR, cplx aC, double omega) {
  detail::require_omega(omega);
  ContactResponse r{aW, aR, aC, 0.0, 0.0, 0.0};
  const cplx sum = aW + aR + aC;
  if (sum == cplx(0.0, 0.0) || !std::isfinite(std::abs(sum)))
    throw NumericalError("contact force is unbounded: alpha_W + alpha_R + alpha_C = 0 (add damping)");
  r.force_per_roughness = 1.0 / sum;
  r.wheel_velocity = kI * omega * aW * r.force_per_roughness;
  r.rail_velocity = kI * omega * aR * r.force_per_roughness;
  return r;
}

cplx rail_point_receptance(const RailModel& rail, double omega, double x_force_m) {
  if (const auto* d = std::get_if<DiscreteTrack>(&rail)) return discrete_point_receptance(*d, omega, x_force_m);
  if (const auto* t = std::get_if<SampledTrack>(&rail)) {
    for (std::size_t k = 0; k < t->load_x_m.size(); ++k)
      if (std::abs(t->load_x_m[k] - x_force_m) < 1e-9) return t->at(omega / (2 * std::numbers::pi)).contact[k][0][0];
    input_error("rail.load_position", x_force_m, fmt::format("the sampled rail ({}) has no receptance at this load position", t->name));
  }
  return continuous_waves(rail, omega).receptance(0.0);
}

namespace {

// What every band of interaction_spectra needs, fixed once per call.
struct InteractionSetup {
  const WheelModel& wheel;
  const RailModel& rail;
  cplx aC;                             // contact receptance
  bool discrete;                       // discrete-support rail
  std::vector<double> xg;              // EN 15461 grid: offsets from the accelerometer (m)
  std::vector<double> load_x;          // load positions averaged over (m)
  double x0;                           // accelerometer position (m)
  std::vector<double> x_resp;          // x0 + xg (m)
  const SupportProperties* sleeper;    // sleeper under the pad, if any
  const SlabTrack* slab;               // continuous slab track, if it is one
  const DiscreteTrack* discrete_slab;  // slab track with discrete fastenings, if it is one
  const LateralCoupling* lateral;      // lateral-torsional rail, if coupled
  const SampledTrack* sampled;         // receptances of another model (waveguide), if it is one
  int np;                              // points per band
  double inv_np, inv_nl;               // 1/np, 1/(number of load positions)
};

// Per-frequency results of one band.
struct BandSamples {
  std::vector<double> f, F2, W2, R2, bw, be, T2, bs;  // bs: slab field decay (slab track)
  std::vector<double> A2;  // band mean of w^2 |transfer receptance|^2 at each grid point
  std::vector<double> Y2, X2, bwy, bey;  // lateral: rail head, wheel axial, decays (wave, energy)
  std::vector<double> Yf, bfy;  // lateral, discrete: the forced field's amplitude^2 and decay (empty: none)
  std::vector<double> A2y;  // lateral EN 15461 transfer (lateral head force -> lateral head)
};

// A sampled rail must carry what the options ask for: the same EN 15461 grid, the lateral entries
// when the contact is coupled laterally, and sizes that match.
void check_sampled(const SampledTrack& t, const std::vector<double>& xg, bool lateral) {
  if (t.load_x_m.empty()) input_error("rail.load_positions", 0.0, fmt::format("the sampled rail ({}) has no load position", t.name));
  bool same = t.grid_m.size() == xg.size();
  for (std::size_t n = 0; same && n < xg.size(); ++n) same = std::abs(t.grid_m[n] - xg[n]) <= 1e-9 * (1 + std::abs(xg[n]));
  if (!same)
    input_error("frequency.en15461_grid", static_cast<double>(xg.size()),
                fmt::format("the sampled rail ({}) was computed on another EN 15461 grid ({} points)", t.name, t.grid_m.size()));
  if (lateral && !t.lateral)
    input_error("track.lateral", 1.0, fmt::format("the sampled rail ({}) has no lateral receptances", t.name));
  for (const RailSample& r : t.samples)
    if (r.contact.size() != t.load_x_m.size() || r.radiating.size() != t.load_x_m.size() ||
        r.transfer_vertical.size() != xg.size() || (t.lateral && r.transfer_lateral.size() != xg.size()))
      input_error("rail.samples", r.f_Hz, fmt::format("the sampled rail ({}): a sample of the wrong size", t.name));
}

InteractionSetup make_setup(const WheelModel& wheel, double kH, const RailModel& rail,
                            const InteractionOptions& opt) {
  const cplx aC = contact_receptance(kH);
  const bool discrete = is_discrete(rail);
  const auto* sampled = std::get_if<SampledTrack>(&rail);
  if ((discrete || sampled) && (opt.decay == DecaySource::propagating_wave || opt.decay == DecaySource::energy))
    input_error("frequency.decay", opt.decay == DecaySource::energy ? "energy" : "propagating_wave",
                discrete ? "the discrete-support rail has no single wave; use en15461 (or automatic)"
                         : "the sampled (waveguide) rail gives its field by EN 15461 on its transfer receptances; use "
                           "en15461 (or automatic)");

  const double L = bay_length_m(rail);
  require_positive("track.bay_length", L);
  std::vector<double> grid = opt.en15461_grid_bays.empty() ? en15461_standard_grid_bays() : opt.en15461_grid_bays;
  std::vector<double> xg(grid.size());
  for (std::size_t n = 0; n < grid.size(); ++n) xg[n] = grid[n] * L;
  en15461_delta_x(xg);  // validates the grid

  std::vector<double> load_x = {0.0};
  if (const auto* d = std::get_if<DiscreteTrack>(&rail)) load_x = discrete_load_positions(*d);
  // EN 15461: accelerometer at mid-bay x_0, hammer at x_0 + x_n (reciprocity: force at x_0).
  double x0 = discrete ? 0.5 * L : 0.0;
  if (sampled) {
    check_sampled(*sampled, xg, opt.lateral.has_value());
    load_x = sampled->load_x_m, x0 = sampled->grid_load_x_m;
  }
  std::vector<double> x_resp(xg.size());
  for (std::size_t n = 0; n < xg.size(); ++n) x_resp[n] = x0 + xg[n];

  const int np = opt.points_per_band;
  const double inv_np = 1.0 / np;
  const double inv_nl = 1.0 / static_cast<double>(load_x.size());
  return {wheel, rail, aC, discrete, std::move(xg), std::move(load_x), x0, std::move(x_resp),
          sleeper_support(rail), std::get_if<SlabTrack>(&rail), discrete_slab_of(rail),
          opt.lateral ? &*opt.lateral : nullptr, sampled,
          np, inv_np, inv_nl};
}

// Adds one coupled contact response (weight wt) to frequency i: the vertical rail velocity is the
// vertical bending's (what radiates as before), the lateral one the head's at the contact.
void add_coupled(const CoupledContactResponse& r, double wt, int i, BandSamples& b) {
  b.F2[i] += std::norm(r.force[0]) * wt;
  b.W2[i] += std::norm(r.wheel_vertical_velocity) * wt;
  b.R2[i] += std::norm(r.rail_vertical_beam_velocity) * wt;
  b.Y2[i] += std::norm(r.rail_velocity[1]) * wt;
  b.X2[i] += std::norm(r.wheel_axial_velocity) * wt;
}

// Continuous lateral rail at frequency i: the coupled response, and the decay of the head's
// lateral field, a wave sum sum_j ([1, h] A_j L^T F) e^{-i kappa_j |x|} (L^T F = (F_y, e F_z + h F_y)).
void sample_continuous_lateral(const InteractionSetup& c, int i, double w, cplx aW, cplx av, BandSamples& b) {
  const LateralCoupling& lat = *c.lateral;
  const auto waves = lateral_rail_waves(lat, w);
  const auto r = coupled_contact_response(aW, c.wheel.unsprung_mass_kg, av, waves.receptance(0.0), c.aC, lat, w);
  add_coupled(r, 1.0, i, b);
  const double h = lat.contact_height_m;
  const cplx Q = r.force[1], T = lat.contact_offset_m * r.force[0] + h * r.force[1];
  WaveSum ws;
  ws.wavenumbers = waves.wavenumbers;
  for (const auto& A : waves.amplitudes) ws.amplitudes.push_back(A.vv * Q + A.vp * T + h * (A.pv * Q + A.pp * T));
  b.bwy[i] = ws.propagating_decay_per_m();
  b.bey[i] = ws.energy_decay_per_m();
  for (std::size_t n = 0; n < c.xg.size(); ++n) {
    const auto g = waves.receptance(c.xg[n]);
    b.A2y[n] += w * w * std::norm(g.vv + h * (g.vp + g.pv) + h * h * g.pp) * c.inv_np;
  }
}

// The slab under discrete fastenings at frequency i (mean over the load positions): its velocity
// under the load relative to the rail's, T2 = |u_s(x_F)/u_r(x_F)|^2, and the energy-equivalent
// decay of the slab field from the fastenings, beta_s = |u_s(x_F)|^2 / (L sum_n |u_s(x_n)|^2)
// (an exponential field e^{-2 beta |x|} has the integral 1/beta).
// Returns the rail's point receptance at each load position (the same solve).
std::vector<cplx> sample_discrete_slab_field(const InteractionSetup& c, int i, double w, BandSamples& b) {
  const DiscreteTrack& d = *c.discrete_slab;
  double T2 = 0.0, under = 0.0, sum = 0.0;
  std::vector<cplx> point;
  for (const DiscreteSlabField& f : discrete_slab_fields(d, w, c.load_x)) {
    point.push_back(f.rail_under_load);
    T2 += std::norm(f.slab_under_load / f.rail_under_load) * c.inv_nl;
    under += std::norm(f.slab_under_load);
    for (const cplx& u : f.slab_at_fastenings) sum += std::norm(u) * d.sleeper_spacing_m;
  }
  b.T2[i] = T2;
  b.bs[i] = under / sum;
  return point;
}

// Sleepers of a discrete track at frequency i: sleeper n moves as T u_r(x_n) (T the pad-sleeper
// transmissibility, u_r the rail at the support from the discrete solve), not as the rail under the
// load: with stiff pads the rail above a sleeper moves far less than at mid-span. The field is an
// exponential A^2 e^{-2 beta_s |x - x_F|} with the sum and the first moment of |T u_r(x_n)|^2
// (sampled at spacing L: sum = A^2/(beta L), first moment = A^2/(2 beta^2 L)), relative to the
// rail's contact velocity: T2 = A^2/|u_r(x_F)|^2.
void sample_discrete_sleeper_field(const InteractionSetup& c, int i, double w, BandSamples& b) {
  const auto& d = std::get<DiscreteTrack>(c.rail);
  const double L = d.sleeper_spacing_m;
  const double T2 = std::norm(sleeper_transmissibility(*c.sleeper, w));
  std::vector<double> xs;
  for (int n = -d.supports_each_side; n <= d.supports_each_side; ++n) xs.push_back(n * L);
  double S0 = 0.0, S1 = 0.0, P = 0.0;
  for (double xF : c.load_x) {
    auto x = xs;
    x.push_back(xF);
    const std::vector<cplx> u = discrete_transfer_receptances(d, w, xF, x);
    for (std::size_t n = 0; n < xs.size(); ++n) {
      S0 += T2 * std::norm(u[n]);
      S1 += T2 * std::norm(u[n]) * std::abs(xs[n] - xF);
    }
    P += std::norm(u.back());
  }
  const double beta = S0 / (2.0 * S1);
  b.bs[i] = beta;
  b.T2[i] = S0 * beta * L / P;
}

// The lateral-torsional rail's receptances for every load position: at the load (point 0) and, on
// discrete supports, along the rail (x_F + k L/2, |k| <= 60) for its forced field.
struct LateralResponses {
  std::vector<std::vector<track::analytic::Mat2>> G;  // [load][point]
  std::vector<std::vector<double>> x;                  // [load][point]
};
LateralResponses lateral_responses(const InteractionSetup& c, double w) {
  LateralResponses out;
  if (!c.lateral->discrete) {
    for (const auto& g : lateral_rail_point_receptances(*c.lateral, w, c.load_x)) out.G.push_back({g});
    return out;
  }
  const double L = c.lateral->sleeper_spacing_m;
  for (double xF : c.load_x) {
    std::vector<double> x = {xF};
    for (int k = -60; k <= 60; ++k) x.push_back(xF + 0.5 * k * L);
    out.x.push_back(std::move(x));
  }
  LateralCoupling near = *c.lateral;
  near.supports_each_side = 20;  // beyond the +-30 bays of the field points
  out.G = lateral_rail_responses(near, w, c.load_x, out.x);
  return out;
}

// The rail head's lateral field of the coupled forces, not the contact velocity times a decay: the
// wheel holds the head nearly still at the contact while the waves of the torque e F_z travel on
// (the contact is near a node of the field). Sums of |v_y|^2 dx and |v_y|^2 |x - x_F| dx over the
// field points; the field is then A^2 e^{-2 beta |x|}, beta = S0/(2 S1), A^2 = S0 beta (as the
// sleepers'). v_y(x) = i w [1, h] G(x) (F_y, e F_z + h F_y)^T.
struct LateralFieldSums {
  double S0 = 0.0, S1 = 0.0;
};
void add_lateral_field_sums(const LateralCoupling& lat, const LateralResponses& resp, std::size_t l,
                            const CoupledContactResponse& r, double w, LateralFieldSums& sums) {
  if (resp.x.empty()) return;
  const double h = lat.contact_height_m, dx = 0.5 * lat.sleeper_spacing_m;
  const cplx Q = r.force[1], T = lat.contact_offset_m * r.force[0] + h * r.force[1];
  for (std::size_t p = 1; p < resp.x[l].size(); ++p) {
    const auto& g = resp.G[l][p];
    const double v2 = w * w * std::norm(g.vv * Q + g.vp * T + h * (g.pv * Q + g.pp * T)) * dx;
    sums.S0 += v2;
    sums.S1 += v2 * std::abs(resp.x[l][p] - resp.x[l][0]);
  }
}

// Frequency i of a discrete-support rail: contact response averaged over the load positions.
void sample_discrete(const InteractionSetup& c, int i, double w, cplx aW, BandSamples& b) {
  const auto& d = std::get<DiscreteTrack>(c.rail);
  const std::vector<cplx> slab_points =
      c.discrete_slab ? sample_discrete_slab_field(c, i, w, b) : std::vector<cplx>{};
  const LateralResponses lateral = c.lateral ? lateral_responses(c, w) : LateralResponses{};
  LateralFieldSums sums;
  for (std::size_t l = 0; l < c.load_x.size(); ++l) {
    const double xF = c.load_x[l];
    const cplx aR = c.discrete_slab ? slab_points[l] : discrete_point_receptance(d, w, xF);
    if (c.lateral) {
      const auto r = coupled_contact_response(aW, c.wheel.unsprung_mass_kg, aR, lateral.G[l][0], c.aC, *c.lateral, w);
      add_coupled(r, c.inv_nl, i, b);
      add_lateral_field_sums(*c.lateral, lateral, l, r, w, sums);
      continue;
    }
    const ContactResponse r = contact_response(aW, aR, c.aC, w);
    b.F2[i] += std::norm(r.force_per_roughness) * c.inv_nl;
    b.W2[i] += std::norm(r.wheel_velocity) * c.inv_nl;
    b.R2[i] += std::norm(r.rail_velocity) * c.inv_nl;
  }
  if (!b.Yf.empty() && sums.S1 > 0.0) {
    b.bfy[i] = sums.S0 / (2.0 * sums.S1);
    b.Yf[i] = sums.S0 * b.bfy[i] * c.inv_nl;
  }
  const std::vector<cplx> a = discrete_transfer_receptances(d, w, c.x0, c.x_resp);
  for (std::size_t n = 0; n < a.size(); ++n) b.A2[n] += w * w * std::norm(a[n]) * c.inv_np;
  if (c.lateral) {
    const std::vector<cplx> ay = lateral_head_transfer(*c.lateral, w, c.x0, c.x_resp);
    for (std::size_t n = 0; n < ay.size(); ++n) b.A2y[n] += w * w * std::norm(ay[n]) * c.inv_np;
  }
}

// Frequency i of a sampled rail (waveguide): contact response averaged over its load positions, the
// radiating vertical velocity (the section's mean) and the EN 15461 grid transfers.
void sample_sampled(const InteractionSetup& c, int i, double w, cplx aW, BandSamples& b) {
  const RailSample& s = c.sampled->at(b.f[i]);
  for (std::size_t k = 0; k < s.contact.size(); ++k) {
    if (c.lateral) {
      const auto r = coupled_contact_response(aW, c.wheel.unsprung_mass_kg, s.contact[k], s.radiating[k], c.aC,
                                              c.lateral->contact_stiffness_N_per_m, w);
      add_coupled(r, c.inv_nl, i, b);
      continue;
    }
    const ContactResponse r = contact_response(aW, s.contact[k][0][0], c.aC, w);
    b.F2[i] += std::norm(r.force_per_roughness) * c.inv_nl;
    b.W2[i] += std::norm(r.wheel_velocity) * c.inv_nl;
    b.R2[i] += std::norm(kI * w * s.radiating[k][0] * r.force_per_roughness) * c.inv_nl;
  }
  for (std::size_t n = 0; n < c.xg.size(); ++n) {
    b.A2[n] += w * w * std::norm(s.transfer_vertical[n]) * c.inv_np;
    if (c.lateral) b.A2y[n] += w * w * std::norm(s.transfer_lateral[n]) * c.inv_np;
  }
}

// Frequency i of a continuous (or slab) rail: contact response and the waves' decay rates.
void sample_continuous(const InteractionSetup& c, int i, double w, cplx aW, BandSamples& b) {
  const WaveSum ws = continuous_waves(c.rail, w);
  if (c.lateral) {
    sample_continuous_lateral(c, i, w, aW, ws.receptance(0.0), b);
  } else {
    const ContactResponse r = contact_response(aW, ws.receptance(0.0), c.aC, w);
    b.F2[i] = std::norm(r.force_per_roughness);
    b.W2[i] = std::norm(r.wheel_velocity);
    b.R2[i] = std::norm(r.rail_velocity);
  }
  b.bw[i] = ws.propagating_decay_per_m();
  b.be[i] = ws.energy_decay_per_m();
  for (std::size_t n = 0; n < c.xg.size(); ++n)
    b.A2[n] += w * w * std::norm(ws.receptance(c.xg[n])) * c.inv_np;
}

// The np frequencies of one band, at the centres of np equal parts of it.
BandSamples sample_band(const InteractionSetup& c, const signal::Band& band) {
  const int np = c.np;
  BandSamples b;
  b.f.resize(np);
  b.F2.assign(np, 0.0);
  b.W2.assign(np, 0.0);
  b.R2.assign(np, 0.0);
  b.bw.assign(np, kNaN);
  b.be.assign(np, kNaN);
  b.T2.assign(np, 0.0);
  b.bs.assign(np, kNaN);
  b.A2.assign(c.xg.size(), 0.0);
  b.Y2.assign(np, 0.0);
  if (c.lateral && c.lateral->discrete && c.discrete) b.Yf.assign(np, 0.0), b.bfy.assign(np, kNaN);
  b.X2.assign(np, 0.0);
  b.bwy.assign(np, kNaN);
  b.bey.assign(np, kNaN);
  b.A2y.assign(c.xg.size(), 0.0);
  for (int i = 0; i < np; ++i) {
    b.f[i] = band_sample_frequency(band, i, np);
    const double w = 2.0 * std::numbers::pi * b.f[i];
    const cplx aW = wheel_receptance(c.wheel, w);
    if (c.sampled) {
      sample_sampled(c, i, w, aW, b);
    } else if (c.discrete) {
      sample_discrete(c, i, w, aW, b);
    } else {
      sample_continuous(c, i, w, aW, b);
    }
    if (c.sleeper && c.discrete) sample_discrete_sleeper_field(c, i, w, b);
    else if (c.sleeper) b.T2[i] = std::norm(sleeper_transmissibility(*c.sleeper, w));
    if (c.slab) {
      const WaveSum slab = slab_track_slab_waves(*c.slab, w);
      b.T2[i] = std::norm(slab.receptance(0.0) / continuous_waves(c.rail, w).receptance(0.0));
      b.bs[i] = slab.energy_decay_per_m();
    }
  }
  return b;
}

// Band decay rate of the per-frequency betas, weighted as the field integral:
// DR_band = 8.686 sum |v0|^2 / sum (|v0|^2 / beta).
double band_decay_rate(const std::vector<double>& beta, const std::vector<double>& R2, bool discrete) {
  if (discrete) return kNaN;
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < beta.size(); ++i) {
    if (!(beta[i] > 0.0)) return 0.0;
    num += R2[i];
    den += R2[i] / beta[i];
  }
  return decay_rate_dB_per_m_from_beta(num / den);
}

// The lateral results of one band, with the lateral decay of the same source as the vertical one.
void append_lateral_band(InteractionSpectra& s, const signal::Band& band, const BandSamples& b,
                         const InteractionSetup& c) {
  double dr = 0.0;
  std::vector<double> beta(c.np);
  switch (s.decay_used) {
    case DecaySource::propagating_wave: beta = b.bwy; dr = band_decay_rate(b.bwy, b.Y2, false); break;
    case DecaySource::energy: beta = b.bey; dr = band_decay_rate(b.bey, b.Y2, false); break;
    default:
      dr = en15461_decay_rate_dB_per_m(b.A2y, c.xg);
      std::fill(beta.begin(), beta.end(), beta_from_decay_rate(dr));
      break;
  }
  for (double x : beta)
    if (!(x > 0.0))
      input_error("track.loss_factor", band.label,
                  "the lateral rail vibration does not decay in this band (a lossless track): give the "
                  "rail or the lateral pads a loss factor or damping");
  if (!b.Yf.empty()) {
    beta = b.bfy;  // the field of the coupled forces (discrete supports)
    s.rail_lateral_v2.push_back(b.Yf);
  } else {
    s.rail_lateral_v2.push_back(b.Y2);
  }
  s.rail_lateral_contact_v2.push_back(b.Y2);
  s.wheel_axial_v2.push_back(b.X2);
  s.beta_lateral_per_m.push_back(std::move(beta));
  s.decay_rate_lateral_dB_per_m.push_back(dr);
}

// Decay rates of one band, the beta of the chosen decay source, and the band's results into s.
void append_band(InteractionSpectra& s, const signal::Band& band, BandSamples b, const InteractionSetup& c) {
  const double dr_en = en15461_decay_rate_dB_per_m(b.A2, c.xg);
  const bool no_waves = c.discrete || c.sampled;
  const double dr_w = band_decay_rate(b.bw, b.R2, no_waves), dr_e = band_decay_rate(b.be, b.R2, no_waves);
  std::vector<double> beta(c.np);
  double dr_used = 0.0;
  switch (s.decay_used) {
    case DecaySource::propagating_wave: beta = b.bw; dr_used = dr_w; break;
    case DecaySource::energy: beta = b.be; dr_used = dr_e; break;
    default:
      std::fill(beta.begin(), beta.end(), beta_from_decay_rate(dr_en));
      dr_used = dr_en;
      break;
  }
  for (double x : beta)
    if (!(x > 0.0))
      input_error("track.loss_factor", band.label,
                  "the rail vibration does not decay in this band (a lossless track): give the "
                  "rail, pads or supports a loss factor or damping");
  s.frequency_Hz.push_back(std::move(b.f));
  s.force2.push_back(std::move(b.F2));
  s.wheel_v2.push_back(std::move(b.W2));
  s.rail_v2.push_back(std::move(b.R2));
  s.beta_per_m.push_back(std::move(beta));
  s.sleeper_T2.push_back(std::move(b.T2));
  if (c.slab || c.discrete_slab || (c.sleeper && c.discrete)) s.sleeper_beta_per_m.push_back(std::move(b.bs));
  s.decay_rate_dB_per_m.push_back(dr_used);
  s.decay_rate_wave_dB_per_m.push_back(dr_w);
  s.decay_rate_energy_dB_per_m.push_back(dr_e);
  s.decay_rate_en15461_dB_per_m.push_back(dr_en);
  if (c.lateral) append_lateral_band(s, band, b, c);
}
}  // namespace

InteractionSpectra interaction_spectra(const WheelModel& wheel, double kH, const RailModel& rail,
                                       const signal::BandSet& bands, const InteractionOptions& opt) {
  check_bands(bands);
  if (opt.points_per_band < 1)
    input_error("frequency.points_per_band", opt.points_per_band, "must be >= 1");
  const InteractionSetup c = make_setup(wheel, kH, rail, opt);

  InteractionSpectra s;
  s.bands = bands;
  s.rail_model = rail_model_name(rail);
  // Slab track: the "sleeper" field is the slab under the rail, through the slab/rail
  // displacement ratio at the load, decaying along the track like the rail.
  s.has_sleepers = c.sleeper != nullptr || c.slab != nullptr || c.discrete_slab != nullptr;
  s.en15461_floor_dB_per_m = en15461_floor_dB_per_m(c.xg);
  s.has_lateral = c.lateral != nullptr;
  s.decay_used = opt.decay == DecaySource::automatic
                     ? (c.discrete || c.sampled ? DecaySource::en15461 : DecaySource::energy)
                     : opt.decay;

  for (const signal::Band& band : bands.bands) append_band(s, band, sample_band(c, band), c);
  return s;
}

// --- Roughness ------------------------------------------------------------------------------------

std::vector<double> roughness_ms_from_wavelength_bands(const RoughnessSpectrum& r, double V,
                                                       const signal::BandSet& bands) {
  require_positive("speed", V);
  check_bands(bands);
  if (r.wavelength_m.size() != r.level_dB.size() || r.wavelength_m.empty())
    input_error("roughness", static_cast<double>(r.level_dB.size()),
                "give one level per wavelength band (and at least one band)");
  std::vector<std::pair<double, double>> pts;  // (lg lambda, level)
  for (std::size_t i = 0; i < r.wavelength_m.size(); ++i) {
    require_positive(fmt::format("roughness.wavelength[{}]", i), r.wavelength_m[i]);
    if (!std::isfinite(r.level_dB[i])) input_error(fmt::format("roughness.level[{}]", i), r.level_dB[i], "must be finite");
    pts.emplace_back(std::log10(r.wavelength_m[i]), r.level_dB[i]);
  }
  std::sort(pts.begin(), pts.end());
  for (std::size_t i = 1; i < pts.size(); ++i)
    if (pts[i].first == pts[i - 1].first)
      input_error("roughness.wavelength", std::pow(10.0, pts[i].first), "wavelengths must be distinct");
  const double tol = std::log10(1.02);
  std::vector<double> ms;
  for (const auto& b : bands.bands) {
    const double lg = std::log10(V / b.centre);
    if (lg < pts.front().first - tol || lg > pts.back().first + tol)
      input_error("roughness.wavelength", V / b.centre,
                  fmt::format("band {} Hz at {:.4g} m/s needs the roughness at this wavelength, outside the "
                              "spectrum's range [{:.4g}, {:.4g}] m",
                              b.label, V, std::pow(10.0, pts.front().first), std::pow(10.0, pts.back().first)));
    double level;
    if (lg <= pts.front().first) level = pts.front().second;
    else if (lg >= pts.back().first) level = pts.back().second;
    else {
      const auto hi = std::upper_bound(pts.begin(), pts.end(), std::make_pair(lg, -std::numeric_limits<double>::infinity()));
      const auto lo = hi - 1;
      const double t = (lg - lo->first) / (hi->first - lo->first);
      level = lo->second + t * (hi->second - lo->second);
    }
    ms.push_back(1e-12 * std::pow(10.0, level / 10.0));
  }
  return ms;
}

std::vector<double> roughness_ms_from_psd(const std::function<double(double)>& S, double V,
                                          const signal::BandSet& bands) {
  require_positive("speed", V);
  check_bands(bands);
  if (!S) input_error("roughness.psd", "", "a PSD function is needed");
  constexpr int N = 64;  // even: Simpson
  std::vector<double> ms;
  for (const auto& b : bands.bands) {
    const double u1 = std::log(2.0 * std::numbers::pi * b.lower / V);
    const double u2 = std::log(2.0 * std::numbers::pi * b.upper / V);
    const double h = (u2 - u1) / N;
    double sum = 0.0;
    for (int k = 0; k <= N; ++k) {
      const double Om = std::exp(u1 + k * h);
      const double v = S(Om);
      if (!(v >= 0.0) || !std::isfinite(v))
        input_error("roughness.psd", v, fmt::format("the PSD at {} rad/m must be finite and >= 0", Om));
      const double wk = (k == 0 || k == N) ? 1.0 : (k % 2 ? 4.0 : 2.0);
      sum += wk * v * Om;  // dOmega = Omega du
    }
    ms.push_back(sum * h / 3.0);
  }
  return ms;
}

// --- Output ---------------------------------------------------------------------------------------

namespace {
// The lateral head velocity along the rail (its own decay) and the wheels' axial velocity.
template <class Factor>
void add_lateral_field(const InteractionSpectra& s, std::span<const double> r2, const FieldLayout& layout,
                       const Factor& factor, FrequencyDomainVibration& out) {
  const std::size_t nb = s.bands.size();
  out.decay_rate_lateral_dB_per_m = s.decay_rate_lateral_dB_per_m;
  out.rail_lateral_contact_ms.assign(nb, 0.0);
  out.rail_lateral_ms.assign(layout.rail_x_m.size(), std::vector<double>(nb, 0.0));
  std::vector<double> axial(nb, 0.0);
  for (std::size_t b = 0; b < nb; ++b) {
    const std::size_t np = s.frequency_Hz[b].size();
    const double w = r2[b] / static_cast<double>(np);
    for (std::size_t i = 0; i < np; ++i) {
      const double v0 = w * s.rail_lateral_v2[b][i];
      out.rail_lateral_contact_ms[b] += w * s.rail_lateral_contact_v2[b][i];
      axial[b] += w * s.wheel_axial_v2[b][i];
      for (std::size_t j = 0; j < layout.rail_x_m.size(); ++j)
        out.rail_lateral_ms[j][b] += v0 * factor(s.beta_lateral_per_m[b][i], layout.rail_x_m[j]);
    }
  }
  out.wheel_axial_ms.assign(layout.wheel_x_m.size(), axial);
}
}  // namespace

FrequencyDomainVibration frequency_domain_vibration(const InteractionSpectra& s,
                                                    std::span<const double> r2,
                                                    const FieldLayout& layout) {
  const std::size_t nb = s.bands.size();
  if (r2.size() != nb)
    input_error("roughness", static_cast<double>(r2.size()),
                fmt::format("one band mean square per frequency band is needed ({})", nb));
  for (std::size_t b = 0; b < nb; ++b)
    if (!(r2[b] >= 0.0) || !std::isfinite(r2[b]))
      input_error(fmt::format("roughness[{}]", b), r2[b], "band mean squares must be finite and >= 0");
  if (layout.wheel_x_m.empty()) input_error("field.wheels", 0.0, "at least one wheel position is needed");
  if (!(layout.duration_s >= 0.0) || !std::isfinite(layout.duration_s))
    input_error("field.duration", layout.duration_s, "must be a finite value >= 0");
  if (layout.duration_s > 0.0) require_positive("field.speed", layout.speed_m_per_s);

  FrequencyDomainVibration out;
  out.bands = s.bands;
  out.speed_m_per_s = layout.speed_m_per_s;
  out.duration_s = layout.duration_s;
  out.rail_x_m = layout.rail_x_m;
  out.rail_dx_m = layout.rail_x_m.empty() ? std::vector<double>{} : tributary_lengths(layout.rail_x_m);
  out.sleeper_x_m = layout.sleeper_x_m;
  out.roughness_ms.assign(r2.begin(), r2.end());
  out.decay_rate_dB_per_m = s.decay_rate_dB_per_m;
  out.decay_rate_en15461_dB_per_m = s.decay_rate_en15461_dB_per_m;
  out.contact_force_ms.assign(nb, 0.0);
  out.rail_contact_ms.assign(nb, 0.0);
  out.rail_line_integral.assign(nb, 0.0);
  std::vector<double> wheel(nb, 0.0);
  out.rail_ms.assign(layout.rail_x_m.size(), std::vector<double>(nb, 0.0));
  out.sleeper_ms.assign(layout.sleeper_x_m.size(), std::vector<double>(nb, 0.0));

  auto factor = [&](double beta, double x) {
    double sum = 0.0;
    for (double xw : layout.wheel_x_m)
      sum += passby_field_factor(beta, x, xw, layout.speed_m_per_s, layout.duration_s);
    return sum;
  };
  for (std::size_t b = 0; b < nb; ++b) {
    const std::size_t np = s.frequency_Hz[b].size();
    const double w = r2[b] / static_cast<double>(np);  // flat roughness PSD over the band
    for (std::size_t i = 0; i < np; ++i) {
      const double beta = s.beta_per_m[b][i];
      const double v0 = w * s.rail_v2[b][i];
      out.contact_force_ms[b] += w * s.force2[b][i];
      wheel[b] += w * s.wheel_v2[b][i];
      out.rail_contact_ms[b] += v0;
      out.rail_line_integral[b] += v0 / beta;
      for (std::size_t j = 0; j < layout.rail_x_m.size(); ++j)
        out.rail_ms[j][b] += v0 * factor(beta, layout.rail_x_m[j]);
      if (s.has_sleepers)
        for (std::size_t k = 0; k < layout.sleeper_x_m.size(); ++k)
          out.sleeper_ms[k][b] +=
              v0 * s.sleeper_T2[b][i] *
              factor(s.sleeper_beta_per_m.empty() ? beta : s.sleeper_beta_per_m[b][i], layout.sleeper_x_m[k]);
    }
  }
  out.wheel_ms.assign(layout.wheel_x_m.size(), wheel);
  if (s.has_lateral) add_lateral_field(s, r2, layout, factor, out);
  for (std::size_t j = 0; j < out.rail_ms.size(); ++j)
    for (double v : out.rail_ms[j]) out.rail_mean_square_in_bands += out.rail_dx_m[j] * v;
  return out;
}

field::VibrationField vibration_field(const FrequencyDomainVibration& f) {
  field::VibrationField v;
  v.bands = f.bands;
  v.duration_s = f.duration_s;
  v.rail_x_m = f.rail_x_m;
  v.rail_dx_m = f.rail_dx_m;
  v.rail_ms = f.rail_ms;
  v.sleeper_x_m = f.sleeper_x_m;
  v.sleeper_ms = f.sleeper_ms;
  v.wheel_ms = f.wheel_ms;
  v.rail_lateral_ms = f.rail_lateral_ms;
  v.wheel_axial_ms = f.wheel_axial_ms;
  v.rail_mean_square_in_bands = f.rail_mean_square_in_bands;
  v.rail_mean_square_total = f.rail_mean_square_in_bands;
  return v;
}

}  // namespace railnoise::frequency
