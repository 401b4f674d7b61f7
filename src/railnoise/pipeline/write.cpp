// SPDX-License-Identifier: GPL-3.0-or-later
// The results folder of a run: case.resolved.toml, summary.json, time_history.csv and/or the
// folder time_history/ (output.time_history_format), spectra.csv and the sound files (time
// domain); case.resolved.toml, summary.json and the sound files (frequency domain); frf.csv and
// frf_summary.json (hammer test).
#include <fmt/format.h>

#include <future>
#include <nlohmann/json.hpp>
#include <optional>

#include "railnoise/config/case_io.hpp"
#include "railnoise/output/passby_output.hpp"
#include "railnoise/output/results.hpp"
#include "railnoise/output/sound_output.hpp"
#include "railnoise/output/spectra.hpp"
#include "railnoise/output/time_history.hpp"
#include "railnoise/pipeline/auralise.hpp"
#include "railnoise/pipeline/pipeline.hpp"
#include "railnoise/pipeline/vtk_output.hpp"
#include "railnoise/report/report.hpp"
#include "railnoise/signal/levels.hpp"

namespace railnoise::pipeline {

using nlohmann::json;

namespace {

json wheels_json(const dynamics::InteractionResult& r) {
  json wheels = json::array();
  for (const auto& w : r.wheels)
    wheels.push_back({{"name", w.name},
                      {"static_contact_force_N", w.static_force_N},
                      {"peak_contact_force_N", w.peak_force_N},
                      {"min_contact_force_N", w.min_force_N},
                      {"contact_loss_duration_s", w.contact_loss_s},
                      {"x_at_peak_m", w.x_at_peak_m},
                      {"t_at_peak_s", w.t_at_peak_s}});
  return wheels;
}

json track_json(const Model& m) {
  const auto& T = *m.track;
  return {{"rail", m.rail.name},
          {"x_min_m", T.x_min()},
          {"x_max_m", T.x_max()},
          {"elements", T.element_count()},
          {"element_length_max_m", T.max_element_length()},
          {"element_length_min_m", T.min_element_length()},
          {"bending_wavelength_at_max_frequency_m", m.bending_wavelength_at_max_frequency_m},
          {"dofs", T.dof_count()},
          {"half_bandwidth", T.half_bandwidth()},
          {"sleepers", T.layout().supports.size()}};
}

// The automatic choices of the run, as comments of case.resolved.toml.
std::vector<std::string> resolved_notes(const Model& m) {
  std::vector<std::string> notes;
  if (!m.scheme_choice.empty()) notes.push_back("run.scheme = \"auto\" chose " + m.scheme_choice);
  if (!m.spectrum_window_choice.empty())
    notes.push_back("output.spectrum_window = \"auto\" chose " + m.spectrum_window_choice);
  if (!m.lateral_choice.empty()) notes.push_back(m.lateral_choice);
  return notes;
}

json time_summary(const Model& m, const dynamics::InteractionResult& r, const output::BandTable& spectra) {
  json j;
  j["railnoise_version"] = RAILNOISE_VERSION;
  j["case"] = m.resolved.name;
  j["wheels"] = wheels_json(r);
  j["run"] = {{"scheme", m.resolved.run.scheme},
              {"scheme_choice", m.scheme_choice.empty() ? json(nullptr) : json(m.scheme_choice)},
              {"dt_s", r.dt_s},
              {"steps", r.steps},
              {"simulated_time_s", r.dt_s * static_cast<double>(r.steps)},
              {"wall_time_s", r.wall_time_s},
              {"max_frequency_Hz", m.resolved.run.max_frequency_Hz},
              {"stable_time_step_s", m.stable_time_step_s > 0 ? json(m.stable_time_step_s) : json(nullptr)},
              {"speed_m_per_s", m.resolved.run.speed_m_per_s}};
  j["track"] = track_json(m);
  j["contact"] = {{"hertz_constant_N_per_m1.5", m.interaction.hertz_constant}};
  j["validity"] = {
      {"note", "Valid up to max_frequency: the time step gives >= 20 steps per period there, the mesh the "
               "stated elements per bending wavelength. The rail is vertical-only; wheels are rigid."},
      {"max_frequency_Hz", m.resolved.run.max_frequency_Hz}};
  j["spectra"] = output::band_table_json(spectra);
  j["warnings"] = m.warnings;
  return j;
}

std::vector<double> levels_dB(const std::vector<double>& ms, double ref) {
  std::vector<double> out;
  for (double v : ms) out.push_back(signal::level_db(v, ref));
  return out;
}

json frequency_summary(const Model& m, const Solution& sol, const acoustics::SoundResult& s) {
  const frequency::FrequencyDomainVibration& f = *sol.frequency;
  std::vector<std::string> labels;
  for (const auto& b : f.bands.bands) labels.push_back(b.label);
  json j;
  j["railnoise_version"] = RAILNOISE_VERSION;
  j["case"] = m.resolved.name;
  j["run"] = {{"domain", "frequency"}, {"speed_m_per_s", f.speed_m_per_s}, {"duration_s", f.duration_s}};
  j["frequency"] = {{"bands_Hz", labels},
                    {"contact_force_dB_re_1N", levels_dB(f.contact_force_ms, 1.0)},
                    {"rail_velocity_at_contact_dB_re_1e-9m_per_s", levels_dB(f.rail_contact_ms, 1e-9)},
                    {"roughness_dB_re_1um", levels_dB(f.roughness_ms, 1e-6)},
                    {"decay_rate_dB_per_m", f.decay_rate_dB_per_m},
                    {"decay_rate_en15461_dB_per_m", f.decay_rate_en15461_dB_per_m}};
  if (m.resolved.run.rail_model == "waveguide")
    j["frequency"]["rail_model"] = {{"name", sol.frequency_rail_model},
                                    {"note", sol.frequency_rail_note},
                                    {"receptances_wall_time_s", sol.frequency_rail_wall_time_s}};
  j["sound"] = output::sound_json(s);
  j["warnings"] = m.warnings;
  return j;
}

// summary.json: the solver's figures and, with sound, its "sound" section (time domain).
// spectra: the run's band table (time domain; computed by the caller when it also writes spectra.csv).
json summary_of(const Model& m, const Solution& s, const acoustics::SoundResult* sound,
                const acoustics::SoundResult* without, const acoustics::TrainPassby* passby,
                const output::BandTable* spectra) {
  if (!s.time) {
    RAILNOISE_ASSERT(s.frequency && sound, "a frequency-domain run has a field and sound");
    return frequency_summary(m, s, *sound);
  }
  json summary = time_summary(m, *s.time,
                              spectra ? *spectra : output::run_band_table(*s.time, m.resolved.run.max_frequency_Hz, m.spectrum_window()));
  if (sound) {
    summary["sound"] = output::sound_json(*sound);
    if (without) {
      summary["sound"]["without_defects"] = output::sound_json(*without)["receivers"];
      summary["sound"]["without_defects_baseline"] = without_flats_baseline_note(m.resolved);
    }
  }
  if (passby) summary["passby"] = output::passby_json(*passby);
  return summary;
}

// time_history.csv and/or the folder time_history/ of .npy columns, as output.time_history_format
// says; returns the names of the files written.
std::vector<std::string> write_time_history(const Model& m, const dynamics::InteractionResult& r,
                                            const std::string& dir) {
  const std::string& format = m.resolved.output.time_history_format;
  RAILNOISE_ASSERT(format == "csv" || format == "npy" || format == "both", "output.time_history_format is checked");
  std::vector<std::string> files;
  if (format != "npy") {
    output::write_time_history_csv(dir + "/time_history.csv", r);
    files.push_back("time_history.csv");
  }
  if (format != "csv")
    for (const auto& f : output::write_time_history_npy(dir + "/time_history", r)) files.push_back("time_history/" + f);
  return files;
}

// The sound files (and the comparison without the defects).
void write_sound(const config::Case& c, const acoustics::SoundResult* sound, const acoustics::SoundResult* without,
                 const std::string& dir, std::vector<std::string>& files) {
  if (!sound) return;
  output::write_sound_results(dir, *sound);
  files.insert(files.end(), {"sound.csv", "sound_power.csv", "radiation_efficiency.csv", "passby_level.csv"});
  if (!without) return;
  output::write_file_atomic(dir + "/sound_comparison.csv",
                            output::sound_comparison_csv(*sound, *without, without_flats_baseline_note(c)));
  files.push_back("sound_comparison.csv");
}

}  // namespace

std::string results_directory(const config::Case& c, const std::string& out_option) {
  if (!out_option.empty()) return out_option;
  if (!c.output.directory.empty()) return c.output.directory;
  return "results/" + c.name;
}

std::string summary_json(const Model& m, const Solution& s, const acoustics::SoundResult* sound,
                         const acoustics::SoundResult* without, const acoustics::TrainPassby* passby) {
  return summary_of(m, s, sound, without, passby, nullptr).dump(2) + "\n";
}

namespace {

// report.html of a staged folder, naming the folder it becomes.
std::string write_folder_report(const std::string& staging_dir, const std::string& final_dir) {
  report::ReportOptions o;
  o.label = final_dir;
  report::write_report(staging_dir, o);
  return "report.html";
}

}  // namespace

std::vector<std::string> write(const Model& m, const Solution& s, const acoustics::SoundResult* sound,
                               const acoustics::SoundResult* without, const std::string& final_dir,
                               bool single_thread) {
  return write(m, s, sound, without, nullptr, final_dir, single_thread);
}

std::vector<std::string> write(const Model& m, const Solution& s, const acoustics::SoundResult* sound,
                               const acoustics::SoundResult* without, const acoustics::TrainPassby* passby,
                               const std::string& final_dir, bool single_thread) {
  check_same_model(m, s);
  output::StagedFolder folder(final_dir);
  const std::string dir = folder.path();
  // The time history, the largest file by far, is formatted and written on a second thread while
  // this one computes the band spectra and writes the other files (bench/README.md: 77 -> 55 ms
  // for the reference case when the second core is free); get() re-throws its error (an IoError
  // naming the file). Should this thread throw first (its error is then the one reported), the
  // future's destructor waits for the other thread before the folder's removes the staging folder.
  std::future<std::vector<std::string>> history;
  if (s.time)
    history = std::async(single_thread ? std::launch::deferred : std::launch::async,
                         [&m, &s, dir] { return write_time_history(m, *s.time, dir); });
  output::write_file_atomic(dir + "/case.resolved.toml", config::write_resolved_case(m.resolved, resolved_notes(m)));
  std::optional<output::BandTable> spectra;  // spectra.csv and summary.json's "spectra": one table
  std::vector<std::string> others;
  if (s.time) {
    spectra = output::run_band_table(*s.time, m.resolved.run.max_frequency_Hz, m.spectrum_window());
    output::write_file_atomic(dir + "/spectra.csv", output::spectra_csv(*spectra, m.resolved.name));
    others = {"spectra.csv", "case.resolved.toml"};
    write_sound(m.resolved, sound, without, dir, others);
    if (passby)
      for (const auto& f : output::write_passby_results(dir, *passby)) others.push_back(f);
  } else {
    write_sound(m.resolved, sound, nullptr, dir, others);
    others.push_back("case.resolved.toml");
  }
  for (const auto& f : write_vtk(m, s, dir)) others.push_back(f);
  for (const auto& f : write_auralisation(m, s, sound, passby, dir)) others.push_back(f);
  output::write_file_atomic(dir + "/summary.json",
                            summary_of(m, s, sound, without, passby, spectra ? &*spectra : nullptr).dump(2) + "\n");
  std::vector<std::string> files = {"summary.json"};
  if (history.valid()) {
    const auto written = history.get();
    files.insert(files.end(), written.begin(), written.end());
  }
  files.insert(files.end(), others.begin(), others.end());
  if (m.resolved.output.report) files.push_back(write_folder_report(dir, final_dir));
  folder.commit();
  return files;
}

std::vector<std::string> write(const RunResult& r, const std::string& dir, bool single_thread) {
  return write(r.model, r.solution, r.sound ? &*r.sound : nullptr,
               r.sound_without_defects ? &*r.sound_without_defects : nullptr, r.passby ? &*r.passby : nullptr, dir,
               single_thread);
}

std::string frf_directory(const config::Case& c, const std::string& out_option) {
  return out_option.empty() ? results_directory(c) + "-frf" : out_option;
}

std::vector<std::string> write_frf(const FrfRun& run, const std::string& final_dir) {
  output::StagedFolder folder(final_dir);
  const std::string& dir = folder.path();
  const auto& r = run.result;
  std::vector<std::string> notes = {"railnoise frf: the hammer test's own track (the [frf] table):"};
  for (const auto& n : r.choices) notes.push_back("  " + n);
  output::write_file_atomic(dir + "/case.resolved.toml", config::write_resolved_case(run.resolved, notes));
  output::write_file_atomic(dir + "/frf.csv", output::frf_csv(r));
  if (!r.decay_rates.empty()) output::write_file_atomic(dir + "/decay_rate.csv", output::frf_decay_rate_csv(r));
  json j;
  j["case"] = run.resolved.name;
  json res = json::array();
  for (const auto& x : r.resonances)
    res.push_back({{"name", x.name}, {"estimate_Hz", x.estimate_Hz}, {"found_Hz", x.found_Hz}, {"curve", x.where}});
  j["resonances"] = res;
  j["peaks_above_sleeper_Hz"] = r.peaks_above_sleeper_Hz;
  j["peaks_mid_span_Hz"] = r.peaks_mid_span_Hz;
  j["track"] = {{"dofs", r.dofs}, {"element_length_m", r.element_length_m}, {"length_m", r.track_length_m},
                {"ends", r.ends}, {"choices", r.choices}};
  if (!r.decay_rates.empty()) {
    json d = json::array();
    for (const auto& b : r.decay_rates)
      d.push_back({{"f_Hz", b.f_Hz}, {"band", b.label}, {"direction", b.direction},
                   {"decay_rate_dB_per_m", b.decay_rate_dB_per_m}, {"suitable", b.suitable}});
    j["decay_rate"] = {{"method", "EN 15461:2008+A1:2010 Formula 1, 29-point grid"}, {"x0_m", r.decay_x0_m},
                       {"floor_dB_per_m", r.decay_rates.front().floor_dB_per_m}, {"bands", d}};
  }
  j["warnings"] = r.warnings;
  output::write_file_atomic(dir + "/frf_summary.json", j.dump(2) + "\n");
  std::vector<std::string> files = {"frf.csv", "frf_summary.json", "case.resolved.toml"};
  if (!r.decay_rates.empty()) files.push_back("decay_rate.csv");
  if (run.resolved.output.report) files.push_back(write_folder_report(dir, final_dir));
  folder.commit();
  return files;
}

}  // namespace railnoise::pipeline
