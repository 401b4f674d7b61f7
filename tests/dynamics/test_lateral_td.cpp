// SPDX-License-Identifier: GPL-3.0-or-later
// The FE lateral-torsional rail of the time domain (track/fe_lateral.hpp, issue 10) against
// independent references: the analytic lateral-torsional rail on discrete supports (Heckl's
// Green's-function model of track/analytic_lateral, hysteretic E(1 + i eta), G(1 + i eta)) for
// its receptances, the closed-form wave solution on the smeared foundation for its decay rate, and
// its own harmonic solve for the time integration of an impulse.
#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "railnoise/dynamics/frf.hpp"
#include "railnoise/dynamics/lateral_step.hpp"
#include "railnoise/frequency/decay.hpp"
#include "railnoise/config/case_io.hpp"
#include "railnoise/output/spectra.hpp"
#include "railnoise/pipeline/model.hpp"
#include "railnoise/pipeline/pipeline.hpp"
#include "railnoise/dynamics/newmark.hpp"
#include "railnoise/dynamics/viscoelastic.hpp"
#include "railnoise/signal/fft.hpp"
#include "railnoise/track/analytic_lateral.hpp"
#include "railnoise/track/fe_lateral.hpp"
#include "railnoise/track/material_damping.hpp"

using namespace railnoise;
using namespace railnoise::dynamics;
namespace an = railnoise::track::analytic;

namespace {

constexpr double kPi = std::numbers::pi;

// 60E1 lateral section (analytic_lateral.hpp defaults) and the default lateral support of a case.
an::LateralSupportProperties default_support() {
  an::LateralSupportProperties s;
  s.lateral_pad_stiffness_N_per_m = 50e6;
  s.lateral_pad_damping_N_s_per_m = 1730;
  s.rotational_pad_stiffness_N_m_per_rad = 1.3e9 * 0.15 * 0.15 / 12;
  s.rotational_pad_damping_N_m_s_per_rad = 45e3 * 0.15 * 0.15 / 12;
  s.sleeper_mass_kg = 150;
  s.ballast_stiffness_N_per_m = 45e6;
  s.ballast_damping_N_s_per_m = 32e3;
  return s;
}

struct Tracks {
  track::TrackLayout vertical;
  std::vector<double> xs;
};

// N supports at spacing s, the rail ending half a bay beyond the outer ones.
Tracks vertical_layout(int N, double s, double h) {
  Tracks t;
  t.vertical.rail = track::RailSection{};
  t.vertical.rail.area_m2 = 7.670e-3;
  t.vertical.rail.second_moment_m4 = 3.038e-5;
  t.vertical.max_element_length_m = h;
  t.vertical.rail_pieces = {{-0.5 * N * s, 0.5 * N * s}};
  for (int k = 0; k < N; ++k) {
    t.xs.push_back(-0.5 * N * s + (k + 0.5) * s);
    t.vertical.supports.push_back(track::Support{k, t.xs.back(), 1.3e9, 45e3, 150, 45e6, 32e3});
  }
  return t;
}

track::LateralLayout lateral_layout(const an::LateralBeamProperties& b, const an::LateralSupportProperties& s,
                                    double eta, bool lumped = false) {
  track::LateralLayout L;
  L.rail = track::lateral_rail_properties(b);
  L.support = track::lateral_support_spec(s);
  if (eta > 0) L.rail_damping = track::fit_constant_loss_factor(eta, 20.0, 10000.0);
  L.lumped_mass = lumped;
  return L;
}

double median(std::vector<double> e) {
  std::nth_element(e.begin(), e.begin() + e.size() / 2, e.end());
  return e[e.size() / 2];
}

}  // namespace

// Issue 10's check: the damped FE lateral-torsional rail on 100 discrete supports against the
// analytic one on the same supports, v and phi point receptances above a sleeper and at mid-span,
// median |H| error within 2 % over 50 Hz - 5 kHz.
TEST(LateralTimeDomain, FeLateralTrackMatchesTheAnalyticDiscreteRail) {
  const double s = 0.6, eta = 0.02;
  const int N = 100;
  const Tracks t = vertical_layout(N, s, s / 24);
  const track::FeTrack V(t.vertical);
  an::LateralBeamProperties b;
  b.loss_factor = eta;
  const an::LateralSupportProperties sp = default_support();
  const track::FeLateralTrack T(V, lateral_layout(b, sp, eta));
  const double x_sl = t.xs[N / 2], x_mid = x_sl + 0.5 * s;
  std::vector<double> f;
  for (double fr = 50; fr <= 5000; fr *= 1.03) f.push_back(fr);
  for (int point = 0; point < 2; ++point) {
    const double x = point == 0 ? x_sl : x_mid;
    std::vector<double> ev, ep, ec;
    for (double fr : f) {
      const double w = 2 * kPi * fr;
      const auto fe = lateral_receptances(T, x, {x}, w)[0];
      const auto ref = an::lateral_torsional_discrete_receptance(b, t.xs, {sp}, w, x, {x})[0];
      ev.push_back(std::abs(std::abs(fe.vv) / std::abs(ref.vv) - 1.0));
      ep.push_back(std::abs(std::abs(fe.pp) / std::abs(ref.pp) - 1.0));
      ec.push_back(std::abs(std::abs(fe.vp) / std::abs(ref.vp) - 1.0));
    }
    const char* where = point == 0 ? "above a sleeper" : "mid-span";
    EXPECT_LT(median(ev), 0.02) << where << " (v)";
    EXPECT_LT(median(ep), 0.02) << where << " (phi)";
    EXPECT_LT(median(ec), 0.02) << where << " (v-phi)";
    RecordProperty(point == 0 ? "median_error_v_sleeper" : "median_error_v_mid", std::to_string(median(ev)));
    RecordProperty(point == 0 ? "median_error_phi_sleeper" : "median_error_phi_mid", std::to_string(median(ep)));
    std::printf("%s: median |H| error v %.4f, phi %.4f, v-phi %.4f\n", where, median(ev), median(ep), median(ec));
  }
}

// The time integration of the lateral-torsional rail (Newmark with the rail's Maxwell branches, as
// the time loop's LateralNewmark): a lateral impulse at the railhead (v + h_c phi, h_c = 0.13 m),
// the DFT of the head's response against the harmonic receptance of the same FE track, as band
// energies of third octaves 100 Hz - 4 kHz within 2 %.
TEST(LateralTimeDomain, NewmarkImpulseResponseIsTheHarmonicReceptance) {
  const Tracks t = vertical_layout(20, 0.6, 0.05);
  const track::FeTrack V(t.vertical);
  an::LateralBeamProperties b;
  auto L = lateral_layout(b, default_support(), 0.02);
  L.absorbing_length_m = 3.0;
  L.absorbing_damping_N_s_per_m2 = 1e5;
  const track::FeLateralTrack T(V, L);
  const int n = T.dof_count();
  const double dt = 5e-6, hc = 0.13, x0 = 0.15;
  const int steps = 1 << 16;
  const auto p = T.point(x0);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
  for (int q = 0; q < 8; ++q) f(p.dofs[q]) = p.v(q) + hc * p.phi(q);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> mass(T.mass().to_sparse());
  const Eigen::VectorXd v0 = mass.solve(f);
  Eigen::VectorXd Cv(n);
  T.damping().multiply(v0.data(), Cv.data());
  const Eigen::VectorXd a0 = -mass.solve(Cv);
  NewmarkIntegrator nm(T.stiffness(), T.mass(), T.damping(), Eigen::VectorXd::Zero(n), dt,
                       viscoelastic_forces(T.damped_parts(), dt));
  nm.set_state(Eigen::VectorXd::Zero(n), v0, a0);
  std::vector<double> u(steps, 0.0);
  for (int s = 1; s < steps; ++s) {
    nm.correct(nm.predict());
    for (int q = 0; q < 8; ++q) u[s] += f(p.dofs[q]) * nm.u()(p.dofs[q]);
  }
  const auto U = signal::real_fft(u);
  const double df = 1.0 / (steps * dt);
  for (double fc = 100.0; fc <= 4000.0; fc *= std::pow(2.0, 1.0 / 3.0)) {
    const double f1 = fc * std::pow(2.0, -1.0 / 6.0), f2 = fc * std::pow(2.0, 1.0 / 6.0);
    double e_time = 0, e_freq = 0;
    for (std::size_t k = static_cast<std::size_t>(std::ceil(f1 / df)); k * df < f2; ++k) {
      e_time += std::norm(U[k] * dt);
      const auto g = lateral_receptances(T, x0, {x0}, 2 * kPi * k * df)[0];
      e_freq += std::norm(g.vv + hc * (g.vp + g.pv) + hc * hc * g.pp);
    }
    EXPECT_NEAR(10 * std::log10(e_time / e_freq), 0.0, 0.09) << fc << " Hz";  // 2 %
  }
}

// Issue 10's check: the lateral decay rate (EN 15461 from the railhead's lateral transfer
// receptances) of the FE rail with eta = 0.02 on a continuous foundation (a support at every node,
// the support scaled by h / s: the smeared foundation of analytic_lateral) against the closed-form
// wave solution (track::analytic::lateral_torsional_waves) on the same grid, within 0.2 dB/m, 100 Hz - 5 kHz.
TEST(LateralTimeDomain, DecayRateMatchesTheClosedForm) {
  const double s = 0.6, h = 0.0125, eta = 0.02, hc = 0.13;
  an::LateralSupportProperties sp = default_support();
  track::TrackLayout V;
  V.rail = track::RailSection{};
  V.rail.area_m2 = 7.670e-3;
  V.rail.second_moment_m4 = 3.038e-5;
  V.max_element_length_m = h;
  V.rail_pieces = {{-70.0, 70.0}};
  for (int k = 0; k * h <= 140.0 + 1e-9; ++k) V.supports.push_back(track::Support{k, -70.0 + k * h, 1.3e9, 45e3, 150, 45e6, 32e3});
  const track::FeTrack VT(V);
  an::LateralSupportProperties scaled = sp;
  const double r = h / s;
  scaled.lateral_pad_stiffness_N_per_m *= r, scaled.lateral_pad_damping_N_s_per_m *= r;
  scaled.rotational_pad_stiffness_N_m_per_rad *= r, scaled.rotational_pad_damping_N_m_s_per_rad *= r;
  scaled.sleeper_mass_kg *= r, scaled.ballast_stiffness_N_per_m *= r, scaled.ballast_damping_N_s_per_m *= r;
  an::LateralBeamProperties b;
  b.loss_factor = eta;
  auto L = lateral_layout(b, scaled, eta);
  L.absorbing_length_m = 20.0;
  L.absorbing_damping_N_s_per_m2 = 3e4;
  const track::FeLateralTrack T(VT, L);
  std::vector<double> xg;
  for (double nb : frequency::en15461_standard_grid_bays()) xg.push_back(nb * s);
  std::vector<double> ends(1, 0.0);
  for (double fc = 100.0; fc <= 5100.0; fc *= std::pow(2.0, 1.0 / 3.0)) {
    const double w = 2 * kPi * fc;
    const auto fe = lateral_receptances(T, 0.0, xg, w);
    const auto waves = an::lateral_torsional_waves(b, an::lateral_continuous_foundation(sp, s, w)[0],
                                                   an::lateral_continuous_foundation(sp, s, w)[1], w);
    std::vector<double> a_fe, a_cf;
    for (std::size_t k = 0; k < xg.size(); ++k) {
      const auto& g = fe[k];
      const auto gc = waves.receptance(xg[k]);
      a_fe.push_back(std::norm(g.vv + hc * (g.vp + g.pv) + hc * hc * g.pp));
      a_cf.push_back(std::norm(gc.vv + hc * (gc.vp + gc.pv) + hc * hc * gc.pp));
    }
    const double dr_fe = frequency::en15461_decay_rate_dB_per_m(a_fe, xg);
    const double dr_cf = frequency::en15461_decay_rate_dB_per_m(a_cf, xg);
    EXPECT_NEAR(dr_fe, dr_cf, 0.2) << fc << " Hz";
    std::printf("%7.0f Hz: lateral decay FE %.3f dB/m, closed form %.3f dB/m\n", fc, dr_fe, dr_cf);
  }
}

// With track.lateral = false the lateral keys a case gives are not used: a warning names them; with
// it (the default) the time domain uses them and no such warning is given.
TEST(LateralTimeDomain, UnusedLateralKeysAreNamed) {
  const std::string file = RAILNOISE_SOURCE_DIR "/cases/wheel_flat_150kmh.toml";
  const auto off = config::read_case_file(file, {"track.lateral=false", "contact.lateral_offset=\"5 mm\""});
  bool named = false;
  for (const auto& w : pipeline::unused_input_warnings(off))
    named = named || (w.find("track.lateral = false") != std::string::npos && w.find("contact.lateral_offset") != std::string::npos);
  EXPECT_TRUE(named);
  const auto on = config::read_case_file(file, {"contact.lateral_offset=\"5 mm\""});
  for (const auto& w : pipeline::unused_input_warnings(on)) EXPECT_EQ(w.find("lateral_offset"), std::string::npos) << w;
}

// Both schemes integrate the same coupled model: a short run of the wheel-flat case (flat removed,
// rough rail) with Newmark at 5 us and central difference at its stable step, the railhead's lateral
// velocity at the contact and the lateral contact force per third octave 200 Hz - 2 kHz within 1 dB,
// the static roll the same in both (it comes from the shared static equilibrium).
TEST(LateralTimeDomain, NewmarkAndCentralDifferenceAgree) {
  const std::string file = RAILNOISE_SOURCE_DIR "/cases/wheel_flat_150kmh.toml";
  std::vector<std::string> base = {"vehicle.flats=[]", "track.roughness=\"sato\"", "run.max_frequency=\"5 kHz\"",
                                   "sound.enabled=false", "run.start_position=\"-1 m\"", "run.travel_distance=\"2 m\"",
                                   "track.lateral=true"};
  std::vector<output::BandTable> tables;
  for (const char* scheme : {"newmark", "central_difference"}) {
    auto sets = base;
    sets.push_back(std::string("run.scheme=\"") + scheme + "\"");
    if (std::string(scheme) == "newmark") sets.push_back("run.time_step=\"5 us\"");
    const auto pr = pipeline::build(config::read_case_file(file, sets));
    ASSERT_TRUE(pr.interaction.lateral.has_value());
    const auto r = dynamics::simulate(pr.interaction, pr.settings);
    ASSERT_FALSE(r.lateral_force_N.empty());
    tables.push_back(output::run_band_table(r, 5000.0));
  }
  auto find = [](const output::BandTable& t, const char* what) {
    for (const auto& s : t.signals)
      if (s.name.find(what) == 0) return &s;
    return static_cast<const output::SignalBands*>(nullptr);
  };
  for (const char* what : {"rail_lateral_velocity", "lateral_contact_force", "contact_force"}) {
    const auto* a = find(tables[0], what);
    const auto* b = find(tables[1], what);
    ASSERT_TRUE(a && b) << what;
    for (std::size_t k = 0; k < tables[0].bands.size(); ++k) {
      const double f = tables[0].bands.bands[k].centre;
      if (f < 190 || f > 2100) continue;
      EXPECT_NEAR(10 * std::log10(a->mean_squares[k] / b->mean_squares[k]), 0.0, 1.0) << what << " " << f << " Hz";
    }
  }
}

// The time domain's default: without track.lateral the run is vertical only and case.resolved.toml
// says why; the frequency domain couples the lateral rail; track.lateral = true turns it on.
TEST(LateralTimeDomain, OffInTheTimeDomainUnlessAskedFor) {
  const std::string file = RAILNOISE_SOURCE_DIR "/cases/wheel_flat_150kmh.toml";
  const std::vector<std::string> base = {"vehicle.flats=[]", "track.roughness=\"sato\"", "run.travel_distance=\"0.2 m\"",
                                         "contact.lateral_offset=\"5 mm\""};
  const auto td = pipeline::build(config::read_case_file(file, base));
  EXPECT_FALSE(td.resolved.track.lateral);
  EXPECT_FALSE(td.interaction.lateral.has_value());
  EXPECT_NE(td.lateral_choice.find("track.lateral not given: false in the time domain"), std::string::npos);
  bool named = false;
  for (const auto& w : td.warnings)
    named = named || (w.find("the time domain's default") != std::string::npos && w.find("contact.lateral_offset") != std::string::npos);
  EXPECT_TRUE(named) << "the unused lateral key is named";
  auto on = base;
  on.push_back("track.lateral=true");
  const auto tl = pipeline::build(config::read_case_file(file, on));
  EXPECT_TRUE(tl.interaction.lateral.has_value());
  EXPECT_TRUE(tl.lateral_choice.empty());
  auto fd = base;
  fd.push_back("run.domain=\"frequency\"");
  EXPECT_TRUE(pipeline::build(config::read_case_file(file, fd)).resolved.track.lateral);
}
