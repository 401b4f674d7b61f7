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
