// SPDX-License-Identifier: GPL-3.0-or-later
// The speed study of a case (seed 002): one run per speed of run.speeds, then the fits.
#include <fmt/format.h>

#include <cmath>
#include <optional>

#include "railnoise/output/results.hpp"
#include "railnoise/pipeline/pipeline.hpp"

namespace railnoise::pipeline {

namespace {

// One point of the study; its errors say which point failed.
RunResult run_point(const config::Case& c, const RunOptions& o, std::optional<CaseSpectra>& spectra, double v) {
  const std::string point = fmt::format("speed study, point {:g} km/h", std::round(v * 36e3) / 1e4);
  try {
    return run_with_spectra(c, o, &spectra);
  } catch (const InputError& e) {
    std::vector<Diagnostic> ds = e.diagnostics();
    for (auto& d : ds) d.rule = point + ": " + d.rule;
    throw InputError(ds);
  } catch (const NumericalError& e) {
    throw NumericalError(point + ": " + e.what());
  }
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
    const RunResult r = run_point(ci, o, spectra, v);
    study::SpeedPoint p;
    p.speed_m_per_s = v;
    p.directory = dir.empty() ? std::string() : fmt::format("{}/speed_{:g}kmh", dir, std::round(v * 36) / 10);
    p.sound = *r.sound;
    if (r.solution.time && !r.solution.time->wheels.empty()) p.peak_force_N = r.solution.time->wheels[0].peak_force_N;
    if (folder) write(r, fmt::format("{}/speed_{:g}kmh", folder->path(), std::round(v * 36) / 10));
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
