// SPDX-License-Identifier: GPL-3.0-or-later
// railnoise::analysis::compare at library level, on results folders written here in the formats of
// railnoise run and frf: a record against itself, a known delay and gain at another sampling rate,
// an FRF against analytic single-DOF curves (asymptotes, peak frequency, receptance -> mobility),
// a calibrated pass-by WAV, and every kind of bad input refused with a message naming the problem.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "railnoise/analysis/compare.hpp"
#include "railnoise/analysis/wav.hpp"
#include "railnoise/core/error.hpp"

// CompareOptions are given as designated initializers naming only the fields a test sets.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace fs = std::filesystem;
using namespace railnoise;
using namespace railnoise::analysis;

namespace {

constexpr double kPi = std::numbers::pi;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / fmt::format("railnoise_test_compare_{}", ::getpid()) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write_text(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

// A time series CSV: time column, then the columns.
void write_series(const fs::path& p, const std::string& time_name, double t0, double fs,
                  const std::vector<std::string>& names, const std::vector<std::vector<double>>& cols) {
  std::string out = "# written by test_compare\n" + time_name;
  for (const auto& n : names) out += "," + n;
  out += "\n";
  for (std::size_t i = 0; i < cols[0].size(); ++i) {
    out += fmt::format("{:.12g}", t0 + static_cast<double>(i) / fs);
    for (const auto& c : cols) out += fmt::format(",{:.17g}", c[i]);
    out += "\n";
  }
  write_text(p, out);
}

// The results folder of a time-domain run: summary.json (run.max_frequency_Hz) and time_history.csv.
fs::path write_run_folder(const std::string& name, double fs, double max_frequency, const std::vector<std::string>& names,
                          const std::vector<std::vector<double>>& cols) {
  const fs::path d = temp_dir(name);
  write_text(d / "summary.json", fmt::format("{{\"run\": {{\"max_frequency_Hz\": {}}}}}\n", max_frequency));
  write_series(d / "time_history.csv", "t_s", 0.0, fs, names, cols);
  return d;
}

// A Gaussian burst of tones at the exact third-octave centres 50 Hz .. 8 kHz, centred at tc (s).
double burst(double t, double tc) {
  double s = 0;
  for (int x = -13; x <= 9; ++x) {
    const double f = 1000 * std::pow(10.0, x / 10.0);
    s += std::sin(2 * kPi * f * (t - tc) + 0.7 * x);
  }
  const double sigma = 0.05;
  return s * std::exp(-0.5 * (t - tc) * (t - tc) / (sigma * sigma));
}

std::vector<double> sample_burst(double fs, std::size_t n, double tc, double gain = 1.0) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = gain * burst(static_cast<double>(i) / fs, tc);
  return x;
}

template <class F>
std::string input_error_text(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    std::string s;
    for (const auto& d : e.diagnostics()) s += d.format() + "\n";
    return s;
  }
  return "(no InputError)";
}

}  // namespace

TEST(Compare, RecordAgainstItselfGivesZeroDecibelsLagZeroCorrelationOne) {
  const double fs = 20000;
  const auto x = sample_burst(fs, 8000, 0.2);
  const fs::path run = write_run_folder("self", fs, 5000, {"wheel_acceleration_m_per_s2[wheel1]"}, {x});
  const Comparison c = compare((run / "time_history.csv").string(), run.string(),
                               {.columns = {"wheel_acceleration_m_per_s2[wheel1]"}});
  EXPECT_EQ(c.kind, CompareKind::axlebox);  // told from the name
  ASSERT_EQ(c.pairs.size(), 1u);
  const auto& p = c.pairs[0];
  ASSERT_TRUE(p.time);
  EXPECT_EQ(p.time->lag_samples, 0);
  EXPECT_EQ(p.time->lag_s, 0.0);
  EXPECT_NEAR(p.time->correlation, 1.0, 1e-12);
  EXPECT_EQ(p.time->resampled, "none");
  ASSERT_GT(p.bands.size(), 15u);
  for (const auto& b : p.bands) EXPECT_NEAR(b.difference_db, 0.0, 1e-9) << b.band.label;
  EXPECT_NEAR(p.overall_difference_db, 0.0, 1e-9);
  // run.max_frequency = 5 kHz limits the bands: the 5 kHz band's exact centre, 5012 Hz, lies above it
  EXPECT_EQ(p.bands.back().band.label, "4000");
}

TEST(Compare, KnownDelayAndGainAtAnotherSamplingRateAreRecovered) {
  // Run: 100 kHz, 0.5 s, burst at 0.2 s. Measured: 25.6 kHz, 0.6 s from t0 = -0.05 s, burst at
  // 0.2 + 0.0173 s on the same clock, gain 1.8 (+5.1055 dB).
  const double fs_run = 100000, fs_m = 25600, delay = 0.0173, gain = 1.8, t0 = -0.05;
  const auto run_x = sample_burst(fs_run, 50000, 0.2);
  const auto m_x = sample_burst(fs_m, 15360, 0.2 + delay - t0, gain);
  const fs::path run = write_run_folder("delay", fs_run, 10000, {"wheel_acceleration_m_per_s2[wheel1]"}, {run_x});
  const fs::path m = temp_dir("delay_measured") / "aba.csv";
  write_series(m, "time_s", t0, fs_m, {"axlebox_acceleration_m_per_s2"}, {m_x});
  const Comparison c = compare(m.string(), run.string(), {});
  ASSERT_EQ(c.pairs.size(), 1u);
  const auto& p = c.pairs[0];
  EXPECT_EQ(p.computed, "wheel_acceleration_m_per_s2[wheel1]");
  ASSERT_TRUE(p.time);
  EXPECT_EQ(p.time->resampled, "computed");
  EXPECT_DOUBLE_EQ(p.time->sampling_rate_Hz, fs_m);
  EXPECT_NEAR(p.time->lag_s, delay, 1.0 / fs_m);  // within one sample
  EXPECT_GT(p.time->correlation, 0.99);
  const double expected_db = 20 * std::log10(gain);
  int checked = 0;
  for (const auto& b : p.bands)
    if (b.band.centre > 45 && b.band.centre < 9000) {  // the bands holding the tones
      EXPECT_NEAR(b.difference_db, expected_db, 0.01) << b.band.label;
      ++checked;
    }
  EXPECT_EQ(checked, 23);
  EXPECT_NEAR(p.overall_difference_db, expected_db, 0.01);
  EXPECT_NEAR(p.time->measured_leq_db - p.time->computed_leq_db, expected_db, 0.01);
  // Low-passed at 1 kHz (as seed 000 compares at 2 kHz): the residual fractional lag of 0.12
  // sample costs less correlation, r ≥ cos(2π · 1 kHz · 0.12 / 25.6 kHz) = 0.9996 for the tones
  // left; the band levels are those of the unfiltered records.
  const Comparison lp = compare(m.string(), run.string(), {.lowpass_Hz = 1000});
  ASSERT_TRUE(lp.pairs[0].time);
  EXPECT_EQ(lp.pairs[0].time->lag_samples, p.time->lag_samples);
  EXPECT_GT(lp.pairs[0].time->correlation, 0.999);
  EXPECT_GT(lp.pairs[0].time->correlation, p.time->correlation);
  ASSERT_EQ(lp.pairs[0].bands.size(), p.bands.size());
  for (std::size_t b = 0; b < p.bands.size(); ++b) EXPECT_EQ(lp.pairs[0].bands[b].difference_db, p.bands[b].difference_db);
  EXPECT_NE(compare_time_csv(lp).find("# both low-passed at 1000 Hz"), std::string::npos);
}

TEST(Compare, CalibratedAccelerometerWavAgainstTheWheel) {
  // A float WAV in full-scale units, 200 m/s² per full scale, at 25.6 kHz; the run at 51.2 kHz.
  const double fs_run = 51200, fs_m = 25600, gain = 0.5, cal = 200;
  const fs::path run = write_run_folder("wav_aba", fs_run, 10000, {"wheel_acceleration_m_per_s2[wheel1]"},
                                        {sample_burst(fs_run, 25600, 0.2)});
  auto x = sample_burst(fs_m, 12800, 0.25, gain / cal);
  const fs::path wav = temp_dir("wav_aba_measured") / "aba.wav";
  write_wav(wav.string(), fs_m, {x}, 32, true);
  const std::string err = input_error_text([&] { compare(wav.string(), run.string(), {.quantity = "acceleration"}); });
  EXPECT_NE(err.find("cannot tell what this record is (columns: ch1): give --kind axlebox, rail or passby"),
            std::string::npos) << err;
  const Comparison c = compare(wav.string(), run.string(),
                               {.kind = CompareKind::axlebox, .quantity = "acceleration", .calibration = cal});
  ASSERT_EQ(c.pairs.size(), 1u);
  const auto& p = c.pairs[0];
  EXPECT_EQ(p.measured, "ch1");
  EXPECT_EQ(c.measured_format, "WAV, 32-bit float");
  ASSERT_TRUE(p.time);
  EXPECT_EQ(p.time->resampled, "computed");
  EXPECT_NEAR(p.time->lag_s, 0.05, 1.0 / fs_m);
  EXPECT_GT(p.time->correlation, 0.999);
  for (const auto& b : p.bands)
    if (b.band.centre > 45 && b.band.centre < 9000) EXPECT_NEAR(b.difference_db, 20 * std::log10(gain), 0.01) << b.band.label;
}

namespace {

// Receptance of a single-DOF oscillator (mass m, stiffness k, damping ratio zeta): 1/(k - m w² + i c w).
std::complex<double> sdof_receptance(double f, double m, double k, double zeta) {
  const double w = 2 * kPi * f, c = 2 * zeta * std::sqrt(k * m);
  return 1.0 / std::complex<double>(k - m * w * w, c * w);
}

// frf.csv of railnoise frf with one point, 1 Hz steps from 1 Hz to 20 kHz.
fs::path write_frf_folder(const std::string& name, double m, double k, double zeta) {
  const fs::path d = temp_dir(name);
  std::string out = "f_Hz,point,receptance_abs_m_per_N,receptance_phase_rad,inertance_abs_m_per_s2_per_N\n";
  for (int f = 1; f <= 20000; ++f) {
    const auto a = sdof_receptance(f, m, k, zeta);
    const double w = 2 * kPi * f;
    out += fmt::format("{},above_sleeper,{:.10e},{:.8f},{:.10e}\n", f, std::abs(a), std::arg(a), w * w * std::abs(a));
  }
  write_text(d / "frf.csv", out);
  write_text(d / "frf_summary.json", "{}\n");
  return d;
}

}  // namespace

TEST(Compare, FrfAgainstAnalyticSingleDofMobility) {
  // Computed: m = 100 kg, k = 1e8 N/m, f_n = 159.15 Hz. Measured mobility: k 21 % stiffer,
  // f_n = 1.1 x 159.15 = 175.07 Hz. Far below both resonances |Y| = w/k: -20 lg 1.21 = -1.656 dB;
  // far above, |Y| = 1/(w m): 0 dB. A viscously damped mobility peaks at f_n exactly.
  const double m = 100, k = 1e8, zeta = 0.2;
  const fs::path run = write_frf_folder("frf_sdof", m, k, zeta);
  std::string csv = "f_Hz,mobility_abs_m_per_s_per_N\n";
  for (double f = 5; f <= 10000; f += 0.5)
    csv += fmt::format("{},{:.12e}\n", f, 2 * kPi * f * std::abs(sdof_receptance(f, m, 1.21 * k, zeta)));
  const fs::path meas = temp_dir("frf_sdof_measured") / "hammer.csv";
  write_text(meas, csv);
  const Comparison c = compare(meas.string(), run.string(), {});
  EXPECT_EQ(c.kind, CompareKind::frf);
  ASSERT_EQ(c.pairs.size(), 1u);
  const auto& p = c.pairs[0];
  EXPECT_EQ(p.quantity, "mobility");
  EXPECT_EQ(p.computed, "above_sleeper");
  int low = 0, high = 0;
  for (const auto& b : p.bands) {
    if (b.band.upper < 16) {
      EXPECT_NEAR(b.difference_db, -20 * std::log10(1.21), 0.05) << b.band.label;
      ++low;
    }
    if (b.band.lower > 3000) {
      EXPECT_NEAR(b.difference_db, 0.0, 0.05) << b.band.label;
      ++high;
    }
  }
  EXPECT_GE(low, 2);
  EXPECT_GE(high, 4);
  EXPECT_EQ(p.bands.back().band.label, "8000");  // the 10 kHz band reaches above the measured range
  ASSERT_EQ(p.peaks.size(), 1u);
  const double fn = std::sqrt(k / m) / (2 * kPi);
  EXPECT_NEAR(p.peaks[0].measured_Hz, 1.1 * fn, 0.5);
  EXPECT_NEAR(p.peaks[0].computed_Hz, fn, 0.5);
}

TEST(Compare, FrfGivenAsRealAndImaginaryInertanceMatchesItsReceptance) {
  const double m = 50, k = 2e8, zeta = 0.05;
  const fs::path run = write_frf_folder("frf_reim", m, k, zeta);
  std::string csv = "frequency [Hz],inertance_re,inertance_im,coherence\n";
  for (double f = 20; f <= 5000; f += 10) {
    const double w = 2 * kPi * f;
    const auto h = -w * w * sdof_receptance(f, m, k, zeta);  // inertance = (iw)² receptance
    csv += fmt::format("{},{:.12e},{:.12e},0.99\n", f, h.real(), h.imag());
  }
  const fs::path meas = temp_dir("frf_reim_measured") / "hammer.csv";
  write_text(meas, csv);
  const Comparison c = compare(meas.string(), run.string(), {});
  ASSERT_EQ(c.pairs.size(), 1u);
  EXPECT_EQ(c.pairs[0].quantity, "inertance");
  // the computed curve is interpolated from 1 Hz steps: small differences at the sharp resonance
  for (const auto& b : c.pairs[0].bands) EXPECT_NEAR(b.difference_db, 0.0, 0.02) << b.band.label;
  ASSERT_EQ(c.notes.size(), 1u);
  EXPECT_NE(c.notes[0].find("coherence"), std::string::npos) << c.notes[0];  // nothing silently ignored
}

TEST(Compare, CalibratedPassbyWavAgainstSoundCsv) {
  // 1 kHz tone, 0.25 full scale, calibration 8 Pa per full scale: 2 Pa amplitude, Lp = 20 lg(2/√2 / 20 µPa) = 96.99 dB.
  const double fs = 48000;
  std::vector<double> ch(48000);
  for (std::size_t i = 0; i < ch.size(); ++i) ch[i] = 0.25 * std::sin(2 * kPi * 1000 * static_cast<double>(i) / fs);
  const fs::path d = temp_dir("passby");
  write_wav((d / "mic.wav").string(), fs, {ch}, 24, false);
  const fs::path run = d / "run";
  write_text(run / "sound.csv",
             "# test\nreceiver,x_m,y_m,z_m,model,component,band_nominal_Hz,band_centre_Hz,Lp_dB_re_20uPa,LpA_dBA_re_20uPa\n"
             "r7.5,0,7.5,1.2,efficiency,rail,1000,1000,94,94\n"
             "r7.5,0,7.5,1.2,efficiency,total,1000,1000,95,95\n");
  const Comparison c = compare((d / "mic.wav").string(), run.string(), {.calibration = 8.0});
  EXPECT_EQ(c.kind, CompareKind::passby);
  ASSERT_EQ(c.pairs.size(), 1u);
  const auto& p = c.pairs[0];
  EXPECT_EQ(p.computed, "r7.5/efficiency");
  ASSERT_EQ(p.bands.size(), 1u);
  const double expected = 20 * std::log10(2 / std::sqrt(2.0) / 20e-6);
  EXPECT_NEAR(p.bands[0].measured_db, expected, 0.01);
  EXPECT_NEAR(p.bands[0].difference_db, expected - 95, 0.01);
  EXPECT_NEAR(p.overall_a_difference_db, expected - 95, 0.01);  // one band: A(1 kHz) cancels
  const std::string err = input_error_text([&] { compare((d / "mic.wav").string(), run.string(), {.run_columns = {"far"}}); });
  EXPECT_NE(err.find("--run-column = far: no such receiver; the receivers are: r7.5"), std::string::npos) << err;
}

TEST(Compare, BadInputIsRefusedWithMessagesNamingTheProblem) {
  const double fs = 20000;
  const auto x = sample_burst(fs, 4000, 0.1);
  const fs::path run = write_run_folder("bad", fs, 5000, {"wheel_acceleration_m_per_s2[wheel1]", "acceleration_m_per_s2[p1]"}, {x, x});
  const std::string th = (run / "time_history.csv").string();
  auto err = [&](const std::string& measured, const std::string& results, const CompareOptions& o) {
    return input_error_text([&] { compare(measured, results, o); });
  };
  EXPECT_NE(err(th, run.string(), {.columns = {"nope"}}).find("--column = nope: unknown column; the signal columns are:"),
            std::string::npos);
  EXPECT_NE(err(th, run.string(), {.kind = CompareKind::frf}).find("has no frf.csv"), std::string::npos);
  EXPECT_NE(err(th, run.string(), {.kind = CompareKind::passby, .columns = {"acceleration_m_per_s2[p1]"}})
                .find("has no sound.csv"), std::string::npos);
  EXPECT_NE(err(th, run.string(), {.calibration = 0}).find("--calibration = 0: the calibration factor must be a positive"),
            std::string::npos);
  EXPECT_NE(err(th, run.string(), {.kind = CompareKind::rail, .columns = {"acceleration_m_per_s2[p1]"},
                                   .run_columns = {"wheel_acceleration_m_per_s2[wheel1]"}})
                .find("not of the measured quantity and kind; the columns this comparison can use are: acceleration_m_per_s2[p1]"),
            std::string::npos);
  // A 20 Hz record of 0.2 s: the bands would run from 2/T = 10 Hz to fs/2 = 10 Hz.
  const fs::path slow = temp_dir("bad_slow") / "slow.csv";
  write_series(slow, "t_s", 0, 20, {"axlebox_acceleration"}, {{0.1, -0.2, 0.3, 0.1}});
  EXPECT_NE(err(slow.string(), run.string(), {}).find("no third-octave band fits the aligned overlap"), std::string::npos)
      << err(slow.string(), run.string(), {});
  // An FRF outside the computed range; a folder without summary.json.
  const fs::path frf = write_frf_folder("bad_frf", 100, 1e8, 0.1);
  const fs::path hf = temp_dir("bad_hf") / "hf.csv";
  write_text(hf, "f_Hz,inertance_abs\n25000,1\n26000,2\n");
  EXPECT_NE(err(hf.string(), frf.string(), {}).find("no overlap in frequency"), std::string::npos);
  EXPECT_NE(err(th, frf.string(), {}).find("holds an FRF (frf.csv)"), std::string::npos);
  EXPECT_NE(err(hf.string(), frf.string(), {.columns = {"f_Hz"}}).find("is the frequency column"), std::string::npos);
  const fs::path neg = temp_dir("bad_neg") / "neg.csv";
  write_text(neg, "f_Hz,inertance_abs\n25,1\n26,-2\n");
  EXPECT_NE(err(neg.string(), frf.string(), {}).find("a magnitude must be >= 0"), std::string::npos);
  EXPECT_NE(err(hf.string(), frf.string(), {.calibration = 2}).find("--calibration = 2: multiplies the samples of a record"),
            std::string::npos);
  EXPECT_NE(err(hf.string(), run.string(), {.kind = CompareKind::axlebox}).find("has a frequency or band column"),
            std::string::npos);
  EXPECT_NE(err(hf.string(), frf.string(), {.lowpass_Hz = 2000}).find("--lowpass = 2000 Hz: applies to time histories"),
            std::string::npos);
  EXPECT_NE(err(th, run.string(), {.columns = {"wheel_acceleration_m_per_s2[wheel1]"}, .lowpass_Hz = 10000})
                .find("--lowpass = 10000 Hz: must be below half the common sampling rate, 10000 Hz"), std::string::npos);
  EXPECT_NE(err(th, run.string(), {.columns = {"wheel_acceleration_m_per_s2[wheel1]"}, .model = "efficiency"})
                .find("--model = efficiency: applies to a passby comparison only"), std::string::npos);
  const fs::path two = temp_dir("bad_two") / "x.csv";
  write_series(two, "t_s", 0, fs, {"accel_a", "velocity_b"}, {x, x});
  EXPECT_NE(err(two.string(), run.string(), {.kind = CompareKind::axlebox, .run_columns = {"wheel_acceleration_m_per_s2[wheel1]"}})
                .find("compare one quantity and weighting at a time"), std::string::npos);
}
