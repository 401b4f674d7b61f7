// SPDX-License-Identifier: GPL-3.0-or-later
// railnoise frf as a user runs it (issue 10, item 6): with no options, on every bundled track the
// analytic module describes (no joint), the FE receptance against the infinite track of
// track/analytic (Timoshenko rail on discrete supports, Heckl 1995) and, for the slab track,
// against the same Green's-function method with the slab as a Timoshenko beam on the resilient
// layer; the non-reflecting ends against a 60 m free-ended track; the EN 15461 decay rate against
// the frequency domain's own EN 15461 value and against the continuous-support closed form.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "railnoise/config/case_io.hpp"
#include "railnoise/core/error.hpp"
#include "railnoise/frequency/decay.hpp"
#include "railnoise/frequency/receptance.hpp"
#include "railnoise/pipeline/pipeline.hpp"
#include "railnoise/track/analytic.hpp"
#include "railnoise/track/rail_section.hpp"

using namespace railnoise;
namespace an = track::analytic;
using cplx = std::complex<double>;

namespace {

config::Case read(const std::string& file, std::vector<std::string> sets = {}) {
  return config::read_case_file(std::string(RAILNOISE_SOURCE_DIR) + "/" + file, sets);
}

an::BeamProperties rail_of(const config::Case& c) {
  const auto rail = track::resolve_rail_section(c.track.rail);
  auto b = track::analytic_beam(rail);
  b.loss_factor = rail.loss_factor;
  return b;
}

// The FE rail's own material at w: the time domain's (and frf's) generalised Maxwell fit of eta
// gives K_rail*(w) = K_rail m(w) (bending and shear alike), i.e. E and G scaled by Re m and the
// loss factor Im m / Re m. The analytic references with this material test the FE track and its
// ends alone; with the constant E(1 + i eta) they also see the fit's storage-stiffness drift
// (Kramers-Kronig, +-4 %).
an::BeamProperties rail_at(const pipeline::FrfRun& run, double w) {
  auto b = rail_of(run.resolved);
  if (!run.result.rail_damping) return b;
  const cplx m = run.result.rail_damping->modulus_factor(w);
  b.youngs_modulus_Pa *= m.real();
  b.shear_modulus_Pa *= m.real();
  b.loss_factor = m.imag() / m.real();
  return b;
}

// Supports 60 bays either side of x: the far ones' effect is below -70 dB (decay >= 2 dB/m).
std::vector<double> supports_around(const config::Case& c, double x) {
  const double s = c.track.sleeper_spacing_m, o = c.track.sleeper_offset_m;
  const double k0 = std::round((x - o) / s);
  std::vector<double> xs;
  for (int k = -60; k <= 60; ++k) xs.push_back(o + (k0 + k) * s);
  return xs;
}

// Slab track: the frequency domain's slab model with discrete fastenings (frequency/receptance,
// DiscreteTrack::slab): rail (free Timoshenko Green's function) on the pads to a Timoshenko slab on
// the resilient layer, by the Green's-function method. The FE track is the independent side. The
// library measures x from a fastening: shift by the fastening next to the load.
cplx slab_reference(const config::Case& c, const an::BeamProperties& rail, double w, double xF, double xr) {
  const auto& so = c.track.slab;
  frequency::DiscreteTrack t;
  t.rail = rail;
  t.support = track::analytic_support(c.track.support);
  t.support.single_layer = true;
  t.sleeper_spacing_m = c.track.sleeper_spacing_m;
  t.supports_each_side = 60;
  frequency::SlabFoundation f;
  f.slab.youngs_modulus_Pa = so.youngs_modulus_Pa;
  f.slab.shear_modulus_Pa = so.youngs_modulus_Pa / (2 * (1 + so.poisson_ratio));
  f.slab.density_kg_per_m3 = so.density_kg_per_m3;
  f.slab.area_m2 = so.width_m * so.thickness_m;
  f.slab.second_moment_m4 = so.width_m * std::pow(so.thickness_m, 3) / 12;
  f.slab.shear_coefficient = 5.0 / 6.0;
  f.layer_stiffness_N_per_m2 = so.layer_stiffness_N_per_m2;
  f.layer_damping_N_s_per_m2 = so.layer_damping_N_s_per_m2;
  t.slab = f;
  const double s = c.track.sleeper_spacing_m, o = c.track.sleeper_offset_m;
  const double shift = o + std::round((xF - o) / s) * s;
  return frequency::discrete_transfer_receptances(t, w, xF - shift, {xr - shift})[0];
}

cplx reference(const config::Case& c, const an::BeamProperties& rail, double w, double xF, double xr) {
  if (c.track.type == "slab") return slab_reference(c, rail, w, xF, xr);
  return an::timoshenko_discrete_receptance(rail, supports_around(c, xF), {track::analytic_support(c.track.support)},
                                            w, xF, {xr})[0];
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Median and largest relative |H| error of every curve of `r` over 50 Hz .. 5 kHz (and where);
// same_material: the reference rail has the FE's fitted complex modulus, else the constant eta.
std::tuple<double, double, double> error_against_reference(const pipeline::FrfRun& run, bool same_material) {
  std::vector<double> e;
  double worst = 0, f_worst = 0;
  for (const auto& cv : run.result.curves)
    for (std::size_t i = 0; i < run.result.f_Hz.size(); ++i) {
      const double f = run.result.f_Hz[i];
      if (f < 50 || f > 5000) continue;
      const double w = 2 * std::numbers::pi * f;
      const cplx H = reference(run.resolved, same_material ? rail_at(run, w) : rail_of(run.resolved), w, cv.x_force_m,
                               cv.x_response_m);
      e.push_back(std::abs(std::abs(cv.receptance[i]) - std::abs(H)) / std::abs(H));
      if (e.back() > worst) worst = e.back(), f_worst = f;
    }
  return {median(e), worst, f_worst};
}

}  // namespace

class FrfOnBundledTrack : public ::testing::TestWithParam<const char*> {};

// Issue 10's check: frf with no options, median |H| error <= 2 % over 50 Hz .. 5 kHz.
TEST_P(FrfOnBundledTrack, MatchesTheInfiniteTrackWithin2PercentMedian) {
  const auto run = pipeline::frf(read(GetParam(), {"frf.decay_rate=false"}));
  EXPECT_EQ(run.result.ends, "non_reflecting");
  for (bool same : {true, false}) {
    const auto [med, worst, f_worst] = error_against_reference(run, same);
    std::printf("%s, %s: median |H| error %.3f %%, largest %.2f %% at %.0f Hz (element %.4f m, track %.2f m, %d DOFs)\n",
                GetParam(), same ? "the FE's fitted rail material" : "constant eta", 100 * med, 100 * worst, f_worst,
                run.result.element_length_m, run.result.track_length_m, run.result.dofs);
    EXPECT_LE(med, 0.02) << (same ? "fitted material" : "constant eta");
  }
}

INSTANTIATE_TEST_SUITE_P(NoJoint, FrfOnBundledTrack,
                         ::testing::Values("bench/cases/reference_flat.toml", "cases/wheel_flat_150kmh.toml",
                                           "cases/wheel_flat_passby_150kmh.toml", "cases/urban_rolling_noise.toml"));

// The non-reflecting ends against a free-ended track 60 m beyond the points (waves returning from
// its ends have lost 2 x 60 m x the slowest decay, > 200 dB): equal at every frequency.
TEST(FrfEnds, NonReflectingEqualsAVeryLongFreeTrackAtEveryFrequency) {
  for (const char* file : {"bench/cases/reference_flat.toml", "cases/urban_rolling_noise.toml"}) {
    const std::vector<std::string> common = {"frf.decay_rate=false", "frf.f_step=\"5 Hz\""};
    auto sets = common;
    const auto nr = pipeline::frf(read(file, sets));
    sets.push_back("frf.ends=\"free\"");
    sets.push_back("frf.track_extension=\"60 m\"");
    const auto fr = pipeline::frf(read(file, sets));
    EXPECT_GT(fr.result.track_length_m, 5 * nr.result.track_length_m);
    double worst = 0, f_worst = 0;
    for (std::size_t c = 0; c < nr.result.curves.size(); ++c)
      for (std::size_t i = 0; i < nr.result.f_Hz.size(); ++i) {
        const cplx a = nr.result.curves[c].receptance[i], b = fr.result.curves[c].receptance[i];
        const double e = std::abs(a - b) / std::abs(b);
        if (e > worst) worst = e, f_worst = nr.result.f_Hz[i];
      }
    std::printf("%s: non-reflecting vs 60 m free track: largest |dH|/|H| %.2e at %.0f Hz\n", file, worst, f_worst);
    EXPECT_LT(worst, 1e-3) << file << " at " << f_worst << " Hz";
  }
}

// frf.ends = "absorbing" (the run's graded dashpot zones, frf's auto extension 3 bays + the zone)
// against the same 60 m free track: within 2 % in |H| at every frequency 10 Hz .. 5 kHz.
TEST(FrfEnds, AbsorbingZonesWithTheirAutoExtensionStayWithin2Percent) {
  const std::vector<std::string> common = {"frf.decay_rate=false", "frf.f_step=\"5 Hz\""};
  auto sets = common;
  sets.push_back("frf.ends=\"absorbing\"");
  const auto ab = pipeline::frf(read("bench/cases/reference_flat.toml", sets));
  sets = common;
  sets.push_back("frf.ends=\"free\"");
  sets.push_back("frf.track_extension=\"60 m\"");
  const auto fr = pipeline::frf(read("bench/cases/reference_flat.toml", sets));
  double worst = 0, f_worst = 0;
  for (std::size_t c = 0; c < ab.result.curves.size(); ++c)
    for (std::size_t i = 0; i < ab.result.f_Hz.size(); ++i) {
      const double a = std::abs(ab.result.curves[c].receptance[i]), b = std::abs(fr.result.curves[c].receptance[i]);
      if (std::abs(a - b) / b > worst) worst = std::abs(a - b) / b, f_worst = ab.result.f_Hz[i];
    }
  std::printf("absorbing zones vs 60 m free track: largest |H| difference %.2f %% at %.0f Hz\n", 100 * worst, f_worst);
  EXPECT_LT(worst, 0.02);
  bool warned = false;
  for (const auto& w : ab.result.warnings) warned |= w.find("frf.ends = absorbing") != std::string::npos;
  EXPECT_TRUE(warned);
}

namespace {

struct BandDecay {
  double f, fe, fd, wave, energy;  // centre; FE (frf); frequency domain EN 15461; continuous wave; energy
};

// Per band of run.result.decay_rates: the frequency domain's own EN 15461 value on the same track
// (frequency::discrete_transfer_receptances, same grid, same band frequencies) and the
// continuous-support Timoshenko rail's propagating-wave and energy decay (frequency/receptance
// WaveSum), band-weighted by the point mobility as frequency/rolling.cpp does.
std::vector<BandDecay> decay_references(const pipeline::FrfRun& run) {
  const auto& c = run.resolved;
  const double s = c.track.sleeper_spacing_m;
  frequency::DiscreteTrack d;
  d.rail = rail_of(c);  // at each frequency: the FE's fitted material (rail_at)
  d.support = track::analytic_support(c.track.support);
  d.sleeper_spacing_m = s;
  d.supports_each_side = 40;
  frequency::ContinuousTrack ct{d.rail, d.support, s, frequency::RailBeam::timoshenko};
  std::vector<double> xg, xr;
  for (double n : frequency::en15461_standard_grid_bays()) xg.push_back(n * s), xr.push_back(0.5 * s + n * s);
  std::vector<BandDecay> out;
  const int np = c.frf.decay_points_per_band;
  for (const auto& b : run.result.decay_rates) {
    const double lo = b.f_Hz / std::pow(10.0, 0.05), hi = b.f_Hz * std::pow(10.0, 0.05);
    std::vector<double> A2(xr.size(), 0.0);
    double num = 0, den = 0;
    for (int i = 0; i < np; ++i) {
      const double w = 2 * std::numbers::pi * (lo + (i + 0.5) * (hi - lo) / np);
      d.rail = ct.rail = rail_at(run, w);
      const auto H = frequency::discrete_transfer_receptances(d, w, 0.5 * s, xr);
      for (std::size_t n = 0; n < xr.size(); ++n) A2[n] += w * w * std::norm(H[n]) / np;
      const auto ws = frequency::continuous_track_waves(ct, w);
      const double v2 = w * w * std::norm(ws.receptance(0.0));
      num += v2, den += v2 / ws.propagating_decay_per_m();
    }
    ct.rail = rail_at(run, 2 * std::numbers::pi * b.f_Hz);
    const auto ws = frequency::continuous_track_waves(ct, 2 * std::numbers::pi * b.f_Hz);
    out.push_back({b.f_Hz, b.decay_rate_dB_per_m, frequency::en15461_decay_rate_dB_per_m(A2, xg),
                   frequency::decay_rate_dB_per_m_from_beta(num / den),
                   frequency::decay_rate_dB_per_m_from_beta(ws.energy_decay_per_m())});
  }
  return out;
}

}  // namespace

// decay_rate.csv against the frequency domain's EN 15461 on the same discrete track (Heckl's
// Green's-function model, no FE; the rail with the FE's fitted material at each frequency, as
// rail_at): the FE receptances are within 2 % (above), so the decay rates
// agree within 0.2 dB/m or 3 %, whichever is larger, in every band from 50 Hz to 5 kHz, with the
// rail loss factor 0.02. (With eta = 0 the nearly undamped pinned-pinned band, 1 kHz, differs by
// 0.41 dB/m and the 5 kHz band by 0.29 dB/m: docs/validation.md.)
TEST(FrfDecayRate, AgreesWithTheFrequencyDomainsEn15461) {
  for (const char* eta : {"0.02"}) {
    const auto run = pipeline::frf(read("bench/cases/reference_flat.toml",
                                        {"frf.f_max=\"5 kHz\"", "frf.f_step=\"1 kHz\"", std::string("track.rail.loss_factor=") + eta}));
    ASSERT_EQ(run.result.decay_rates.size(), 21u);
    for (const auto& b : decay_references(run)) {
      std::printf("eta %s  %6.0f Hz  FE %7.3f  freq-domain EN15461 %7.3f  continuous wave %7.3f  energy %7.3f dB/m\n", eta,
                  b.f, b.fe, b.fd, b.wave, b.energy);
      EXPECT_NEAR(b.fe, b.fd, std::max(0.2, 0.03 * b.fd)) << b.f << " Hz, eta " << eta;
    }
  }
}

// Issue 10's check: with eta = 0.02, where the discrete track tends to the continuously supported
// one (pads soft against the rail, above the pinned-pinned stop band: 2 - 5 kHz), the EN 15461
// decay rate of decay_rate.csv is within 0.2 dB/m of the closed form 8.686 |Im k| of the
// propagating wave of the Timoshenko rail on the smeared support (frequency/receptance WaveSum).
TEST(FrfDecayRate, TendsToTheContinuousSupportClosedFormWithin0p2dBPerM) {
  for (const char* k : {"100e6", "300e6"}) {
    const auto run = pipeline::frf(read("bench/cases/reference_flat.toml",
                                        {"frf.f_step=\"1 kHz\"", "track.rail.loss_factor=0.02",
                                         std::string("track.support.pad_stiffness=") + k, "track.support.pad_damping=10000"}));
    int compared = 0;
    for (const auto& b : decay_references(run)) {
      std::printf("pads %s N/m  %6.0f Hz  FE %7.3f  continuous wave %7.3f dB/m\n", k, b.f, b.fe, b.wave);
      if (b.f < 1900) continue;
      EXPECT_NEAR(b.fe, b.wave, 0.2) << b.f << " Hz, pads " << k;
      ++compared;
    }
    EXPECT_EQ(compared, 5);
  }
}

// Bad input: an unknown end treatment names the key and the choices; non-reflecting ends whose end
// bay would hold the fishplate are refused, naming frf.track_extension; the run's own mesh keys
// are named in a warning, not silently dropped.
TEST(FrfInput, BadEndsAndShortTracksAreRefusedWithTheKey) {
  try {
    (void)read("cases/insulated_joint_100kmh.toml", {"frf.ends=\"mirror\""});
    FAIL() << "frf.ends = mirror accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frf.ends"), std::string::npos) << e.what();
  }
  try {
    (void)pipeline::frf(read("cases/insulated_joint_100kmh.toml", {"frf.track_extension=\"0.05 m\"", "frf.decay_rate=false",
                                                                    "frf.f_max=\"200 Hz\""}));
    FAIL() << "a fishplate in the end bay accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frf.track_extension"), std::string::npos) << e.what();
  }
  const auto run = pipeline::frf(read("bench/cases/reference_flat.toml", {"frf.decay_rate=false", "frf.f_max=\"200 Hz\""}));
  bool named = false;
  for (const auto& w : run.result.warnings) named |= w.find("track.element_length = 0.15 m") != std::string::npos;
  EXPECT_TRUE(named);
}
