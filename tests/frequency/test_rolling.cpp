// SPDX-License-Identifier: GPL-3.0-or-later
// Frequency-domain rolling-noise interaction (railnoise/frequency/rolling.hpp): contact force for
// one roughness wavelength against the hand-written closed form, the speed law
// (physics-and-standards.md §8), energy consistency of the rail field, roughness inputs, errors.
#include "railnoise/frequency/rolling.hpp"

#include "common.hpp"
#include "railnoise/contact/hertz.hpp"
#include "railnoise/core/error.hpp"
#include "railnoise/frequency/decay.hpp"
#include "railnoise/signal/bands.hpp"
#include "railnoise/signal/weighting.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace railnoise::frequency;
using namespace freqtest;
namespace sig = railnoise::signal;

namespace {

double hertz_stiffness_50kN() {
  return linearised_contact_stiffness(railnoise::contact::hertz_constants({}, {}, {}), 50e3);
}

// ISO 3095:2013 Figure 2 rail roughness limit (physics-and-standards.md §1.3), dB re 1 um, at the
// nominal third-octave wavelengths 40 cm ... 0.315 cm.
RoughnessSpectrum iso3095_limit() {
  RoughnessSpectrum r;
  r.wavelength_m = {0.40, 0.315, 0.25, 0.20, 0.16, 0.125, 0.10, 0.08, 0.063, 0.05, 0.04,
                    0.0315, 0.025, 0.02, 0.016, 0.0125, 0.01, 0.008, 0.0063, 0.005, 0.004, 0.00315};
  r.level_dB = {17.1, 15.0, 13.0, 11.0, 9.0, 7.0, 4.9, 2.9, 0.9, -1.1, -3.2,
                -5.0, -5.6, -6.2, -6.8, -7.4, -8.0, -8.6, -9.2, -9.8, -10.4, -11.0};
  return r;
}

// CNOSSOS-EU Table G-1b column M, "average network" rail roughness (physics-and-standards.md §1.6),
// dB re 1 um, 400 mm ... 3.15 mm.
RoughnessSpectrum cnossos_average_network() {
  RoughnessSpectrum r = iso3095_limit();
  r.level_dB = {13.5, 10.5, 9, 6.5, 5.5, 5, 3.5, 2, 0.1, -0.2, -0.3,
                -0.8, -3, -5, -7, -8, -9, -10, -12, -13, -14, -15};
  return r;
}

double sum(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s;
}

// Least-squares slope of y against lg x.
double slope_per_decade(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) { mx += std::log10(x[i]); my += y[i]; }
  mx /= x.size(); my /= x.size();
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double dx = std::log10(x[i]) - mx;
    sxy += dx * (y[i] - my);
    sxx += dx * dx;
  }
  return sxy / sxx;
}

}  // namespace

TEST(ContactForce, SingleWavelengthRigidWheelOnEulerBernoulliRail) {
  // r(x) = r0 cos(2 pi x / lambda) at V: one line at f = V/lambda.
  const double r0 = 10e-6, lambda = 0.03, V = 30.0, f = V / lambda, w = 2 * kPi * f;
  const double M = 600.0, kH = hertz_stiffness_50kN();
  const ContinuousTrack track{uic60(), one_layer(300e6, 0.25), 0.6, RailBeam::euler_bernoulli};

  // Closed form by hand: s = (k_pad/L)(1 + i eta_p), k^4 = (m w^2 - s)/(E(1 + i eta_r) I),
  // alpha_R = -(1 + i)/(4 E*I k^3), alpha_W = -1/(M w^2), alpha_C = 1/k_H, F = r0/(sum).
  const cplx s = 300e6 / 0.6 * cplx(1.0, 0.25);
  const cplx EI = 210e9 * cplx(1.0, 0.02) * 3.038e-5;
  const cplx k = eb_root_by_enumeration((60.2 * w * w - s) / EI);
  const cplx aR = -(1.0 + kI) / (4.0 * EI * k * k * k);
  const cplx aW = -1.0 / (M * w * w);
  const cplx aC = 1.0 / kH;
  const cplx F = r0 / (aW + aR + aC);

  const ContactResponse c = contact_response(wheel_receptance(WheelModel{M, {}}, w),
                                             rail_point_receptance(track, w), contact_receptance(kH), w);
  EXPECT_LT(std::abs(r0 * c.force_per_roughness - F) / std::abs(F), 1e-12);
  EXPECT_LT(std::abs(r0 * c.rail_velocity - kI * w * aR * F) / std::abs(w * aR * F), 1e-12);
  EXPECT_LT(std::abs(r0 * c.wheel_velocity - kI * w * aW * F) / std::abs(w * aW * F), 1e-12);
  std::printf("f = %.0f Hz: |F| = %.1f N for r0 = 10 um; |aW| %.2e, |aR| %.2e, |aC| %.2e m/N\n", f,
              std::abs(F), std::abs(aW), std::abs(aR), std::abs(aC));

  // Through the band pipeline: one band, one point at its centre (f_1 + f_2)/2, and the speed set so
  // that V/lambda falls on it; the band mean square of r is r0^2/2.
  sig::BandSet one;
  one.bands.push_back(sig::make_band(sig::BandKind::third_octave, 0));
  const double fmid = 0.5 * (one.bands[0].lower + one.bands[0].upper);
  const double wm = 2 * kPi * fmid;
  const cplx km = eb_root_by_enumeration((60.2 * wm * wm - s) / EI);
  const cplx Fm = r0 / (-1.0 / (M * wm * wm) - (1.0 + kI) / (4.0 * EI * km * km * km) + aC);
  InteractionOptions opt;
  opt.points_per_band = 1;
  const InteractionSpectra is = interaction_spectra(WheelModel{M, {}}, kH, track, one, opt);
  const std::vector<double> r2{0.5 * r0 * r0};
  const FrequencyDomainVibration v = frequency_domain_vibration(is, r2, FieldLayout{});
  EXPECT_NEAR(v.contact_force_ms[0] / (0.5 * std::norm(Fm)), 1.0, 1e-12);
  EXPECT_NEAR(v.wheel_ms[0][0] / (0.5 * std::norm(wm * Fm / (M * wm * wm))), 1.0, 1e-12);
}

namespace {

// Speed study: total (unweighted) rail velocity, rail line integral, wheel velocity and force
// levels for a roughness fixed in wavelength; bands 125 Hz - 6.3 kHz (all band centres map into the
// 0.315 - 40 cm wavelength range at 80 ... 160 km/h). Returns the slopes in dB per decade of V.
struct SpeedSlopes { double rail, line, wheel, force, rail_A; };
SpeedSlopes speed_slopes(const RailModel& rail, const RoughnessSpectrum& r) {
  const auto bands = sig::make_band_set(sig::BandKind::third_octave, 125.0, 6300.0);
  const InteractionSpectra is = interaction_spectra(WheelModel{600.0, {}}, hertz_stiffness_50kN(), rail, bands);
  std::vector<double> V, Lrail, Lwheel, Lforce, Lline, LrailA;
  for (double kmh : {80.0, 100.0, 120.0, 140.0, 160.0}) {
    const double v = kmh / 3.6;
    const auto fd = frequency_domain_vibration(is, roughness_ms_from_wavelength_bands(r, v, bands), FieldLayout{});
    V.push_back(v);
    Lrail.push_back(10 * std::log10(sum(fd.rail_contact_ms) / 2.5e-15));  // dB re 5e-8 m/s
    Lwheel.push_back(10 * std::log10(sum(fd.wheel_ms[0]) / 2.5e-15));
    Lforce.push_back(10 * std::log10(sum(fd.contact_force_ms)));
    Lline.push_back(10 * std::log10(sum(fd.rail_line_integral)));
    double a = 0.0;  // A-weighted rail velocity (a proxy for the radiated sound above ~500 Hz)
    for (std::size_t b = 0; b < bands.size(); ++b)
      a += fd.rail_contact_ms[b] * std::pow(10.0, sig::weighting_db(sig::Weighting::A, bands.bands[b].centre) / 10);
    LrailA.push_back(10 * std::log10(a / 2.5e-15));
  }
  return {slope_per_decade(V, Lrail), slope_per_decade(V, Lline), slope_per_decade(V, Lwheel),
          slope_per_decade(V, Lforce), slope_per_decade(V, LrailA)};
}

// Test-local Hertzian line contact filter |2 J1(ka)/(ka)|^2 (Remington 1987), band-averaged over
// the wavenumbers of each wavelength band, applied to a spectrum -- only to build a realistic
// effective roughness for the speed test, independently of the roughness module.
RoughnessSpectrum with_line_filter(RoughnessSpectrum r, double a) {
  for (std::size_t i = 0; i < r.wavelength_m.size(); ++i) {
    const double k = 2 * kPi / r.wavelength_m[i];
    double m = 0.0;
    const int n = 64;
    for (int j = 0; j < n; ++j) {
      const double kj = k * std::pow(10.0, -0.05 + 0.1 * (j + 0.5) / n);
      const double x = kj * a;
      m += std::pow(2.0 * std::cyl_bessel_j(1.0, x) / x, 2) / n;
    }
    r.level_dB[i] += 10 * std::log10(m);
  }
  return r;
}

const std::vector<RailModel>& speed_models() {
  static const std::vector<RailModel> m{
      ContinuousTrack{uic60(), two_layer(), 0.6, RailBeam::timoshenko},
      ContinuousTrack{uic60(), two_layer(), 0.6, RailBeam::euler_bernoulli}};
  return m;
}

}  // namespace

TEST(SpeedLaw, RoughnessFallingAsLambdaCubedGivesExactly30LogV) {
  // Band mean squares r^2 ∝ lambda^3 (3 dB per third octave): at a fixed frequency band
  // r^2 ∝ V^3 while every receptance is speed independent, so every level rises by 30 lg V.
  RoughnessSpectrum r = iso3095_limit();
  for (std::size_t i = 0; i < r.level_dB.size(); ++i) r.level_dB[i] = 30 * std::log10(r.wavelength_m[i] / 0.1);
  for (const RailModel& m : speed_models()) {
    const SpeedSlopes s = speed_slopes(m, r);
    EXPECT_NEAR(s.rail, 30.0, 1e-6);
    EXPECT_NEAR(s.line, 30.0, 1e-6);
    EXPECT_NEAR(s.wheel, 30.0, 1e-6);
  }
}

TEST(SpeedLaw, TotalRailVelocityRisesAbout30LogV) {
  // The ISO 3095 limit as the rail roughness, seen through the Hertzian line filter of the 50 kN
  // contact (semi-axis a = 5.68 mm): the effective roughness falls steeply below ~3 cm.
  const auto patch = railnoise::contact::hertz_patch(railnoise::contact::hertz_constants({}, {}, {}), 50e3);
  const RoughnessSpectrum eff = with_line_filter(iso3095_limit(), patch.semi_axis_rolling_m);
  for (const RailModel& m : speed_models()) {
    const SpeedSlopes s = speed_slopes(m, eff);
    const SpeedSlopes raw = speed_slopes(m, iso3095_limit());
    std::printf("%s: dB/decade of V, filtered ISO 3095: rail %.1f (A-weighted %.1f), line integral %.1f, wheel %.1f, "
                "force %.1f; unfiltered: rail %.1f (A %.1f), line %.1f\n", rail_model_name(m).c_str(), s.rail,
                s.rail_A, s.line, s.wheel, s.force, raw.rail, raw.rail_A, raw.line);
    EXPECT_GT(s.rail, 20.0);
    EXPECT_LT(s.rail, 40.0);
    EXPECT_GT(s.line, 20.0);
    EXPECT_LT(s.line, 40.0);
    const SpeedSlopes net = speed_slopes(m, with_line_filter(cnossos_average_network(), patch.semi_axis_rolling_m));
    std::printf("   CNOSSOS average-network roughness, filtered: rail %.1f (A-weighted %.1f), line %.1f dB/decade\n",
                net.rail, net.rail_A, net.line);
    // Reported, not asserted: the unweighted rail velocity is dominated by 125-250 Hz, where this
    // spectrum's wavelengths (15-35 cm at these speeds) rise only ~10-20 dB/decade: the model's
    // exponent is 10 n for a local slope r^2 ∝ lambda^n (see the lambda^3 test).
    EXPECT_GT(net.rail, 10.0);
    // Unfiltered, the ISO 3095 limit rises only 2 dB per third octave of wavelength (r^2 ∝ lambda^2)
    // and 0.6 dB below 3.15 cm: the levels then rise by at most 20 lg V.
    EXPECT_LT(raw.rail, 20.5);
    EXPECT_GT(raw.rail, 5.0);
  }
}

TEST(RailField, LineIntegralOfTheFieldIsV0SquaredOverBeta) {
  const auto bands = sig::make_band_set(sig::BandKind::third_octave, 100.0, 5000.0);
  const RailModel rail = ContinuousTrack{uic60(), two_layer(), 0.6, RailBeam::timoshenko};
  const InteractionSpectra is = interaction_spectra(WheelModel{600.0, {}}, hertz_stiffness_50kN(), rail, bands);
  const double V = 120 / 3.6;
  const auto r2 = roughness_ms_from_wavelength_bands(iso3095_limit(), V, bands);
  FieldLayout lay;
  for (double x = -150.0; x <= 150.0 + 1e-9; x += 0.01) lay.rail_x_m.push_back(x);
  lay.wheel_x_m = {0.0};
  const auto fd = frequency_domain_vibration(is, r2, lay);
  for (std::size_t b = 0; b < bands.size(); ++b) {
    double num = 0.0;
    for (std::size_t j = 0; j < fd.rail_x_m.size(); ++j) num += fd.rail_dx_m[j] * fd.rail_ms[j][b];
    // Trapezoid error at the cusp x = 0: ~ (2 beta h)^2 / 12 with h = 1 cm.
    EXPECT_NEAR(num / fd.rail_line_integral[b], 1.0, 5e-4) << bands.bands[b].label;
    // Band decay rate = 8.686 <|v0|^2> / <|v0|^2/beta> by construction: v0^2 / line = 2 beta_band... 
    const double beta_band = fd.rail_contact_ms[b] / fd.rail_line_integral[b];
    EXPECT_NEAR(decay_rate_dB_per_m_from_beta(beta_band), fd.decay_rate_dB_per_m[b], 1e-9 * fd.decay_rate_dB_per_m[b]);
  }
  // The pass-by average moves the field but keeps its integral (when the grid covers the pass).
  FieldLayout pass = lay;
  pass.wheel_x_m = {-20.0, -17.5, 0.0, 2.5};
  pass.speed_m_per_s = V;
  pass.duration_s = 1.0;
  const auto fp = frequency_domain_vibration(is, r2, pass);
  for (std::size_t b = 0; b < bands.size(); ++b) {
    double num = 0.0;
    for (std::size_t j = 0; j < fp.rail_x_m.size(); ++j) num += fp.rail_dx_m[j] * fp.rail_ms[j][b];
    EXPECT_NEAR(num / (4.0 * fp.rail_line_integral[b]), 1.0, 1e-3) << bands.bands[b].label;
  }
  ASSERT_EQ(fp.wheel_ms.size(), 4u);
  EXPECT_EQ(fp.wheel_ms[3], fp.wheel_ms[0]);
}

TEST(RailField, SleeperVelocityFromThePadTransmissibility) {
  const auto bands = sig::make_band_set(sig::BandKind::third_octave, 100.0, 2000.0);
  const ContinuousTrack t{uic60(), two_layer(), 0.6, RailBeam::timoshenko};
  InteractionOptions opt;
  opt.points_per_band = 1;
  const InteractionSpectra is = interaction_spectra(WheelModel{600.0, {}}, hertz_stiffness_50kN(), t, bands, opt);
  ASSERT_TRUE(is.has_sleepers);
  const std::vector<double> r2(bands.size(), 1e-12);
  FieldLayout lay;
  lay.rail_x_m = {0.0, 1.2};
  lay.sleeper_x_m = {0.0, 1.2};
  const auto fd = frequency_domain_vibration(is, r2, lay);
  for (std::size_t b = 0; b < bands.size(); ++b) {
    const double w = 2 * kPi * is.frequency_Hz[b][0];
    const double T2 = std::norm(sleeper_transmissibility(t.support, w));
    EXPECT_NEAR(fd.sleeper_ms[1][b] / (fd.rail_ms[1][b] * T2), 1.0, 1e-12);
  }
  // Single layer and slab: no sleepers.
  const InteractionSpectra s1 = interaction_spectra(WheelModel{600.0, {}}, hertz_stiffness_50kN(),
                                                    ContinuousTrack{uic60(), one_layer(), 0.6}, bands, opt);
  EXPECT_FALSE(s1.has_sleepers);
}

TEST(Models, DiscreteAndSlabTracksThroughThePipeline) {
  const auto bands = sig::make_band_set(sig::BandKind::third_octave, 200.0, 3150.0);
  const WheelModel wheel{600.0, {{360.0, 150.0, 0.002}}};
  InteractionOptions opt;
  opt.points_per_band = 2;
  DiscreteTrack d{uic60(), two_layer(), 0.6, 30, LoadPosition::span_averaged, 3, {}};
  const auto t0 = std::chrono::steady_clock::now();
  const InteractionSpectra sd = interaction_spectra(wheel, hertz_stiffness_50kN(), d, bands, opt);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(sd.decay_used, DecaySource::en15461);
  const InteractionSpectra sc = interaction_spectra(wheel, hertz_stiffness_50kN(),
                                                    ContinuousTrack{uic60(), two_layer(), 0.6}, bands, opt);
  std::printf("discrete (%.0f ms) vs continuous Timoshenko: band, DR EN 15461 discrete / continuous, |F|^2 ratio\n", ms);
  for (std::size_t b = 0; b < bands.size(); ++b) {
    EXPECT_DOUBLE_EQ(sd.decay_rate_dB_per_m[b], sd.decay_rate_en15461_dB_per_m[b]);
    EXPECT_TRUE(std::isnan(sd.decay_rate_wave_dB_per_m[b]));
    EXPECT_GT(sd.decay_rate_dB_per_m[b], 2.0 * sd.en15461_floor_dB_per_m);
    std::printf("  %6s Hz: %.2f / %.2f dB/m, %.2f\n", bands.bands[b].label.c_str(), sd.decay_rate_dB_per_m[b],
                sc.decay_rate_en15461_dB_per_m[b], sum(sd.force2[b]) / sum(sc.force2[b]));
  }
  // Where the support is effectively continuous (low frequency) the two agree closely.
  EXPECT_NEAR(sd.decay_rate_dB_per_m[0] / sc.decay_rate_en15461_dB_per_m[0], 1.0, 0.2);

  SlabTrack slab;
  slab.rail = uic60();
  slab.pad_stiffness_N_per_m2 = 40e6 / 0.6;
  slab.pad_loss_factor = 0.2;
  slab.slab_bending_stiffness_N_m2 = 30e9 * 1.3 * 0.008 / 12;
  slab.slab_loss_factor = 0.05;
  slab.slab_mass_per_m_kg = 650;
  slab.layer_stiffness_N_per_m2 = 100e6;
  slab.layer_loss_factor = 0.3;
  // The slab's slow rail wave (about 0.25 dB/m here) is still 10 dB up at the end of the standard
  // grid (39.6 m): the grid truncates its tail. A longer grid (to 400 bays) removes that error.
  // One frequency per band here, so that the comparison is not blurred by the two different band
  // averages (EN 15461: mobility-weighted |A|^2; energy: |v_R|^2-weighted mean of 1/beta).
  InteractionOptions longer = opt;
  longer.points_per_band = 1;
  InteractionOptions single = longer;
  longer.en15461_grid_bays = en15461_standard_grid_bays();
  for (double g : {80.0, 100.0, 130.0, 160.0, 200.0, 250.0, 300.0, 350.0, 400.0}) longer.en15461_grid_bays.push_back(g);
  const InteractionSpectra ss = interaction_spectra(wheel, hertz_stiffness_50kN(), slab, bands, longer);
  const InteractionSpectra ss_std = interaction_spectra(wheel, hertz_stiffness_50kN(), slab, bands, single);
  EXPECT_EQ(ss.rail_model, "slab_track");
  EXPECT_TRUE(ss.has_sleepers);  // the slab under the rail is carried as the "sleeper" field
  for (std::size_t b = 0; b < bands.size(); ++b) {
    EXPECT_GT(ss.decay_rate_dB_per_m[b], 0.0);
    std::printf("slab %6s Hz: EN 15461 standard grid %.3f, to 400 bays %.3f, energy %.3f, wave %.3f dB/m\n",
                bands.bands[b].label.c_str(), ss_std.decay_rate_en15461_dB_per_m[b], ss.decay_rate_en15461_dB_per_m[b],
                ss.decay_rate_energy_dB_per_m[b], ss.decay_rate_wave_dB_per_m[b]);
    EXPECT_NEAR(ss.decay_rate_en15461_dB_per_m[b] / ss.decay_rate_energy_dB_per_m[b], 1.0, 0.05)
        << bands.bands[b].label;
    EXPECT_NEAR(ss_std.decay_rate_en15461_dB_per_m[b] / ss.decay_rate_energy_dB_per_m[b], 1.0, 0.15);
  }
  // Asking for a wave decay on the discrete model is a user error.
  opt.decay = DecaySource::propagating_wave;
  EXPECT_THROW(interaction_spectra(wheel, hertz_stiffness_50kN(), d, bands, opt), railnoise::InputError);
}

TEST(Roughness, WavelengthBandsAndPsd) {
  const auto bands = sig::make_band_set(sig::BandKind::third_octave, 500.0, 2000.0);
  // At V = 50 m/s the 1 kHz band centre is lambda = 5 cm: the level -1.1 dB is carried over.
  const auto r2 = roughness_ms_from_wavelength_bands(iso3095_limit(), 50.0, bands);
  std::size_t i1k = 0;
  for (std::size_t b = 0; b < bands.size(); ++b) if (bands.bands[b].index == 0) i1k = b;
  EXPECT_NEAR(10 * std::log10(r2[i1k] / 1e-12), -1.1, 1e-9);
  // Between tabulated wavelengths: linear in lg(lambda). 500 Hz band centre at 50 m/s: 0.0998 m.
  const double lam = 50.0 / bands.bands[0].centre;
  const double t = (std::log10(lam) - std::log10(0.08)) / (std::log10(0.10) - std::log10(0.08));
  EXPECT_NEAR(10 * std::log10(r2[0] / 1e-12), 2.9 + t * (4.9 - 2.9), 1e-9);

  // PSD: constant S gives S (Omega_2 - Omega_1); S = c / Omega^2 gives c (1/Omega_1 - 1/Omega_2).
  const double V = 40.0;
  const auto c1 = roughness_ms_from_psd([](double) { return 2e-12; }, V, bands);
  const auto c2 = roughness_ms_from_psd([](double O) { return 3e-9 / (O * O); }, V, bands);
  for (std::size_t b = 0; b < bands.size(); ++b) {
    const double O1 = 2 * kPi * bands.bands[b].lower / V, O2 = 2 * kPi * bands.bands[b].upper / V;
    EXPECT_NEAR(c1[b] / (2e-12 * (O2 - O1)), 1.0, 1e-12);
    EXPECT_NEAR(c2[b] / (3e-9 * (1 / O1 - 1 / O2)), 1.0, 1e-8);
  }
}

TEST(Roughness, InputErrors) {
  const auto bands = sig::make_band_set(sig::BandKind::third_octave, 100.0, 5000.0);
  // At 10 m/s the 5 kHz band needs lambda = 2 mm, below the ISO 3095 table.
  EXPECT_THROW(roughness_ms_from_wavelength_bands(iso3095_limit(), 10.0, bands), railnoise::InputError);
  RoughnessSpectrum bad = iso3095_limit();
  bad.level_dB.pop_back();
  EXPECT_THROW(roughness_ms_from_wavelength_bands(bad, 30.0, bands), railnoise::InputError);
  EXPECT_THROW(roughness_ms_from_psd([](double) { return -1.0; }, 30.0, bands), railnoise::InputError);

  const InteractionSpectra is = interaction_spectra(WheelModel{600.0, {}}, hertz_stiffness_50kN(),
                                                    ContinuousTrack{uic60(), two_layer(), 0.6}, bands);
  const std::vector<double> short_r2(3, 1e-12);
  EXPECT_THROW(frequency_domain_vibration(is, short_r2, FieldLayout{}), railnoise::InputError);
  std::vector<double> neg(bands.size(), 1e-12);
  neg[2] = -1;
  EXPECT_THROW(frequency_domain_vibration(is, neg, FieldLayout{}), railnoise::InputError);
  EXPECT_THROW(interaction_spectra(WheelModel{600.0, {}}, 0.0, ContinuousTrack{}, bands), railnoise::InputError);
  // A lossless track has an undamped propagating wave: the field would not decay.
  ContinuousTrack lossless{uic60(0.0), one_layer(300e6, 0.0), 0.6, RailBeam::euler_bernoulli};
  EXPECT_THROW(interaction_spectra(WheelModel{600.0, {}}, 1e9, lossless, bands), railnoise::InputError);
}

// A SampledTrack (the waveguide rail's way in, run.rail_model = "waveguide") filled with the discrete
// Timoshenko beam's own receptances gives that beam's results: the sampled path adds nothing.
TEST(Models, SampledTrackWithTheBeamsReceptancesReproducesTheBeam) {
  const auto bands = sig::make_band_set(sig::BandKind::third_octave, 200.0, 1000.0);
  const WheelModel wheel{600.0, {{360.0, 150.0, 0.002}}};
  InteractionOptions opt;
  opt.points_per_band = 2;
  const DiscreteTrack d{uic60(), two_layer(), 0.6, 30, LoadPosition::span_averaged, 3, {}};
  SampledTrack st;
  st.name = "beam_sampled", st.support = d.support, st.sleeper_spacing_m = 0.6, st.discrete = true;
  st.load_x_m = discrete_load_positions(d), st.grid_load_x_m = 0.3;
  for (double bays : en15461_standard_grid_bays()) st.grid_m.push_back(bays * 0.6);
  std::vector<double> xr;
  for (double x : st.grid_m) xr.push_back(0.3 + x);
  for (double f : interaction_sample_frequencies(bands, opt.points_per_band)) {
    const double w = 2 * std::numbers::pi * f;
    RailSample s;
    s.f_Hz = f;
    for (double xF : st.load_x_m) {
      const cplx a = discrete_point_receptance(d, w, xF);
      s.contact.push_back(Mat2c{{{a, 0.0}, {0.0, 0.0}}}), s.radiating.push_back({a, 0.0});
    }
    s.transfer_vertical = discrete_transfer_receptances(d, w, 0.3, xr);
    st.samples.push_back(s);
  }
  const InteractionSpectra beam = interaction_spectra(wheel, hertz_stiffness_50kN(), d, bands, opt);
  const InteractionSpectra sampled = interaction_spectra(wheel, hertz_stiffness_50kN(), st, bands, opt);
  EXPECT_EQ(sampled.rail_model, "beam_sampled");
  EXPECT_EQ(sampled.decay_used, DecaySource::en15461);
  for (std::size_t b = 0; b < bands.size(); ++b) {
    EXPECT_NEAR(sum(sampled.force2[b]) / sum(beam.force2[b]), 1.0, 1e-12);
    EXPECT_NEAR(sum(sampled.rail_v2[b]) / sum(beam.rail_v2[b]), 1.0, 1e-12);
    // The sleepers: the beam takes the rail at each support from its discrete solve (T u_r(x_n)); a
    // sampled rail has no support displacements, so its sleepers follow the local pad-sleeper
    // transmissibility |T|^2 of the rail under the load (docs/frequency.md §8).
    for (std::size_t i = 0; i < sampled.sleeper_T2[b].size(); ++i) {
      const double T2 = std::norm(sleeper_transmissibility(d.support, 2 * std::numbers::pi * sampled.frequency_Hz[b][i]));
      EXPECT_NEAR(sampled.sleeper_T2[b][i] / T2, 1.0, 1e-12);
    }
    EXPECT_NEAR(sampled.decay_rate_dB_per_m[b], beam.decay_rate_dB_per_m[b], 1e-9);
  }
  // The sampled rail holds no single wave: asking for one is refused by name.
  opt.decay = DecaySource::energy;
  try {
    interaction_spectra(wheel, hertz_stiffness_50kN(), st, bands, opt);
    ADD_FAILURE() << "accepted decay = energy";
  } catch (const railnoise::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frequency.decay"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("EN 15461 on its transfer receptances"), std::string::npos) << e.what();
  }
}
