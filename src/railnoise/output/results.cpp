// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/output/results.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "railnoise/config/case_io.hpp"
#include "railnoise/output/sound_output.hpp"
#include "railnoise/core/error.hpp"
#include "railnoise/output/spectra.hpp"

namespace railnoise::output {

namespace fs = std::filesystem;

void write_file_atomic(const std::string& path, const std::string& content) {
  const fs::path p(path);
  if (p.has_parent_path()) fs::create_directories(p.parent_path());
  const fs::path tmp = p.string() + ".partial";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw InputError(Diagnostic{path, 0, 0, "", "", "cannot write this file (check the results folder)"});
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    if (!out) throw InputError(Diagnostic{path, 0, 0, "", "", "writing failed (disk full?)"});
  }
  fs::rename(tmp, p);
}

std::string results_directory(const config::Case& c, const std::string& out_option) {
  if (!out_option.empty()) return out_option;
  if (!c.output.directory.empty()) return c.output.directory;
  return "results/" + c.name;
}

nlohmann::json run_summary(const dynamics::PreparedRun& pr, const dynamics::InteractionResult& r) {
  using nlohmann::json;
  json j;
  j["railnoise_version"] = RAILNOISE_VERSION;
  j["case"] = pr.resolved.name;
  json wheels = json::array();
  for (const auto& w : r.wheels)
    wheels.push_back({{"name", w.name},
                      {"static_contact_force_N", w.static_force_N},
                      {"peak_contact_force_N", w.peak_force_N},
                      {"min_contact_force_N", w.min_force_N},
                      {"contact_loss_duration_s", w.contact_loss_s},
                      {"x_at_peak_m", w.x_at_peak_m},
                      {"t_at_peak_s", w.t_at_peak_s}});
  j["wheels"] = wheels;
  const auto& T = *pr.track;
  j["run"] = {{"scheme", pr.resolved.run.scheme},
              {"dt_s", r.dt_s},
              {"steps", r.steps},
              {"simulated_time_s", r.dt_s * static_cast<double>(r.steps)},
              {"wall_time_s", r.wall_time_s},
              {"max_frequency_Hz", pr.resolved.run.max_frequency_Hz},
              {"stable_time_step_s", pr.stable_time_step_s > 0 ? json(pr.stable_time_step_s) : json(nullptr)},
              {"speed_m_per_s", pr.resolved.run.speed_m_per_s}};
  j["track"] = {{"rail", pr.rail.name},
                {"x_min_m", T.x_min()},
                {"x_max_m", T.x_max()},
                {"elements", T.element_count()},
                {"element_length_max_m", T.max_element_length()},
                {"element_length_min_m", T.min_element_length()},
                {"bending_wavelength_at_max_frequency_m", pr.bending_wavelength_at_max_frequency_m},
                {"dofs", T.dof_count()},
                {"half_bandwidth", T.half_bandwidth()},
                {"sleepers", T.layout().supports.size()}};
  j["contact"] = {{"hertz_constant_N_per_m1.5", pr.model.hertz_constant}};
  j["validity"] = {
      {"note", "Valid up to max_frequency: the time step gives >= 20 steps per period there, the mesh the "
               "stated elements per bending wavelength. The rail is vertical-only; wheels are rigid."},
      {"max_frequency_Hz", pr.resolved.run.max_frequency_Hz}};
  j["spectra"] = spectra_json(pr, r);
  j["warnings"] = pr.warnings;
  return j;
}

namespace {
void append_row(std::string& out, const std::vector<const std::vector<double>*>& cols, std::size_t i) {
  for (std::size_t c = 0; c < cols.size(); ++c) {
    if (c) out += ',';
    fmt::format_to(std::back_inserter(out), "{:.10g}", (*cols[c])[i]);
  }
  out += '\n';
}
}  // namespace

std::string time_history_csv(const dynamics::PreparedRun& pr, const dynamics::InteractionResult& r) {
  std::vector<std::string> names = {"t_s"};
  std::vector<const std::vector<double>*> cols = {&r.t_s};
  auto add = [&](const std::string& n, const std::vector<double>& c) {
    names.push_back(n);
    cols.push_back(&c);
  };
  for (const auto& w : r.wheels) {
    add(fmt::format("x_wheel_m[{}]", w.name), w.x_wheel_m);
    add(fmt::format("x_contact_m[{}]", w.name), w.x_contact_m);
    add(fmt::format("excitation_drop_m[{}]", w.name), w.drop_m);
    add(fmt::format("contact_force_N[{}]", w.name), w.force_N);
    add(fmt::format("wheel_displacement_m[{}]", w.name), w.wheel.u);
    add(fmt::format("wheel_velocity_m_per_s[{}]", w.name), w.wheel.v);
    add(fmt::format("wheel_acceleration_m_per_s2[{}]", w.name), w.wheel.a);
    add(fmt::format("rail_displacement_m[{}]", w.name), w.rail.u);
    add(fmt::format("rail_velocity_m_per_s[{}]", w.name), w.rail.v);
    add(fmt::format("rail_acceleration_m_per_s2[{}]", w.name), w.rail.a);
  }
  for (std::size_t k = 0; k < r.probes.size(); ++k) {
    add(fmt::format("displacement_m[{}]", r.probe_names[k]), r.probes[k].u);
    add(fmt::format("velocity_m_per_s[{}]", r.probe_names[k]), r.probes[k].v);
    add(fmt::format("acceleration_m_per_s2[{}]", r.probe_names[k]), r.probes[k].a);
  }
  std::string out;
  out.reserve(r.t_s.size() * cols.size() * 14);
  out += "# railnoise time history: displacements positive downward; rail values at each wheel's "
         "contact point; excitation_drop_m is the rigid-wheel centre drop over the defects\n";
  for (std::size_t c = 0; c < names.size(); ++c) out += (c ? "," : "") + names[c];
  out += '\n';
  for (std::size_t i = 0; i < r.t_s.size(); ++i) append_row(out, cols, i);
  (void)pr;
  return out;
}

void write_run_results(const std::string& dir, const dynamics::PreparedRun& pr,
                       const dynamics::InteractionResult& r, const acoustics::SoundResult* sound,
                       const acoustics::SoundResult* sound_without_defects) {
  write_file_atomic(dir + "/case.resolved.toml", config::write_resolved_case(pr.resolved));
  write_file_atomic(dir + "/time_history.csv", time_history_csv(pr, r));
  write_file_atomic(dir + "/spectra.csv", spectra_csv(pr, r));
  nlohmann::json summary = run_summary(pr, r);
  if (sound) {
    write_sound_results(dir, *sound);
    summary["sound"] = sound_json(*sound);
    if (sound_without_defects) {
      write_file_atomic(dir + "/sound_comparison.csv", sound_comparison_csv(*sound, *sound_without_defects));
      summary["sound"]["without_defects"] = sound_json(*sound_without_defects)["receivers"];
    }
  }
  write_file_atomic(dir + "/summary.json", summary.dump(2) + "\n");
}

std::string frf_csv(const dynamics::FrfResult& r) {
  std::string out = "f_Hz,point,receptance_abs_m_per_N,receptance_phase_rad,inertance_abs_m_per_s2_per_N\n";
  for (const auto& c : r.curves)
    for (std::size_t i = 0; i < r.f_Hz.size(); ++i) {
      const double w = 2 * std::numbers::pi * r.f_Hz[i];
      fmt::format_to(std::back_inserter(out), "{:.10g},{},{:.8e},{:.8f},{:.8e}\n", r.f_Hz[i], c.label,
                     std::abs(c.receptance[i]), std::arg(c.receptance[i]), w * w * std::abs(c.receptance[i]));
    }
  return out;
}

void write_frf_results(const std::string& dir, const dynamics::FrfResult& r) {
  write_file_atomic(dir + "/case.resolved.toml", config::write_resolved_case(r.resolved));
  write_file_atomic(dir + "/frf.csv", frf_csv(r));
  nlohmann::json j;
  j["case"] = r.resolved.name;
  nlohmann::json res = nlohmann::json::array();
  for (const auto& x : r.resonances)
    res.push_back({{"name", x.name}, {"estimate_Hz", x.estimate_Hz}, {"found_Hz", x.found_Hz}, {"curve", x.where}});
  j["resonances"] = res;
  j["peaks_above_sleeper_Hz"] = r.peaks_above_sleeper_Hz;
  j["peaks_mid_span_Hz"] = r.peaks_mid_span_Hz;
  j["track"] = {{"dofs", r.dofs}, {"element_length_m", r.element_length_m}, {"length_m", r.track_length_m}};
  j["warnings"] = r.warnings;
  write_file_atomic(dir + "/frf_summary.json", j.dump(2) + "\n");
}

}  // namespace railnoise::output
