// SPDX-License-Identifier: GPL-3.0-or-later
// railnoise command line: parse arguments, call the stages, map errors to exit codes.
//   0 success, 2 bad input (file, line, key, value, rule), 3 numerical failure, 4 input/output error
//   (results folder, disk), 5 resources (above the run.max_memory budget, or out of memory),
//   1 internal error.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "railnoise/analysis/analyze.hpp"
#include "railnoise/analysis/options.hpp"
#include "railnoise/config/case_io.hpp"
#include "railnoise/core/error.hpp"
#include "railnoise/output/results.hpp"
#include "railnoise/output/spectra.hpp"
#include "railnoise/pipeline/pipeline.hpp"

namespace railnoise::app {
extern const char* const kDefaultCaseToml;
}

namespace fs = std::filesystem;
using namespace railnoise;

namespace {

// Bundled cases: next to the installed executable (../cases), then the source tree's.
std::vector<std::string> exe_case_folders() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return {(exe.parent_path().parent_path() / "cases").string()};
}

std::string find_case(const std::string& arg) { return config::find_case_file(arg, exe_case_folders()); }

config::Case load_case(const std::string& arg, const std::vector<std::string>& sets) {
  if (arg.empty()) return config::read_case_text(app::kDefaultCaseToml, "<built-in default case>", sets);
  return config::read_case_file(find_case(arg), sets);
}

void print_diagnostics(const InputError& e) {
  const auto& ds = e.diagnostics();
  fmt::print(stderr, "railnoise: {} problem{} in the input:\n", ds.size(), ds.size() == 1 ? "" : "s");
  for (const auto& d : ds) fmt::print(stderr, "  {}\n", d.format());
}

void print_resource_error(const ResourceError& e) {
  fmt::print(stderr, "railnoise: the run is too large:\n");
  for (const auto& d : e.diagnostics()) fmt::print(stderr, "  {}\n", d.format());
}

// "estimated 1.2 GiB of memory, about 14 s (budget 11.7 GiB)"
std::string estimate_line(const pipeline::Model& m) {
  return fmt::format("estimated {} (budget {})", m.estimate.summary(),
                     pipeline::format_bytes(pipeline::memory_budget_bytes(m.resolved)));
}

void print_warnings(const std::vector<std::string>& ws) {
  for (const auto& w : ws) fmt::print(stderr, "railnoise: warning: {}\n", escape_control_characters(w, true));
}

int cmd_speed_study(const config::Case& c, const std::string& out, bool quiet) {
  const std::string dir = pipeline::results_directory(c, out);
  output::check_results_folder(dir);
  const output::FolderLock lock(dir);  // the whole study: no second run into this folder meanwhile
  pipeline::RunOptions o;
  if (!quiet) o.message = [](const std::string& m) { fmt::print(stderr, "railnoise: {}\n", m); };
  o.built = [](const pipeline::Model& m) { print_warnings(m.warnings); };
  const auto st = pipeline::run_speed_study(c, dir, o);
  for (const auto& s : st.series)
    fmt::print("{} ({}): L = {:.2f} + {:.4f} V[km/h] dB(A), L = {:.2f} + {:.2f} lg V dB(A)\n", s.receiver, s.model,
               s.linear_kmh.intercept, s.linear_kmh.slope, s.log10.intercept, s.log10.slope);
  fmt::print("results in {}/ (speed_study.csv, speed_study.json, one folder per speed)\n", dir);
  return 0;
}

// Progress of a long stage on stderr once it has taken a second: "  harmonic solves  45.0 %  ...".
std::function<void(double)> stage_progress(const std::string& stage) {
  const auto t0 = std::chrono::steady_clock::now();
  auto shown = std::make_shared<double>(0.0);  // when the line was last printed (s)
  return [stage, t0, shown](double frac) {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (wall < 1.0 || (frac < 1.0 && wall - *shown < 0.25)) return;
    *shown = wall;
    const double left = frac > 0 ? wall * (1 - frac) / frac : 0;
    fmt::print(stderr, "\r  {} {:5.1f} %  elapsed {:.1f} s, about {:.1f} s left   ", stage, 100 * frac, wall, left);
    if (frac >= 1.0) fmt::print(stderr, "\n");
  };
}

// Progress on stderr: the run's size once built, then a line that updates itself.
pipeline::RunOptions run_progress(bool quiet, double& sim_time) {
  pipeline::RunOptions o;
  o.built = [quiet, &sim_time](const pipeline::Model& m) {
    print_warnings(m.warnings);
    sim_time = m.settings.dt_s * m.settings.steps;
    if (quiet || m.frequency_domain()) return;
    fmt::print(stderr, "railnoise: {}: {} steps of {:.3g} s ({} scheme), {} DOFs, {} rail elements; {}\n",
               m.resolved.name, m.settings.steps, m.settings.dt_s, m.resolved.run.scheme, m.track->dof_count(),
               m.track->element_count(), estimate_line(m));
    if (!m.scheme_choice.empty()) fmt::print(stderr, "railnoise: run.scheme = auto: {}\n", m.scheme_choice);
  };
  if (quiet) return o;
  o.geometry_progress = stage_progress("contact geometry");
  o.bem_progress = stage_progress("rail radiation (2D BEM)");
  o.message = [](const std::string& m) { fmt::print(stderr, "railnoise: {}\n", m); };
  o.progress = [&sim_time](double frac, double t, double wall) {
    if (wall < 1.0 && frac < 1.0) return;
    const double left = frac > 0 ? wall * (1 - frac) / frac : 0;
    fmt::print(stderr, "\r  {:5.1f} %  t = {:.4f} of {:.4f} s  elapsed {:.1f} s, about {:.1f} s left   ",
               100 * frac, t, sim_time, wall, left);
    if (frac >= 1.0) fmt::print(stderr, "\n");
  };
  return o;
}

void print_levels(const acoustics::SoundResult& sound) {
  for (const auto& rs : sound.receivers)
    fmt::print("{} ({}): L_Aeq {:.1f} dB(A){}\n", rs.receiver.name, rs.model, rs.LAeq_dB,
               std::isfinite(rs.LAFmax_dB) ? fmt::format(", L_AFmax {:.1f} dB(A)", rs.LAFmax_dB) : std::string());
}

void print_passby(const acoustics::TrainPassby& p) {
  for (const auto& r : p.receivers)
    fmt::print("{} (train pass-by, {}, {} axles, T_p {:.3f} s): L_pAeq,Tp {:.1f} dB(A), TEL {:.1f} dB(A), "
               "L_AE {:.1f} dB(A), L_pAFmax {:.1f} dB(A)\n",
               r.receiver.name, r.model, p.axles.size(), p.Tp_s, r.LpAeq_Tp_dB, r.TEL_dB, r.LAE_dB, r.LpAFmax_dB);
}

void print_without_flats(const acoustics::SoundResult& without) {
  for (const auto& rs : without.receivers)
    fmt::print("{} ({}), without the flats (roughness kept): L_Aeq {:.1f} dB(A)\n", rs.receiver.name, rs.model,
               rs.LAeq_dB);
}

int cmd_run(const std::string& case_arg, const std::string& out, const std::vector<std::string>& sets, bool quiet) {
  const config::Case c = load_case(case_arg, sets);
  if (!c.run.speeds_m_per_s.empty()) return cmd_speed_study(c, out, quiet);
  output::check_results_folder(pipeline::results_directory(c, out));
  const output::FolderLock lock(pipeline::results_directory(c, out));
  double sim_time = 0;
  const auto r = pipeline::run(c, run_progress(quiet, sim_time));
  if (r.sound) print_warnings(r.sound->warnings);
  if (r.passby) print_warnings(r.passby->warnings);
  const std::string dir = pipeline::results_directory(r.resolved(), out);
  const auto files = pipeline::write(r, dir);
  if (r.sound) print_levels(*r.sound);
  if (r.sound_without_defects) print_without_flats(*r.sound_without_defects);
  if (r.passby) print_passby(*r.passby);
  if (r.solution.frequency) {
    fmt::print("frequency-domain model ({}); results in {}/ ({})\n", r.solution.frequency_rail_model, dir,
               fmt::join(files, ", "));
    return 0;
  }
  for (const auto& w : r.solution.time->wheels)
    fmt::print("{}: static {:.1f} kN, peak {:.1f} kN at x = {:.4f} m, min {:.1f} kN, contact lost {:.2f} ms\n",
               w.name, w.static_force_N / 1e3, w.peak_force_N / 1e3, w.x_at_peak_m, w.min_force_N / 1e3,
               1e3 * w.contact_loss_s);
  fmt::print("results in {}/ ({}); solver {:.2f} s, total {:.2f} s\n", dir, fmt::join(files, ", "),
             r.solution.time->wall_time_s, r.wall_time_s);
  return 0;
}

int cmd_frf(const std::string& case_arg, const std::string& out, const std::vector<std::string>& sets) {
  const config::Case c = load_case(case_arg, sets);
  output::check_results_folder(pipeline::frf_directory(c, out));
  const output::FolderLock lock(pipeline::frf_directory(c, out));
  const auto run = pipeline::frf(c, stage_progress("harmonic solves"), [](const pipeline::ResourceEstimate& e) {
    fmt::print(stderr, "railnoise: {}: estimated {}\n", e.stage, e.summary());
  });
  const auto& r = run.result;
  print_warnings(r.warnings);
  const std::string dir = pipeline::frf_directory(run.resolved, out);
  const auto files = pipeline::write_frf(run, dir);
  fmt::print("virtual hammer test, wheel removed: {:.0f} .. {:.0f} Hz in {:.0f} Hz steps, {} DOFs\n",
             r.f_Hz.front(), r.f_Hz.back(), run.resolved.frf.f_step_Hz, r.dofs);
  fmt::print("{:<18} {:>12} {:>12}  {}\n", "resonance", "estimate Hz", "FE peak Hz", "curve");
  for (const auto& x : r.resonances)
    fmt::print("{:<18} {:>12.0f} {:>12.0f}  {}\n", x.name, x.estimate_Hz, x.found_Hz, x.where);
  fmt::print("peaks above the sleeper: {}\n", fmt::join(r.peaks_above_sleeper_Hz, ", "));
  fmt::print("peaks at mid-span:       {}\n", fmt::join(r.peaks_mid_span_Hz, ", "));
  fmt::print("results in {}/ ({})\n", dir, fmt::join(files, ", "));
  return 0;
}

int cmd_check(const std::string& case_arg, const std::vector<std::string>& sets) {
  config::ReadResult read;
  if (case_arg.empty()) {
    read = config::try_read_case_text(app::kDefaultCaseToml, "<built-in default case>", sets);
  } else {
    const std::string path = find_case(case_arg);
    read = config::try_read_case_text(config::read_case_file_text(path), path, sets);
  }
  std::vector<Diagnostic> problems = read.problems;
  if (problems.empty()) problems = pipeline::validate_case(read.c);
  if (problems.empty()) {
    // A speed study is sized at its slowest speed: the most time steps, the largest run.
    const auto& speeds = read.c.run.speeds_m_per_s;
    config::Case sized = read.c;
    std::string study;
    if (!speeds.empty()) {
      sized.run.speed_m_per_s = *std::min_element(speeds.begin(), speeds.end());
      sized.run.speeds_m_per_s.clear();
      study = fmt::format("speed study of {} speeds, the slowest ({:g} km/h): ", speeds.size(),
                          std::round(sized.run.speed_m_per_s * 36e3) / 1e4);
    }
    try {
      const auto m = pipeline::build(sized);
      print_warnings(m.warnings);
      if (m.frequency_domain())
        fmt::print("{}: ok ({}frequency domain, {} DOFs; {})\n", read.c.name, study, m.track->dof_count(),
                   estimate_line(m));
      else
        fmt::print("{}: ok ({}{} steps of {:.3g} s ({}), {} DOFs; {})\n", read.c.name, study, m.settings.steps,
                   m.settings.dt_s, m.resolved.run.scheme, m.track->dof_count(), estimate_line(m));
      if (!m.scheme_choice.empty()) fmt::print("run.scheme = auto: {}\n", m.scheme_choice);
      return 0;
    } catch (const ResourceError& e) {
      if (!study.empty()) fmt::print(stderr, "railnoise: {}\n", study.substr(0, study.size() - 2));
      print_resource_error(e);
      return 5;
    } catch (const InputError& e) {
      problems = e.diagnostics();
    }
  }
  print_diagnostics(InputError(problems));
  return 2;
}

struct AnalyzeArgs {
  std::string input, out;
  analysis::AnalyzeTextOptions options;
};

int cmd_analyze(const AnalyzeArgs& args) {
  const analysis::AnalyzeOptions o = analysis::parse_options(args.options);
  const auto a = analysis::analyze_file(args.input, o);
  const std::string dir = args.out.empty() ? analysis::default_analysis_directory(args.input) : args.out;
  const auto files = analysis::write_analysis(dir, a);
  for (const auto& n : a.notes) fmt::print(stderr, "railnoise: note: {}\n", n);
  const double T = static_cast<double>(a.input.samples()) / a.input.sampling_rate;
  fmt::print("{} ({}): {} samples at {:.6g} Hz, {:.4g} s; {} bands {:.4g} .. {:.4g} Hz\n", a.input.path,
             a.input.format, a.input.samples(), a.input.sampling_rate, T, a.bands.bands.size(),
             a.bands.bands.bands.empty() ? 0.0 : a.bands.bands.bands.front().centre,
             a.bands.bands.bands.empty() ? 0.0 : a.bands.bands.bands.back().centre);
  const std::string w = output::weighting_letter(o.weighting);
  fmt::print("{:<40} {:>14} {:>9} {:>9} {:>9} {:>9} {:>9}\n", "signal", "dB re", fmt::format("L{}eq", w),
             fmt::format("L{}Fmax", w), "bands", "L_Aeq", "L_AFmax");
  for (std::size_t i = 0; i < a.levels.size(); ++i) {
    const auto& l = a.levels[i];
    auto f = [](double v) { return std::isfinite(v) ? fmt::format("{:.1f}", v) : std::string("-"); };
    fmt::print("{:<40} {:>14} {:>9} {:>9} {:>9} {:>9} {:>9}\n", l.name, output::reference_label(l.quantity, l.reference),
               f(l.leq_db), f(l.lfmax_db), f(a.bands.signals[i].band_sum_db), f(l.laeq_db), f(l.lafmax_db));
  }
  fmt::print("results in {}/ ({})\n", dir, fmt::join(files, ", "));
  return 0;
}

int cmd_cases() {
  for (const auto& d : config::case_folders(exe_case_folders())) {
    if (!fs::is_directory(d)) continue;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(d))
      if (e.path().extension() == ".toml") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      std::string desc;
      try {
        desc = config::read_case_file(f.string()).description;
      } catch (const std::exception& e) {
        desc = "(does not load: see railnoise check)";
      }
      fmt::print("{:<28} {}\n", f.stem().string(), desc);
    }
    return 0;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"railnoise: wheel-rail impact and rolling noise"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("railnoise ") + RAILNOISE_VERSION);
  std::string case_arg, out;
  std::vector<std::string> sets;
  bool quiet = false;

  auto* run = app.add_subcommand("run", "simulate a case (no CASE: the built-in seed 000 insulated joint)");
  run->add_option("case", case_arg, "case file or bundled case name");
  run->add_option("--out", out, "results folder (default results/<case name>)");
  run->add_option("--set", sets, "override a key: --set run.speed=\"120 km/h\"")->take_all();
  run->add_flag("--quiet", quiet, "no progress on stderr");

  auto* frf = app.add_subcommand("frf", "virtual hammer test: track receptance and inertance");
  frf->add_option("case", case_arg, "case file or bundled case name")->required();
  frf->add_option("--out", out, "results folder");
  frf->add_option("--set", sets, "override a key")->take_all();

  auto* check = app.add_subcommand("check", "validate a case and list every problem");
  check->add_option("case", case_arg, "case file or bundled case name");
  check->add_option("--set", sets, "override a key")->take_all();

  AnalyzeArgs an;
  auto* analyze = app.add_subcommand("analyze", "band levels, overall and Fast levels, filtered signals of a measured "
                                                "CSV (time column + signals) or WAV file");
  analyze->add_option("input", an.input, "CSV or WAV file")->required();
  analyze->add_option("--column", an.options.columns, "signal column to analyse (repeatable; WAV: ch1, ch2, ...)")->take_all();
  analyze->add_option("--quantity", an.options.quantity, "acceleration|velocity|pressure|force (default: from the column names; WAV: pressure)");
  analyze->add_option("--bands", an.options.bands, "third-octave|octave (default third-octave)");
  analyze->add_option("--weighting", an.options.weighting, "A|C|Z for band, Leq and Fast levels (default Z)");
  analyze->add_option("--method", an.options.method, "band levels by fft (default, as spectra.csv) or filter-bank");
  analyze->add_option("--lowpass", an.options.lowpass, "write zero-phase low-pass filtered signals, e.g. \"2 kHz\"");
  analyze->add_flag("--wavelet", an.options.wavelet, "write the Morlet wavelet power map");
  analyze->add_option("--calibration", an.options.calibration, "multiplies the samples (WAV: Pa per full-scale unit)");
  analyze->add_option("--out", an.out, "results folder (default results/<input stem>-analysis)");

  auto* cases = app.add_subcommand("cases", "list the bundled cases");
  auto* fmt_cmd = app.add_subcommand("case-format", "print the case file reference (docs/case-format.md)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (*run) return cmd_run(case_arg, out, sets, quiet);
    if (*frf) return cmd_frf(case_arg, out, sets);
    if (*check) return cmd_check(case_arg, sets);
    if (*analyze) return cmd_analyze(an);
    if (*cases) return cmd_cases();
    if (*fmt_cmd) {
      fmt::print("{}", config::case_format_reference());
      return 0;
    }
  } catch (const ResourceError& e) {
    print_resource_error(e);
    return 5;
  } catch (const InputError& e) {
    print_diagnostics(e);
    return 2;
  } catch (const NumericalError& e) {
    fmt::print(stderr, "railnoise: numerical failure: {}\n", e.what());
    return 3;
  } catch (const IoError& e) {
    fmt::print(stderr, "railnoise: input/output error: {}\n", e.what());
    return 4;
  } catch (const std::filesystem::filesystem_error& e) {
    fmt::print(stderr, "railnoise: input/output error: {}\n", e.what());
    return 4;
  } catch (const std::bad_alloc&) {
    fmt::print(stderr, "railnoise: out of memory: the run needs more memory than this machine has (shorten "
                       "run.travel_distance, lower run.max_frequency or record fewer points)\n");
    return 5;
  } catch (const std::exception& e) {
    fmt::print(stderr, "railnoise: {}\n", e.what());
    return 1;
  }
  return 0;
}
