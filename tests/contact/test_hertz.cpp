// SPDX-License-Identifier: GPL-3.0-or-later
// Exact elliptic Hertz constants against /work/shared/reference/physics-and-standards.md §4.2,
// the circular Hertz solution, and the defining equations.
#include "railnoise/contact/hertz.hpp"

#include "railnoise/core/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

using namespace railnoise::contact;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

HertzConstants reference_constants() {
  ContactRadii r;  // defaults: R_w = 0.46 m, rail crown 0.30 m, both straight the other way
  ElasticMaterial steel;  // 210 GPa, 0.3
  return hertz_constants(r, steel, steel);
}

// B/A from Johnson eq. 4.39 evaluated directly with the standard library.
double ratio_from_e2(double e2) {
  const double K = std::comp_ellint_1(std::sqrt(e2));
  const double E = std::comp_ellint_2(std::sqrt(e2));
  return (E / (1.0 - e2) - K) / (K - E);
}

}  // namespace

TEST(Hertz, ReferenceConstantsForUic60AndA920mmWheel) {
  const HertzConstants h = reference_constants();
  const double rel_CH = h.C_H / 9.41e10 - 1.0;
  std::printf("C_H = %.6e N/m^1.5 (reference 9.41e10: %+.3f %%; 9.4125e10: %+.4f %%)\n", h.C_H,
              100 * rel_CH, 100 * (h.C_H / 9.4125e10 - 1.0));
  EXPECT_LT(std::abs(rel_CH), 1e-3);                 // brief: < 0.1 %
  EXPECT_NEAR(h.C_H, 9.4125e10, 0.0001e10);          // printed 5 significant digits
  EXPECT_NEAR(h.B / h.A, 1.5333, 0.00005);
  EXPECT_NEAR(h.eccentricity_squared, 0.434162, 0.0000005);
  EXPECT_NEAR(std::sqrt(1.0 - h.eccentricity_squared), 0.75222, 0.000005);
  EXPECT_NEAR(h.K, 1.80198, 0.000005);
  EXPECT_NEAR(h.E, 1.38308, 0.000005);
  EXPECT_NEAR(h.effective_modulus_Pa, 115.38e9, 0.005e9);
  EXPECT_DOUBLE_EQ(h.effective_modulus_Pa, 210e9 / (2.0 * (1.0 - 0.09)));
  EXPECT_DOUBLE_EQ(h.A, 0.5 / 0.46);
  EXPECT_DOUBLE_EQ(h.B, 0.5 / 0.30);
  EXPECT_TRUE(h.semi_axis_a_along_rolling);
  // The eccentricity satisfies Johnson eq. 4.39 to rounding.
  EXPECT_NEAR(ratio_from_e2(h.eccentricity_squared), h.B / h.A, 1e-12);
  EXPECT_NEAR(h.K_minus_E_over_e2, (h.K - h.E) / h.eccentricity_squared, 1e-14);
}

TEST(Hertz, PatchTableFromReference) {
  const HertzConstants h = reference_constants();
  struct Row {
    double P_kN, a_mm, b_mm, delta_um, p0_MPa, kH;
  };
  const Row rows[] = {{25, 4.512, 3.394, 41.32, 780, 9.08e8},
                      {50, 5.684, 4.276, 65.59, 982, 1.14e9},
                      {75, 6.507, 4.895, 85.95, 1124, 1.31e9},
                      {100, 7.162, 5.387, 104.12, 1238, 1.44e9},
                      {125, 7.715, 5.803, 120.82, 1333, 1.55e9}};
  for (const Row& r : rows) {
    const HertzPatch p = hertz_patch(h, r.P_kN * 1e3);
    std::printf("P = %5.0f kN: a = %.4f mm, b = %.4f mm, delta = %.3f um, p0 = %.1f MPa, "
                "k_H = %.4e N/m\n",
                r.P_kN, p.semi_axis_rolling_m * 1e3, p.semi_axis_lateral_m * 1e3,
                p.approach_m * 1e6, p.max_pressure_Pa * 1e-6, p.linear_stiffness_N_per_m);
    // Tolerances: half a unit in the last printed digit (plus rounding slack).
    EXPECT_NEAR(p.semi_axis_rolling_m * 1e3, r.a_mm, 0.0006) << r.P_kN;
    EXPECT_NEAR(p.semi_axis_lateral_m * 1e3, r.b_mm, 0.0006) << r.P_kN;
    EXPECT_NEAR(p.approach_m * 1e6, r.delta_um, 0.006) << r.P_kN;
    EXPECT_NEAR(p.max_pressure_Pa * 1e-6, r.p0_MPa, 0.6) << r.P_kN;
    EXPECT_NEAR(p.linear_stiffness_N_per_m, r.kH, 0.006 * r.kH) << r.P_kN;
    // Internal consistency: P = C_H delta^1.5, k_H = 1.5 P/delta, p0 = 3P/(2 pi a b).
    const double P = r.P_kN * 1e3;
    EXPECT_NEAR(h.C_H * std::pow(p.approach_m, 1.5), P, 1e-10 * P);
    EXPECT_NEAR(p.linear_stiffness_N_per_m, 1.5 * P / p.approach_m, 1e-10 * p.linear_stiffness_N_per_m);
  }
  // Contact-patch lengths quoted in §4.2: 2a = 11.4 mm at 50 kN and 14.3 mm at 100 kN.
  EXPECT_NEAR(2e3 * hertz_patch(h, 50e3).semi_axis_rolling_m, 11.4, 0.05);
  EXPECT_NEAR(2e3 * hertz_patch(h, 100e3).semi_axis_rolling_m, 14.3, 0.05);
}

TEST(Hertz, LinearStiffnessIsTheDerivativeOfTheLaw) {
  const HertzConstants h = reference_constants();
  const double P0 = 80e3;
  const double d0 = hertz_patch(h, P0).approach_m;
  const double dd = 1e-4 * d0;
  const double dPdd = h.C_H * (std::pow(d0 + dd, 1.5) - std::pow(d0 - dd, 1.5)) / (2 * dd);
  EXPECT_NEAR(hertz_patch(h, P0).linear_stiffness_N_per_m, dPdd, 1e-7 * dPdd);
}

TEST(Hertz, CircularContactIsTheClassicalHertzSolution) {
  // Sphere of radius R_1 on a sphere of radius R_2 -> A = B = 1/(2R), 1/R = 1/R_1 + 1/R_2.
  ContactRadii r;
  r.wheel_rolling_radius_m = 0.4;
  r.wheel_transverse_radius_m = 0.4;
  r.rail_crown_radius_m = kInf;
  r.rail_longitudinal_radius_m = kInf;
  const ElasticMaterial steel;
  const HertzConstants h = hertz_constants(r, steel, steel);
  const double R = 0.4, Es = h.effective_modulus_Pa;
  EXPECT_EQ(h.eccentricity_squared, 0.0);
  EXPECT_DOUBLE_EQ(h.K, std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(h.E, std::numbers::pi / 2);
  // P = (4/3) E* sqrt(R) delta^{3/2}, a^3 = 3PR/(4E*), delta = a^2/R (Hertz; Johnson §4.2).
  EXPECT_NEAR(h.C_H, 4.0 / 3.0 * Es * std::sqrt(R), 1e-12 * h.C_H);
  const double P = 60e3;
  const HertzPatch p = hertz_patch(h, P);
  const double a = std::cbrt(3 * P * R / (4 * Es));
  EXPECT_NEAR(p.semi_axis_rolling_m, a, 1e-12 * a);
  EXPECT_NEAR(p.semi_axis_lateral_m, a, 1e-12 * a);
  EXPECT_NEAR(p.approach_m, a * a / R, 1e-12 * a * a / R);
  EXPECT_NEAR(p.max_pressure_Pa, 3 * P / (2 * std::numbers::pi * a * a), 1e-9 * p.max_pressure_Pa);
}

TEST(Hertz, NearlyCircularIsContinuous) {
  ContactRadii r;
  r.wheel_rolling_radius_m = 0.4;
  r.wheel_transverse_radius_m = kInf;
  r.rail_longitudinal_radius_m = kInf;
  const ElasticMaterial steel;
  r.rail_crown_radius_m = 0.4;
  const double C0 = hertz_constants(r, steel, steel).C_H;
  for (double eps : {1e-10, 1e-7, 1e-4, 1e-2}) {
    r.rail_crown_radius_m = 0.4 / (1.0 + eps);  // B/A = 1 + eps
    const HertzConstants h = hertz_constants(r, steel, steel);
    EXPECT_NEAR(h.B / h.A, 1.0 + eps, 1e-14);
    // The textbook form of eq. 4.39 cancels as e -> 0, so check it only where it is accurate.
    if (eps >= 1e-4) EXPECT_NEAR(ratio_from_e2(h.eccentricity_squared), 1.0 + eps, 1e-9) << eps;
    EXPECT_NEAR(h.eccentricity_squared, 4.0 * eps / 3.0, 2.0 * eps * eps + 1e-15) << eps;
    // C_H ~ sqrt(R_e), R_e = 1/(2 sqrt(AB)) to first order: relative change ~ -eps/4.
    EXPECT_NEAR(h.C_H / C0 - 1.0, -0.25 * eps, 0.1 * eps + 1e-14) << eps;
  }
}

TEST(Hertz, SwappedCurvaturesSwapTheAxes) {
  const ElasticMaterial steel;
  ContactRadii r;  // A < B: long axis along rolling
  ContactRadii s;  // swapped: A > B
  s.wheel_rolling_radius_m = kInf;
  s.rail_longitudinal_radius_m = 0.30;
  s.wheel_transverse_radius_m = 0.46;
  s.rail_crown_radius_m = kInf;
  const HertzConstants h = hertz_constants(r, steel, steel);
  const HertzConstants g = hertz_constants(s, steel, steel);
  EXPECT_FALSE(g.semi_axis_a_along_rolling);
  EXPECT_NEAR(g.C_H, h.C_H, 1e-12 * h.C_H);
  EXPECT_NEAR(g.eccentricity_squared, h.eccentricity_squared, 1e-14);
  const HertzPatch ph = hertz_patch(h, 100e3), pg = hertz_patch(g, 100e3);
  EXPECT_NEAR(pg.semi_axis_rolling_m, ph.semi_axis_lateral_m, 1e-15);
  EXPECT_NEAR(pg.semi_axis_lateral_m, ph.semi_axis_rolling_m, 1e-15);
  EXPECT_NEAR(pg.approach_m, ph.approach_m, 1e-15);
}

TEST(Hertz, DissimilarMaterialsAndElongatedContact) {
  ElasticMaterial a{210e9, 0.3}, b{110e9, 0.25};
  ContactRadii r;
  r.rail_crown_radius_m = 0.01;  // B/A = 46: strongly elongated patch
  const HertzConstants h = hertz_constants(r, a, b);
  EXPECT_DOUBLE_EQ(h.effective_modulus_Pa, 1.0 / ((1 - 0.09) / 210e9 + (1 - 0.0625) / 110e9));
  EXPECT_NEAR(ratio_from_e2(h.eccentricity_squared), h.B / h.A, 1e-9 * h.B / h.A);
  const HertzPatch p = hertz_patch(h, 50e3);
  EXPECT_GT(p.semi_axis_rolling_m, 5 * p.semi_axis_lateral_m);
}

TEST(Hertz, ZeroLoadIsNoContact) {
  const HertzPatch p = hertz_patch(reference_constants(), 0.0);
  EXPECT_EQ(p.approach_m, 0.0);
  EXPECT_EQ(p.linear_stiffness_N_per_m, 0.0);
  EXPECT_EQ(p.semi_axis_rolling_m, 0.0);
}

TEST(Hertz, InvalidInputsThrowInputError) {
  const ElasticMaterial steel;
  auto with = [](auto mutate) {
    ContactRadii r;
    mutate(r);
    return r;
  };
  EXPECT_THROW(hertz_constants(with([](ContactRadii& r) { r.wheel_rolling_radius_m = 0; }), steel, steel),
               railnoise::InputError);
  EXPECT_THROW(hertz_constants(with([](ContactRadii& r) { r.rail_crown_radius_m = -0.3; }), steel, steel),
               railnoise::InputError);
  EXPECT_THROW(hertz_constants(with([](ContactRadii& r) { r.wheel_transverse_radius_m = std::nan(""); }),
                               steel, steel),
               railnoise::InputError);
  // Straight in both directions across: a line contact.
  EXPECT_THROW(hertz_constants(with([](ContactRadii& r) { r.rail_crown_radius_m = kInf; }), steel, steel),
               railnoise::InputError);
  const ContactRadii r;
  EXPECT_THROW(hertz_constants(r, ElasticMaterial{0.0, 0.3}, steel), railnoise::InputError);
  EXPECT_THROW(hertz_constants(r, steel, ElasticMaterial{-1e9, 0.3}), railnoise::InputError);
  EXPECT_THROW(hertz_constants(r, steel, ElasticMaterial{210e9, 0.5}), railnoise::InputError);
  EXPECT_THROW(hertz_constants(r, ElasticMaterial{210e9, -1.0}, steel), railnoise::InputError);
  EXPECT_NO_THROW(hertz_constants(r, ElasticMaterial{210e9, -0.99}, steel));
  EXPECT_THROW(hertz_patch(reference_constants(), -1.0), railnoise::InputError);
  EXPECT_THROW(hertz_patch(reference_constants(), std::nan("")), railnoise::InputError);
  try {
    hertz_constants(r, steel, ElasticMaterial{210e9, 0.7});
    FAIL();
  } catch (const railnoise::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Poisson"), std::string::npos) << e.what();
  }
}
