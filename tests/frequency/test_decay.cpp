// SPDX-License-Identifier: GPL-3.0-or-later
// EN 15461 track decay rate (physics-and-standards.md §1.5) on exponential FRFs and on the analytic
// continuous-support rail, against the closed forms 8.686 |Im k| and the exact energy integral;
// the exponential field helpers.
#include "railnoise/frequency/decay.hpp"

#include "common.hpp"
#include "railnoise/core/error.hpp"
#include "railnoise/frequency/receptance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace railnoise::frequency;
using namespace freqtest;

namespace {
std::vector<double> standard_grid_m(double bay = 0.6) {
  std::vector<double> x;
  for (double g : en15461_standard_grid_bays()) x.push_back(bay * g);
  return x;
}
}  // namespace

TEST(En15461, StandardGridAndDeltaX) {
  const auto g = en15461_standard_grid_bays();
  ASSERT_EQ(g.size(), 29u);
  EXPECT_EQ(g.front(), 0.0);
  EXPECT_EQ(g.back(), 66.0);
  const auto x = standard_grid_m();
  const auto dx = en15461_delta_x(x);
  EXPECT_NEAR(dx[0], 0.5 * 0.15, 1e-12);                  // 0 to halfway to 0.25 bays
  EXPECT_NEAR(dx[1], 0.5 * (0.3 - 0.0), 1e-12);           // halfway to each neighbour
  EXPECT_NEAR(dx[11], 0.5 * (0.6 * 3.5 - 0.6 * 2.5), 1e-12);
  EXPECT_NEAR(dx.back(), 0.6 * (66 - 54), 1e-12);         // symmetric about the last point
  double total = 0.0;
  for (double d : dx) total += d;
  EXPECT_NEAR(total, 0.6 * 66 + 0.5 * 0.6 * 12, 1e-9);
  EXPECT_NEAR(en15461_floor_dB_per_m(x), 4.343 / 39.6, 1e-3);
}

TEST(En15461, PureExponentialDecayGives8686Beta) {
  // |A|^2 = e^{-2 beta x}: the sum approximates int_0^inf e^{-2 beta x} dx = 1/(2 beta); the error
  // is the midpoint/endpoint quadrature on the uneven grid plus the truncation at 39.6 m.
  const auto x = standard_grid_m();
  for (double dr : {0.5, 1.0, 3.0, 10.0, 20.0}) {
    const double beta = beta_from_decay_rate(dr);
    std::vector<double> A2;
    for (double xx : x) A2.push_back(std::exp(-2.0 * beta * xx));
    const double got = en15461_decay_rate_dB_per_m(A2, x);
    // Exact value of the grid sum for this FRF, for the expected quadrature error.
    const auto dx = en15461_delta_x(x);
    double sum = 0.0;
    for (std::size_t n = 0; n < x.size(); ++n) sum += A2[n] * dx[n];
    EXPECT_NEAR(got, 4.343 / sum, 1e-3 * got);
    std::printf("DR %5.1f dB/m -> EN 15461 %.3f dB/m (%+.2f %%)\n", dr, got, 100 * (got / dr - 1));
    // Quadrature error of the 0.15 m steps near x_0, ~ (2 beta h)^2/12, and a 1 % floor.
    const double tol = std::max(0.01, 1.2 * std::pow(2.0 * beta * 0.15, 2) / 12.0);
    EXPECT_NEAR(got / dr, 1.0, tol) << dr;
  }
  EXPECT_NEAR(decay_rate_dB_per_m_from_beta(1.0), 8.686, 1e-3);
}

TEST(En15461, ContinuousRailReproducesTheClosedForms) {
  // Physics-and-standards §1.5 engine check. The point FRF includes the near field, which EN 15461
  // normalises by: the grid sum therefore reproduces the energy-equivalent decay rate
  // 8.686 |u0|^2/(2 int_0^inf |u|^2 dx) (closed form from the wave sum), and, where the
  // propagating wave dominates the integral, 8.686 |Im k| |u(0)|^2/|a_p|^2, with the ratio
  // exactly 2 for the EB rail (alpha(0) = -(1+i)/(4EIk^3), a_p = -i/(4EIk^3)): the near field
  // doubles the point value, so the EN 15461 rate is twice 8.686 |Im k| for an EB rail.
  const auto x = standard_grid_m();
  const double floor2 = 2.0 * en15461_floor_dB_per_m(x);
  for (RailBeam beam : {RailBeam::euler_bernoulli, RailBeam::timoshenko}) {
    const ContinuousTrack t{uic60(), two_layer(), 0.6, beam};
    for (double f : {100., 200., 315., 400., 500., 630., 800., 1000., 1600., 2500., 4000.}) {
      const WaveSum ws = continuous_track_waves(t, omega(f));
      std::vector<double> A2;
      for (double xx : x) A2.push_back(omega(f) * omega(f) * std::norm(ws.receptance(xx)));  // mobility
      const double dr = en15461_decay_rate_dB_per_m(A2, x);
      ASSERT_GT(dr, floor2);
      const double dr_energy = decay_rate_dB_per_m_from_beta(ws.energy_decay_per_m());
      const double dr_wave = decay_rate_dB_per_m_from_beta(ws.propagating_decay_per_m());
      const double near = std::norm(ws.receptance(0.0)) / std::norm(ws.amplitudes[ws.propagating_index()]);
      std::printf("%s %5.0f Hz: EN 15461 %.3f, energy %.3f, 8.686|Im k| %.3f (x |u0/a_p|^2 = %.3f: %.3f)\n",
                  beam == RailBeam::timoshenko ? "Timo" : "EB  ", f, dr, dr_energy, dr_wave, near, dr_wave * near);
      EXPECT_NEAR(dr / dr_energy, 1.0, 0.02) << f;  // grid truncation
      if (beam == RailBeam::euler_bernoulli) {
        EXPECT_NEAR(near, 2.0, 1e-9);
        // EB closed form written out: 8.686 |Im k| with k^4 = (m w^2 - s)/EI.
        const cplx s = railnoise::track::analytic::continuous_foundation_stiffness(t.support, 0.6, omega(f));
        const cplx EI = t.rail.youngs_modulus_Pa * t.rail.second_moment_m4 * cplx(1.0, t.rail.loss_factor);
        const cplx k = eb_root_by_enumeration((t.rail.mass_per_length() * omega(f) * omega(f) - s) / EI);
        EXPECT_NEAR(dr_wave, 8.686 * std::abs(k.imag()), 1e-3 * dr_wave);
        // Propagating region (|Im k| << Re k, above ~1 kHz here): EN 15461 = 2 x 8.686 |Im k|.
        if (f >= 1000.0) {
          EXPECT_NEAR(dr / (2.0 * dr_wave), 1.0, 0.08) << f;
        }
      } else if (f >= 2500.0) {
        // Timoshenko rail: the near field fades at high frequency and EN 15461 ~ 8.686 |Im k_p|.
        EXPECT_NEAR(dr / dr_wave, 1.0, 0.05) << f;
      }
    }
  }
}

TEST(En15461, InputErrors) {
  const std::vector<double> x{0.0, 0.5, 0.4};
  EXPECT_THROW(en15461_delta_x(x), railnoise::InputError);
  const std::vector<double> ok{0.0, 0.5};
  const std::vector<double> bad{0.0, 1.0};
  EXPECT_THROW(en15461_decay_rate_dB_per_m(bad, ok), railnoise::InputError);
  const std::vector<double> one{1.0};
  EXPECT_THROW(en15461_decay_rate_dB_per_m(one, ok), railnoise::InputError);
}

TEST(Field, PassbyAverageOfTheExponentialField) {
  const double beta = 0.3, V = 30.0, T = 0.5;
  for (double x : {-5.0, 0.0, 3.0, 7.5, 20.0}) {
    // Numerical time average (midpoint rule, fine).
    const int n = 200000;
    double s = 0.0;
    for (int k = 0; k < n; ++k) s += field_factor(beta, x, 1.0 + V * (k + 0.5) * T / n);
    EXPECT_NEAR(passby_field_factor(beta, x, 1.0, V, T), s / n, 1e-8) << x;
  }
  EXPECT_DOUBLE_EQ(passby_field_factor(beta, 2.0, 1.0, V, 0.0), std::exp(-2.0 * beta));
}

TEST(Field, TributaryLengthsMirrorTheVibrationField) {
  const auto dx = tributary_lengths({0.0, 1.0, 3.0});
  EXPECT_DOUBLE_EQ(dx[0], 1.0);
  EXPECT_DOUBLE_EQ(dx[1], 1.5);
  EXPECT_DOUBLE_EQ(dx[2], 2.0);
  EXPECT_THROW(tributary_lengths({0.0, 0.0}), railnoise::InputError);
}
