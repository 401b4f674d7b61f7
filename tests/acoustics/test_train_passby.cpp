// SPDX-License-Identifier: GPL-3.0-or-later
// The train pass-by assembly (issue 13, item 6) against closed forms it does not compute itself:
// a point source moving past a receiver in free field, p^2(t) = rho c W / (4 pi (d^2 + (V t - s)^2)),
//   int_0^{T_p} p^2 dt = rho c W / (4 pi d V) [atan((l - s)/d) + atan(s/d)]     (L_pAeq,Tp)
//   int_{-inf}^{inf} p^2 dt = rho c W / (4 d V)                                 (TEL, L_AE)
// the latter also seed 001 eq. 10 with T = T_p; the Fast-weighted maximum from an RK4 solution
// of tau dy/dt = p^2(t) - y on a fine grid; and TEL of N identical wheels = TEL of one + 10 lg N.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "railnoise/acoustics/sources/passby.hpp"
#include "railnoise/acoustics/train_passby.hpp"
#include "railnoise/core/error.hpp"

using namespace railnoise;
using namespace railnoise::acoustics;

namespace {

constexpr double kSpeed = 150.0 / 3.6, kDistance = 7.5, kPower = 1e-3;

signal::BandSet one_band() { return signal::make_band_set(signal::BandKind::third_octave, 1000.0, 1000.0); }

// One wheel source of constant power, K frames of one "revolution" of 4 ms.
SourceGroup point_group(std::size_t frames = 1, double pulse = 1.0) {
  SourceGroup g;
  g.state = "point";
  g.revolution_s = 0.004 * static_cast<double>(frames);
  g.frames = frames;
  g.xi_m[kWheelFamily] = {0.0};
  std::vector<std::vector<double>> powers(frames, std::vector<double>{kPower});
  powers[0][0] *= pulse;
  g.power_W[kWheelFamily] = {powers};
  return g;
}

PropagationSettings free_field() {
  PropagationSettings s;
  s.ground_reflection = false;
  s.air_absorption = false;
  return s;
}

PassbyPaths free_field_paths() {
  PassbyPaths p;
  p[kWheelFamily] = {FamilyPath{0.0, 0.0, 1.0, free_field()}};
  return p;
}

Receiver receiver_at(double d) { return Receiver{"r", Point3{0.0, d, 0.0}}; }

double rho_c() { return free_field().air.impedance(); }

double p2_point(double t, double offset) {
  const double x = kSpeed * t - offset;
  return rho_c() * kPower / (4 * std::numbers::pi * (kDistance * kDistance + x * x));
}

// Fast-weighted maximum of the closed-form p^2(t): RK4 of tau dy/dt = p^2 - y, 0.1 ms steps.
double fast_max_reference(double offset) {
  const double tau = 0.125, h = 1e-4, t0 = -60.0 + offset / kSpeed;
  double y = p2_point(t0, offset), best = y;
  for (double t = t0; t < -t0 + 2 * offset / kSpeed; t += h) {
    auto f = [&](double tt, double yy) { return (p2_point(tt, offset) - yy) / tau; };
    const double k1 = f(t, y), k2 = f(t + h / 2, y + h / 2 * k1), k3 = f(t + h / 2, y + h / 2 * k2),
                 k4 = f(t + h, y + h * k3);
    y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    best = std::max(best, y);
  }
  return best;
}

double db(double ratio) { return 10 * std::log10(ratio); }

}  // namespace

TEST(TrainPassby, MovingPointSourceMatchesClosedForms) {
  const double length = 20.0, offset = 6.0;  // one axle 6 m behind the front of a 20 m train
  const TrainLayout train{length, {TrainAxle{offset, 0, 0.0}}};
  const auto r = passby_at_receiver({point_group()}, train, kSpeed, free_field_paths(), receiver_at(kDistance), one_band());
  const double Tp = length / kSpeed, d = kDistance;
  const double k = rho_c() * kPower / (4 * std::numbers::pi * d * kSpeed);
  const double leq_exact = k * (std::atan((length - offset) / d) + std::atan(offset / d)) / Tp;
  const double exposure_exact = rho_c() * kPower / (4 * d * kSpeed);
  std::printf("closed-form errors (dB): L_peq,Tp %.2e, exposure %.2e, Fast max %.2e; tail fraction %.3e\n",
              db(r.Leq_Tp_p2[0] / leq_exact), db(r.exposure_Pa2s[0] / exposure_exact),
              db(r.Fmax_p2[0] / fast_max_reference(offset)), r.tail_fraction);
  EXPECT_NEAR(db(r.Leq_Tp_p2[0] / leq_exact), 0.0, 0.005);
  EXPECT_NEAR(db(r.exposure_Pa2s[0] / exposure_exact), 0.0, 0.005);
  // Seed 001 eq. 10 (W = sigma rho c A <v^2>: sigma = 1, A = 1 m^2) with T = T_p is the TEL's p^2.
  const WheelPassbyTerm wheel{1.0, 0.0, kPower / rho_c()};
  const double seed001 = wheel_passby_mean_square(1.0, rho_c(), std::span(&wheel, 1), PassbyGeometry{d, kSpeed, Tp});
  EXPECT_NEAR(db(r.exposure_Pa2s[0] / Tp / seed001), 0.0, 0.005);
  EXPECT_NEAR(db(r.Fmax_p2[0] / fast_max_reference(offset)), 0.0, 0.01);
  EXPECT_GT(r.tail_fraction, 0.0);
  EXPECT_LT(r.tail_fraction, 0.05);
  // The A-weighted figures are the band's with its A-weighting (1 kHz: about 0 dB).
  EXPECT_NEAR(r.LAE_dB - r.TEL_dB, db(Tp), 1e-9);
  EXPECT_NEAR(r.LpAeq_Tp_dB, 10 * std::log10(leq_exact / 4e-10), 0.05);
}

// The rail's vibration travels with the contact as sources at offsets xi: a uniform line of
// length L (60 cells) against seed 001 eq. 8 (the whole passage) and eq. 7 evaluated directly over
// the T_p window centred on the line's passing (passby.hpp: adaptive quadrature in xi and t).
TEST(TrainPassby, MovingLineSourceMatchesSeed001Eqs7And8) {
  const double length = 20.0, L = 6.0, per_metre = 2e-4;
  const int cells = 60;
  SourceGroup g;
  g.revolution_s = 0.004;
  for (int i = 0; i < cells; ++i) {
    g.xi_m[kRailFamily].push_back(-0.5 * L + (i + 0.5) * L / cells);
    g.power_W[kRailFamily].push_back({{per_metre * L / cells}});
  }
  g.xi_m[kWheelFamily] = {0.0};
  g.power_W[kWheelFamily] = {{{0.0}}};
  PassbyPaths paths;
  paths[kRailFamily] = {FamilyPath{0.0, 0.0, 1.0, free_field()}};
  paths[kWheelFamily] = paths[kRailFamily];
  const TrainLayout train{length, {TrainAxle{0.5 * length, 0, 0.0}}};
  const auto r = passby_at_receiver({g}, train, kSpeed, paths, receiver_at(kDistance), one_band());
  const double Tp = length / kSpeed;
  const PassbyGeometry geometry{kDistance, kSpeed, Tp};
  // Eq. 8 with sigma = 1, A = 1 m^2: <p^2> = (rho c)^2 <v^2> / (4 d V T) = rho c W / (4 d V T).
  const double eq8 = line_source_passby_mean_square(1.0, rho_c(), 1.0, per_metre * L / rho_c(), geometry);
  EXPECT_NEAR(db(r.exposure_Pa2s[0] / Tp / eq8), 0.0, 0.005);
  LineSourceProfile profile{L, {per_metre}};
  const double eq7 = line_source_passby_mean_square_direct(profile, rho_c(), geometry);
  std::printf("line source: exposure vs eq. 8 %.2e dB, L_peq,Tp vs eq. 7 %.2e dB\n",
              db(r.exposure_Pa2s[0] / Tp / eq8), db(r.Leq_Tp_p2[0] / eq7));
  EXPECT_NEAR(db(r.Leq_Tp_p2[0] / eq7), 0.0, 0.005);
}

TEST(TrainPassby, TelOfIdenticalWheelsGrowsAsTenLgN) {
  TrainOptions o;
  o.cars = 3;
  o.flat_axles.clear();
  const TrainLayout many = train_layout(o, false);
  ASSERT_EQ(many.axles.size(), 12u);
  const TrainLayout one{many.length_m, {many.axles[5]}};
  // With the ground image and air absorption, a pulsed source (a flat) and spread phases.
  PassbyPaths paths;
  paths[kWheelFamily] = {FamilyPath{0.75, 0.46, 1.0, propagation_settings(Atmosphere{}, Ground::rigid(-0.2))},
                         FamilyPath{-0.75, 0.46, 1.0, propagation_settings(Atmosphere{}, Ground::rigid(-0.2))}};
  const auto bands = signal::make_band_set(signal::BandKind::third_octave, 250.0, 4000.0);
  SourceGroup g = point_group(16, 40.0);
  for (auto& frame : g.power_W[kWheelFamily][0]) frame.assign(bands.size(), frame[0]);
  const auto rn = passby_at_receiver({g}, many, kSpeed, paths, receiver_at(7.5), bands);
  const auto r1 = passby_at_receiver({g}, one, kSpeed, paths, receiver_at(7.5), bands);
  std::printf("TEL(12 wheels) - TEL(1) - 10 lg 12 = %.2e dB\n", rn.TEL_dB - r1.TEL_dB - 10 * std::log10(12.0));
  EXPECT_NEAR(rn.TEL_dB - r1.TEL_dB, 10 * std::log10(12.0), 0.02);
  EXPECT_NEAR(rn.LAE_dB - r1.LAE_dB, 10 * std::log10(12.0), 0.02);
  // L_pAeq,Tp is not additive that way (the outer axles spend part of their passage outside T_p).
  EXPECT_LT(rn.LpAeq_Tp_dB - r1.LpAeq_Tp_dB, 10 * std::log10(12.0));
}

TEST(TrainPassby, DefaultWagonAxlesAndStates) {
  TrainOptions o;  // Sgns-type wagon: 19.74 m over buffers, bogie centres 14.2 m, wheelbase 1.8 m
  o.flat_axles = {1, 4};
  const auto t = train_layout(o, true);
  ASSERT_EQ(t.axles.size(), 4u);
  EXPECT_DOUBLE_EQ(t.length_m, 19.74);
  const double first = (19.74 - 14.2 - 1.8) / 2;
  const double expected[4] = {first, first + 1.8, first + 14.2, first + 16.0};
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(t.axles[i].offset_m, expected[i], 1e-12) << i;
  EXPECT_EQ(t.axles[0].state, 0u);
  EXPECT_EQ(t.axles[1].state, 1u);
  EXPECT_EQ(t.axles[2].state, 1u);
  EXPECT_EQ(t.axles[3].state, 0u);
  EXPECT_DOUBLE_EQ(t.axles[0].phase, 0.0);
  EXPECT_NEAR(t.axles[1].phase, 0.618034, 1e-6);
  o.flat_phases = "aligned";
  for (const auto& a : train_layout(o, true).axles) EXPECT_DOUBLE_EQ(a.phase, 0.0);
  for (const auto& a : train_layout(o, false).axles) EXPECT_EQ(a.state, 0u);
}

TEST(TrainPassby, RefusesAnAxleWithoutItsWheelState) {
  const TrainLayout train{20.0, {TrainAxle{5.0, 1, 0.0}}};
  EXPECT_THROW(passby_at_receiver({point_group()}, train, kSpeed, free_field_paths(), receiver_at(7.5), one_band()),
               InputError);
}
