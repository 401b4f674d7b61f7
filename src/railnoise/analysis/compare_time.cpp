// SPDX-License-Identifier: GPL-3.0-or-later
// `railnoise compare` of measured records: axle-box and rail vibration against the run's time
// history, pass-by sound against sound.csv (compare.hpp, docs/compare.md).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "railnoise/analysis/compare.hpp"
#include "railnoise/analysis/input_rules.hpp"
#include "railnoise/analysis/compare_inputs.hpp"
#include "railnoise/analysis/wav.hpp"
#include "railnoise/core/error.hpp"
#include "railnoise/output/spectra.hpp"
#include "railnoise/signal/correlation.hpp"
#include "railnoise/signal/filters.hpp"
#include "railnoise/signal/levels.hpp"
#include "railnoise/signal/weighting.hpp"

namespace railnoise::analysis {

namespace fs = std::filesystem;

namespace compare_detail {
namespace {

using detail::fail;

bool is_wav_series(const TimeSeries& s) { return s.format.starts_with("WAV"); }

// The quantity of a measured column: --quantity, pressure for WAV, else from its name.
std::optional<signal::Quantity> measured_quantity(const TimeSeries& s, const std::string& name, const CompareOptions& o) {
  if (!o.quantity.empty()) {
    auto q = parse_quantity(o.quantity);
    if (!q) fail(s.path, "must be acceleration, velocity or pressure for a record", "--quantity", o.quantity);
    return q;
  }
  return is_wav_series(s) ? std::optional(signal::Quantity::pressure) : quantity_from_name(name);
}

// The measured columns to compare: --column, else every column of a quantity the kind takes.
std::vector<std::string> measured_columns(const TimeSeries& s, const CompareOptions& o,
                                          const std::vector<signal::Quantity>& wanted, Comparison& c) {
  std::vector<std::string> out, left_out;
  for (const auto& name : o.columns) {
    if (std::find(s.names.begin(), s.names.end(), name) == s.names.end())
      fail(s.path, fmt::format("unknown column; the signal columns are: {}", fmt::join(s.names, ", ")), "--column", name);
    const auto q = measured_quantity(s, name, o);
    if (!q || std::find(wanted.begin(), wanted.end(), *q) == wanted.end())
      fail(s.path, fmt::format("a {} comparison takes {} columns: give --quantity, or another column",
                               compare_kind_name(c.kind), wanted.size() == 1 ? "pressure" : "acceleration or velocity"),
           "--column", name);
    out.push_back(name);
  }
  if (o.columns.empty())
    for (const auto& name : s.names) {
      const auto q = measured_quantity(s, name, o);
      (q && std::find(wanted.begin(), wanted.end(), *q) != wanted.end() ? out : left_out).push_back(name);
    }
  if (out.empty())
    fail(s.path, fmt::format("no column of the quantity a {} comparison takes ({}): give --column and --quantity",
                             compare_kind_name(c.kind), fmt::join(s.names, ", ")), "--column");
  if (!left_out.empty()) c.notes.push_back(fmt::format("measured columns left out: {}", fmt::join(left_out, ", ")));
  return out;
}

// The run's columns a kind compares with: wheel_*[...] (axlebox); rail_*[...] and the probes' (rail).
std::vector<std::string> run_candidates(const TimeSeries& run, CompareKind kind, signal::Quantity q) {
  const std::string unit = q == signal::Quantity::acceleration ? "acceleration_m_per_s2[" : "velocity_m_per_s[";
  std::vector<std::string> out;
  for (const auto& n : run.names) {
    const bool wheel = n.starts_with("wheel_" + unit);
    const bool rail = n.starts_with("rail_" + unit) || n.starts_with(unit);
    if (kind == CompareKind::axlebox ? wheel : rail) out.push_back(n);
  }
  return out;
}

std::size_t run_column_index(const RunTimeHistory& run, const std::string& name, const std::vector<std::string>& candidates,
                             const std::string& dir) {
  const auto it = std::find(run.series.names.begin(), run.series.names.end(), name);
  if (it == run.series.names.end() || std::find(candidates.begin(), candidates.end(), name) == candidates.end())
    fail(dir + "/" + run.file, fmt::format("{}; the columns this comparison can use are: {}",
                                           it == run.series.names.end() ? "no such column" : "not of the measured quantity and kind",
                                           fmt::join(candidates, ", ")), "--run-column", name);
  return static_cast<std::size_t>(it - run.series.names.begin());
}

// The two records at one rate: the faster one is resampled (FFT method, signal/correlation.hpp)
// to the rate of the slower; rates within 1e-9 of each other count as equal.
struct CommonRate {
  std::vector<double> measured, computed;
  double fs = 0;
  std::string resampled = "none";
};

CommonRate common_rate(const std::vector<double>& m, double fs_m, const std::vector<double>& c, double fs_c) {
  CommonRate r;
  if (std::abs(fs_m - fs_c) <= 1e-9 * std::max(fs_m, fs_c)) {
    r = {m, c, fs_c, "none"};
  } else if (fs_m > fs_c) {
    r = {signal::resample_fft(m, fs_m, fs_c).x, c, fs_c, "measured"};
  } else {
    r = {m, signal::resample_fft(c, fs_c, fs_m).x, fs_m, "computed"};
  }
  return r;
}

// Aligns the pair and fills the band comparison over the aligned overlap.
// With --lowpass: both records low-passed (zero phase) for alignment and correlation.
std::pair<std::vector<double>, std::vector<double>> lowpassed(const CommonRate& cr, double lowpass_Hz, const std::string& path) {
  if (!(lowpass_Hz > 0)) return {cr.measured, cr.computed};
  if (!(lowpass_Hz < 0.5 * cr.fs))
    fail(path, fmt::format("must be below half the common sampling rate, {:g} Hz", 0.5 * cr.fs), "--lowpass",
         fmt::format("{:g} Hz", lowpass_Hz));
  return {signal::lowpass_zero_phase(cr.measured, cr.fs, lowpass_Hz, 4), signal::lowpass_zero_phase(cr.computed, cr.fs, lowpass_Hz, 4)};
}

PairComparison compare_record_pair(Comparison& c, const TimeSeries& ms, std::size_t mi, signal::Quantity q,
                                   const RunTimeHistory& run, std::size_t ri, double lowpass_Hz) {
  PairComparison p;
  p.measured = ms.names[mi];
  p.computed = run.series.names[ri];
  p.quantity = output::quantity_name(q);
  p.unit = output::quantity_unit(q);
  const output::LevelReferences refs;
  p.reference = output::reference_label(q, refs.of(q));
  if (ms.samples() < 2) fail(ms.path, "a record needs at least two samples", p.measured);
  const CommonRate cr = common_rate(ms.columns[mi], ms.sampling_rate, run.series.columns[ri], run.series.sampling_rate);
  const auto [lm, lc] = lowpassed(cr, lowpass_Hz, ms.path);
  const signal::Alignment al = signal::align_by_cross_correlation(lm, lc);
  TimeAlignment t;
  t.lowpass_Hz = lowpass_Hz;
  t.sampling_rate_Hz = cr.fs;
  t.resampled = cr.resampled;
  t.lag_samples = al.lag_samples;
  t.lag_s = ms.t0 - run.series.t0 + static_cast<double>(al.lag_samples) / cr.fs;
  t.correlation = al.correlation;
  t.overlap_s = static_cast<double>(al.length) / cr.fs;
  const auto a0 = cr.measured.begin() + static_cast<long>(al.a_start), b0 = cr.computed.begin() + static_cast<long>(al.b_start);
  const std::vector<double> m_seg(a0, a0 + static_cast<long>(al.length)), c_seg(b0, b0 + static_cast<long>(al.length));
  t.measured.assign(lm.begin() + static_cast<long>(al.a_start), lm.begin() + static_cast<long>(al.a_start + al.length));
  t.computed.assign(lc.begin() + static_cast<long>(al.b_start), lc.begin() + static_cast<long>(al.b_start + al.length));
  for (std::size_t n = 0; n < al.length; ++n) t.t_s.push_back(run.series.t0 + static_cast<double>(al.b_start + n) / cr.fs);
  t.measured_leq_db = signal::level_db(signal::mean_square(m_seg), refs.of(q));
  t.computed_leq_db = signal::level_db(signal::mean_square(c_seg), refs.of(q));
  output::BandTableOptions bo;
  bo.f_hi = std::min(run.max_frequency_Hz, 0.5 * cr.fs);
  bo.f_hi_source = run.max_frequency_Hz <= 0.5 * cr.fs ? "run.max_frequency" : "fs/2 of the common rate";
  const output::BandTable table = output::compute_band_table({{p.measured, q, m_seg}, {p.computed, q, c_seg}}, cr.fs, bo);
  if (table.bands.bands.empty())
    fail(ms.path, fmt::format("no third-octave band fits the aligned overlap of {:.4g} s at {:.6g} Hz: the bands run from "
                              "2/T = {:.4g} Hz to min(fs/2, run.max_frequency) = {:.4g} Hz (a longer record or a higher "
                              "sampling rate is needed)", t.overlap_s, cr.fs, table.f_lo, table.f_hi),
         p.measured, fmt::format("{:g} Hz", ms.sampling_rate));
  for (std::size_t b = 0; b < table.bands.size(); ++b)
    add_band(p, table.bands.bands[b], table.signals[0].levels_db[b], table.signals[1].levels_db[b], c.notes, 0);
  if (p.bands.empty()) fail(ms.path, "no band has power in both signals", p.measured);
  summarise_bands(p);
  p.time = std::move(t);
  return p;
}

// The run column a measured column is compared with, when --run-column names none: the only candidate.
std::string only_candidate(const std::vector<std::string>& candidates, const Comparison& c, const std::string& file) {
  if (candidates.size() == 1) return candidates.front();
  fail(c.results_path + "/" + file,
       candidates.empty() ? fmt::format("has no column a {} comparison can use", compare_kind_name(c.kind))
                          : fmt::format("has {} columns a {} comparison can use ({}): choose with --run-column",
                                        candidates.size(), compare_kind_name(c.kind), fmt::join(candidates, ", ")),
       "--run-column");
}

}  // namespace

void compare_time_series(Comparison& c, const CompareOptions& o) {
  const bool wav = looks_like_wav(c.measured_path) || fs::path(c.measured_path).extension() == ".wav";
  if (!wav && measured_layout(c.measured_path) != MeasuredLayout::time_series)
    fail(c.measured_path, fmt::format("has a frequency or band column: a {} comparison takes a record (WAV, or CSV with "
                                      "a time column); an FRF goes with --kind frf, a spectrum with --kind passby",
                                      compare_kind_name(c.kind)), "--kind", compare_kind_name(c.kind));
  const TimeSeries ms = read_time_series(c.measured_path, o.calibration);
  c.measured_format = ms.format;
  const RunTimeHistory run = read_run_time_history(c.results_path);
  c.run_files = {"summary.json", run.file};
  using signal::Quantity;
  const auto names = measured_columns(ms, o, {Quantity::acceleration, Quantity::velocity}, c);
  for (const auto& n : names)
    if (*measured_quantity(ms, n, o) != *measured_quantity(ms, names.front(), o))
      fail(ms.path, fmt::format("the columns {} ({}) and {} ({}) differ: compare one quantity and weighting at a time "
                                "(--column)", names.front(), output::quantity_name(*measured_quantity(ms, names.front(), o)),
                                n, output::quantity_name(*measured_quantity(ms, n, o))), "--column");
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto mi = static_cast<std::size_t>(std::find(ms.names.begin(), ms.names.end(), names[i]) - ms.names.begin());
    const Quantity q = *measured_quantity(ms, names[i], o);
    const auto candidates = run_candidates(run.series, c.kind, q);
    // Without --run-column: the run column of the same name, else the only candidate.
    const bool same_name = std::find(candidates.begin(), candidates.end(), names[i]) != candidates.end();
    const std::string auto_run =
        !o.run_columns.empty() ? "" : same_name ? names[i] : only_candidate(candidates, c, run.file);
    const auto pairs = pair_up(names, o.run_columns, auto_run);
    const std::size_t ri = run_column_index(run, pairs[i].second, candidates, c.results_path);
    c.pairs.push_back(compare_record_pair(c, ms, mi, q, run, ri, o.lowpass_Hz));
  }
}

namespace {

const RunSoundSpectrum& choose_sound(const std::vector<RunSoundSpectrum>& all, const std::string& receiver,
                                     const std::string& model, const std::string& path) {
  std::vector<std::string> receivers, models;
  for (const auto& s : all) {
    if (std::find(receivers.begin(), receivers.end(), s.receiver) == receivers.end()) receivers.push_back(s.receiver);
    if ((receiver.empty() || s.receiver == receiver) && std::find(models.begin(), models.end(), s.model) == models.end())
      models.push_back(s.model);
  }
  if (receiver.empty() && receivers.size() != 1)
    fail(path, fmt::format("has {} receivers ({}): choose one with --run-column", receivers.size(), fmt::join(receivers, ", ")),
         "--run-column");
  const std::string r = receiver.empty() ? receivers.front() : receiver;
  if (std::find(receivers.begin(), receivers.end(), r) == receivers.end())
    fail(path, fmt::format("no such receiver; the receivers are: {}", fmt::join(receivers, ", ")), "--run-column", r);
  if (model.empty() && models.size() != 1)
    fail(path, fmt::format("receiver {} has {} sound models ({}): choose one with --model", r, models.size(), fmt::join(models, ", ")),
         "--model");
  const std::string m = model.empty() ? models.front() : model;
  for (const auto& s : all)
    if (s.receiver == r && s.model == m) return s;
  fail(path, fmt::format("no such model for receiver {}; its models are: {}", r, fmt::join(models, ", ")), "--model", m);
}

// Per common band: measured and computed in the measured weighting; A-weighted band sums.
PairComparison compare_spectra(Comparison& c, const MeasuredSpectrum& m, const RunSoundSpectrum& s) {
  PairComparison p;
  p.measured = m.column;
  p.computed = s.receiver + "/" + s.model;
  p.quantity = "pressure";
  p.unit = "Pa";
  p.reference = "20e-6_Pa";
  p.weighting = m.a_weighted ? "A" : "Z";
  std::vector<double> am, ac;
  std::vector<std::string> unmatched;
  for (std::size_t i = 0; i < m.band_index.size(); ++i) {
    const auto it = std::find(s.band_index.begin(), s.band_index.end(), m.band_index[i]);
    if (it == s.band_index.end()) {
      unmatched.push_back(signal::make_band(signal::BandKind::third_octave, m.band_index[i]).label);
      continue;
    }
    const signal::Band band = signal::make_band(signal::BandKind::third_octave, m.band_index[i]);
    const double a = signal::weighting_db(signal::Weighting::A, band.centre);  // IEC 61672-1 at the exact centre
    const double computed_z = s.lp_db[static_cast<std::size_t>(it - s.band_index.begin())];
    const std::size_t before = p.bands.size();
    add_band(p, band, m.level_db[i], computed_z + (m.a_weighted ? a : 0.0), c.notes, 0);
    if (p.bands.size() == before) continue;
    am.push_back(m.level_db[i] + (m.a_weighted ? 0.0 : a));
    ac.push_back(computed_z + a);
  }
  if (p.bands.empty())
    fail(c.measured_path, fmt::format("no third-octave band in common with {}/sound.csv ({} .. {} Hz there)", c.results_path,
                                      signal::make_band(signal::BandKind::third_octave, s.band_index.front()).label,
                                      signal::make_band(signal::BandKind::third_octave, s.band_index.back()).label),
         m.column);
  if (!unmatched.empty())
    c.notes.push_back(fmt::format("{}: measured bands not in sound.csv left out: {} Hz", m.column, fmt::join(unmatched, ", ")));
  summarise_bands(p);
  p.overall_a_measured_db = signal::add_levels(am);
  p.overall_a_computed_db = signal::add_levels(ac);
  p.overall_a_difference_db = p.overall_a_measured_db - p.overall_a_computed_db;
  return p;
}

// A pressure record as a spectrum: third-octave band levels over the whole record, as `analyze`.
MeasuredSpectra record_spectra(Comparison& c, const CompareOptions& o) {
  const TimeSeries ms = read_time_series(c.measured_path, o.calibration);
  c.measured_format = ms.format;
  const auto names = measured_columns(ms, o, {signal::Quantity::pressure}, c);
  std::vector<output::BandSignal> signals;
  for (const auto& n : names) {
    const auto i = static_cast<std::size_t>(std::find(ms.names.begin(), ms.names.end(), n) - ms.names.begin());
    signals.push_back({n, signal::Quantity::pressure, ms.columns[i]});
  }
  const output::BandTable t = output::compute_band_table(signals, ms.sampling_rate, {});
  if (t.bands.bands.empty())
    fail(c.measured_path, fmt::format("the record ({:.4g} s at {:.6g} Hz) holds no third-octave band between 2/T and fs/2",
                                      t.duration_s, ms.sampling_rate), names.front());
  MeasuredSpectra out;
  for (const auto& sb : t.signals) {
    MeasuredSpectrum m{sb.name, false, {}, sb.levels_db};
    for (const auto& b : t.bands.bands) m.band_index.push_back(b.index);
    out.spectra.push_back(std::move(m));
  }
  return out;
}

}  // namespace

void compare_passby(Comparison& c, const CompareOptions& o) {
  const auto sound = read_run_sound(c.results_path);
  c.run_files = {"sound.csv"};
  const bool wav = looks_like_wav(c.measured_path) || fs::path(c.measured_path).extension() == ".wav";
  const MeasuredLayout layout = wav ? MeasuredLayout::time_series : measured_layout(c.measured_path);
  if (layout == MeasuredLayout::frequency)
    fail(c.measured_path, "has a frequency column: a pass-by comparison takes a third-octave spectrum (a band column, "
                          "e.g. band_nominal_Hz) or a pressure record (WAV, or CSV with a time column)");
  const bool spectrum = layout == MeasuredLayout::bands;
  MeasuredSpectra measured;
  if (spectrum) {
    c.measured_format = "CSV (third-octave spectrum)";
    if (o.calibration != 1.0)
      fail(c.measured_path, "multiplies the samples of a record; a spectrum of levels is compared as given",
           "--calibration", fmt::format("{:g}", o.calibration));
    if (!o.quantity.empty() && o.quantity != "pressure")
      fail(c.measured_path, "a pass-by spectrum is a sound pressure level", "--quantity", o.quantity);
    measured = read_measured_spectrum(c.measured_path, o.columns);
    if (!measured.left_out.empty()) c.notes.push_back(fmt::format("measured columns left out: {}", fmt::join(measured.left_out, ", ")));
  } else {
    measured = record_spectra(c, o);
  }
  std::vector<std::string> names;
  for (const auto& m : measured.spectra) names.push_back(m.column);
  const auto pairs = pair_up(names, o.run_columns, "");
  for (std::size_t i = 0; i < pairs.size(); ++i)
    c.pairs.push_back(compare_spectra(c, measured.spectra[i], choose_sound(sound, pairs[i].second, o.model, c.results_path + "/sound.csv")));
}

}  // namespace compare_detail
}  // namespace railnoise::analysis
