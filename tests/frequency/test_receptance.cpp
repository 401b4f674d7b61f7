// SPDX-License-Identifier: GPL-3.0-or-later
// Contact-point receptances (railnoise/frequency/receptance.hpp) against track/analytic, closed
// forms, limits, and the governing differential equations.
#include "railnoise/frequency/receptance.hpp"

#include "common.hpp"
#include "railnoise/contact/hertz.hpp"
#include "railnoise/core/error.hpp"
#include "railnoise/track/analytic.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

using namespace railnoise::frequency;
using namespace freqtest;
namespace an = railnoise::track::analytic;

namespace {

double rel(cplx a, cplx b) { return std::abs(a - b) / std::abs(b); }

// Numerical int_0^X |u|^2 dx by the composite Simpson rule.
double simpson_squared(const WaveSum& w, double X, int n) {
  const double h = X / n;
  double s = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double wk = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    s += wk * std::norm(w.receptance(k * h));
  }
  return s * h / 3.0;
}

// Derivative d^n/dx^n of the wave sum at x > 0: sum a_j (-i kappa_j)^n e^{-i kappa_j x}.
cplx derivative(const WaveSum& w, int n, double x) {
  cplx s = 0.0;
  for (std::size_t j = 0; j < w.wavenumbers.size(); ++j)
    s += w.amplitudes[j] * std::pow(-kI * w.wavenumbers[j], n) * std::exp(-kI * w.wavenumbers[j] * x);
  return s;
}

SlabTrack reference_slab() {
  SlabTrack t;
  t.rail = uic60();
  t.pad_stiffness_N_per_m2 = 40e6 / 0.6;  // 40 MN/m pads every 0.6 m
  t.pad_loss_factor = 0.2;
  t.slab_bending_stiffness_N_m2 = 30e9 * (1.3 * 0.2 * 0.2 * 0.2 / 12.0);  // half of a 2.6 m x 0.2 m slab
  t.slab_loss_factor = 0.05;
  t.slab_mass_per_m_kg = 2500 * 1.3 * 0.2;
  t.layer_stiffness_N_per_m2 = 100e6;
  t.layer_loss_factor = 0.3;
  return t;
}

}  // namespace

TEST(WheelReceptance, RigidIsMinusOneOverMassOmegaSquared) {
  WheelModel w{600.0, {}};
  for (double f : {10.0, 100.0, 1000.0}) {
    const cplx a = wheel_receptance(w, omega(f));
    EXPECT_NEAR(a.real(), -1.0 / (600.0 * omega(f) * omega(f)), 1e-18);
    EXPECT_EQ(a.imag(), 0.0);
  }
}

TEST(WheelReceptance, ModalTendsToRigidFarBelowTheFirstMode) {
  WheelModel modal{600.0, {}};
  for (const auto& m : seed002_wheelset_modes())
    for (int k = 0; k < m.multiplicity; ++k) modal.modes.push_back({m.frequency_Hz, 300.0, 0.002});
  ASSERT_EQ(seed002_wheelset_modes().size(), 8u);
  EXPECT_DOUBLE_EQ(seed002_wheelset_modes()[0].frequency_Hz, 87.59);
  const WheelModel rigid{600.0, {}};
  const double f1 = 87.59;
  for (double ratio : {1.0 / 10.0, 1.0 / 30.0, 1.0 / 100.0}) {
    const double w = omega(f1 * ratio);
    const double err = rel(wheel_receptance(modal, w), wheel_receptance(rigid, w));
    // Leading term of the difference: M w^2 sum 1/(m_n w_n^2) (static flexibility of the modes).
    double bound = 0.0;
    for (const auto& m : modal.modes) bound += 600.0 * w * w / (m.modal_mass_kg * std::pow(omega(m.frequency_Hz), 2));
    std::printf("f = f1/%.0f: |alpha_modal/alpha_rigid - 1| = %.3e (leading term %.3e)\n", 1 / ratio, err, bound);
    EXPECT_LT(err, 1.05 * bound);
    EXPECT_GT(err, 0.95 * bound);
  }
  EXPECT_LT(rel(wheel_receptance(modal, omega(f1 / 100)), wheel_receptance(rigid, omega(f1 / 100))), 2e-3);
  // At the first resonance the (lightly damped) modal term dominates: |alpha| ~ 1/(2 zeta m w^2)/2 modes.
  const double w1 = omega(f1);
  EXPECT_GT(std::abs(wheel_receptance(modal, w1)), 100 * std::abs(wheel_receptance(rigid, w1)));
}

TEST(WheelReceptance, BadInputsAreInputErrors) {
  EXPECT_THROW(wheel_receptance(WheelModel{0.0, {}}, 10.0), railnoise::InputError);
  EXPECT_THROW(wheel_receptance(WheelModel{600.0, {{100.0, -1.0, 0.01}}}, 10.0), railnoise::InputError);
  EXPECT_THROW(wheel_receptance(WheelModel{600.0, {{100.0, 10.0, -0.1}}}, 10.0), railnoise::InputError);
  EXPECT_THROW(wheel_receptance(WheelModel{600.0, {}}, 0.0), railnoise::InputError);
}

TEST(ContactReceptance, LinearisedHertzAt50kN) {
  const auto h = railnoise::contact::hertz_constants({}, {}, {});
  const double k = linearised_contact_stiffness(h, 50e3);
  // physics-and-standards.md §4.2: k_H = 1.14e9 N/m at 50 kN; = 1.5 P/delta = 1.5 C_H^{2/3} P^{1/3}.
  EXPECT_NEAR(k / 1.14e9, 1.0, 0.01);
  EXPECT_NEAR(k, 1.5 * std::cbrt(h.C_H * h.C_H * 50e3), 1e-6 * k);
  EXPECT_DOUBLE_EQ(contact_receptance(k).real(), 1.0 / k);
  EXPECT_THROW(linearised_contact_stiffness(h, 0.0), railnoise::InputError);
  EXPECT_THROW(contact_receptance(-1.0), railnoise::InputError);
}

TEST(ContinuousRail, EulerBernoulliWavesMatchTrackAnalytic) {
  for (bool single : {true, false}) {
    ContinuousTrack t{uic60(), single ? one_layer() : two_layer(), 0.6, RailBeam::euler_bernoulli};
    for (double f : {50.0, 200.0, 500.0, 1000.0, 3000.0}) {
      const double w = omega(f);
      const cplx s = an::continuous_foundation_stiffness(t.support, 0.6, w);
      const WaveSum ws = continuous_track_waves(t, w);
      for (double x : {0.0, 0.3, 1.7, 10.0})
        EXPECT_LT(rel(ws.receptance(x), an::eb_receptance(t.rail, s, w, x)), 1e-12) << f << " Hz, x " << x;
      // The propagating wave is k, decay 8.686 |Im k| (closed form, k by enumeration of the roots).
      const cplx EI = t.rail.youngs_modulus_Pa * t.rail.second_moment_m4 * cplx(1.0, t.rail.loss_factor);
      const cplx k = eb_root_by_enumeration((t.rail.mass_per_length() * w * w - s) / EI);
      EXPECT_NEAR(ws.propagating_decay_per_m(), std::abs(k.imag()), 1e-12 * std::abs(k));
      EXPECT_NEAR(8.686 * ws.propagating_decay_per_m(), an::eb_decay_rate_dB_per_m(t.rail, s, w), 1e-3);
    }
  }
}

TEST(ContinuousRail, SquaredIntegralIsExact) {
  for (RailBeam beam : {RailBeam::euler_bernoulli, RailBeam::timoshenko}) {
    ContinuousTrack t{uic60(), two_layer(), 0.6, beam};
    for (double f : {100.0, 400.0, 1500.0}) {
      const WaveSum ws = continuous_track_waves(t, omega(f));
      const double beta = ws.propagating_decay_per_m();
      const double X = 40.0 / beta;  // e^{-80}
      const double num = simpson_squared(ws, X, 200000);
      EXPECT_NEAR(ws.squared_integral_one_side() / num, 1.0, 1e-6) << f;
      // The energy decay is of the order of the wave decay (the near field and the cross terms
      // move it either way).
      const double bE = ws.energy_decay_per_m();
      std::printf("%s %6.0f Hz: beta_wave %.4f, beta_energy %.4f 1/m\n",
                  beam == RailBeam::timoshenko ? "Timoshenko" : "EB        ", f, beta, bE);
      EXPECT_GT(bE, 0.5 * beta);
      EXPECT_LT(bE, 2.5 * beta);
    }
  }
}

TEST(ContinuousRail, TimoshenkoWithoutFoundationIsTheFreeRail) {
  const BeamProperties b = uic60();
  for (double f : {100.0, 1000.0, 4000.0}) {
    const WaveSum ws = timoshenko_on_foundation_waves(b, 0.0, omega(f));
    const auto fw = an::timoshenko_free_waves(b, omega(f));
    for (double x : {0.0, 0.2, 2.0})
      EXPECT_LT(rel(ws.receptance(x), an::timoshenko_free_receptance(fw, x)), 1e-10) << f;
  }
}

TEST(ContinuousRail, TimoshenkoTendsToEulerBernoulliWhenShearRigidAtLowFrequency) {
  BeamProperties b = uic60();
  b.shear_modulus_Pa *= 1e6;
  const SupportProperties s = two_layer();
  for (double f : {30.0, 100.0, 200.0}) {
    const double w = omega(f);
    const cplx K = an::continuous_foundation_stiffness(s, 0.6, w);
    const cplx aT = timoshenko_on_foundation_waves(b, K, w).receptance(0.0);
    const cplx aE = euler_bernoulli_on_foundation_waves(b, K, w).receptance(0.0);
    // What remains is rotary inertia, rho w^2/E against k^2: ~ 1e-3 at 200 Hz.
    std::printf("%5.0f Hz: |aT/aE - 1| = %.2e\n", f, rel(aT, aE));
    EXPECT_LT(rel(aT, aE), 5e-3) << f;
  }
}

TEST(ContinuousRail, TimoshenkoOnFoundationSatisfiesItsEquations) {
  // Rotation psi from the second equation is not stored; check instead the combined fourth-order
  // equation for w at x > 0: kGA EI w'''' + [kGA rho I w^2 + (m w^2 - s) EI] w'' ... written as
  // sum over waves of the dispersion polynomial, and symmetry w'(0) = 0.
  const BeamProperties b = uic60();
  const double w = omega(800.0);
  const cplx K = an::continuous_foundation_stiffness(two_layer(), 0.6, w);
  const WaveSum ws = timoshenko_on_foundation_waves(b, K, w);
  // Symmetry: rotation psi(0) = 0, so the shear force kGA (w' - psi) = kGA w'(0+) carries half the
  // load: 2 kGA w'(0+) = -F (F = 1; w positive in the force direction).
  const cplx loss(1.0, b.loss_factor);
  const cplx EI = b.youngs_modulus_Pa * loss * b.second_moment_m4;
  const cplx kGA = b.shear_coefficient * b.shear_modulus_Pa * loss * b.area_m2;
  const cplx Es = b.youngs_modulus_Pa * loss;
  const cplx mw2 = b.mass_per_length() * w * w - K;
  const double rho = b.density_kg_per_m3;
  EXPECT_LT(std::abs(2.0 * kGA * derivative(ws, 1, 0.0) + 1.0), 1e-9);
  for (const cplx& k : ws.wavenumbers) {
    // (xi^2 - kp^2)(xi^2 - kd^2) = xi^4 - [rho w^2/E + mw2/kGA] xi^2 + (mw2/EI)(rho w^2 I/kGA - 1)
    const cplx P = std::pow(k, 4) - (rho * w * w / Es + mw2 / kGA) * k * k +
                   (mw2 / EI) * (rho * w * w * b.second_moment_m4 / kGA - 1.0);
    EXPECT_LT(std::abs(P) / std::norm(k * k), 1e-10);
  }
}

TEST(DiscreteRail, ApproachesTheContinuousTimoshenkoRailAtLowFrequency) {
  DiscreteTrack d{uic60(), two_layer(), 0.6, 40, LoadPosition::span_averaged, 5, {}};
  ContinuousTrack c{uic60(), two_layer(), 0.6, RailBeam::timoshenko};
  for (double f : {100.0, 150.0, 200.0}) {
    cplx mean = 0.0;
    const auto xs = discrete_load_positions(d);
    ASSERT_EQ(xs.size(), 5u);
    for (double x : xs) mean += discrete_point_receptance(d, omega(f), x) / 5.0;
    const double e = rel(mean, continuous_track_waves(c, omega(f)).receptance(0.0));
    std::printf("%4.0f Hz: span-averaged discrete vs continuous: %.3f\n", f, e);
    EXPECT_LT(e, 0.15);
  }
  // Near the pinned-pinned frequency (~1070 Hz for 0.6 m, §3.4) mid-span is far more receptive
  // than above a sleeper.
  const double w = omega(1070.0);
  EXPECT_GT(std::abs(discrete_point_receptance(d, w, 0.3)), 3.0 * std::abs(discrete_point_receptance(d, w, 0.0)));
}

// Slab track with discrete fastenings (issue 10): a slab that cannot move (bending stiffness and
// mass x 1e12, layer x 1e12) leaves the rail on the pads on a rigid base: the single-layer discrete
// track of Heckl's method, which this model reduces to exactly when g_s -> 0.
namespace {
DiscreteTrack discrete_slab(double scale) {
  DiscreteTrack d{uic60(), one_layer(60e6, 0.0), 0.6, 40, LoadPosition::span_averaged, 5, {}};
  d.support.pad_damping_N_s_per_m = 15e3;
  SlabFoundation f;
  f.slab.youngs_modulus_Pa = 34.5e9 * scale;
  f.slab.shear_modulus_Pa = 14.4e9 * scale;
  f.slab.density_kg_per_m3 = 2500 * scale;
  f.slab.area_m2 = 1.3 * 0.2;
  f.slab.second_moment_m4 = 1.3 * 0.008 / 12;
  f.slab.shear_coefficient = 5.0 / 6.0;
  f.layer_stiffness_N_per_m2 = 1e8 * scale;
  f.layer_damping_N_s_per_m2 = 1e5;
  d.slab = f;
  return d;
}
}  // namespace

TEST(DiscreteSlabTrack, ImmovableSlabGivesTheRailOnPadsOnARigidBase) {
  DiscreteTrack rigid{uic60(), one_layer(60e6, 0.0), 0.6, 40, LoadPosition::span_averaged, 5, {}};
  rigid.support.pad_damping_N_s_per_m = 15e3;
  const DiscreteTrack slab = discrete_slab(1e12);
  for (double f : {50.0, 300.0, 1070.0, 3000.0})
    for (double x : {0.0, 0.3}) {
      const double e = rel(discrete_point_receptance(slab, omega(f), x), discrete_point_receptance(rigid, omega(f), x));
      EXPECT_LT(e, 1e-6) << f << " Hz, x = " << x;
    }
}

// Statically (f -> 0) the pads carry the whole load into the slab and the layer carries it into the
// ground: the slab's displacement under the fastenings integrates to F / k_layer (the layer's
// reaction sum_n u_s(x_n) k_l L balances the unit force), and the rail deflects more than the slab.
TEST(DiscreteSlabTrack, TheLayerCarriesTheLoadAtLowFrequency) {
  const DiscreteTrack d = discrete_slab(1.0);
  const auto fields = discrete_slab_fields(d, omega(1.0), {0.0, 0.3});
  ASSERT_EQ(fields.size(), 2u);
  for (const auto& f : fields) {
    cplx sum = 0.0;
    for (const cplx& u : f.slab_at_fastenings) sum += u * d.sleeper_spacing_m;
    EXPECT_NEAR(std::abs(sum) * d.slab->layer_stiffness_N_per_m2, 1.0, 0.01);
    EXPECT_GT(std::abs(f.rail_under_load), std::abs(f.slab_under_load));
  }
  const DiscreteTrack ballasted{uic60(), two_layer(), 0.6, 40, LoadPosition::mid_span, 5, {}};
  EXPECT_THROW(discrete_slab_fields(ballasted, omega(100.0), {0.0}), railnoise::InputError);
}

TEST(SlabTrack, StiffSlabGivesTheSingleLayerRail) {
  SlabTrack t = reference_slab();
  t.slab_bending_stiffness_N_m2 *= 1e16;  // static slab deflection ~ (EI)^{-1/4}
  for (double f : {50.0, 300.0, 1000.0, 3000.0}) {
    const double w = omega(f);
    const cplx sp = t.pad_stiffness_N_per_m2 * cplx(1.0, t.pad_loss_factor);
    const cplx ref = an::eb_receptance(t.rail, sp, w, 0.0);
    const double e = rel(slab_track_waves(t, w).receptance(0.0), ref);
    std::printf("%5.0f Hz stiff slab vs single layer: %.2e\n", f, e);
    EXPECT_LT(e, 2e-3) << f;
  }
}

TEST(SlabTrack, SlabWithoutBendingStiffnessIsTheTwoLayerTrack) {
  SlabTrack t = reference_slab();
  // Two-layer equivalent per metre: pad s_p, "sleeper" mass m_s per metre, "ballast" s_l.
  auto two_layer_s = [&](double w) {
    const cplx sp = t.pad_stiffness_N_per_m2 * cplx(1.0, t.pad_loss_factor);
    const cplx sl = t.layer_stiffness_N_per_m2 * cplx(1.0, t.layer_loss_factor);
    const double ms = t.slab_mass_per_m_kg * w * w;
    return sp * (sl - ms) / (sp + sl - ms);
  };
  for (double scale : {0.0, 1e-10}) {
    SlabTrack u = t;
    u.slab_bending_stiffness_N_m2 = t.slab_bending_stiffness_N_m2 * scale;
    for (double f : {20.0, 60.0, 300.0, 2000.0}) {
      const double w = omega(f);
      const cplx ref = an::eb_receptance(u.rail, two_layer_s(w), w, 0.0);
      const double e = rel(slab_track_waves(u, w).receptance(0.0), ref);
      EXPECT_LT(e, scale == 0.0 ? 1e-12 : 1e-3) << f << " scale " << scale;
      const cplx ref1 = an::eb_receptance(u.rail, two_layer_s(w), w, 1.3);
      EXPECT_LT(rel(slab_track_waves(u, w).receptance(1.3), ref1), scale == 0.0 ? 1e-12 : 1e-3);
    }
  }
}

TEST(SlabTrack, FlexibleSlabSatisfiesTheCoupledBeamEquations) {
  const SlabTrack t = reference_slab();
  for (double f : {40.0, 250.0, 1200.0}) {
    const double w = omega(f);
    const WaveSum wr = slab_track_waves(t, w);
    ASSERT_EQ(wr.wavenumbers.size(), 4u);
    const cplx EIr = t.rail.youngs_modulus_Pa * t.rail.second_moment_m4 * cplx(1.0, t.rail.loss_factor);
    const cplx EIs = t.slab_bending_stiffness_N_m2 * cplx(1.0, t.slab_loss_factor);
    const cplx sp = t.pad_stiffness_N_per_m2 * cplx(1.0, t.pad_loss_factor);
    const cplx sl = t.layer_stiffness_N_per_m2 * cplx(1.0, t.layer_loss_factor);
    const double mr = t.rail.mass_per_length(), ms = t.slab_mass_per_m_kg;
    // Slab displacement u_s(x) and its fourth derivative by finite differences of the slab receptance.
    auto us = [&](double x) { return slab_track_slab_receptance(t, w, x); };
    for (double x : {0.1, 0.5, 2.0}) {
      const double h = 2e-3;
      const cplx us4 = (us(x - 2 * h) - 4.0 * us(x - h) + 6.0 * us(x) - 4.0 * us(x + h) + us(x + 2 * h)) / std::pow(h, 4);
      const cplx ur = wr.receptance(x);
      // Rail: E_r I_r u_r'''' - m_r w^2 u_r + s_p (u_r - u_s) = 0 for x > 0.
      const cplx r1 = EIr * derivative(wr, 4, x) - mr * w * w * ur + sp * (ur - us(x));
      const double scale1 = std::abs(EIr * derivative(wr, 4, x)) + std::abs(mr * w * w * ur) + std::abs(sp * ur);
      EXPECT_LT(std::abs(r1) / scale1, 1e-9) << f << " Hz, x " << x;
      // Slab: E_s I_s u_s'''' - m_s w^2 u_s + s_p (u_s - u_r) + s_l u_s = 0.
      const cplx r2 = EIs * us4 - ms * w * w * us(x) + sp * (us(x) - ur) + sl * us(x);
      const double scale2 = std::abs(EIs * us4) + std::abs(ms * w * w * us(x)) + std::abs(sp * ur) + std::abs(sl * us(x));
      EXPECT_LT(std::abs(r2) / scale2, 1e-3) << f << " Hz, x " << x;
    }
    // Symmetry u_r'(0) = 0 and the shear jump 2 E_r I_r u_r'''(0+) = F (= 1): E I u'''' = F delta.
    EXPECT_LT(std::abs(derivative(wr, 1, 0.0)) * std::abs(wr.wavenumbers[0]) /
                  std::abs(derivative(wr, 2, 0.0)), 1e-9);
    EXPECT_LT(std::abs(2.0 * EIr * derivative(wr, 3, 0.0) - 1.0), 1e-8) << f;
  }
}

TEST(SlabTrack, DecayOfTheRailWaveIsFinite) {
  const SlabTrack t = reference_slab();
  for (double f : {100.0, 500.0, 2000.0}) {
    const WaveSum w = slab_track_waves(t, omega(f));
    EXPECT_GT(w.propagating_decay_per_m(), 0.0);
    EXPECT_GT(w.energy_decay_per_m(), 0.0);
  }
}

TEST(Sleepers, TransmissibilityThroughThePad) {
  const SupportProperties s = two_layer();
  const cplx kp = 300e6 * cplx(1, 0.25), kb = 50e6 * cplx(1, 1.0);
  EXPECT_LT(rel(sleeper_transmissibility(s, omega(0.01)), kp / (kp + kb)), 1e-6);
  const double w = omega(500);
  EXPECT_LT(rel(sleeper_transmissibility(s, w), kp / (kp + kb - 162.0 * w * w)), 1e-14);
  EXPECT_EQ(sleeper_transmissibility(one_layer(), w), cplx(0.0, 0.0));
}

TEST(RailModels, InputErrors) {
  ContinuousTrack t{uic60(), two_layer(), 0.6, RailBeam::timoshenko};
  t.rail.area_m2 = -1;
  EXPECT_THROW(continuous_track_waves(t, 100.0), railnoise::InputError);
  SlabTrack s = reference_slab();
  s.slab_mass_per_m_kg = 0;
  EXPECT_THROW(slab_track_waves(s, 100.0), railnoise::InputError);
  DiscreteTrack d{uic60(), two_layer(), 0.6, 0, LoadPosition::mid_span, 5, {}};
  EXPECT_THROW(discrete_point_receptance(d, 100.0, 0.3), railnoise::InputError);
}
