// SPDX-License-Identifier: GPL-3.0-or-later
// Analytic track references (railnoise/track/analytic.hpp) against closed forms and the numbers of
// /work/shared/reference/physics-and-standards.md §3. Self-contained: only analytic.hpp is used.
#include "railnoise/track/analytic.hpp"

#include "railnoise/core/error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

using namespace railnoise::track::analytic;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr cplx kI{0.0, 1.0};

// §3.4 rail: E = 210 GPa, I = 3.0383e-5 m^4, m = 60.2 kg/m, kappa = 0.4; G = 81 GPa and
// rho = 7850 kg/m^3 reproduce the reference's Timoshenko numbers (see PinnedPinnedTimoshenko).
BeamProperties uic60() {
  BeamProperties b;
  b.youngs_modulus_Pa = 210e9;
  b.shear_modulus_Pa = 81e9;
  b.density_kg_per_m3 = 7850;
  b.area_m2 = 60.2 / 7850;
  b.second_moment_m4 = 3.0383e-5;
  b.shear_coefficient = 0.4;
  b.loss_factor = 0.0;
  return b;
}

// Reference §3.6, rolland test track: pad 300 MN/m (eta 0.25), sleeper 162 kg per rail seat,
// ballast 50 MN/m (eta 1.0).
SupportProperties rolland_support() {
  SupportProperties s;
  s.pad_stiffness_N_per_m = 300e6;
  s.pad_loss_factor = 0.25;
  s.sleeper_mass_kg = 162;
  s.ballast_stiffness_N_per_m = 50e6;
  s.ballast_loss_factor = 1.0;
  return s;
}

SupportProperties pad_only(double k, double eta) {
  SupportProperties s;
  s.pad_stiffness_N_per_m = k;
  s.pad_loss_factor = eta;
  s.single_layer = true;
  return s;
}

std::vector<double> supports_at(double spacing, int count_each_side) {
  std::vector<double> x;
  for (int n = -count_each_side; n <= count_each_side; ++n) x.push_back(n * spacing);
  return x;
}

double rel(cplx a, cplx b) { return std::abs(a - b) / std::abs(b); }

double w_of(double f_Hz) { return 2 * kPi * f_Hz; }

}  // namespace

// ---- Support stiffness --------------------------------------------------------------------------

TEST(AnalyticSupport, DynamicStiffness) {
  SupportProperties s = rolland_support();
  const double w = w_of(200);
  const cplx kp = 300e6 * cplx(1, 0.25), kb = 50e6 * cplx(1, 1.0);
  const cplx series = 1.0 / (1.0 / kp + 1.0 / (kb - 162.0 * w * w));
  EXPECT_LT(rel(support_dynamic_stiffness(s, w), series), 1e-14);
  // Static: pad and ballast in series.
  EXPECT_LT(rel(support_dynamic_stiffness(s, 0.0), 1.0 / (1.0 / kp + 1.0 / kb)), 1e-14);
  // Viscous dashpots enter as i w c.
  s.pad_loss_factor = 0;
  s.ballast_loss_factor = 0;
  s.pad_damping_N_s_per_m = 20e3;
  s.ballast_damping_N_s_per_m = 60e3;
  const cplx kpv = 300e6 + kI * w * 20e3, kbv = 50e6 + kI * w * 60e3;
  EXPECT_LT(rel(support_dynamic_stiffness(s, w), kpv * (kbv - 162 * w * w) / (kpv + kbv - 162 * w * w)),
            1e-14);
  // Single layer: the pad alone, also when sleeper mass and ballast are both zero.
  s.single_layer = true;
  EXPECT_EQ(support_dynamic_stiffness(s, w), kpv);
  s.single_layer = false;
  s.sleeper_mass_kg = 0;
  s.ballast_stiffness_N_per_m = 0;
  s.ballast_damping_N_s_per_m = 0;
  EXPECT_EQ(support_dynamic_stiffness(s, w), kpv);
  // Smearing over the spacing.
  EXPECT_LT(rel(continuous_foundation_stiffness(rolland_support(), 0.6, w),
                support_dynamic_stiffness(rolland_support(), w) / 0.6),
            1e-15);
}

// ---- Euler-Bernoulli rail on a continuous foundation ---------------------------------------------

TEST(AnalyticEB, StaticLimitAndWinkler) {
  const BeamProperties b = uic60();
  const double EI = b.youngs_modulus_Pa * b.second_moment_m4;
  const double s = 300e6 / 0.6;  // N/m^2
  const double beta = std::pow(s / (4 * EI), 0.25);
  const double alpha0 = 1.0 / (8 * EI * beta * beta * beta);
  // Exactly static and as omega -> 0.
  const cplx a0 = eb_receptance(b, s, 0.0, 0.0);
  EXPECT_NEAR(a0.real(), alpha0, 1e-13 * alpha0);
  EXPECT_NEAR(a0.imag(), 0.0, 1e-13 * alpha0);
  EXPECT_NEAR(a0.real(), std::sqrt(2.0) / (4 * std::pow(EI, 0.25) * std::pow(s, 0.75)), 1e-13 * alpha0);
  const cplx a_small = eb_receptance(b, s, w_of(0.01), 0.0);
  EXPECT_LT(rel(a_small, alpha0), 1e-8);
  // Winkler w0 = P beta/(2k) and the classical deflection line
  // w(x) = (P beta/(2k)) e^{-beta x}(cos beta x + sin beta x) (Hetenyi 1946).
  const double P = 100e3;
  EXPECT_NEAR(winkler_static_deflection_m(b, s, P), P * alpha0, 1e-13 * P * alpha0);
  for (double x : {0.25, 0.7, 1.3, 2.9, -1.1}) {
    const double bx = beta * std::abs(x);
    const double w = P * beta / (2 * s) * std::exp(-bx) * (std::cos(bx) + std::sin(bx));
    const cplx a = eb_receptance(b, s, 0.0, x);
    EXPECT_NEAR(P * a.real(), w, 1e-12 * P * alpha0) << x;
    EXPECT_NEAR(a.imag(), 0.0, 1e-13 * alpha0) << x;
  }
}

TEST(AnalyticEB, WavenumberBranchAndDispersion) {
  const BeamProperties b = uic60();
  const double EI = b.youngs_modulus_Pa * b.second_moment_m4, m = b.mass_per_length();
  const double s = 300e6 / 0.6;
  const double f_cut_on = std::sqrt(s / m) / (2 * kPi);
  for (double f : {50.0, 300.0, 1000.0, 5000.0}) {
    for (double eta : {0.0, 0.2}) {
      const cplx sf = s * cplx(1, eta);
      const cplx k = eb_wavenumber(b, sf, w_of(f));
      const cplx k4 = (m * w_of(f) * w_of(f) - sf) / EI;
      EXPECT_LT(std::abs(k * k * k * k - k4), 1e-12 * std::abs(k4)) << f;
      EXPECT_GT(k.real(), 0.0) << f;
      EXPECT_LE(k.imag(), 0.0) << f;
      if (eta == 0.0 && f < f_cut_on) EXPECT_NEAR(std::arg(k), -kPi / 4, 1e-14) << f;
      if (eta == 0.0 && f > f_cut_on) EXPECT_EQ(k.imag(), 0.0) << f;
    }
  }
}

TEST(AnalyticEB, DecayRate) {
  const BeamProperties b = uic60();
  const cplx s = (300e6 / 0.6) * cplx(1, 0.25);
  const double f_cut_on = std::sqrt(300e6 / 0.6 / b.mass_per_length()) / (2 * kPi);  // 458 Hz
  std::printf("EB decay rate (s = 500 MN/m^2, eta = 0.25, cut-on %.0f Hz):\n", f_cut_on);
  for (double f : {100.0, 500.0, 1000.0, 2000.0}) {
    const double w = w_of(f);
    const cplx k = eb_wavenumber(b, s, w);
    const double dr = eb_decay_rate_dB_per_m(b, s, w);
    EXPECT_NEAR(dr, 8.685889638065037 * std::abs(k.imag()), 1e-12 * dr);
    // Far-field slope of 20 lg|alpha(x)|: the near field e^{-kx} is gone by x = 30/Re k. Above
    // cut-on Re k >> |Im k|, so only the propagating wave is left.
    const double x1 = 30.0 / k.real(), x2 = x1 + 2.0;
    const double slope = 20 * std::log10(std::abs(eb_receptance(b, s, w, x1)) /
                                         std::abs(eb_receptance(b, s, w, x2))) /
                         (x2 - x1);
    if (f > f_cut_on) EXPECT_NEAR(slope, dr, 1e-6 * dr) << f;
    // EN 15461 estimator DR = 4.343 / sum_n |A(x_n)/A(x_0)|^2 dx_n on a dense long grid, once with
    // the reference point x_0 beyond the near field (gives the wave decay) and once with x_0 at
    // the load (the near field doubles |A(0)|^2: DR -> 2 x 8.686|Im k| at high frequency).
    auto en_decay = [&](double x0) {
      const double dx = 0.002, L = x0 + 40.0 / std::max(std::abs(k.imag()), 1e-3);
      const double a0 = std::norm(eb_receptance(b, s, w, x0));
      double sum = 0.5 * dx;  // trapezium, first point
      for (double x = x0 + dx; x < L; x += dx) sum += std::norm(eb_receptance(b, s, w, x)) / a0 * dx;
      return 10.0 / std::numbers::ln10 / sum;
    };
    const double dr_far = en_decay(x1), dr_point = en_decay(0.0);
    std::printf("  f = %5.0f Hz: 8.686|Im k| = %7.4f dB/m, far-field slope = %7.4f, EN sum from "
                "x0 = %.1f m: %7.4f (%+.3f %%), EN sum from the load: %7.4f (x %.3f)\n",
                f, dr, slope, x1, dr_far, 100 * (dr_far / dr - 1), dr_point, dr_point / dr);
    if (f > f_cut_on) {
      EXPECT_NEAR(dr_far, dr, 2e-3 * dr) << f;
      if (f >= 2000) EXPECT_NEAR(dr_point / dr, 2.0, 0.05) << f;
    }
  }
}

TEST(AnalyticEB, PassiveAndReciprocalPointReceptance) {
  const BeamProperties b = uic60();
  for (double f = 20; f < 5000; f *= 1.3) {
    const cplx s = continuous_foundation_stiffness(rolland_support(), 0.6, w_of(f));
    const cplx a = eb_receptance(b, s, w_of(f), 0.0);
    EXPECT_LT(a.imag(), 0.0) << f;  // Re(mobility) = -w Im(alpha) > 0: power flows into the track
  }
}

// ---- Timoshenko free rail ------------------------------------------------------------------------

// Checks that g(x) is the Green's function of the free Timoshenko beam: each wave satisfies the
// dispersion relation, the rotation psi is odd (psi(0) = 0), and the shear force jumps by the load,
// kGA (w'(0+) - w'(0-)) = -F, i.e. w'(0+) = -1/(2 kGA). These three conditions fix F_p, F_d.
void check_green_function(const BeamProperties& b, double f, const char* label) {
  const double w = w_of(f);
  const TimoshenkoFreeWaves fw = timoshenko_free_waves(b, w);
  const cplx loss(1.0, b.loss_factor);
  const cplx EI = b.youngs_modulus_Pa * loss * b.second_moment_m4;
  const cplx kGA = b.shear_coefficient * b.shear_modulus_Pa * loss * b.area_m2;
  const double m = b.mass_per_length(), rhoI = b.density_kg_per_m3 * b.second_moment_m4;
  // Dispersion (Timoshenko): EI kGA k^4 - (kGA rhoI + m EI) w^2 k^2 - m w^2 (kGA - rhoI w^2) = 0.
  auto disp = [&](cplx k) {
    return EI * kGA * k * k * k * k - (kGA * rhoI + m * EI) * w * w * k * k -
           m * w * w * (kGA - rhoI * w * w);
  };
  const double scale = std::abs(m * w * w * kGA);
  EXPECT_LT(std::abs(disp(fw.kp)), 1e-9 * scale) << label << " " << f;
  EXPECT_LT(std::abs(disp(fw.kd)), 1e-9 * scale) << label << " " << f;
  EXPECT_LE(fw.kp.imag(), 0.0) << label << " " << f;
  EXPECT_LE(fw.kd.imag(), 0.0) << label << " " << f;
  // psi for a wave e^{-ikx}: from -rho I w^2 psi - EI psi'' - kGA (w' - psi) = 0,
  // psi = -i k kGA W / (kGA - rho I w^2 + EI k^2).
  auto psi = [&](cplx k, cplx W) { return -kI * k * kGA * W / (kGA - rhoI * w * w + EI * k * k); };
  const cplx psi0 = psi(fw.kp, fw.Fp) + psi(fw.kd, fw.Fd);
  const cplx slope0 = -kI * fw.kp * fw.Fp - kI * fw.kd * fw.Fd;
  const double ref = 1.0 / (2.0 * std::abs(kGA));
  EXPECT_LT(std::abs(psi0), 1e-9 * ref) << label << " " << f;
  EXPECT_LT(std::abs(slope0 + 1.0 / (2.0 * kGA)), 1e-9 * ref) << label << " " << f;
  // Outgoing: no wave grows with distance; the propagating one has Re k > 0.
  EXPECT_GT(fw.kp.real(), 0.0) << label << " " << f;
}

TEST(AnalyticTimoshenko, FreeRailGreenFunction) {
  BeamProperties b = uic60();
  const double f_cut = std::sqrt(b.shear_coefficient * b.shear_modulus_Pa * b.area_m2 /
                                 (b.density_kg_per_m3 * b.second_moment_m4)) /
                       (2 * kPi);
  std::printf("Timoshenko second-branch cut-off: %.1f Hz\n", f_cut);
  for (double f : {10.0, 300.0, 1068.0, 4000.0, 0.99 * f_cut, 1.01 * f_cut, 8000.0, 12000.0}) {
    b.loss_factor = 0.0;
    check_green_function(b, f, "lossless");
    const TimoshenkoFreeWaves lossless = timoshenko_free_waves(b, w_of(f));
    if (f < f_cut) {
      EXPECT_EQ(lossless.kd.real(), 0.0) << f;  // pure near field
      EXPECT_LT(lossless.kd.imag(), 0.0) << f;
    } else {
      EXPECT_EQ(lossless.kd.imag(), 0.0) << f;  // second propagating wave, outgoing
      EXPECT_GT(lossless.kd.real(), 0.0) << f;
    }
    b.loss_factor = 0.02;
    check_green_function(b, f, "eta=0.02");
    // The lossless branch is the limit of vanishing damping.
    b.loss_factor = 1e-9;
    const TimoshenkoFreeWaves tiny = timoshenko_free_waves(b, w_of(f));
    EXPECT_LT(rel(tiny.kp, lossless.kp), 1e-7) << f;
    EXPECT_LT(rel(tiny.kd, lossless.kd), 1e-6) << f;
    EXPECT_LT(rel(tiny.Fd, lossless.Fd), 1e-6) << f;
    EXPECT_LT(std::abs(timoshenko_free_receptance(tiny, 0.45) -
                       timoshenko_free_receptance(lossless, 0.45)),
              1e-6 * std::abs(timoshenko_free_receptance(lossless, 0.0)))
        << f;
  }
}

TEST(AnalyticTimoshenko, FreeWavesTendToEulerBernoulli) {
  // Scale A by lambda and rho by 1/lambda: m = rho A stays, kGA ~ lambda -> inf and the rotary
  // inertia rho I ~ 1/lambda -> 0, so the Timoshenko beam becomes the EB beam.
  const BeamProperties base = uic60();
  const double EI = base.youngs_modulus_Pa * base.second_moment_m4, m = base.mass_per_length();
  std::printf("Timoshenko -> EB as kGA -> inf (f = 1000 Hz):\n");
  double previous = 1.0;
  for (double lambda : {1.0, 1e2, 1e4, 1e6}) {
    BeamProperties b = base;
    b.area_m2 *= lambda;
    b.density_kg_per_m3 /= lambda;
    const double w = w_of(1000);
    const TimoshenkoFreeWaves fw = timoshenko_free_waves(b, w);
    const double kb = std::pow(m * w * w / EI, 0.25);
    const double e_kp = std::abs(fw.kp - kb) / kb, e_kd = std::abs(fw.kd + kI * kb) / kb;
    const cplx Fp_eb = -kI / (4 * EI * kb * kb * kb), Fd_eb = -1.0 / (4 * EI * kb * kb * kb);
    double e_g = 0.0;
    for (double x : {0.0, 0.3, 1.0, 3.0}) {
      const cplx g_eb = eb_receptance(b, 0.0, w, x);
      e_g = std::max(e_g, std::abs(timoshenko_free_receptance(fw, x) - g_eb) / std::abs(Fd_eb));
    }
    std::printf("  lambda = %7.0e: |kp/k_EB - 1| = %.2e, |kd/(-i k_EB) - 1| = %.2e, "
                "|Fp/Fp_EB - 1| = %.2e, max|g - g_EB|/|alpha_EB(0)| = %.2e\n",
                lambda, e_kp, e_kd, rel(fw.Fp, Fp_eb), e_g);
    EXPECT_LT(e_kp, previous) << lambda;
    previous = e_kp;
    if (lambda >= 1e6) {
      EXPECT_LT(e_kp, 1e-5);
      EXPECT_LT(e_kd, 1e-5);
      EXPECT_LT(rel(fw.Fp, Fp_eb), 1e-5);
      EXPECT_LT(rel(fw.Fd, Fd_eb), 1e-5);
      EXPECT_LT(e_g, 1e-5);
    }
  }
}

// ---- Timoshenko rail on discrete supports --------------------------------------------------------

TEST(AnalyticDiscrete, NoSupportsIsTheFreeRail) {
  const BeamProperties b = uic60();
  const std::vector<double> xr{-0.7, 0.0, 0.2, 1.5};
  const auto r = timoshenko_discrete_receptance(b, {}, {pad_only(1e8, 0.1)}, w_of(500), 0.1, xr);
  const TimoshenkoFreeWaves fw = timoshenko_free_waves(b, w_of(500));
  for (std::size_t i = 0; i < xr.size(); ++i)
    EXPECT_EQ(r[i], timoshenko_free_receptance(fw, xr[i] - 0.1));
}

TEST(AnalyticDiscrete, Reciprocity) {
  // Irregular spacing and mixed supports; force and response points off the supports.
  BeamProperties b = uic60();
  b.loss_factor = 0.02;
  std::vector<double> xs;
  std::vector<SupportProperties> sp;
  double x = -12.0;
  for (int n = 0; x < 12.0; ++n) {
    xs.push_back(x);
    SupportProperties s = rolland_support();
    s.pad_stiffness_N_per_m *= 1.0 + 0.3 * std::sin(1.7 * n);
    s.sleeper_mass_kg *= 1.0 + 0.2 * std::cos(0.9 * n);
    if (n % 7 == 3) s.single_layer = true;
    sp.push_back(s);
    x += 0.6 + 0.08 * std::sin(2.3 * n);
  }
  double worst = 0.0;
  for (double f : {80.0, 450.0, 1050.0, 3000.0, 7000.0}) {
    const double x1 = 0.13, x2 = 1.91;
    const cplx a12 = timoshenko_discrete_receptance(b, xs, sp, w_of(f), x2, {x1})[0];
    const cplx a21 = timoshenko_discrete_receptance(b, xs, sp, w_of(f), x1, {x2})[0];
    worst = std::max(worst, rel(a12, a21));
    EXPECT_LT(rel(a12, a21), 1e-9) << f;
  }
  std::printf("discrete model reciprocity: max |a12 - a21|/|a21| = %.2e\n", worst);
}

TEST(AnalyticDiscrete, PassiveAndStaticEquilibrium) {
  BeamProperties b = uic60();
  b.loss_factor = 0.02;
  const auto xs = supports_at(0.6, 60);
  const std::vector<SupportProperties> sp{rolland_support()};
  for (double f : {30.0, 200.0, 900.0, 1070.0, 2500.0, 6000.0}) {
    const cplx a = timoshenko_discrete_receptance(b, xs, sp, w_of(f), 0.3, {0.3})[0];
    EXPECT_LT(a.imag(), 0.0) << f;
  }
  // At 0.5 Hz the support reactions carry the load: sum K_n u_n = F = 1.
  const double w = w_of(0.5);
  const auto u = timoshenko_discrete_receptance(b, xs, sp, w, 0.3, xs);
  cplx total = 0.0;
  for (std::size_t n = 0; n < xs.size(); ++n) total += support_dynamic_stiffness(sp[0], w) * u[n];
  std::printf("support reactions at 0.5 Hz: sum = %.8f %+.2ei\n", total.real(), total.imag());
  EXPECT_LT(std::abs(total - 1.0), 1e-4);
}

TEST(AnalyticDiscrete, TendsToContinuousEBForCloseSoftSupports) {
  // Supports of the same smeared stiffness s = 100 MN/m^2 (beta^-1 = 0.71 m) at spacing d, 50 Hz.
  // (1) An EB-like rail (A x 1e4, rho / 1e4: kGA -> inf, no rotary inertia) on discrete supports
  //     converges to the EB rail on the continuous foundation as d -> 0.
  // (2) The real UIC60 Timoshenko rail differs from EB by its shear flexibility, of relative size
  //     ~ EI beta^2/kGA; quantified here for s = 100 and 10 MN/m^2.
  const BeamProperties real = uic60();
  BeamProperties eb_like = real;
  eb_like.area_m2 *= 1e4;
  eb_like.density_kg_per_m3 /= 1e4;
  const double w = w_of(50);
  std::printf("discrete Timoshenko vs continuous EB at 50 Hz (relative errors):\n");
  double previous = 1.0;
  for (double s_smeared : {100e6, 10e6}) {
    for (double d : {0.6, 0.3, 0.1, 0.05}) {
      SupportProperties sp = pad_only(s_smeared * d, 0.2);
      const auto xs = supports_at(d, static_cast<int>(std::ceil(25.0 / d)));
      const cplx s = continuous_foundation_stiffness(sp, d, w);
      const cplx eb0 = eb_receptance(real, s, w, 0.0), eb1 = eb_receptance(real, s, w, 1.0);
      double err_eb = 0.0, err_real = 0.0;
      for (const BeamProperties* b : {static_cast<const BeamProperties*>(&eb_like), &real}) {
        const cplx on = timoshenko_discrete_receptance(*b, xs, {sp}, w, 0.0, {0.0})[0];
        const cplx mid = timoshenko_discrete_receptance(*b, xs, {sp}, w, 0.5 * d, {0.5 * d})[0];
        const cplx tr = timoshenko_discrete_receptance(*b, xs, {sp}, w, 0.0, {1.0})[0];
        (b == &real ? err_real : err_eb) = std::max({rel(on, eb0), rel(mid, eb0), rel(tr, eb1)});
      }
      std::printf("  s = %3.0f MN/m^2, d = %.2f m: EB-like rail %.2e, UIC60 Timoshenko rail %.2e\n",
                  s_smeared * 1e-6, d, err_eb, err_real);
      if (s_smeared == 100e6) {
        EXPECT_LT(err_eb, previous) << d;  // converges as the spacing shrinks
        previous = err_eb;
        if (d <= 0.1) EXPECT_LT(err_eb, 2e-3) << d;
      }
      if (s_smeared == 10e6 && d <= 0.1) EXPECT_LT(err_real, 0.02) << d;
    }
  }
}

// ---- Pinned-pinned frequencies --------------------------------------------------------------------

TEST(AnalyticPinnedPinned, EulerBernoulli) {
  BeamProperties b = uic60();
  const double f = pinned_pinned_frequency_eb_Hz(b, 0.6);
  std::printf("EB pinned-pinned: %.3f Hz (reference 1420.5)\n", f);
  EXPECT_NEAR(f, 1420.5, 0.05);
  // Independent of how m splits into rho and A.
  b.density_kg_per_m3 = 7800;
  b.area_m2 = 60.2 / 7800;
  EXPECT_NEAR(pinned_pinned_frequency_eb_Hz(b, 0.6), f, 1e-9 * f);
}

TEST(AnalyticPinnedPinned, Timoshenko) {
  BeamProperties b = uic60();  // G = 81 GPa, rho = 7850
  struct Case {
    double kappa, f_ref;
  };
  for (const Case c : {Case{0.4, 1067.9}, Case{0.393, 1064.3}, Case{0.34, 1033.5}}) {
    b.shear_coefficient = c.kappa;
    const double f = pinned_pinned_frequency_timoshenko_Hz(b, 0.6);
    std::printf("Timoshenko pinned-pinned, G = 81 GPa, rho = 7850, kappa = %.3f: %.3f Hz "
                "(reference %.1f)\n",
                c.kappa, f, c.f_ref);
    EXPECT_NEAR(f, c.f_ref, 0.05);
    // Consistent with the free-wave solver: at w_pp the propagating wavenumber is pi/L.
    b.loss_factor = 0.0;
    const TimoshenkoFreeWaves fw = timoshenko_free_waves(b, w_of(f));
    EXPECT_NEAR(fw.kp.real(), kPi / 0.6, 1e-9 * kPi / 0.6);
  }
  // With nu = 0.3 (G = E/2.6): which density reproduces 1067.9 Hz?
  b.shear_coefficient = 0.4;
  b.shear_modulus_Pa = 210e9 / 2.6;
  for (double rho : {7850.0, 7800.0}) {
    b.density_kg_per_m3 = rho;
    b.area_m2 = 60.2 / rho;
    const double f = pinned_pinned_frequency_timoshenko_Hz(b, 0.6);
    std::printf("Timoshenko pinned-pinned, G = E/2.6, rho = %.0f: %.3f Hz (%+.3f %% vs 1067.9)\n",
                rho, f, 100 * (f / 1067.9 - 1));
    EXPECT_NEAR(f, 1067.9, 1e-3 * 1067.9);
  }
}

TEST(AnalyticPinnedPinned, MidSpanPeakOfTheDiscreteModel) {
  // Rail on 0.6 m bays, load and response at mid-span: the receptance peak near the pinned-pinned
  // frequency (reference §3.4: 1068-1070 Hz for the discrete model).
  BeamProperties b = uic60();
  b.loss_factor = 0.02;
  const auto xs = supports_at(0.6, 60);
  const std::vector<SupportProperties> sp{rolland_support()};
  const double f_pp = pinned_pinned_frequency_timoshenko_Hz(b, 0.6);
  auto mag = [&](double f) {
    return std::abs(timoshenko_discrete_receptance(b, xs, sp, w_of(f), 0.3, {0.3})[0]);
  };
  double f_best = 0, a_best = 0;
  for (double f = 950; f <= 1250; f += 2) {
    const double a = mag(f);
    if (a > a_best) {
      a_best = a;
      f_best = f;
    }
  }
  // Refine by golden-section search around the coarse maximum.
  double lo = f_best - 2, hi = f_best + 2;
  for (int it = 0; it < 40; ++it) {
    const double m1 = hi - 0.618034 * (hi - lo), m2 = lo + 0.618034 * (hi - lo);
    if (mag(m1) < mag(m2))
      lo = m1;
    else
      hi = m2;
  }
  const double f_peak = 0.5 * (lo + hi);
  // At the support the pinned-pinned mode has a node: the on-support receptance has a minimum.
  double f_min = 0, a_min = 1e300;
  for (double f = 950; f <= 1250; f += 2) {
    const double a = std::abs(timoshenko_discrete_receptance(b, xs, sp, w_of(f), 0.0, {0.0})[0]);
    if (a < a_min) {
      a_min = a;
      f_min = f;
    }
  }
  std::printf("discrete model: mid-span peak %.2f Hz, on-support minimum ~%.0f Hz, Timoshenko "
              "pinned-pinned %.2f Hz (peak %+.2f %%)\n",
              f_peak, f_min, f_pp, 100 * (f_peak / f_pp - 1));
  EXPECT_NEAR(f_peak, f_pp, 0.01 * f_pp);
  // The on-support dip is not a reference value; it sits a few per cent above the peak.
  EXPECT_GT(f_min, f_peak);
  EXPECT_LT(f_min, 1.05 * f_pp);
  // EB would put it some 350 Hz higher.
  EXPECT_GT(pinned_pinned_frequency_eb_Hz(b, 0.6) - f_peak, 300.0);
}

// ---- Input checks -----------------------------------------------------------------------------------

TEST(AnalyticInputs, Errors) {
  BeamProperties b = uic60();
  EXPECT_THROW(timoshenko_free_waves(b, 0.0), railnoise::InputError);
  EXPECT_THROW(timoshenko_free_waves(b, -1.0), railnoise::InputError);
  EXPECT_THROW(eb_receptance(b, 0.0, 0.0, 0.0), railnoise::NumericalError);  // free rail, static
  EXPECT_THROW(pinned_pinned_frequency_eb_Hz(b, 0.0), railnoise::InputError);
  EXPECT_THROW(continuous_foundation_stiffness(rolland_support(), -0.6, 1.0), railnoise::InputError);
  EXPECT_THROW(timoshenko_discrete_receptance(b, {0.0, 0.6, 1.2},
                                              {rolland_support(), rolland_support()}, 100.0, 0.0,
                                              {0.0}),
               railnoise::InputError);
  b.shear_coefficient = 0.0;
  EXPECT_THROW(timoshenko_free_waves(b, 100.0), railnoise::InputError);
  b = uic60();
  b.second_moment_m4 = -1.0;
  EXPECT_THROW(eb_receptance(b, 1e8, 100.0, 0.0), railnoise::InputError);
  EXPECT_THROW(winkler_static_deflection_m(uic60(), 0.0, 1.0), railnoise::InputError);
}
