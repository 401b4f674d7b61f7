// SPDX-License-Identifier: GPL-3.0-or-later
// Propagation: ISO 9613-1 air absorption against Table 1 values, image-source ground reflection
// against the analytic two-path result, spreading, receivers and source positions.
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "railnoise/acoustics/propagation/air_absorption.hpp"
#include "railnoise/acoustics/propagation/geometry.hpp"
#include "railnoise/acoustics/propagation/ground.hpp"
#include "railnoise/acoustics/propagation/propagate.hpp"
#include "railnoise/acoustics/propagation/spreading.hpp"
#include "railnoise/core/error.hpp"

namespace railnoise::acoustics {
namespace {

constexpr double pi = std::numbers::pi;

// ISO 9613-1:1993 Table 1 (α in dB/km, 101.325 kPa, exact third-octave mid-band frequencies
// 1000·10^(x/10)). The standard itself was not available; these entries are the transcriptions in
// two public repositories' test data (a Python "sound_propagation" test file transcribing the scanned
// table, and the ITA-Toolbox's ISO 9613 example script: the −20 °C/10 %/50 Hz entry appears in
// both). 20 °C / 70 % / 1 kHz = 4.98 dB/km is also the widely quoted value.
struct TableEntry {
  double t_c, rh;
  int band;  // third-octave band number x
  double alpha_db_km;
};
const TableEntry table1[] = {
    {-20, 10, -13, 0.589}, {-20, 70, 0, 11.5},   {-20, 100, 9, 41.1},  {-10, 70, 0, 9.18},
    {0, 15, 0, 18.3},      {0, 100, 0, 3.37},    {10, 70, -9, 0.411},  {10, 10, 6, 57.3},
    {10, 100, 6, 23.5},    {15, 70, 6, 26.4},    {20, 10, -13, 0.270}, {20, 100, -13, 0.0403},
    {20, 50, -10, 0.294},  {20, 70, -9, 0.339},  {20, 70, -7, 0.776},  {20, 70, 0, 4.98},
    {20, 100, 0, 5.42},    {20, 10, 6, 109.0},   {20, 100, 6, 19.4},   {20, 15, 8, 175.0},
    {20, 80, -13, 0.0501}, {20, 80, 0, 5.15},    {20, 80, 10, 105.0},  {30, 70, 6, 23.1},
    {40, 70, 0, 8.66},     {50, 10, 9, 155.0},   {50, 70, 9, 80.3},    {50, 70, -10, 0.0913},
};

TEST(AirAbsorption, MatchesIso9613Table1) {
  double worst = 0.0;
  for (const auto& e : table1) {
    const double f = 1000.0 * std::pow(10.0, e.band / 10.0);
    const double a = 1000.0 * air_absorption_db_per_m(f, {e.t_c, e.rh, 101.325});
    const double rel = a / e.alpha_db_km - 1.0;
    worst = std::max(worst, std::abs(rel));
    // Three significant figures in the table: half a unit of the last digit ≤ 0.5 %, allow 1 %.
    EXPECT_NEAR(rel, 0.0, 0.01) << e.t_c << " °C " << e.rh << " % " << f << " Hz: " << a;
  }
  std::printf("[air] ISO 9613-1 Table 1 (%zu entries): worst relative error %.3f %%\n",
              std::size(table1), 100 * worst);
}

TEST(AirAbsorption, RelaxationFrequenciesAndBand) {
  const Atmosphere atm{20.0, 70.0, 101.325};
  const auto fr = relaxation_frequencies(atm);
  // h ≈ 1.63 % at 20 °C/70 % (p_sat ≈ 2.34 kPa); f_rO of order 30 kHz, f_rN of order 400 Hz.
  EXPECT_NEAR(molar_water_vapour_concentration(atm), 1.63, 0.02);
  EXPECT_GT(fr.oxygen, 2e4);
  EXPECT_LT(fr.oxygen, 6e4);
  EXPECT_GT(fr.nitrogen, 300);
  EXPECT_LT(fr.nitrogen, 600);
  // Band attenuation over 100 m at 4 kHz: close to the mid-band value (α varies ~f² slowly).
  const auto band = signal::make_band(signal::BandKind::third_octave, 6);
  const double mid = air_absorption_db(band.centre, 100.0, atm);
  EXPECT_NEAR(air_absorption_band_db(band, 100.0, atm), mid, 0.05 * mid);
  EXPECT_THROW(air_absorption_db_per_m(1000, {20, 120, 101.325}), InputError);
  EXPECT_THROW(air_absorption_db_per_m(1000, {20, 50, -1}), InputError);
}

// Analytic image-source field, written out independently of the library: a monopole of power W at
// S over a plane z = z_g with reflection coefficient Q: ⟨p²⟩ = ρcW/(4π) |e^{ikr₁}/r₁ + Q e^{ikr₂}/r₂|².
double two_path_reference(const Point3& s, const Point3& r, double zg, double k, std::complex<double> q,
                          double rho_c) {
  const double r1 = std::sqrt(std::pow(r.x - s.x, 2) + std::pow(r.y - s.y, 2) + std::pow(r.z - s.z, 2));
  const double r2 = std::sqrt(std::pow(r.x - s.x, 2) + std::pow(r.y - s.y, 2) + std::pow(r.z + s.z - 2 * zg, 2));
  const std::complex<double> i(0, 1);
  const std::complex<double> p = std::exp(i * k * r1) / r1 + q * std::exp(i * k * r2) / r2;
  return rho_c / (4 * pi) * std::norm(p);
}

TEST(Ground, RigidImageSourceMatchesTwoPathInterference) {
  PropagationSettings s;
  s.air_absorption = false;
  s.ground = Ground::rigid(-0.2);
  const PointSource src{rail_source_position(0.0)};
  const Receiver rec = iso3095_receiver();
  double worst = 0.0;
  for (double f = 50; f < 10000; f *= 1.07) {
    const double k = s.air.wavenumber(f);
    const double ref = two_path_reference(src.position, rec.position, -0.2, k, 1.0, s.air.impedance());
    const double got = point_source_transfer(src, rec.position, f, s);
    worst = std::max(worst, std::abs(got / ref - 1));
  }
  EXPECT_LT(worst, 1e-12);
  // The relative factor |1 + (r₁/r₂) e^{ikΔr}|² from ground.hpp, checked at one frequency.
  const auto geo = image_geometry(src.position, rec.position, -0.2);
  const double k = s.air.wavenumber(800.0);
  const double free = spherical_spreading(1.0, geo.direct, s.air.impedance());
  EXPECT_NEAR(point_source_transfer(src, rec.position, 800.0, s) / free,
              std::norm(two_path_factor(k, geo, 1.0)), 1e-12);
}

TEST(Ground, ImageDoublesPressureAtGrazingIncidenceOnRigidGround) {
  PropagationSettings s;
  s.air_absorption = false;
  s.ground = Ground::rigid(0.0);
  const PointSource src{{0, 0, 1e-4}};
  const Point3 rec{0, 10.0, 1e-4};
  const double f = 100.0;
  const double free = spherical_spreading(1.0, 10.0, s.air.impedance());
  EXPECT_NEAR(point_source_transfer(src, rec, f, s) / free, 4.0, 1e-6);  // +6.02 dB
}

TEST(Ground, AbsorbingGroundPlaneWaveCoefficient) {
  // Admittance ground: Q = (cos θ − β)/(cos θ + β), in the two-path formula.
  const std::complex<double> beta(0.3, 0.2);
  PropagationSettings s;
  s.air_absorption = false;
  s.ground = Ground::with_admittance(beta, -0.2);
  const PointSource src{sleeper_source_position(0.0)};
  const Receiver rec = iso3095_receiver();
  const auto geo = image_geometry(src.position, rec.position, -0.2);
  const std::complex<double> q = (geo.cos_incidence - beta) / (geo.cos_incidence + beta);
  for (double f : {100.0, 500.0, 2000.0}) {
    const double k = s.air.wavenumber(f);
    EXPECT_NEAR(point_source_transfer(src, rec.position, f, s) /
                    two_path_reference(src.position, rec.position, -0.2, k, q, s.air.impedance()),
                1.0, 1e-12);
  }
  // Passive ground: |R_p| ≤ 1; at grazing incidence R_p → −1 for any finite β.
  for (double c : {1.0, 0.5, 0.1, 0.0}) EXPECT_LE(std::abs(plane_wave_reflection_coefficient(beta, c)), 1.0);
  EXPECT_NEAR(std::abs(plane_wave_reflection_coefficient(beta, 0.0) + 1.0), 0.0, 1e-15);
}

TEST(Ground, DelanyBazleyForms) {
  // The kPa·s/m² form equals the X = ρ₀ f/σ form 1 + 0.0571 X^−0.754 + i 0.087 X^−0.732 (ρ₀ = 1.2)
  // to the rounding of the published coefficients (< 1 %), e^{−iωt}: Im Z > 0.
  for (double sigma : {20e3, 200e3}) {
    for (double f : {100.0, 1000.0}) {
      const double x = 1.2 * f / sigma;
      const std::complex<double> alt(1 + 0.0571 * std::pow(x, -0.754), 0.087 * std::pow(x, -0.732));
      const auto z = delany_bazley_impedance(f, sigma);
      EXPECT_NEAR(z.real() / alt.real(), 1.0, 0.01);
      EXPECT_NEAR(z.imag() / alt.imag(), 1.0, 0.01);
      EXPECT_GT(z.imag(), 0.0);
    }
  }
  const Ground grass = Ground::porous(200e3, -0.2);
  const auto q = reflection_coefficient(grass, 500.0, 0.5);
  EXPECT_LT(std::abs(q), 1.0);
  EXPECT_THROW(Ground::porous(-1.0), InputError);
  EXPECT_THROW(Ground::with_admittance({-0.1, 0.0}), InputError);
}

TEST(Spreading, PointLineAndDirectivityEnergy) {
  const double rc = 415.0;
  EXPECT_NEAR(spherical_spreading(1.0, 2.0, rc), rc / (16 * pi), 1e-12);
  EXPECT_NEAR(cylindrical_spreading(1.0, 2.0, rc), rc / 8, 1e-12);
  EXPECT_NEAR(finite_line_spreading(1.0, 2.0, -1e7, 1e7, rc) / cylindrical_spreading(1.0, 2.0, rc), 1.0, 1e-6);
  // Power through a sphere of radius 3 m around a lateral dipole (free field, no absorption) = W.
  PropagationSettings s;
  s.ground_reflection = false;
  s.air_absorption = false;
  const PointSource dip{{0, 0, 0}, SourceKind::dipole, {0, 1, 0}};
  double flux = 0.0;
  const int nt = 200, np = 64;
  const double r = 3.0;
  for (int i = 0; i < nt; ++i) {
    const double mu = -1 + (i + 0.5) * 2.0 / nt;
    for (int j = 0; j < np; ++j) {
      const double phi = 2 * pi * (j + 0.5) / np;
      const double st = std::sqrt(1 - mu * mu);
      const Point3 p{r * st * std::cos(phi), r * st * std::sin(phi), r * mu};
      flux += point_source_transfer(dip, p, 1000.0, s) / s.air.impedance() * r * r * (2.0 / nt) * (2 * pi / np);
    }
  }
  EXPECT_NEAR(flux, 1.0, 1e-3);
}

TEST(Propagation, LineSourceAndBands) {
  PropagationSettings s;
  s.ground_reflection = false;
  s.air_absorption = false;
  const Point3 rec{0, 7.5, 0};
  // A long incoherent line of monopoles (no ground, no absorption) → cylindrical spreading.
  const LineSource line{-5000, 5000, 0, 0};
  EXPECT_NEAR(line_source_transfer(line, rec, 1000, s) / cylindrical_spreading(1.0, 7.5, s.air.impedance()), 1.0, 1e-3);
  // Band average of a frequency-independent transfer is the transfer.
  const auto band = signal::make_band(signal::BandKind::third_octave, 0);
  const PointSource mono{{0, 0, 0}};
  EXPECT_NEAR(point_source_band_transfer(mono, rec, band, s) / point_source_transfer(mono, rec, 1000, s), 1.0, 1e-10);
  // With air absorption the band value lies below the free-field value by ≈ α r.
  s.atmosphere = {20, 70, 101.325};
  s.air_absorption = true;
  const Point3 far{0, 500, 0};
  const double loss = 10 * std::log10(spherical_spreading(1.0, 500, s.air.impedance()) /
                                      point_source_band_transfer(mono, far, band, s));
  EXPECT_NEAR(loss, air_absorption_band_db(band, 500, s.atmosphere), 1e-6);
}

TEST(Receivers, PresetsAndSourcePositions) {
  const auto iso = iso3095_receiver();
  EXPECT_DOUBLE_EQ(iso.position.y, 7.5);
  EXPECT_DOUBLE_EQ(iso.position.z, 1.2);
  const auto s0 = seed000_receivers();
  ASSERT_EQ(s0.size(), 4u);
  EXPECT_NEAR(s0[0].position.y - (default_rail_y + 0.035), 0.03, 1e-12);
  EXPECT_DOUBLE_EQ(s0[1].position.y - default_rail_y, 1.5);
  EXPECT_DOUBLE_EQ(s0[2].position.y - default_rail_y, 3.0);
  EXPECT_DOUBLE_EQ(s0[3].position.y - default_rail_y, 6.0);
  for (int i = 1; i < 4; ++i) EXPECT_DOUBLE_EQ(s0[static_cast<std::size_t>(i)].position.z, 0.6);
  EXPECT_DOUBLE_EQ(rail_source_position(1.0).z, -0.07);
  EXPECT_DOUBLE_EQ(sleeper_source_position(1.0).z, -0.2);
  EXPECT_DOUBLE_EQ(wheel_source_position(0.0, 0.46).z, 0.46);
  EXPECT_THROW(iso3095_receiver(0.0, 0), InputError);
  EXPECT_THROW(image_geometry({0, 0, -0.3001}, iso.position, -0.2), InputError);
}

}  // namespace
}  // namespace railnoise::acoustics
