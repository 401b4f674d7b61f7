// SPDX-License-Identifier: GPL-3.0-or-later
// The speed study of a case (seed 002): one run per speed of run.speeds, then the fits.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <optional>

#include "railnoise/output/results.hpp"
#include "railnoise/pipeline/pipeline.hpp"

namespace railnoise::pipeline {

namespace {

double kmh_value(double v) { return std::round(v * 36e3) / 1e4; }  // m/s -> km/h, to 1e-4
std::string kmh(double v) { return fmt::format("{:g} km/h", kmh_value(v)); }

// The error of a failed point: prefix on every rule (which point), suffix on the last (where the
// finished points are); a ResourceError stays one (exit code 5).
[[noreturn]] void rethrow_for_point(const InputError& e, const std::string& prefix, const std::string& suffix) {
  std::vector<Diagnostic> ds = e.diagnostics();
  for (auto& d : ds) d.rule = prefix + ": " + d.rule;
  ds.back().rule += suffix;
  if (dynamic_cast<const ResourceError*>(&e)) throw ResourceError(ds);
  throw InputError(ds);
}

// A failed study keeps its finished points in <dir>.incomplete/ with study_status.json: which
// speeds finished, which failed and why, and the override that runs the rest. Returns the note
// for the error message ("" when nothing finished or there is no folder).
std::string keep_finished_points(output::StagedFolder* folder, const std::string& dir, const config::Case& c,
                                 const study::SpeedStudy& st, const std::string& error) {
  if (!folder || st.points.empty()) return "";
  nlohmann::json status;
  std::vector<std::string> rest;
  for (const auto& p : st.points) status["finished_km_per_h"].push_back(kmh_value(p.speed_m_per_s));
  for (std::size_t i = st.points.size(); i < c.run.speeds_m_per_s.size(); ++i)  // the failed one and after
    rest.push_back(fmt::format("\"{}\"", kmh(c.run.speeds_m_per_s[i])));
  status["failed_km_per_h"] = kmh_value(c.run.speeds_m_per_s[st.points.size()]);
  status["error"] = error;
  status["rerun_the_rest"] = fmt::format("--set 'run.speeds=[{}]'", fmt::join(rest, ", "));
  const std::string kept = dir + ".incomplete";
  try {
    output::write_file_atomic(folder->path() + "/study_status.json", status.dump(2) + "\n");
    folder->keep_as(kept);
  } catch (const IoError&) {
    return "";  // the original error matters more than the partial results
  }
  return fmt::format(" (the {} finished point(s) are kept in {}/, with study_status.json)", st.points.size(), kept);
}

}  // namespace

study::SpeedStudy run_speed_study(const config::Case& c, const std::string& dir, const RunOptions& o) {
  if (!c.sound.enabled)
    throw InputError(at_key(c, "run.speeds", "a speed study reports sound levels: set sound.enabled = true"));
  study::SpeedStudy st;
  std::optional<CaseSpectra> spectra;  // frequency domain: speed independent, once
  std::optional<output::StagedFolder> folder;  // the study's folder is replaced as a whole
  if (!dir.empty()) folder.emplace(dir);
  for (double v : c.run.speeds_m_per_s) {
    config::Case ci = c;
    ci.run.speed_m_per_s = v;
    ci.run.speeds_m_per_s.clear();
    if (o.message) o.message(fmt::format("speed study: {:.1f} km/h", v * 3.6));
    const std::string point = "speed study, point " + kmh(v);
    output::StagedFolder* staged = folder ? &*folder : nullptr;
    std::optional<RunResult> done;
    try {
      done.emplace(run_with_spectra(ci, o, &spectra));
    } catch (const InputError& e) {
      rethrow_for_point(e, point, keep_finished_points(staged, dir, c, st, point + ": " + e.what()));
    } catch (const NumericalError& e) {
      const std::string what = point + ": " + e.what();
      throw NumericalError(what + keep_finished_points(staged, dir, c, st, what));
    }
    const RunResult& r = *done;
    const std::string subfolder = fmt::format("speed_{:g}kmh", std::round(v * 36) / 10);
    study::SpeedPoint p;
    p.speed_m_per_s = v;
    p.directory = dir.empty() ? std::string() : dir + "/" + subfolder;
    p.sound = *r.sound;
    if (r.solution.time && !r.solution.time->wheels.empty()) p.peak_force_N = r.solution.time->wheels[0].peak_force_N;
    if (folder) write(r, folder->path() + "/" + subfolder);
    st.points.push_back(std::move(p));
  }
  study::fit_series(st);
  if (folder && !st.points.empty()) {
    output::write_file_atomic(folder->path() + "/speed_study.csv", study::speed_study_csv(st));
    output::write_file_atomic(folder->path() + "/speed_study.json", study::speed_study_json(st));
    folder->commit();
  }
  return st;
}

}  // namespace railnoise::pipeline
