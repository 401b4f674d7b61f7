// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/analysis/analyze.hpp"
#include "railnoise/analysis/input_rules.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "railnoise/analysis/wav.hpp"
#include "railnoise/core/csv.hpp"
#include "railnoise/core/error.hpp"
#include "railnoise/output/results.hpp"
#include "railnoise/signal/filters.hpp"
#include "railnoise/report/report.hpp"

namespace railnoise::analysis {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using detail::fail;

using detail::lower;

bool is_time_name(const std::string& name) {
  std::string n = lower(name);
  for (const char* suffix : {" [s]", "[s]", " (s)", "(s)"})
    if (n.size() > std::strlen(suffix) && n.ends_with(suffix)) n.resize(n.size() - std::strlen(suffix));
  return n == "t" || n == "t_s" || n == "time" || n == "time_s";
}

std::string num(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{:.10g}", v);
}
std::string db(double v) { return std::isfinite(v) ? fmt::format("{:.4f}", v) : num(v); }
nlohmann::json json_num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

TimeSeries read_csv_series(const std::string& path) {
  const CsvTable t = read_csv(path);
  int time = -1;
  for (std::size_t c = 0; c < t.names.size(); ++c)
    if (is_time_name(t.names[c])) {
      time = static_cast<int>(c);
      break;
    }
  if (time < 0) {
    const auto& first = t.columns[0];
    bool increasing = first.size() >= 2;
    for (std::size_t i = 1; i < first.size() && increasing; ++i) increasing = first[i] > first[i - 1];
    if (!increasing || t.names.size() < 2)
      fail(path, fmt::format("no time column: no column is named t, t_s, time or time_s, and the first column "
                             "'{}' is not an increasing time (put the time in seconds first, or name it t_s)",
                             t.names[0]));
    time = 0;
  }
  if (t.names.size() < 2) fail(path, fmt::format("has the time column '{}' but no signal column", t.names[time]));
  const auto& tt = t.columns[static_cast<std::size_t>(time)];
  const std::size_t n = tt.size();
  if (n < 2) fail(path, fmt::format("has {} data row: a record needs at least two samples", n));
  for (std::size_t i = 1; i < n; ++i)
    if (!(tt[i] > tt[i - 1]))
      fail(path, fmt::format("non-uniform sampling: the time does not increase from data row {} to {} ({} s to {} s)",
                             i, i + 1, num(tt[i - 1]), num(tt[i])),
           t.names[time]);
  // Every sample within a tolerance of the uniform grid through the first and last: tolerates the
  // rounding of printed times, catches dropped or repeated samples and changes of rate.
  const double step = (tt[n - 1] - tt[0]) / static_cast<double>(n - 1);
  for (std::size_t i = 1; i < n; ++i) {
    const double grid = tt[0] + static_cast<double>(i) * step;
    if (std::abs(tt[i] - grid) > kSamplingTolerance * step)
      fail(path, fmt::format("non-uniform sampling: data row {} is at {} s, {} s off the uniform grid of the mean step "
                             "{} s (tolerance {} % of the step; previous row at {} s); resample the record to a uniform "
                             "step",
                             i + 1, num(tt[i]), num(tt[i] - grid), num(step), 100 * kSamplingTolerance, num(tt[i - 1])),
           t.names[time]);
  }
  TimeSeries s;
  s.path = path;
  s.format = "CSV";
  s.time_column = t.names[time];
  s.t0 = tt[0];
  s.sampling_rate = 1.0 / step;
  for (std::size_t c = 0; c < t.names.size(); ++c) {
    if (static_cast<int>(c) == time) continue;
    s.names.push_back(t.names[c]);
    s.columns.push_back(t.columns[c]);
  }
  return s;
}

TimeSeries read_wav_series(const std::string& path) {
  WavData w = read_wav(path);
  TimeSeries s;
  s.path = path;
  s.format = fmt::format("WAV, {}-bit {}", w.bits_per_sample, w.is_float ? "float" : "PCM");
  s.sampling_rate = w.sample_rate;
  for (std::size_t c = 0; c < w.channels.size(); ++c) s.names.push_back(fmt::format("ch{}", c + 1));
  s.columns = std::move(w.channels);
  if (s.samples() < 2) fail(path, "the WAV file has fewer than two samples");
  return s;
}

std::string unit_of(signal::Quantity q) { return output::quantity_unit(q); }

// "lowpass_2000Hz_m_per_s2[acc]"
std::string lowpass_column(const Analysis& a, std::size_t i) {
  return fmt::format("lowpass_{:g}Hz_{}[{}]", a.options.lowpass_Hz, unit_of(a.quantities[i]), a.input.names[i]);
}

}  // namespace

std::optional<signal::Quantity> quantity_from_name(const std::string& name) {
  using signal::Quantity;
  const std::string n = lower(name);
  auto has = [&](const char* s) { return n.find(s) != std::string::npos; };
  if (has("acceleration") || has("accel") || has("m_per_s2") || has("m/s2") || has("m/s^2")) return Quantity::acceleration;
  if (has("velocity") || has("m_per_s") || has("m/s")) return Quantity::velocity;
  if (has("pressure") || n.ends_with("_pa") || has("_pa[") || has("[pa]") || has("(pa)")) return Quantity::pressure;
  if (has("force") || n.ends_with("_n") || has("_n[") || has("[n]") || has("(n)")) return Quantity::force;
  return std::nullopt;
}

std::optional<signal::Quantity> parse_quantity(const std::string& text) {
  const std::string t = lower(text);
  if (t == "acceleration") return signal::Quantity::acceleration;
  if (t == "velocity") return signal::Quantity::velocity;
  if (t == "pressure") return signal::Quantity::pressure;
  if (t == "force") return signal::Quantity::force;
  return std::nullopt;
}

TimeSeries read_time_series(const std::string& path, double calibration) {
  if (!fs::exists(path)) fail(path, "no such file");
  if (!(calibration > 0) || !std::isfinite(calibration))
    fail(path, "the calibration factor must be a positive number", "--calibration", num(calibration));
  const bool wav = looks_like_wav(path) || lower(fs::path(path).extension().string()) == ".wav";
  TimeSeries s = wav ? read_wav_series(path) : read_csv_series(path);
  if (calibration != 1.0)
    for (auto& c : s.columns)
      for (auto& v : c) v *= calibration;
  return s;
}

namespace {

// The quantity of a signal column: --quantity, pressure for a WAV file, else from the column's name.
std::optional<signal::Quantity> column_quantity(const std::string& name, bool wav, const AnalyzeOptions& o) {
  return o.quantity ? o.quantity : (wav ? std::optional(signal::Quantity::pressure) : quantity_from_name(name));
}

// The columns named by --column, each with its quantity.
std::vector<std::size_t> select_named_columns(const TimeSeries& input, const AnalyzeOptions& o, Analysis& a) {
  const std::string& path = input.path;
  const bool wav = input.format.starts_with("WAV");
  std::vector<std::size_t> chosen;
  for (const auto& name : o.columns) {
    auto it = std::find(input.names.begin(), input.names.end(), name);
    if (it == input.names.end()) {
      if (!input.time_column.empty() && name == input.time_column)
        fail(path, "is the time column, not a signal", "--column", name);
      fail(path, fmt::format("unknown column; the signal columns are: {}", fmt::join(input.names, ", ")),
           "--column", name);
    }
    const auto c = static_cast<std::size_t>(it - input.names.begin());
    auto q = column_quantity(name, wav, o);
    if (!q)
      fail(path, "cannot tell the quantity of this column from its name: give --quantity "
                 "acceleration|velocity|pressure|force", "--column", name);
    chosen.push_back(c);
    a.quantities.push_back(*q);
  }
  return chosen;
}

// Without --column: every column whose quantity is known; the others are noted as left out.
std::vector<std::size_t> select_known_columns(const TimeSeries& input, const AnalyzeOptions& o, Analysis& a) {
  const std::string& path = input.path;
  const bool wav = input.format.starts_with("WAV");
  std::vector<std::size_t> chosen;
  std::vector<std::string> skipped;
  for (std::size_t c = 0; c < input.names.size(); ++c) {
    auto q = column_quantity(input.names[c], wav, o);
    if (!q) {
      skipped.push_back(input.names[c]);
      continue;
    }
    chosen.push_back(c);
    a.quantities.push_back(*q);
  }
  if (chosen.empty())
    fail(path, fmt::format("no column's quantity can be told from its name ({}): give --quantity or --column",
                           fmt::join(input.names, ", ")));
  if (!skipped.empty())
    a.notes.push_back(fmt::format("left out (quantity unknown; use --column and --quantity): {}",
                                  fmt::join(skipped, ", ")));
  return chosen;
}

// a.input: the record with the chosen columns only (moved out of input).
void take_columns(TimeSeries& input, const std::vector<std::size_t>& chosen, Analysis& a) {
  a.input.path = input.path;
  a.input.format = input.format;
  a.input.time_column = input.time_column;
  a.input.t0 = input.t0;
  a.input.sampling_rate = input.sampling_rate;
  for (auto c : chosen) {
    a.input.names.push_back(input.names[c]);
    a.input.columns.push_back(std::move(input.columns[c]));
  }
}

// Band levels: the code path of spectra.csv.
void compute_bands(Analysis& a, const AnalyzeOptions& o) {
  const double fs = a.input.sampling_rate;
  std::vector<output::BandSignal> signals;
  for (std::size_t i = 0; i < a.input.columns.size(); ++i)
    signals.push_back({a.input.names[i], a.quantities[i], a.input.columns[i]});
  output::BandTableOptions bo;
  bo.kind = o.bands;
  bo.method = o.method;
  bo.weighting = o.weighting;
  bo.references = o.references;
  bo.time_span = "the whole record";
  a.bands = output::compute_band_table(signals, fs, bo);
  if (a.bands.bands.bands.empty())
    a.notes.push_back(fmt::format("the record ({} s) is too short for any band between 2/T and fs/2",
                                  a.bands.duration_s));
}

// Overall levels and Fast histories.
void compute_levels(Analysis& a, const AnalyzeOptions& o) {
  const double fs = a.input.sampling_rate;
  const double tau = signal::time_constant(signal::TimeWeighting::fast);
  const double interval = o.level_interval_s > 1.0 / fs ? o.level_interval_s : 0.0;
  for (std::size_t i = 0; i < a.input.columns.size(); ++i) {
    const auto& x = a.input.columns[i];
    SignalLevels l;
    l.name = a.input.names[i];
    l.quantity = a.quantities[i];
    l.reference = o.references.of(l.quantity);
    const double ms = signal::mean_square(x);
    l.rms = std::sqrt(ms);
    const std::vector<double> xw = signal::apply_weighting(x, fs, o.weighting);
    l.leq_db = signal::level_db(signal::mean_square(xw), l.reference);
    l.lfmax_db = signal::max_time_weighted_level(xw, fs, tau, l.reference);
    if (l.quantity == signal::Quantity::pressure) {
      l.laeq_db = signal::laeq_db(x, fs, l.reference);
      l.lafmax_db = signal::lafmax_db(x, fs, l.reference);
    }
    a.levels.push_back(l);
    auto h = signal::time_weighted_level(xw, fs, tau, l.reference, interval);
    for (auto& t : h.time) t += a.input.t0;
    a.fast.push_back(std::move(h));
  }
}

// Morlet wavelet power maps (--wavelet).
void compute_wavelets(Analysis& a, const AnalyzeOptions& o, const std::string& path) {
  const double fs = a.input.sampling_rate;
  const std::size_t n = a.input.samples();
  if (n > kMaxWaveletSamples)
    fail(path, fmt::format("--wavelet handles records of at most {} samples; this one has {}: cut the record "
                           "or pick a part of it", kMaxWaveletSamples, n), "--wavelet");
  signal::WaveletOptions wo;
  wo.f_lo = a.bands.f_lo;
  wo.f_hi = 0.4 * fs;
  if (o.lowpass_Hz > 0) wo.f_hi = std::min(wo.f_hi, o.lowpass_Hz);
  wo.scales = o.wavelet_scales;
  if (!(wo.f_hi > wo.f_lo)) fail(path, "the record is too short for a wavelet map (2/T is above 0.4 fs)", "--wavelet");
  for (const auto& x : a.input.columns) a.wavelets.push_back(signal::morlet_wavelet_power(x, fs, wo));
}
}  // namespace

Analysis analyze(TimeSeries input, const AnalyzeOptions& o) {
  Analysis a;
  a.options = o;
  const std::string& path = input.path;
  // Select the columns and their quantities.
  const std::vector<std::size_t> chosen =
      o.columns.empty() ? select_known_columns(input, o, a) : select_named_columns(input, o, a);
  take_columns(input, chosen, a);
  const double fs = a.input.sampling_rate;

  try {
    compute_bands(a, o);
    compute_levels(a, o);
    if (o.lowpass_Hz > 0)
      for (const auto& x : a.input.columns)
        a.lowpassed.push_back(signal::lowpass_zero_phase(x, fs, o.lowpass_Hz, o.lowpass_order));
    if (o.wavelet) compute_wavelets(a, o, path);
  } catch (const InputError& e) {
    // Problems found by the signal library (a cut-off above fs/2, ...): name the file.
    auto ds = e.diagnostics();
    for (auto& d : ds)
      if (d.file.empty()) d.file = path;
    throw InputError(ds);
  }
  return a;
}

Analysis analyze_file(const std::string& path, const AnalyzeOptions& options) {
  return analyze(read_time_series(path, options.calibration), options);
}

std::string bands_csv(const Analysis& a) {
  return output::band_table_csv(a.bands, fmt::format("railnoise analyze: band levels of {} ({})", a.input.path,
                                                     a.input.format));
}

std::string levels_csv(const Analysis& a) {
  const std::string w = output::weighting_letter(a.options.weighting);
  std::string out = fmt::format(
      "# railnoise analyze: overall levels of {} over the whole record; {}-weighting for Leq and L_Fmax "
      "(Fast, 125 ms); L_Aeq and L_AFmax for pressure only; rms unweighted with the mean included\n",
      a.input.path, w.empty() ? "Z" : w);
  fmt::format_to(std::back_inserter(out),
                 "signal,quantity,unit,reference,rms,L{0}eq_dB,L{0}Fmax_dB,band_sum_dB{0},L_Aeq_dB,L_AFmax_dB\n", w);
  for (std::size_t i = 0; i < a.levels.size(); ++i) {
    const auto& l = a.levels[i];
    fmt::format_to(std::back_inserter(out), "{},{},{},{:g},{},{},{},{},{},{}\n", l.name, output::quantity_name(l.quantity),
                   unit_of(l.quantity), l.reference, num(l.rms), db(l.leq_db), db(l.lfmax_db),
                   db(a.bands.signals[i].band_sum_db), db(l.laeq_db), db(l.lafmax_db));
  }
  return out;
}

std::string fast_levels_csv(const Analysis& a) {
  const std::string w = output::weighting_letter(a.options.weighting);
  std::string out = fmt::format(
      "# railnoise analyze: {}Fast (125 ms) time-weighted levels of {} (IEC 61672-1 exponential averaging "
      "from rest at the first sample)\n",
      w.empty() ? "" : w + "-weighted ", a.input.path);
  out += "t_s";
  for (const auto& l : a.levels)
    fmt::format_to(std::back_inserter(out), ",L_{}F_dB_re_{}[{}]", w, output::reference_label(l.quantity, l.reference),
                   l.name);
  out += '\n';
  const std::size_t rows = a.fast.empty() ? 0 : a.fast[0].time.size();
  for (std::size_t r = 0; r < rows; ++r) {
    out += num(a.fast[0].time[r]);
    for (const auto& h : a.fast) {
      out += ',';
      out += db(h.level[r]);
    }
    out += '\n';
  }
  return out;
}

std::string lowpass_csv(const Analysis& a) {
  std::string out = fmt::format(
      "# railnoise analyze: zero-phase Butterworth low-pass at {:g} Hz (order {} run forward and backward: "
      "-6.02 dB at the cut-off, order {} overall) of {}\n",
      a.options.lowpass_Hz, a.options.lowpass_order, 2 * a.options.lowpass_order, a.input.path);
  out += "t_s";
  for (std::size_t i = 0; i < a.lowpassed.size(); ++i) {
    out += ',';
    out += lowpass_column(a, i);
  }
  out += '\n';
  const std::size_t n = a.lowpassed.empty() ? 0 : a.lowpassed[0].size();
  for (std::size_t r = 0; r < n; ++r) {
    out += num(a.input.t0 + static_cast<double>(r) / a.input.sampling_rate);
    for (const auto& y : a.lowpassed) {
      out += ',';
      out += num(y[r]);
    }
    out += '\n';
  }
  return out;
}

std::string wavelet_csv(const Analysis& a) {
  if (a.wavelets.empty()) return "";
  const auto& m0 = a.wavelets[0];
  const std::size_t n = m0.time.size();
  const std::size_t stride = std::max<std::size_t>(1, (n + 999) / 1000);
  std::string out = fmt::format(
      "# railnoise analyze: Morlet (omega0 = 6) wavelet power of {}, mean-square normalisation (a sine of "
      "amplitude a reads a^2/2 on its ridge); every {} samples; coi_Hz: below it the record ends affect the map\n",
      a.input.path, stride);
  out += "t_s,f_Hz,coi_Hz";
  for (std::size_t i = 0; i < a.wavelets.size(); ++i)
    fmt::format_to(std::back_inserter(out), ",wavelet_power_{}[{}]", output::quantity_unit_squared(a.quantities[i]),
                   a.input.names[i]);
  out += '\n';
  for (std::size_t t = 0; t < n; t += stride)
    for (std::size_t s = 0; s < m0.frequency.size(); ++s) {
      out += num(a.input.t0 + m0.time[t]);
      out += ',';
      out += num(m0.frequency[s]);
      out += ',';
      out += num(m0.coi_frequency[t]);
      for (const auto& m : a.wavelets) {
        out += ',';
        out += num(m.power(static_cast<Eigen::Index>(s), static_cast<Eigen::Index>(t)));
      }
      out += '\n';
    }
  return out;
}

nlohmann::json analysis_summary(const Analysis& a, const std::vector<std::string>& files) {
  using nlohmann::json;
  json j;
  j["railnoise_version"] = RAILNOISE_VERSION;
  j["input"] = {{"path", a.input.path},
                {"format", a.input.format},
                {"time_column", a.input.time_column.empty() ? json(nullptr) : json(a.input.time_column)},
                {"t0_s", a.input.t0},
                {"sampling_rate_Hz", a.input.sampling_rate},
                {"samples", a.input.samples()},
                {"duration_s", static_cast<double>(a.input.samples()) / a.input.sampling_rate},
                {"calibration", a.options.calibration}};
  j["weighting"] = a.options.weighting == signal::Weighting::Z ? "Z" : output::weighting_letter(a.options.weighting);
  j["spectra"] = output::band_table_json(a.bands);
  json levels = json::object();
  for (const auto& l : a.levels)
    levels[l.name] = {{"quantity", output::quantity_name(l.quantity)},
                      {"unit", unit_of(l.quantity)},
                      {"reference", l.reference},
                      {"rms", l.rms},
                      {"Leq_dB", json_num(l.leq_db)},
                      {"LFmax_dB", json_num(l.lfmax_db)},
                      {"L_Aeq_dB", json_num(l.laeq_db)},
                      {"L_AFmax_dB", json_num(l.lafmax_db)}};
  j["levels"] = levels;
  if (a.options.lowpass_Hz > 0)
    j["lowpass"] = {{"cutoff_Hz", a.options.lowpass_Hz}, {"order_per_pass", a.options.lowpass_order}, {"zero_phase", true}};
  if (!a.wavelets.empty())
    j["wavelet"] = {{"omega0", 6.0},
                    {"scales", a.wavelets[0].frequency.size()},
                    {"f_lo_Hz", a.wavelets[0].frequency.front()},
                    {"f_hi_Hz", a.wavelets[0].frequency.back()},
                    {"normalisation", "mean_square"}};
  j["notes"] = a.notes;
  j["files"] = files;
  return j;
}

std::vector<std::string> write_analysis(const std::string& final_dir, const Analysis& a) {
  output::StagedFolder folder(final_dir);  // replaced as a whole
  const std::string& dir = folder.path();
  std::vector<std::string> files = {"bands.csv", "levels.csv", "levels_fast.csv"};
  output::write_file_atomic(dir + "/bands.csv", bands_csv(a));
  output::write_file_atomic(dir + "/levels.csv", levels_csv(a));
  output::write_file_atomic(dir + "/levels_fast.csv", fast_levels_csv(a));
  if (!a.lowpassed.empty()) {
    output::write_file_atomic(dir + "/lowpass.csv", lowpass_csv(a));
    files.push_back("lowpass.csv");
  }
  if (!a.wavelets.empty()) {
    output::write_file_atomic(dir + "/wavelet.csv", wavelet_csv(a));
    files.push_back("wavelet.csv");
  }
  files.insert(files.end(), {"summary.json", "report.html"});
  output::write_file_atomic(dir + "/summary.json", analysis_summary(a, files).dump(2) + "\n");
  report::ReportOptions ro;
  ro.label = final_dir;
  report::write_report(dir, ro);
  folder.commit();
  return files;
}

namespace {

// Whether the analysis folder `dir` was made from the file `input_path` (its summary.json names it).
bool analysis_of(const fs::path& dir, const std::string& input_path) {
  std::ifstream in(dir / "summary.json");
  const auto j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || !j.contains("input") || !j["input"].contains("path") || !j["input"]["path"].is_string())
    return false;
  std::error_code ec;
  return fs::equivalent(fs::path(j["input"]["path"].get<std::string>()), fs::path(input_path), ec);
}

}  // namespace

std::string default_analysis_directory(const std::string& input_path) {
  // results/<stem>-analysis, unless that holds the analysis of another file of the same name
  // (a/x.wav and b/x.wav): then results/<stem>-analysis-2, -3, ...
  const std::string base = "results/" + fs::path(input_path).stem().string() + "-analysis";
  for (int n = 1;; ++n) {
    const std::string dir = n == 1 ? base : fmt::format("{}-{}", base, n);
    std::error_code ec;
    if (!fs::exists(dir, ec) || analysis_of(dir, input_path)) return dir;
  }
}

}  // namespace railnoise::analysis
