// SPDX-License-Identifier: GPL-3.0-or-later
// `railnoise compare` of a measured FRF with frf.csv (compare.hpp, docs/compare.md).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "railnoise/analysis/compare.hpp"
#include "railnoise/analysis/input_rules.hpp"
#include "railnoise/analysis/compare_inputs.hpp"
#include "railnoise/analysis/wav.hpp"
#include "railnoise/core/error.hpp"
#include "railnoise/signal/levels.hpp"

namespace railnoise::analysis {


namespace compare_detail {
namespace {

using detail::fail;

// |H| of the run in the measured quantity: inertance ω²|α|, mobility ω|α|, receptance |α|.
double run_frf_value(FrfQuantity q, double f, double receptance_abs) {
  const double w = 2 * std::numbers::pi * f;
  return q == FrfQuantity::inertance ? w * w * receptance_abs : q == FrfQuantity::mobility ? w * receptance_abs : receptance_abs;
}

// Linear interpolation of the run's curve at f (inside its range).
double interpolate(const RunFrfCurve& run, FrfQuantity q, double f) {
  const auto& x = run.f_Hz;
  auto hi = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), f) - x.begin());
  hi = std::clamp<std::size_t>(hi, 1, x.size() - 1);
  const std::size_t lo = hi - 1;
  const double a = run_frf_value(q, x[lo], run.receptance_abs[lo]), b = run_frf_value(q, x[hi], run.receptance_abs[hi]);
  const double s = (f - x[lo]) / (x[hi] - x[lo]);
  return a + s * (b - a);
}

// Peaks of 20 lg|H|: local maxima with a prominence of kPeakProminenceDb or more (the prominence
// is the height above the higher of the two lowest points between the peak and a higher point on
// each side, or the end of the curve).
std::vector<std::size_t> find_peaks(const std::vector<double>& level) {
  std::vector<std::size_t> peaks;
  const std::size_t n = level.size();
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (!(level[i] > level[i - 1] && level[i] >= level[i + 1])) continue;
    double left = level[i], right = level[i];
    for (std::size_t j = i; j-- > 0 && level[j] <= level[i];) left = std::min(left, level[j]);
    for (std::size_t j = i + 1; j < n && level[j] <= level[i]; ++j) right = std::min(right, level[j]);
    if (level[i] - std::max(left, right) >= kPeakProminenceDb) peaks.push_back(i);
  }
  return peaks;
}

std::vector<double> db_of(const std::vector<double>& abs) {
  std::vector<double> out;
  for (double v : abs) out.push_back(v > 0 ? 20 * std::log10(v) : -300.0);
  return out;
}

// Each measured peak with the nearest computed peak within a third octave (|lg(fc/fm)| ≤ 0.1).
void match_peaks(PairComparison& p) {
  const auto lm = db_of(p.measured_abs), lc = db_of(p.computed_abs);
  const auto pm = find_peaks(lm), pc = find_peaks(lc);
  p.measured_peaks = pm.size();
  p.computed_peaks = pc.size();
  for (std::size_t i : pm) {
    double best = 0.1;
    std::optional<std::size_t> match;
    for (std::size_t j : pc) {
      const double d = std::abs(std::log10(p.f_Hz[j] / p.f_Hz[i]));
      if (d <= best) {
        best = d;
        match = j;
      }
    }
    if (match) p.peaks.push_back({p.f_Hz[i], p.f_Hz[*match], lm[i], lc[*match]});
  }
}

// Third-octave bands inside the overlap [f.front(), f.back()]: level 10 lg(mean |H|²) over the
// measured frequencies in [f1, f2), re 1 unit, for both curves.
void frf_bands(PairComparison& p, std::vector<std::string>& notes) {
  const auto set = signal::make_band_set(signal::BandKind::third_octave, p.f_Hz.front(), p.f_Hz.back());
  for (const auto& band : set.bands) {
    if (band.lower < p.f_Hz.front() || band.upper > p.f_Hz.back()) continue;
    double sm = 0, sc = 0;
    std::size_t k = 0;
    for (std::size_t i = 0; i < p.f_Hz.size(); ++i)
      if (p.f_Hz[i] >= band.lower && p.f_Hz[i] < band.upper) {
        sm += p.measured_abs[i] * p.measured_abs[i];
        sc += p.computed_abs[i] * p.computed_abs[i];
        ++k;
      }
    if (k == 0) continue;
    add_band(p, band, signal::level_db(sm / k, 1.0), signal::level_db(sc / k, 1.0), notes, k);
  }
}

const RunFrfCurve& find_point(const std::vector<RunFrfCurve>& curves, const std::string& point, const std::string& dir) {
  for (const auto& c : curves)
    if (c.point == point) return c;
  std::vector<std::string> names;
  for (const auto& c : curves) names.push_back(c.point);
  fail(dir + "/frf.csv", fmt::format("no such point; the points are: {}", fmt::join(names, ", ")), "--run-column", point);
}

PairComparison compare_frf_pair(const MeasuredFrf& m, const RunFrfCurve& run, Comparison& c) {
  PairComparison p;
  p.measured = m.column;
  p.computed = run.point;
  p.quantity = frf_quantity_name(m.quantity);
  p.unit = frf_quantity_unit(m.quantity);
  p.reference = "1_" + p.unit;
  for (std::size_t i = 0; i < m.f_Hz.size(); ++i) {
    if (m.f_Hz[i] < run.f_Hz.front() || m.f_Hz[i] > run.f_Hz.back()) continue;
    p.f_Hz.push_back(m.f_Hz[i]);
    p.measured_abs.push_back(m.abs[i]);
    p.computed_abs.push_back(interpolate(run, m.quantity, m.f_Hz[i]));
  }
  if (p.f_Hz.size() < m.f_Hz.size() && p.f_Hz.size() >= 2)
    c.notes.push_back(fmt::format("{}: {} measured frequencies outside the computed range {:g} .. {:g} Hz left out",
                                  m.column, m.f_Hz.size() - p.f_Hz.size(), run.f_Hz.front(), run.f_Hz.back()));
  if (p.f_Hz.size() < 2)
    fail(c.measured_path, fmt::format("no overlap in frequency with {}/frf.csv: measured {:g} .. {:g} Hz, computed {:g} .. "
                                      "{:g} Hz (at least two measured frequencies must lie in the computed range)",
                                      c.results_path, m.f_Hz.front(), m.f_Hz.back(), run.f_Hz.front(), run.f_Hz.back()),
         m.column);
  frf_bands(p, c.notes);
  if (p.bands.empty())
    fail(c.measured_path, fmt::format("no third-octave band lies inside the common range {:g} .. {:g} Hz", p.f_Hz.front(),
                                      p.f_Hz.back()), m.column);
  summarise_bands(p);
  match_peaks(p);
  return p;
}

}  // namespace

void compare_frf(Comparison& c, const CompareOptions& o) {
  c.measured_format = "CSV (FRF)";
  if (looks_like_wav(c.measured_path))
    fail(c.measured_path, "is a WAV record: an FRF comparison takes a CSV table of frequency and FRF", "--kind", "frf");
  if (o.calibration != 1.0)
    fail(c.measured_path, "multiplies the samples of a record; an FRF table is compared as given", "--calibration",
         fmt::format("{:g}", o.calibration));
  const auto curves = read_run_frf(c.results_path);
  c.run_files.push_back("frf.csv");
  const MeasuredFrfs measured = read_measured_frf(c.measured_path, o.columns, o.quantity);
  if (!measured.left_out.empty()) c.notes.push_back(fmt::format("measured columns left out: {}", fmt::join(measured.left_out, ", ")));
  std::string auto_point;
  if (o.run_columns.empty()) {
    if (curves.size() != 1) {
      std::vector<std::string> names;
      for (const auto& r : curves) names.push_back(r.point);
      fail(c.results_path + "/frf.csv", fmt::format("has {} points ({}): choose one with --run-column", names.size(),
                                                    fmt::join(names, ", ")), "--run-column");
    }
    auto_point = curves.front().point;
  }
  std::vector<std::string> names;
  for (const auto& m : measured.curves) names.push_back(m.column);
  const auto pairs = pair_up(names, o.run_columns, auto_point);
  for (std::size_t i = 0; i < pairs.size(); ++i)
    c.pairs.push_back(compare_frf_pair(measured.curves[i], find_point(curves, pairs[i].second, c.results_path), c));
}

}  // namespace compare_detail
}  // namespace railnoise::analysis
