// SPDX-License-Identifier: GPL-3.0-or-later
// railnoise::analysis at library level: synthetic CSV and WAV files with known content give the
// right band levels and overall levels, and every kind of bad input is refused with a message
// that names the file and the problem.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "railnoise/analysis/analyze.hpp"
#include "railnoise/analysis/wav.hpp"
#include "railnoise/core/error.hpp"
#include "railnoise/output/spectra.hpp"

namespace fs = std::filesystem;
using namespace railnoise;

namespace {

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / fmt::format("railnoise_test_analyze_{}", ::getpid());
  fs::create_directories(d);
  return d;
}

std::vector<double> sine(double a, double f, double fs, std::size_t n, double phase = 0.0) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = a * std::sin(2 * std::numbers::pi * f * i / fs + phase);
  return x;
}

// A CSV with a time column t_s and the given columns.
fs::path write_csv(const std::string& name, double fs, const std::vector<std::string>& names,
                   const std::vector<std::vector<double>>& cols, const std::string& time_name = "t_s") {
  const fs::path p = temp_dir() / name;
  std::ofstream out(p);
  out << "# synthetic test record\n" << time_name;
  for (const auto& n : names) out << ',' << n;
  out << '\n';
  for (std::size_t i = 0; i < cols[0].size(); ++i) {
    out << fmt::format("{:.12g}", i / fs);
    for (const auto& c : cols) out << fmt::format(",{:.12g}", c[i]);
    out << '\n';
  }
  return p;
}

void write_bytes(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary);
  out << bytes;
}

std::string le16(unsigned v) { return {static_cast<char>(v & 0xFF), static_cast<char>((v >> 8) & 0xFF)}; }
std::string le32(std::uint32_t v) {
  std::string s;
  for (int i = 0; i < 4; ++i) s += static_cast<char>((v >> (8 * i)) & 0xFF);
  return s;
}

// A RIFF file with an arbitrary fmt chunk and `data_bytes` of zeros (declared size `declared`).
std::string wav_bytes(unsigned tag, unsigned channels, unsigned rate, unsigned bits, std::uint32_t data_bytes,
                      std::uint32_t declared) {
  const unsigned align = channels * bits / 8;
  std::string s = "RIFF" + le32(36 + data_bytes) + "WAVEfmt " + le32(16) + le16(tag) + le16(channels) + le32(rate) +
                  le32(rate * align) + le16(align) + le16(bits) + "data" + le32(declared);
  s += std::string(data_bytes, '\0');
  return s;
}

std::string error_text(const InputError& e) {
  std::string s;
  for (const auto& d : e.diagnostics()) s += d.format() + "\n";
  return s;
}

// Runs f, expects an InputError whose text contains every needle.
template <class F>
void expect_input_error(F f, const std::vector<std::string>& needles) {
  try {
    f();
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    const std::string text = error_text(e);
    for (const auto& n : needles) EXPECT_NE(text.find(n), std::string::npos) << "missing '" << n << "' in: " << text;
  }
}

std::size_t band_of(const output::BandTable& t, double nominal) {
  for (std::size_t i = 0; i < t.bands.size(); ++i)
    if (t.bands.bands[i].nominal == nominal) return i;
  ADD_FAILURE() << "no band " << nominal;
  return 0;
}

double level_of_amplitude(double a, double ref) { return 20 * std::log10(a / std::sqrt(2.0) / ref); }

}  // namespace

TEST(Analyze, CsvSineGivesItsLevelInTheOneKilohertzBandAndLAeq) {
  const double fs = 48000, a = 2.0;  // 2 Pa amplitude: 97.0 dB
  const auto p = write_csv("sine.csv", fs, {"p_Pa", "label"}, {sine(a, 1000, fs, 48000), std::vector<double>(48000, 1)});
  analysis::AnalyzeOptions o;
  const auto r = analysis::analyze_file(p.string(), o);
  ASSERT_EQ(r.input.names.size(), 1u);  // "label" has no known quantity and is left out
  EXPECT_EQ(r.notes.size(), 1u);
  EXPECT_NEAR(r.input.sampling_rate, fs, 1e-6);
  EXPECT_EQ(r.quantities[0], signal::Quantity::pressure);
  const double expected = level_of_amplitude(a, 20e-6);
  const auto k = band_of(r.bands, 1000);
  EXPECT_NEAR(r.bands.signals[0].levels_db[k], expected, 0.01);
  EXPECT_LT(r.bands.signals[0].levels_db[k - 1], expected - 60);
  EXPECT_LT(r.bands.signals[0].levels_db[k + 1], expected - 60);
  EXPECT_NEAR(r.levels[0].leq_db, expected, 0.01);
  EXPECT_NEAR(r.levels[0].laeq_db, expected, 0.02);   // A(1 kHz) = 0.0003 dB
  EXPECT_NEAR(r.levels[0].lafmax_db, expected, 0.05);
  EXPECT_NEAR(r.bands.signals[0].band_sum_db, expected, 0.01);
  // The Fast history of a stationary tone settles on its Leq.
  EXPECT_NEAR(r.fast[0].level.back(), expected, 0.05);
  // Written files.
  const auto dir = temp_dir() / "sine_out";
  const auto files = analysis::write_analysis(dir.string(), r);
  for (const auto& f : files) EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_NE(analysis::bands_csv(r).find("level_dB_re_20e-6_Pa[p_Pa]"), std::string::npos);
}

TEST(Analyze, AWeightingAndOctaveBandsAndFilterBank) {
  const double fs = 48000, a = 1.0;
  const auto p = write_csv("tones.csv", fs, {"pressure"}, {sine(a, 125.89254117941673, fs, 48000)});
  analysis::AnalyzeOptions o;
  o.weighting = signal::Weighting::A;
  auto r = analysis::analyze_file(p.string(), o);
  const double lin = level_of_amplitude(a, 20e-6);
  const double a125 = signal::weighting_db(signal::Weighting::A, 125.89254117941673);  // −16.1 dB
  const auto k = band_of(r.bands, 125);
  EXPECT_NEAR(r.bands.signals[0].levels_db[k], lin + a125, 0.01);
  EXPECT_NEAR(r.levels[0].laeq_db, lin + a125, 0.05);
  EXPECT_NEAR(r.levels[0].leq_db, lin + a125, 0.05);  // chosen weighting A
  o.weighting = signal::Weighting::Z;
  o.bands = signal::BandKind::octave;
  r = analysis::analyze_file(p.string(), o);
  EXPECT_NEAR(r.bands.signals[0].levels_db[band_of(r.bands, 125)], lin, 0.01);
  o.bands = signal::BandKind::third_octave;
  o.method = output::BandMethod::filter_bank;
  r = analysis::analyze_file(p.string(), o);
  EXPECT_NEAR(r.bands.signals[0].levels_db[band_of(r.bands, 125)], lin, 0.3);  // class-1: ±0.3 dB at f_m
}

TEST(Analyze, WavFilesOfEveryFormatWithCalibration) {
  const double fs = 44100, amplitude_fs = 0.5, calibration = 10.0;  // 5 Pa amplitude
  const auto x = sine(amplitude_fs, 1000, fs, 22050);
  const auto y = sine(0.25, 250, fs, 22050);
  struct Format { int bits; bool is_float; };
  for (const Format f : {Format{16, false}, Format{24, false}, Format{32, false}, Format{32, true}}) {
    const auto p = temp_dir() / fmt::format("sine_{}{}.wav", f.bits, f.is_float ? "f" : "");
    analysis::write_wav(p.string(), fs, {x, y}, f.bits, f.is_float);
    const auto w = analysis::read_wav(p.string());
    EXPECT_EQ(w.channels.size(), 2u);
    EXPECT_EQ(w.frames(), x.size());
    EXPECT_EQ(w.bits_per_sample, f.bits);
    analysis::AnalyzeOptions o;
    o.calibration = calibration;
    o.columns = {"ch1"};
    const auto r = analysis::analyze_file(p.string(), o);
    ASSERT_EQ(r.levels.size(), 1u);
    EXPECT_EQ(r.quantities[0], signal::Quantity::pressure);
    const double expected = level_of_amplitude(amplitude_fs * calibration, 20e-6);
    EXPECT_NEAR(r.bands.signals[0].levels_db[band_of(r.bands, 1000)], expected, 0.01) << f.bits;
    EXPECT_NEAR(r.levels[0].laeq_db, expected, 0.02) << f.bits;
    EXPECT_NEAR(r.levels[0].leq_db, expected, 0.01) << f.bits;
  }
}

TEST(Analyze, ParsevalBandsPlusRemainderEqualTheMeanSquare) {
  const double fs = 10000;
  std::mt19937 gen(7);
  std::normal_distribution<double> g(0.0, 3.0);
  std::vector<double> x(5000);
  for (auto& v : x) v = 1.5 + g(gen);  // a mean as well: it belongs to the part below the bands
  output::BandTableOptions o;
  const auto t = output::compute_band_table({{"a_m_per_s2", signal::Quantity::acceleration, x}}, fs, o);
  const auto& s = t.signals[0];
  ASSERT_FALSE(s.mean_squares.empty());
  double sum = s.mean_square_below + s.mean_square_above;
  for (double ms : s.mean_squares) sum += ms;
  EXPECT_NEAR(sum / signal::mean_square(x), 1.0, 1e-10);
  EXPECT_GE(t.bands.bands.front().centre, 2.0 / t.duration_s);
  EXPECT_LT(t.bands.bands.back().upper, 0.5 * fs);
}

TEST(Analyze, LowpassAndWavelet) {
  const double fs = 20000;
  auto x = sine(1.0, 250, fs, 8000);
  const auto hf = sine(1.0, 6000, fs, 8000);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] += hf[i];
  const auto p = write_csv("two_tones.csv", fs, {"a_m_per_s2"}, {x});
  analysis::AnalyzeOptions o;
  o.lowpass_Hz = 2000;
  o.wavelet = true;
  o.wavelet_scales = 20;
  const auto r = analysis::analyze_file(p.string(), o);
  ASSERT_EQ(r.lowpassed.size(), 1u);
  // The middle of the filtered record is the 250 Hz tone alone.
  const auto lo = sine(1.0, 250, fs, 8000);
  double err = 0;
  for (std::size_t i = 2000; i < 6000; ++i) err = std::max(err, std::abs(r.lowpassed[0][i] - lo[i]));
  EXPECT_LT(err, 0.01);
  ASSERT_EQ(r.wavelets.size(), 1u);
  EXPECT_LE(r.wavelets[0].frequency.back(), 2000.0 + 1e-9);
  EXPECT_NE(analysis::wavelet_csv(r).find("wavelet_power_m2_per_s4[a_m_per_s2]"), std::string::npos);
  EXPECT_NE(analysis::lowpass_csv(r).find("lowpass_2000Hz_m_per_s2[a_m_per_s2]"), std::string::npos);
}

TEST(Analyze, QuantityFromColumnNames) {
  using signal::Quantity;
  EXPECT_EQ(analysis::quantity_from_name("contact_force_N[wheel1]"), Quantity::force);
  EXPECT_EQ(analysis::quantity_from_name("rail_acceleration_m_per_s2[wheel1]"), Quantity::acceleration);
  EXPECT_EQ(analysis::quantity_from_name("velocity_m_per_s[probe]"), Quantity::velocity);
  EXPECT_EQ(analysis::quantity_from_name("mic_Pa"), Quantity::pressure);
  EXPECT_FALSE(analysis::quantity_from_name("x_wheel_m[wheel1]"));
  EXPECT_FALSE(analysis::quantity_from_name("displacement_m[probe]"));
}

TEST(AnalyzeErrors, BadCsvInputsAreRefusedWithTheFileAndTheProblem) {
  const auto dir = temp_dir();
  // Non-uniform sampling.
  {
    const auto p = dir / "jitter.csv";
    write_bytes(p, "t_s,a_m_per_s2\n0,1\n0.001,2\n0.002,3\n0.0035,4\n0.004,5\n0.005,6\n0.006,7\n0.007,8\n");
    expect_input_error([&] { analysis::read_time_series(p.string()); },
                       {p.string(), "non-uniform sampling", "data row 4 is at 0.0035 s"});
  }
  // Time going backwards.
  {
    const auto p = dir / "backwards.csv";
    write_bytes(p, "time,a_m_per_s2\n0,1\n0.001,2\n0.0005,3\n");
    expect_input_error([&] { analysis::read_time_series(p.string()); }, {p.string(), "does not increase"});
  }
  // NaN cell (rejected by read_csv with line and column).
  {
    const auto p = dir / "nan.csv";
    write_bytes(p, "t_s,a_m_per_s2\n0,1\n0.001,nan\n0.002,3\n");
    expect_input_error([&] { analysis::read_time_series(p.string()); }, {p.string() + ":3:2", "not a finite number"});
  }
  // Empty file and a header without rows.
  {
    const auto p = dir / "empty.csv";
    write_bytes(p, "");
    expect_input_error([&] { analysis::read_time_series(p.string()); }, {p.string(), "empty"});
    const auto q = dir / "header_only.csv";
    write_bytes(q, "t_s,a\n");
    expect_input_error([&] { analysis::read_time_series(q.string()); }, {q.string(), "no data rows"});
  }
  // No time column: nothing named like a time, and the first column does not increase.
  {
    const auto p = dir / "no_time.csv";
    write_bytes(p, "a_m_per_s2,b_m_per_s2\n1,2\n0.5,3\n2,1\n");
    expect_input_error([&] { analysis::read_time_series(p.string()); }, {p.string(), "no time column"});
    const auto q = dir / "time_only.csv";
    write_bytes(q, "t_s\n0\n1\n");
    expect_input_error([&] { analysis::read_time_series(q.string()); }, {q.string(), "no signal column"});
  }
  // Unknown column, and a column whose quantity cannot be told.
  {
    const auto p = write_csv("columns.csv", 1000, {"a_m_per_s2", "sensor"}, {sine(1, 50, 1000, 200), sine(1, 50, 1000, 200)});
    analysis::AnalyzeOptions o;
    o.columns = {"a_m_per_s3"};
    expect_input_error([&] { analysis::analyze_file(p.string(), o); },
                       {p.string(), "--column", "a_m_per_s3", "unknown column", "a_m_per_s2, sensor"});
    o.columns = {"sensor"};
    expect_input_error([&] { analysis::analyze_file(p.string(), o); }, {p.string(), "give --quantity"});
    o.quantity = signal::Quantity::velocity;
    EXPECT_NO_THROW(analysis::analyze_file(p.string(), o));
    // A low-pass above fs/2: the signal library's diagnostic, with the file named.
    o.lowpass_Hz = 600;
    expect_input_error([&] { analysis::analyze_file(p.string(), o); }, {p.string()});
  }
  // A missing file.
  expect_input_error([&] { analysis::read_time_series((dir / "missing.csv").string()); }, {"missing.csv", "no such file"});
}

TEST(AnalyzeErrors, BadWavFilesAreRefused) {
  const auto dir = temp_dir();
  struct Case {
    std::string name, bytes;
    std::vector<std::string> needles;
  };
  const std::vector<Case> cases = {
      {"pcm8.wav", wav_bytes(1, 1, 8000, 8, 100, 100), {"unsupported WAV format", "8-bit PCM"}},
      {"adpcm.wav", wav_bytes(2, 1, 8000, 4, 100, 100), {"unsupported WAV format", "ADPCM"}},
      {"float16.wav", wav_bytes(3, 1, 8000, 16, 100, 100), {"unsupported WAV format", "16-bit float"}},
      {"truncated.wav", wav_bytes(1, 1, 8000, 16, 100, 4000), {"truncated"}},
      {"nodata.wav", wav_bytes(1, 1, 8000, 16, 0, 0), {"no samples"}},
      {"ghz.wav", wav_bytes(1, 1, 4294967295u, 16, 100, 100), {"sampling rate of 4294967295 Hz", "damaged"}},
      {"notriff.wav", std::string("RIFX....WAVEjunk"), {"not a WAV file"}},
      {"zero.wav", std::string(), {"empty"}},
  };
  for (const auto& c : cases) {
    const auto p = dir / c.name;
    write_bytes(p, c.bytes);
    auto needles = c.needles;
    needles.push_back(p.string());
    expect_input_error([&] { analysis::read_time_series(p.string()); }, needles);
  }
  // WAVE_FORMAT_EXTENSIBLE with the IEEE-float sub-format, one channel, samples 0.5 and -0.25.
  {
    const auto e = dir / "extensible.wav";
    std::string fmt_chunk = le16(0xFFFE) + le16(1) + le32(8000) + le32(32000) + le16(4) + le16(32) + le16(22) +
                            le16(32) + le32(4) + le16(3) + std::string("\x00\x00\x00\x00\x10\x00\x80\x00\x00\xAA\x00\x38\x9B\x71", 14);
    float v[2] = {0.5f, -0.25f};
    std::string data(reinterpret_cast<const char*>(v), 8);
    write_bytes(e, "RIFF" + le32(4 + 8 + 40 + 8 + 8) + "WAVEfmt " + le32(40) + fmt_chunk + "data" + le32(8) + data);
    const auto w = analysis::read_wav(e.string());
    ASSERT_EQ(w.frames(), 2u);
    EXPECT_TRUE(w.is_float);
    EXPECT_DOUBLE_EQ(w.channels[0][0], 0.5);
    EXPECT_DOUBLE_EQ(w.channels[0][1], -0.25);
  }
  // NaN in a float WAV.
  const auto p = dir / "nan.wav";
  analysis::write_wav(p.string(), 8000, {{0.0, std::nan(""), 0.1}}, 32, true);
  expect_input_error([&] { analysis::read_time_series(p.string()); }, {p.string(), "sample 2 of channel 1", "not a finite"});
}
