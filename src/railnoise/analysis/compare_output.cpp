// SPDX-License-Identifier: GPL-3.0-or-later
// The files of `railnoise compare` (compare.hpp): tidy CSV tables, one kind of row each, units in
// the headers, and compare.json.
#include <fmt/format.h>

#include <cmath>
#include <iterator>

#include "railnoise/analysis/compare.hpp"
#include "railnoise/output/folder_lock.hpp"
#include "railnoise/output/results.hpp"
#include "railnoise/report/report.hpp"

namespace railnoise::analysis {

namespace {

std::string num(double v) { return std::isfinite(v) ? fmt::format("{:.10g}", v) : "nan"; }
std::string db(double v) { return std::isfinite(v) ? fmt::format("{:.4f}", v) : "nan"; }

// The first pair's quantity stands for all: compare() refuses pairs of different quantities.
const PairComparison* first(const Comparison& c) { return c.pairs.empty() ? nullptr : &c.pairs.front(); }
std::string unit_of(const Comparison& c) { return first(c) ? first(c)->unit : ""; }
std::string level_label(const Comparison& c) {
  const auto* p = first(c);
  if (!p) return "dB";
  return fmt::format("dB{}_re_{}", p->weighting == "A" ? "A" : "", p->reference);
}

std::string title(const Comparison& c, const std::string& what) {
  return fmt::format("# railnoise compare ({}): {} of {} ({}, calibration {:g}) against {}; differences are measured - "
                     "computed\n", compare_kind_name(c.kind), what, c.measured_path, c.measured_format, c.calibration,
                     c.results_path);
}

std::string band_method(const Comparison& c) {
  if (c.kind == CompareKind::frf)
    return "# band level: 10 lg(mean of |H|^2 over the measured frequencies in [lower, upper)) re 1 unit; the computed "
           "curve interpolated linearly onto the measured frequencies; points: measured frequencies in the band\n";
  if (c.kind == CompareKind::passby)
    return "# band level: Lp of the measured spectrum (a record: FFT band power over the whole record, as railnoise "
           "analyze) and the receiver's total Lp of sound.csv (time average over the run); weighting as in the header\n";
  return "# band level: FFT band power (rectangular window, exact IEC 61260-1 edges, as railnoise analyze and "
         "spectra.csv) of both signals over the aligned overlap at the common rate\n";
}

}  // namespace

std::string compare_bands_csv(const Comparison& c) {
  std::string out = title(c, "third-octave band levels") + band_method(c);
  const std::string L = level_label(c);
  fmt::format_to(std::back_inserter(out),
                 "pair,measured,computed,band_nominal_Hz,band_centre_Hz,lower_Hz,upper_Hz,measured_{0},computed_{0},"
                 "difference_dB{1}\n", L, c.kind == CompareKind::frf ? ",points" : "");
  for (std::size_t i = 0; i < c.pairs.size(); ++i)
    for (const auto& b : c.pairs[i].bands) {
      fmt::format_to(std::back_inserter(out), "{},{},{},{},{:.6g},{:.6g},{:.6g},{},{},{}", i + 1, c.pairs[i].measured,
                     c.pairs[i].computed, b.band.label, b.band.centre, b.band.lower, b.band.upper, db(b.measured_db),
                     db(b.computed_db), db(b.difference_db));
      if (c.kind == CompareKind::frf) fmt::format_to(std::back_inserter(out), ",{}", b.points);
      out += '\n';
    }
  return out;
}

namespace {

std::string summary_header(const Comparison& c) {
  const std::string L = level_label(c);
  std::string h = fmt::format("pair,measured,computed,quantity,bands,lowest_band_Hz,highest_band_Hz,overall_measured_{0},"
                              "overall_computed_{0},overall_difference_dB,mean_band_difference_dB,"
                              "rms_band_difference_dB,max_abs_band_difference_dB", L);
  if (c.kind == CompareKind::frf) h += ",f_min_Hz,f_max_Hz,measured_peaks,computed_peaks,matched_peaks";
  else if (c.kind == CompareKind::passby) h += ",overall_A_measured_dBA_re_20e-6_Pa,overall_A_computed_dBA_re_20e-6_Pa,overall_A_difference_dB";
  else
    h += fmt::format(",sampling_rate_Hz,resampled,lowpass_Hz,lag_samples,lag_s,correlation,overlap_s,leq_measured_dB_re_{0},"
                     "leq_computed_dB_re_{0},leq_difference_dB", first(c) ? first(c)->reference : "");
  return h + '\n';
}

std::string summary_row(const Comparison& c, std::size_t i) {
  const PairComparison& p = c.pairs[i];
  std::string r = fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{}", i + 1, p.measured, p.computed, p.quantity,
                              p.bands.size(), p.bands.front().band.label, p.bands.back().band.label,
                              db(p.overall_measured_db), db(p.overall_computed_db), db(p.overall_difference_db),
                              db(p.mean_difference_db), db(p.rms_difference_db), db(p.max_abs_difference_db));
  if (c.kind == CompareKind::frf)
    r += fmt::format(",{},{},{},{},{}", num(p.f_Hz.front()), num(p.f_Hz.back()), p.measured_peaks, p.computed_peaks, p.peaks.size());
  else if (c.kind == CompareKind::passby)
    r += fmt::format(",{},{},{}", db(p.overall_a_measured_db), db(p.overall_a_computed_db), db(p.overall_a_difference_db));
  else if (p.time)
    r += fmt::format(",{},{},{},{},{},{:.6f},{},{},{},{}", num(p.time->sampling_rate_Hz), p.time->resampled,
                     num(p.time->lowpass_Hz), p.time->lag_samples,
                     num(p.time->lag_s), p.time->correlation, num(p.time->overlap_s), db(p.time->measured_leq_db),
                     db(p.time->computed_leq_db), db(p.time->measured_leq_db - p.time->computed_leq_db));
  return r + '\n';
}

}  // namespace

std::string compare_summary_csv(const Comparison& c) {
  std::string out = title(c, "overall figures per signal pair") +
                    "# overall: energetic sums of the compared bands; mean, rms and max: over the bands' differences\n";
  out += summary_header(c);
  for (std::size_t i = 0; i < c.pairs.size(); ++i) out += summary_row(c, i);
  return out;
}

std::string compare_peaks_csv(const Comparison& c) {
  std::string out = title(c, "FRF peaks matched") +
                    fmt::format("# peaks: local maxima of 20 lg|H| with a prominence >= {:g} dB; each measured peak "
                                "with the nearest computed peak within a third octave (|lg(fc/fm)| <= 0.1)\n",
                                kPeakProminenceDb);
  fmt::format_to(std::back_inserter(out),
                 "pair,measured,computed,measured_peak_Hz,computed_peak_Hz,difference_Hz,difference_percent,"
                 "measured_peak_dB_re_1_{0},computed_peak_dB_re_1_{0}\n", unit_of(c));
  for (std::size_t i = 0; i < c.pairs.size(); ++i)
    for (const auto& k : c.pairs[i].peaks)
      fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{},{:.3f},{},{}\n", i + 1, c.pairs[i].measured,
                     c.pairs[i].computed, num(k.measured_Hz), num(k.computed_Hz), num(k.computed_Hz - k.measured_Hz),
                     100 * (k.computed_Hz - k.measured_Hz) / k.measured_Hz, db(k.measured_db), db(k.computed_db));
  return out;
}

std::string compare_frf_csv(const Comparison& c) {
  std::string out = title(c, "FRF magnitudes on the measured frequencies inside the computed range");
  fmt::format_to(std::back_inserter(out), "pair,measured,computed,f_Hz,measured_abs_{0},computed_abs_{0}\n", unit_of(c));
  for (std::size_t i = 0; i < c.pairs.size(); ++i)
    for (std::size_t k = 0; k < c.pairs[i].f_Hz.size(); ++k)
      fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{}\n", i + 1, c.pairs[i].measured, c.pairs[i].computed,
                     num(c.pairs[i].f_Hz[k]), num(c.pairs[i].measured_abs[k]), num(c.pairs[i].computed_abs[k]));
  return out;
}

std::string compare_time_csv(const Comparison& c) {
  const double lp = c.pairs.empty() || !c.pairs[0].time ? 0.0 : c.pairs[0].time->lowpass_Hz;
  std::string out = title(c, "aligned time histories at the common rate, on the run's clock (t_s of the run; the "
                             "measured sample shown is the one at t_s + lag_s)");
  if (lp > 0)
    out += fmt::format("# both low-passed at {:g} Hz: zero-phase Butterworth, order 4 per pass (-6.02 dB at the "
                       "cut-off), as used for the alignment and the correlation\n", lp);
  fmt::format_to(std::back_inserter(out), "pair,measured,computed,t_s,measured_{0},computed_{0}\n", unit_of(c));
  for (std::size_t i = 0; i < c.pairs.size(); ++i) {
    const auto& t = c.pairs[i].time;
    if (!t) continue;
    for (std::size_t k = 0; k < t->t_s.size(); ++k)
      fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{}\n", i + 1, c.pairs[i].measured, c.pairs[i].computed,
                     num(t->t_s[k]), num(t->measured[k]), num(t->computed[k]));
  }
  return out;
}

namespace {

using nlohmann::json;

json json_num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json bands_json(const PairComparison& p) {
  json j = {{"band_nominal_Hz", json::array()}, {"band_centre_Hz", json::array()}, {"measured_dB", json::array()},
            {"computed_dB", json::array()}, {"difference_dB", json::array()}};
  for (const auto& b : p.bands) {
    j["band_nominal_Hz"].push_back(b.band.label);
    j["band_centre_Hz"].push_back(b.band.centre);
    j["measured_dB"].push_back(b.measured_db);
    j["computed_dB"].push_back(b.computed_db);
    j["difference_dB"].push_back(b.difference_db);
  }
  return j;
}

json pair_json(const Comparison& c, const PairComparison& p) {
  json j = {{"measured", p.measured}, {"computed", p.computed}, {"quantity", p.quantity}, {"unit", p.unit},
            {"reference", p.reference}, {"weighting", p.weighting}, {"bands", bands_json(p)},
            {"overall_measured_dB", json_num(p.overall_measured_db)}, {"overall_computed_dB", json_num(p.overall_computed_db)},
            {"overall_difference_dB", json_num(p.overall_difference_db)}, {"mean_band_difference_dB", json_num(p.mean_difference_db)},
            {"rms_band_difference_dB", json_num(p.rms_difference_db)}, {"max_abs_band_difference_dB", json_num(p.max_abs_difference_db)}};
  if (p.time)
    j["time"] = {{"sampling_rate_Hz", p.time->sampling_rate_Hz}, {"resampled", p.time->resampled},
                 {"lowpass_Hz", p.time->lowpass_Hz > 0 ? json(p.time->lowpass_Hz) : json(nullptr)},
                 {"lag_samples", p.time->lag_samples}, {"lag_s", p.time->lag_s}, {"correlation", p.time->correlation},
                 {"overlap_s", p.time->overlap_s}, {"leq_measured_dB", json_num(p.time->measured_leq_db)},
                 {"leq_computed_dB", json_num(p.time->computed_leq_db)},
                 {"leq_difference_dB", json_num(p.time->measured_leq_db - p.time->computed_leq_db)}};
  if (c.kind == CompareKind::frf) {
    json peaks = json::array();
    for (const auto& k : p.peaks)
      peaks.push_back({{"measured_Hz", k.measured_Hz}, {"computed_Hz", k.computed_Hz}, {"measured_dB", k.measured_db},
                       {"computed_dB", k.computed_db}});
    j["frequency_range_Hz"] = {p.f_Hz.front(), p.f_Hz.back()};
    j["peaks"] = {{"prominence_dB", kPeakProminenceDb}, {"measured", p.measured_peaks}, {"computed", p.computed_peaks},
                  {"matched", peaks}};
  }
  if (c.kind == CompareKind::passby)
    j["overall_A"] = {{"measured_dBA", json_num(p.overall_a_measured_db)}, {"computed_dBA", json_num(p.overall_a_computed_db)},
                      {"difference_dB", json_num(p.overall_a_difference_db)}};
  return j;
}

}  // namespace

nlohmann::json compare_json(const Comparison& c, const std::vector<std::string>& files) {
  json j;
  j["railnoise_version"] = RAILNOISE_VERSION;
  j["kind"] = compare_kind_name(c.kind);
  j["measured"] = {{"path", c.measured_path}, {"format", c.measured_format}, {"calibration", c.calibration}};
  j["results"] = {{"path", c.results_path}, {"files_read", c.run_files}};
  j["difference"] = "measured - computed";
  json pairs = json::array();
  for (const auto& p : c.pairs) pairs.push_back(pair_json(c, p));
  j["pairs"] = pairs;
  j["notes"] = c.notes;
  j["files"] = files;
  return j;
}

std::vector<std::string> write_comparison(const std::string& final_dir, const Comparison& c) {
  output::StagedFolder folder(final_dir);  // replaced as a whole
  const std::string& dir = folder.path();
  std::vector<std::string> files = {"compare_bands.csv", "compare_summary.csv"};
  output::write_file_atomic(dir + "/compare_bands.csv", compare_bands_csv(c));
  output::write_file_atomic(dir + "/compare_summary.csv", compare_summary_csv(c));
  if (c.kind == CompareKind::frf) {
    output::write_file_atomic(dir + "/compare_peaks.csv", compare_peaks_csv(c));
    output::write_file_atomic(dir + "/compare_frf.csv", compare_frf_csv(c));
    files.insert(files.end(), {"compare_peaks.csv", "compare_frf.csv"});
  } else if (c.kind != CompareKind::passby) {
    output::write_file_atomic(dir + "/compare_time.csv", compare_time_csv(c));
    files.push_back("compare_time.csv");
  }
  files.insert(files.end(), {"compare.json", "report.html"});
  output::write_file_atomic(dir + "/compare.json", compare_json(c, files).dump(2) + "\n");
  report::ReportOptions ro;
  ro.label = final_dir;
  report::write_report(dir, ro);
  folder.commit();
  return files;
}

}  // namespace railnoise::analysis
