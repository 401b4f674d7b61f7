// SPDX-License-Identifier: GPL-3.0-or-later
// `railnoise compare`: the kind, the pairs of signals and the figures (compare.hpp, docs/compare.md).
#include "railnoise/analysis/compare.hpp"
#include "railnoise/analysis/input_rules.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "railnoise/analysis/compare_inputs.hpp"
#include "railnoise/analysis/wav.hpp"
#include "railnoise/config/units.hpp"
#include "railnoise/core/error.hpp"
#include "railnoise/output/spectra.hpp"
#include "railnoise/signal/correlation.hpp"
#include "railnoise/signal/levels.hpp"
#include "railnoise/signal/weighting.hpp"

namespace railnoise::analysis {

namespace fs = std::filesystem;
using namespace compare_detail;

namespace {

using detail::fail;

using detail::lower;

bool has(const std::string& text, const char* part) { return lower(text).find(part) != std::string::npos; }

bool is_wav(const std::string& path) {
  return looks_like_wav(path) || lower(fs::path(path).extension().string()) == ".wav";
}

}  // namespace

std::string compare_kind_name(CompareKind k) {
  switch (k) {
    case CompareKind::frf: return "frf";
    case CompareKind::axlebox: return "axlebox";
    case CompareKind::rail: return "rail";
    case CompareKind::passby: return "passby";
  }
  return "";
}

std::optional<CompareKind> parse_compare_kind(const std::string& text) {
  for (auto k : {CompareKind::frf, CompareKind::axlebox, CompareKind::rail, CompareKind::passby})
    if (lower(text) == compare_kind_name(k)) return k;
  return std::nullopt;
}

namespace {

// Axle-box or rail, from the measured column names, else from the run columns named.
std::optional<CompareKind> vibration_kind_from_names(const std::vector<std::string>& measured,
                                                     const std::vector<std::string>& run) {
  bool axle = false, rail = false;
  for (const auto& name : measured) {
    const std::string n = name.substr(0, name.find('['));  // "rail_velocity_m_per_s[wheel1]": at wheel 1's contact
    axle = axle || has(n, "axle") || has(n, "wheel");
    rail = rail || has(n, "rail");
  }
  if (axle != rail) return axle ? CompareKind::axlebox : CompareKind::rail;
  axle = rail = false;
  for (const auto& n : run) {
    axle = axle || lower(n).starts_with("wheel_");
    rail = rail || !lower(n).starts_with("wheel_");
  }
  if (axle != rail) return axle ? CompareKind::axlebox : CompareKind::rail;
  return std::nullopt;
}

// The kind of a measured time series: pressure → pass-by, else axle-box or rail by the names.
CompareKind time_series_kind(const std::string& path, const CompareOptions& o) {
  if (!o.quantity.empty() && !parse_quantity(o.quantity))
    fail(path, "a record is of acceleration, velocity or pressure (inertance, mobility and receptance are FRFs: a CSV "
               "with a frequency column)", "--quantity", o.quantity);
  std::vector<std::string> names = o.columns;
  const bool wav = is_wav(path);
  const TimeSeries s = read_time_series(path, o.calibration);
  for (const auto& n : names)
    if (std::find(s.names.begin(), s.names.end(), n) == s.names.end())
      fail(path, fmt::format("unknown column; the signal columns are: {}", fmt::join(s.names, ", ")), "--column", n);
  if (names.empty()) names = s.names;
  bool pressure = false, vibration = false;
  for (const auto& n : names) {
    auto q = !o.quantity.empty() ? parse_quantity(o.quantity) : (wav ? signal::Quantity::pressure : quantity_from_name(n));
    pressure = pressure || q == signal::Quantity::pressure;
    vibration = vibration || q == signal::Quantity::acceleration || q == signal::Quantity::velocity;
  }
  if (pressure && !vibration) return CompareKind::passby;
  if (vibration && !pressure)
    if (auto k = vibration_kind_from_names(names, o.run_columns)) return *k;
  fail(path, fmt::format("cannot tell what this record is (columns: {}): give --kind axlebox, rail or passby",
                         fmt::join(names, ", ")), "--kind");
}

CompareKind guess_kind(const std::string& measured, const std::string& results, const CompareOptions& o) {
  if (is_wav(measured)) return time_series_kind(measured, o);
  switch (measured_layout(measured)) {
    case MeasuredLayout::frequency: return CompareKind::frf;
    case MeasuredLayout::bands: return CompareKind::passby;
    case MeasuredLayout::time_series: break;
  }
  if (fs::exists(results + "/frf.csv") && !fs::exists(results + "/summary.json"))
    fail(measured, fmt::format("is a time series but {} holds an FRF (frf.csv): compare a record with the results of "
                               "`railnoise run`, an FRF (a frequency column) with those of `railnoise frf`", results));
  return time_series_kind(measured, o);
}

}  // namespace

namespace compare_detail {

// Band statistics of a pair: the energetic band sums and the mean, rms and largest differences.
void summarise_bands(PairComparison& p) {
  std::vector<double> m, c;
  double sum = 0, sum2 = 0, max_abs = 0;
  for (const auto& b : p.bands) {
    m.push_back(b.measured_db);
    c.push_back(b.computed_db);
    sum += b.difference_db;
    sum2 += b.difference_db * b.difference_db;
    max_abs = std::max(max_abs, std::abs(b.difference_db));
  }
  const double n = static_cast<double>(p.bands.size());
  p.overall_measured_db = signal::add_levels(m);
  p.overall_computed_db = signal::add_levels(c);
  p.overall_difference_db = p.overall_measured_db - p.overall_computed_db;
  p.mean_difference_db = sum / n;
  p.rms_difference_db = std::sqrt(sum2 / n);
  p.max_abs_difference_db = max_abs;
}

// Keeps the bands where both levels are finite (a band without power has no level); notes the rest.
void add_band(PairComparison& p, const signal::Band& band, double measured_db, double computed_db,
              std::vector<std::string>& notes, std::size_t points) {
  if (!std::isfinite(measured_db) || !std::isfinite(computed_db)) {
    notes.push_back(fmt::format("{} vs {}: band {} Hz left out (no power in the {} signal)", p.measured, p.computed,
                                band.label, std::isfinite(measured_db) ? "computed" : "measured"));
    return;
  }
  p.bands.push_back({band, measured_db, computed_db, measured_db - computed_db, points});
}

// The pairs (measured, run) from the measured columns and --run-column.
std::vector<std::pair<std::string, std::string>> pair_up(const std::vector<std::string>& measured,
                                                         const std::vector<std::string>& run,
                                                         const std::string& auto_run) {
  std::vector<std::pair<std::string, std::string>> out;
  if (!run.empty() && run.size() != 1 && run.size() != measured.size())
    throw_input_error("--run-column", fmt::format("{}", fmt::join(run, ", ")),
                      fmt::format("give none, one (for every measured column) or one per measured column ({}: {})",
                                  measured.size(), fmt::join(measured, ", ")));
  for (std::size_t i = 0; i < measured.size(); ++i)
    out.emplace_back(measured[i], run.empty() ? auto_run : run[run.size() == 1 ? 0 : i]);
  return out;
}

}  // namespace compare_detail

Comparison compare(const std::string& measured_path, const std::string& results_dir, const CompareOptions& o) {
  if (!fs::exists(measured_path)) fail(measured_path, "no such file");
  if (!fs::is_directory(results_dir)) fail(results_dir, "is not a folder: give a railnoise results folder");
  if (!(o.calibration > 0) || !std::isfinite(o.calibration))
    fail(measured_path, "the calibration factor must be a positive number", "--calibration", fmt::format("{:g}", o.calibration));
  Comparison c;
  c.measured_path = measured_path;
  c.results_path = results_dir;
  c.calibration = o.calibration;
  c.kind = o.kind ? *o.kind : guess_kind(measured_path, results_dir, o);
  if (o.lowpass_Hz > 0 && c.kind != CompareKind::axlebox && c.kind != CompareKind::rail)
    fail(measured_path, fmt::format("applies to time histories (axlebox, rail) only (this comparison is {})",
                                    compare_kind_name(c.kind)), "--lowpass", fmt::format("{:g} Hz", o.lowpass_Hz));
  if (!o.model.empty() && c.kind != CompareKind::passby)
    fail(measured_path, fmt::format("applies to a passby comparison only (this one is {})", compare_kind_name(c.kind)),
         "--model", o.model);
  switch (c.kind) {
    case CompareKind::frf: compare_frf(c, o); break;
    case CompareKind::axlebox:
    case CompareKind::rail: compare_time_series(c, o); break;
    case CompareKind::passby: compare_passby(c, o); break;
  }
  for (const auto& p : c.pairs)
    if (p.unit != c.pairs.front().unit || p.weighting != c.pairs.front().weighting)
      fail(measured_path, fmt::format("the columns {} ({}, {}-weighted) and {} ({}, {}-weighted) differ: compare one "
                                      "quantity and weighting at a time (--column)", c.pairs.front().measured,
                                      c.pairs.front().unit, c.pairs.front().weighting, p.measured, p.unit, p.weighting),
           "--column");
  return c;
}

double parse_lowpass(const std::string& text) {
  std::string err;
  const auto f = units::parse_as(text, units::kFrequency, &err);
  if (!f) throw_input_error("--lowpass", text, err);
  if (!(*f > 0)) throw_input_error("--lowpass", text, "must be > 0 Hz");
  return *f;
}

std::string default_compare_directory(const std::string& measured_path) {
  return "results/" + fs::path(measured_path).stem().string() + "-compare";
}

}  // namespace railnoise::analysis
