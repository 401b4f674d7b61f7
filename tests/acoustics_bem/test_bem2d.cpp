// SPDX-License-Identifier: GPL-3.0-or-later
// 2D exterior Helmholtz BEM (k_x = 0): Hankel functions, cylinder radiation efficiencies against the
// exact sigma_n = 2/(pi ka |H_n'(ka)|^2), mesh convergence, irregular frequencies, pulsating-cylinder
// pressure, ground image, transparent-body test on the rail, rail sections, input validation,
// band values, cache and timing.
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>

#include <functional>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "railnoise/acoustics/bem2d/bands.hpp"
#include "railnoise/acoustics/bem2d/geometry.hpp"
#include "railnoise/acoustics/bem2d/hankel.hpp"
#include "railnoise/acoustics/bem2d/solver.hpp"
#include "railnoise/core/error.hpp"

namespace railnoise::acoustics::bem2d {
namespace {

constexpr double kPi = std::numbers::pi;
const cdouble kI(0.0, 1.0);
constexpr double kRho = 1.21, kC = 343.0;

cdouble H0(double x) { return {std::cyl_bessel_j(0.0, x), std::cyl_neumann(0.0, x)}; }
cdouble H1(double x) { return {std::cyl_bessel_j(1.0, x), std::cyl_neumann(1.0, x)}; }

TEST(Hankel, MatchesStdBesselFunctions) {
  double worst = 0.0;
  for (double x = 1e-4; x < 300.0; x *= 1.037) {
    const Hankel01 h = hankel01(x);
    worst = std::max(worst, std::abs(h.h0 - H0(x)) / std::abs(H0(x)));
    worst = std::max(worst, std::abs(h.h1 - H1(x)) / std::abs(H1(x)));
  }
  std::printf("Hankel: worst relative error vs std::cyl_bessel_j/cyl_neumann %.2e\n", worst);
  EXPECT_LT(worst, 1e-9);
}

TEST(Cylinder, ExactFormulaLimits) {
  // Low-frequency limits of reference bem.md §3.5: sigma_0 ~ pi ka / 2, sigma_1 ~ pi (ka)^3 / 2.
  EXPECT_NEAR(cylinder_sigma_exact(0, 1e-3) / (kPi * 1e-3 / 2), 1.0, 1e-2);
  EXPECT_NEAR(cylinder_sigma_exact(1, 1e-3) / (kPi * 1e-9 / 2), 1.0, 1e-2);
  EXPECT_NEAR(cylinder_sigma_exact(0, 200.0), 1.0, 1e-2);
  EXPECT_NEAR(cylinder_sigma_exact(1, 200.0), 1.0, 1e-2);
}

struct CylinderRun {
  double sigma;
  Solution solution;
};

// Cylinder of radius a = 0.1 m as a regular polygon of `ne` elements, mode n = 0 (v_n = 1) or n = 1
// (rigid lateral motion, v_n = n_y = cos(phi)).
CylinderRun cylinder_bem(int order, double ka, int ne, Formulation f = Formulation::chief) {
  const double a = 0.1;
  const double freq = ka * kC / (2.0 * kPi * a);
  MeshOptions mo;
  mo.elements_per_wavelength = 1.0;  // the polygon sets the resolution
  mo.min_elements = 0;
  mo.corner_levels = 0;
  Mesh mesh = make_mesh(circle_polygon(a, ne), freq, mo);
  EXPECT_EQ(static_cast<int>(mesh.elements.size()), ne);
  SolverOptions so;
  so.formulation = f;
  Solver solver(mesh, freq, so);
  Solution s = order == 0 ? solver.solve(std::vector<cdouble>(mesh.elements.size(), 1.0)) : solver.solve(Motion::lateral);
  return {s.sigma, s};
}

double rel_err(double a, double b) { return std::abs(a - b) / std::abs(b); }

TEST(Cylinder, SigmaMatchesExactAtSixElementsPerWavelength) {
  double worst0 = 0.0, worst1 = 0.0;
  std::printf("   ka    ne   EPW  sigma0 BEM   exact     err%%   sigma1 BEM   exact     err%%\n");
  for (double ka : {0.1, 0.2, 0.5, 1.0, 2.0, 3.0, 5.0, 7.0, 10.0, 12.0}) {
    const int ne = std::max(24, static_cast<int>(std::ceil(6.0 * ka)));
    const double s0 = cylinder_bem(0, ka, ne).sigma, s1 = cylinder_bem(1, ka, ne).sigma;
    const double e0 = cylinder_sigma_exact(0, ka), e1 = cylinder_sigma_exact(1, ka);
    std::printf("%6.2f %5d %5.1f  %.6f  %.6f  %6.3f   %.6f  %.6f  %6.3f\n", ka, ne, ne / ka, s0, e0,
                100 * rel_err(s0, e0), s1, e1, 100 * rel_err(s1, e1));
    worst0 = std::max(worst0, rel_err(s0, e0));
    worst1 = std::max(worst1, rel_err(s1, e1));
  }
  std::printf("worst error: sigma0 %.3f %%, sigma1 %.3f %%\n", 100 * worst0, 100 * worst1);
  EXPECT_LT(worst0, 0.02);
  EXPECT_LT(worst1, 0.02);
}

TEST(Cylinder, MeshConvergence) {
  // CHIEF (default) converges roughly as h^2 (faster than the faceting error of the inscribed
  // polygon would suggest); Burton–Miller with constant elements only as h (docs/bem2d.md).
  for (double ka : {1.0, 5.0}) {
    std::vector<double> e0, e1, bm;
    for (int ne : {12, 24, 48, 96, 192}) {
      e0.push_back(rel_err(cylinder_bem(0, ka, ne).sigma, cylinder_sigma_exact(0, ka)));
      e1.push_back(rel_err(cylinder_bem(1, ka, ne).sigma, cylinder_sigma_exact(1, ka)));
      bm.push_back(rel_err(cylinder_bem(0, ka, ne, Formulation::burton_miller).sigma, cylinder_sigma_exact(0, ka)));
      std::printf("ka %.0f ne %4d EPW %6.1f  error sigma0 %.2e  sigma1 %.2e  (Burton-Miller sigma0 %.2e)\n", ka, ne,
                  ne / ka, e0.back(), e1.back(), bm.back());
    }
    for (std::size_t i = 1; i < e0.size(); ++i) {
      if (i >= 2) {
        EXPECT_LT(e0[i], 0.5 * e0[i - 2]);
        EXPECT_LT(e1[i], 0.5 * e1[i - 2]);
      }
      EXPECT_LT(bm[i], 0.6 * bm[i - 1]);
    }
    EXPECT_LT(e0.back(), 2e-4);
    EXPECT_LT(e1.back(), 2e-4);
  }
}

TEST(Cylinder, IrregularFrequenciesSuppressed) {
  // Zeros of J_0, J_1, J_2, J_0: interior Dirichlet eigenvalues of the disk.
  double worst_cbie = 0.0;
  for (double ka : {2.404826, 3.831706, 5.135622, 5.520078, 7.015587, 8.653728}) {
    const int ne = std::max(36, static_cast<int>(std::ceil(6.0 * ka)));
    const double e0 = cylinder_sigma_exact(0, ka), e1 = cylinder_sigma_exact(1, ka);
    const double c0 = rel_err(cylinder_bem(0, ka, ne).sigma, e0), c1 = rel_err(cylinder_bem(1, ka, ne).sigma, e1);
    const double b0 = rel_err(cylinder_bem(0, ka, ne, Formulation::burton_miller).sigma, e0);
    const double b1 = rel_err(cylinder_bem(1, ka, ne, Formulation::burton_miller).sigma, e1);
    const double p0 = rel_err(cylinder_bem(0, ka, ne, Formulation::cbie).sigma, e0);
    const double p1 = rel_err(cylinder_bem(1, ka, ne, Formulation::cbie).sigma, e1);
    std::printf("ka %.4f ne %d  error %%: CHIEF %.3f %.3f  Burton-Miller %.3f %.3f  plain CBIE %.2f %.2f\n", ka, ne,
                100 * c0, 100 * c1, 100 * b0, 100 * b1, 100 * p0, 100 * p1);
    EXPECT_LT(c0, 0.01);
    EXPECT_LT(c1, 0.01);
    EXPECT_LT(b0, 0.03);
    EXPECT_LT(b1, 0.03);
    worst_cbie = std::max({worst_cbie, p0, p1});
  }
  EXPECT_GT(worst_cbie, 0.05);  // the test does sit on the irregular frequencies
}

TEST(Cylinder, PulsatingSurfaceAndFieldPressure) {
  // e^{-i omega t}: p = i omega rho V H_0(kr) / (k H_0'(ka)) = -i rho c V H_0(kr) / H_1(ka).
  for (double ka : {0.5, 2.0, 6.0}) {
    const int ne = 96;
    const CylinderRun run = cylinder_bem(0, ka, ne);
    const cdouble exact = -kI * kRho * kC * H0(ka) / H1(ka);
    double worst = 0.0;
    for (const cdouble& p : run.solution.pressure) worst = std::max(worst, std::abs(p - exact) / std::abs(exact));
    // Field at r = 3a and 10a, checked through a fresh solver on the same mesh.
    const double a = 0.1, freq = ka * kC / (2.0 * kPi * a);
    MeshOptions mo;
    mo.elements_per_wavelength = 1.0;
    mo.min_elements = 0;
    mo.corner_levels = 0;
    Solver solver(make_mesh(circle_polygon(a, ne), freq, mo), freq);
    const Solution s = solver.solve(std::vector<cdouble>(ne, 1.0));
    const auto field = solver.field_pressure(s, {{0.3, 0.0}, {0.0, 1.0}, {-0.5, -0.5}});
    const double rs[] = {0.3, 1.0, std::hypot(0.5, 0.5)};
    double worst_field = 0.0;
    for (int m = 0; m < 3; ++m) {
      const cdouble pe = -kI * kRho * kC * H0(ka * rs[m] / a) / H1(ka);
      worst_field = std::max(worst_field, std::abs(field[m] - pe) / std::abs(pe));
    }
    std::printf("ka %.1f: surface pressure max error %.3f %%, field %.3f %% (p(a) = %.4f%+.4fi Pa per m/s)\n", ka,
                100 * worst, 100 * worst_field, exact.real(), exact.imag());
    EXPECT_LT(worst, 0.01);
    EXPECT_LT(worst_field, 0.01);
  }
}

TEST(Ground, ImageDoublesLineMonopoleAtGrazingIncidence) {
  // Small pulsating cylinder (line monopole) 5 cm above the plane, receiver 30 m away, 5 cm high.
  const double a = 0.005, f = 500.0, k = 2 * kPi * f / kC;
  const Polygon circle = circle_polygon(a, 24, {0.0, 0.055});
  MeshOptions mo;
  mo.corner_levels = 0;
  const Mesh mesh = make_mesh(circle, f, mo);
  SolverOptions free_opts, rigid_opts, soft_opts;
  rigid_opts.ground = {GroundType::rigid, 0.0};
  soft_opts.ground = {GroundType::pressure_release, 0.0};
  const std::vector<cdouble> v(mesh.elements.size(), 1.0);
  const std::vector<Point> rx = {{30.0, 0.05}, {100.0, 0.05}};
  Solver sf(mesh, f, free_opts), sr(mesh, f, rigid_opts), ss(mesh, f, soft_opts);
  const auto pf = sf.field_pressure(sf.solve(v), rx);
  const auto pr = sr.field_pressure(sr.solve(v), rx);
  const auto ps = ss.field_pressure(ss.solve(v), rx);
  for (std::size_t m = 0; m < rx.size(); ++m) {
    const double r1 = std::hypot(rx[m].y, rx[m].z - 0.055), r2 = std::hypot(rx[m].y, rx[m].z + 0.055);
    const double analytic = std::abs(1.0 + H0(k * r2) / H0(k * r1));
    const double ratio = std::abs(pr[m]) / std::abs(pf[m]);
    const double soft = std::abs(ps[m]) / std::abs(pf[m]);
    std::printf("receiver %.0f m: |p_rigid|/|p_free| = %.5f (two-source analytic %.5f), |p_soft|/|p_free| = %.5f\n",
                rx[m].y, ratio, analytic, soft);
    EXPECT_NEAR(ratio, 2.0, 0.01);
    EXPECT_NEAR(ratio, analytic, 0.005);
    EXPECT_LT(soft, 0.02);
  }
}

// Transparent-body test (bem.md §3.6): a line source inside the rail head; q = dG_H/dn on the
// surface; the BEM must return G_H on the surface and in the field, for every kernel and ground.
TEST(Rail, TransparentBodyInteriorSource) {
  const Polygon rail = rail_section(RailProfile::rail_54E1);
  const Point x0{0.0, 0.14};
  for (GroundType gt : {GroundType::none, GroundType::rigid, GroundType::pressure_release}) {
    for (double f : {300.0, 3000.0, 8000.0}) {
      const double k = 2 * kPi * f / kC;
      const double omega = 2 * kPi * f;
      SolverOptions so;
      if (gt != GroundType::none) so.ground = ground_below(rail, 0.03, gt);
      const double R = gt == GroundType::rigid ? 1.0 : (gt == GroundType::pressure_release ? -1.0 : 0.0);
      const Point x0i{x0.y, 2 * so.ground.z - x0.z};
      auto green = [&](Point x) {
        cdouble g = 0.25 * kI * H0(k * std::hypot(x.y - x0.y, x.z - x0.z));
        if (R != 0.0) g += R * 0.25 * kI * H0(k * std::hypot(x.y - x0i.y, x.z - x0i.z));
        return g;
      };
      auto dgreen_dn = [&](Point x, Point n) {
        auto one = [&](Point s) {
          const double r = std::hypot(x.y - s.y, x.z - s.z);
          return -0.25 * kI * k * H1(k * r) * ((x.y - s.y) * n.y + (x.z - s.z) * n.z) / r;
        };
        cdouble d = one(x0);
        if (R != 0.0) d += R * one(x0i);
        return d;
      };
      for (Formulation form : {Formulation::chief, Formulation::burton_miller}) {
        const Mesh mesh = make_mesh(rail, f);
        Solver solver(mesh, f, so);
        SolverOptions so2 = so;
        so2.formulation = form;
        Solver s2(mesh, f, so2);
        // v_n = q / (i omega rho)
        std::vector<cdouble> v;
        for (const Element& e : mesh.elements) v.push_back(dgreen_dn(e.mid, e.normal) / (kI * omega * kRho));
        const Solution sol = s2.solve(v);
        double num = 0, den = 0;
        for (std::size_t j = 0; j < mesh.elements.size(); ++j) {
          const cdouble ge = green(mesh.elements[j].mid);
          num += std::norm(sol.pressure[j] - ge) * mesh.elements[j].length;
          den += std::norm(ge) * mesh.elements[j].length;
        }
        const double surface = std::sqrt(num / den);
        const std::vector<Point> pts = {{0.3, 0.1}, {-0.5, 0.4}, {2.0, 0.3}};
        const auto pf = s2.field_pressure(sol, pts);
        double field = 0;
        for (std::size_t m = 0; m < pts.size(); ++m) {
          // Normalised by the direct-path magnitude (the total can sit near an interference null).
          const double direct = std::abs(0.25 * H0(k * std::hypot(pts[m].y - x0.y, pts[m].z - x0.z)));
          field = std::max(field, std::abs(pf[m] - green(pts[m])) / direct);
        }
        std::printf("ground %-5s f %5.0f Hz %-13s N %3zu: surface rel L2 error %.3f %%, field max %.3f %% of direct\n",
                    gt == GroundType::none ? "none" : (gt == GroundType::rigid ? "rigid" : "soft"), f,
                    form == Formulation::chief ? "CHIEF" : "Burton-Miller", mesh.elements.size(), 100 * surface,
                    100 * field);
        EXPECT_LT(surface, form == Formulation::chief ? 0.03 : 0.07);
        EXPECT_LT(field, form == Formulation::chief ? 0.04 : 0.15);
      }
    }
  }
}

TEST(Rail, SectionsMatchNominalAreas) {
  struct Case {
    RailProfile p;
    const char* name;
    double area_cm2, height, head, foot;
  };
  for (const Case& c : {Case{RailProfile::rail_54E1, "54E1", 69.77, 0.159, 0.070, 0.140},
                        Case{RailProfile::rail_60E1, "60E1", 76.70, 0.172, 0.072, 0.150}}) {
    const Polygon p = rail_section(c.p);
    EXPECT_NO_THROW(validate_polygon(p));
    const double area = polygon_area(p) * 1e4;
    double ymin = 1e9, ymax = -1e9, zmin = 1e9, zmax = -1e9, head = 0;
    for (const Point& q : p) {
      ymin = std::min(ymin, q.y);
      ymax = std::max(ymax, q.y);
      zmin = std::min(zmin, q.z);
      zmax = std::max(zmax, q.z);
      if (q.z > 0.1) head = std::max(head, 2 * std::abs(q.y));
    }
    std::printf("%s: %zu vertices, area %.2f cm^2 (nominal %.2f, %+.2f %%), perimeter %.1f mm\n", c.name, p.size(),
                area, c.area_cm2, 100 * (area / c.area_cm2 - 1), 1e3 * polygon_perimeter(p));
    EXPECT_NEAR(area / c.area_cm2, 1.0, 0.05);
    EXPECT_NEAR(zmax - zmin, c.height, 1e-9);
    EXPECT_NEAR(ymax - ymin, c.foot, 1e-9);
    EXPECT_NEAR(head, c.head, 1e-9);
    EXPECT_EQ(rail_section(c.name).size(), p.size());
  }
  const Mesh m = make_mesh(rail_section(RailProfile::rail_54E1), 10000.0);
  std::printf("54E1 mesh at 10 kHz: %zu elements, longest %.2f mm (lambda/6 = %.2f mm), shortest %.2f mm\n",
              m.elements.size(), 1e3 * m.max_length, 1e3 * kC / 10000.0 / 6, 1e3 * m.min_length);
  EXPECT_LE(m.max_length, kC / 10000.0 / 6 + 1e-12);
}

TEST(Rail, VerticalEfficiencyIsDipoleAtLowAndOneAtHighFrequency) {
  const Polygon rail = rail_section(RailProfile::rail_54E1);
  auto sigma = [&](double f, Motion m) {
    return Solver(make_mesh(rail, f), f).solve(m).sigma;
  };
  for (Motion m : {Motion::vertical, Motion::lateral}) {
    const double s25 = sigma(25.0, m), s50 = sigma(50.0, m), s100 = sigma(100.0, m);
    const double slope1 = 10 * std::log10(s50 / s25), slope2 = 10 * std::log10(s100 / s50);
    std::printf("%s: sigma(25, 50, 100 Hz) = %.3e %.3e %.3e -> %.2f, %.2f dB/octave (line dipole: 9.03)\n",
                motion_name(m), s25, s50, s100, slope1, slope2);
    EXPECT_NEAR(slope1, 9.0, 0.5);
    EXPECT_NEAR(slope2, 9.0, 0.7);
  }
  // High frequency: the band values (3 frequencies per band) of the top bands approach 1. Below,
  // sigma has peaks above 1 (e.g. ~2 near 2 kHz for vertical motion: the first transverse mode of the
  // channel between head and foot, driven by the in-phase motion of its walls).
  BandOptions o;
  const auto top = band_radiation_efficiency(rail, {Motion::vertical, Motion::lateral}, {8, 9, 10}, o);
  for (const BandEfficiency& b : top) {
    for (std::size_t i = 0; i < b.bands.size(); ++i) {
      std::printf("   %s band %.0f Hz: sigma %.3f\n", motion_name(b.motion), b.centre[i], b.sigma[i]);
      EXPECT_GT(b.sigma[i], 0.8);
      EXPECT_LT(b.sigma[i], 1.2);
    }
  }
}

std::string rule_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.diagnostics().at(0).rule + " | " + e.what();
  }
  return "no error";
}

TEST(Validation, InvalidPolygonsRejectedWithMessages) {
  using ::testing::HasSubstr;
  EXPECT_THAT(rule_of([] { validate_polygon({{0, 0}, {1, 0}}); }), HasSubstr("at least 3 vertices"));
  EXPECT_THAT(rule_of([] { validate_polygon({{0, 0}, {1, 0}, {1, 0}, {0, 1}}); }), HasSubstr("repeated vertex"));
  EXPECT_THAT(rule_of([] { validate_polygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}}); }), HasSubstr("self-intersecting"));
  EXPECT_THAT(rule_of([] { validate_polygon({{0, 0}, {0, 1}, {1, 1}, {1, 0}}); }), HasSubstr("counter-clockwise"));
  EXPECT_THAT(rule_of([] { validate_polygon({{0, 0}, {1, 0}, {NAN, 1}}); }), HasSubstr("finite"));
  EXPECT_THAT(rule_of([] { validate_polygon({{0, 0}, {2, 0}, {1, 0}, {1, 1}}); }), HasSubstr("self-intersecting"));
  EXPECT_THAT(rule_of([] { rail_section("UIC33"); }), HasSubstr("unknown rail profile"));
  // A closed list (first point repeated at the end) is accepted.
  EXPECT_EQ(validate_polygon({{0, 0}, {1, 0}, {0, 1}, {0, 0}}).size(), 3u);
  const Polygon sq = {{0, 0}, {0.1, 0}, {0.1, 0.1}, {0, 0.1}};
  EXPECT_THAT(rule_of([&] { ground_below(sq, 0.0); }), HasSubstr("positive distance"));
  EXPECT_THAT(rule_of([&] {
    SolverOptions o;
    o.ground = {GroundType::rigid, 0.05};
    Solver(make_mesh(sq, 1000.0), 1000.0, o);
  }), HasSubstr("below the section"));
  EXPECT_THAT(rule_of([&] {
    Solver s(make_mesh(sq, 1000.0), 1000.0);
    s.field_pressure(s.solve(Motion::vertical), {{0.05, 0.05}});
  }), HasSubstr("outside the section"));
}

TEST(Bands, CentresFrequenciesAndCache) {
  EXPECT_DOUBLE_EQ(third_octave_centre(0), 1000.0);
  EXPECT_NEAR(third_octave_centre(-10), 100.0, 1e-12);
  const std::vector<int> bands = third_octave_bands(100.0, 10000.0);
  ASSERT_EQ(bands.size(), 21u);
  EXPECT_EQ(bands.front(), -10);
  EXPECT_EQ(bands.back(), 10);
  const auto fr = band_frequencies(0, 3);
  EXPECT_NEAR(fr[0], 1000.0 * std::pow(10.0, -1.0 / 30), 1e-9);
  EXPECT_NEAR(fr[1], 1000.0, 1e-9);

  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "railnoise_bem2d_cache_test";
  std::filesystem::remove_all(dir);
  clear_band_cache();
  BandOptions o;
  o.cache_dir = dir.string();
  const Polygon rail = rail_section(RailProfile::rail_54E1);
  // 20 bands, 100 Hz .. 7.94 kHz, plus the 10 kHz band: 21 bands, vertical + lateral.
  const auto t0 = std::chrono::steady_clock::now();
  const auto first = band_radiation_efficiency(rail, {Motion::vertical, Motion::lateral}, bands, o);
  const auto t1 = std::chrono::steady_clock::now();
  const auto again = band_radiation_efficiency(rail, {Motion::vertical, Motion::lateral}, bands, o);
  const auto t2 = std::chrono::steady_clock::now();
  clear_band_cache();
  const auto disk = band_radiation_efficiency(rail, {Motion::vertical, Motion::lateral}, bands, o);
  const auto t3 = std::chrono::steady_clock::now();
  const double ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  std::printf("54E1, %zu bands 100 Hz-10 kHz, 3 frequencies/band, vertical + lateral: %.0f ms computed, %.3f ms "
              "from memory, %.3f ms from disk\n",
              bands.size(), ms, std::chrono::duration<double, std::milli>(t2 - t1).count(),
              std::chrono::duration<double, std::milli>(t3 - t2).count());
  std::printf("  band   fc[Hz]  N   sigma_v  sigma_v(U)  sigma_l  sigma_l(U)\n");
  for (std::size_t b = 0; b < bands.size(); ++b) {
    std::printf("  %4d %8.1f %3d  %.4f  %.4f      %.4f  %.4f\n", bands[b], first[0].centre[b], first[0].elements[b],
                first[0].sigma[b], first[0].sigma_unit_amplitude[b], first[1].sigma[b], first[1].sigma_unit_amplitude[b]);
  }
  const BandCacheStats st = band_cache_stats();
  EXPECT_EQ(st.disk_hits, 2);
  for (int m = 0; m < 2; ++m) {
    for (std::size_t b = 0; b < bands.size(); ++b) {
      EXPECT_EQ(again[m].sigma[b], first[m].sigma[b]);
      EXPECT_EQ(disk[m].sigma[b], first[m].sigma[b]);
      EXPECT_EQ(disk[m].sigma_unit_amplitude[b], first[m].sigma_unit_amplitude[b]);
    }
  }
  // The key distinguishes ground, motion and band set.
  BandOptions g = o;
  g.solver.ground = ground_below(rail, 0.05);
  EXPECT_NE(band_cache_key(rail, Motion::vertical, bands, o), band_cache_key(rail, Motion::vertical, bands, g));
  EXPECT_NE(band_cache_key(rail, Motion::vertical, bands, o), band_cache_key(rail, Motion::lateral, bands, o));
  EXPECT_NE(band_cache_key(rail, Motion::vertical, bands, o), band_cache_key(rail, Motion::vertical, {0}, o));
  std::filesystem::remove_all(dir);
}

TEST(Bands, GroundChangesLowFrequencyEfficiency) {
  // Near a rigid ground the vertical dipole's image is reversed (it radiates less), the lateral
  // dipole's image adds (reference bem.md §3.5).
  const Polygon rail = rail_section(RailProfile::rail_60E1);
  BandOptions free_o, ground_o;
  ground_o.solver.ground = ground_below(rail, 0.05);
  const std::vector<int> bands = {-10, -7};  // 100, 200 Hz
  const auto fv = band_radiation_efficiency(rail, {Motion::vertical, Motion::lateral}, bands, free_o);
  const auto gv = band_radiation_efficiency(rail, {Motion::vertical, Motion::lateral}, bands, ground_o);
  for (std::size_t b = 0; b < bands.size(); ++b) {
    std::printf("60E1 %5.0f Hz: vertical %.3e -> %.3e with ground, lateral %.3e -> %.3e\n", fv[0].centre[b],
                fv[0].sigma[b], gv[0].sigma[b], fv[1].sigma[b], gv[1].sigma[b]);
    EXPECT_LT(gv[0].sigma[b], fv[0].sigma[b]);
    EXPECT_GT(gv[1].sigma[b], fv[1].sigma[b]);
  }
}

}  // namespace
}  // namespace railnoise::acoustics::bem2d

namespace railnoise::acoustics::bem2d {

TEST(Bands, ADamagedCacheFileIsRecomputedNotUsed) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "railnoise_bem2d_tampered_cache";
  std::filesystem::remove_all(dir);
  clear_band_cache();
  BandOptions o;
  o.cache_dir = dir.string();
  const Polygon rail = rail_section(RailProfile::rail_54E1);
  const std::vector<int> bands = third_octave_bands(400.0, 1000.0);
  const auto first = band_radiation_efficiency(rail, {Motion::vertical}, bands, o);
  // Replace the first band's sigma by 1000 in the cache file.
  const auto path = dir / band_cache_file(band_cache_key(rail, Motion::vertical, bands, o));
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  in.close();
  std::string text = ss.str();
  const auto row = text.find('\n', text.find('\n', text.find('\n') + 1) + 1) + 1;  // after 2 comments, header
  std::vector<std::string> cells;
  std::stringstream line(text.substr(row, text.find('\n', row) - row));
  for (std::string c; std::getline(line, c, ',');) cells.push_back(c);
  ASSERT_EQ(cells.size(), 5u);
  cells[2] = "1000";
  text.replace(row, text.find('\n', row) - row,
               cells[0] + "," + cells[1] + "," + cells[2] + "," + cells[3] + "," + cells[4]);
  std::ofstream(path) << text;
  clear_band_cache();
  const auto again = band_radiation_efficiency(rail, {Motion::vertical}, bands, o);
  EXPECT_EQ(band_cache_stats().disk_hits, 0) << "the damaged file was used";
  for (std::size_t b = 0; b < bands.size(); ++b) EXPECT_EQ(again.sigma[b], first.sigma[b]);
  std::filesystem::remove_all(dir);
}

}  // namespace railnoise::acoustics::bem2d
