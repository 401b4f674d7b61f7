// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/pipeline/pipeline.hpp"

#include <fmt/format.h>

#include <chrono>
#include <exception>
#include <future>

#include "railnoise/output/spectra.hpp"

namespace railnoise::pipeline {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void check_field(const Model& m, const field::VibrationField& f) {
  const std::size_t rail = m.interaction.field_rail_x_m.size(), wheels = m.vehicle.wheel_dofs.size();
  const std::size_t sleepers = m.track->layout().supports.size();
  if (f.rail_ms.size() != rail || f.wheel_ms.size() != wheels || f.sleeper_ms.size() != sleepers)
    throw_input_error("field",
                      fmt::format("{} rail points, {} sleepers, {} wheels", f.rail_ms.size(), f.sleeper_ms.size(),
                                  f.wheel_ms.size()),
                      fmt::format("does not belong to model '{}' ({} rail points, {} sleepers, {} wheels): pass the "
                                  "field made from this model's solution", m.resolved.name, rail, sleepers, wheels));
}

}  // namespace

void check_same_model(const Model& m, const Solution& s) {
  if (s.model_id != m.id)
    throw_input_error("solution", fmt::format("of model {}", s.model_id),
                      fmt::format("was solved from another model than this one ('{}', model {}): pass the model "
                                  "it came from", m.resolved.name, m.id));
}

Solution solve(const Model& m, const Progress& progress, std::optional<CaseSpectra>* spectra) {
  const auto t0 = std::chrono::steady_clock::now();
  Solution s;
  if (m.frequency_domain()) {
    std::optional<CaseSpectra> local;
    std::optional<CaseSpectra>& cache = spectra ? *spectra : local;
    if (!cache) cache = case_spectra(m);
    s.frequency = case_vibration(m, *cache);
    s.frequency_rail_model = cache->spectra.rail_model;
    s.frequency_rail_note = cache->rail_note;
    s.frequency_rail_wall_time_s = cache->rail_wall_time_s;
  } else {
    s.time = dynamics::simulate(m.interaction, m.settings, progress);
  }
  s.wall_time_s = seconds_since(t0);
  s.model_id = m.id;
  return s;
}

field::VibrationField vibration_field(const Model& m, const Solution& s) {
  check_same_model(m, s);
  if (s.frequency) return frequency::vibration_field(*s.frequency);
  RAILNOISE_ASSERT(s.time.has_value(), "a solution holds the time or the frequency domain");
  return vibration_field(m, *s.time);
}

namespace {
// The third-octave bands of a time-domain run's vibration field: 2 / duration to max_frequency.
signal::BandSet time_field_bands(const Model& m, std::size_t samples, double sampling_rate_Hz) {
  const double duration = static_cast<double>(samples) / sampling_rate_Hz;
  return output::valid_bands(signal::BandKind::third_octave, 2.0 / duration, m.resolved.run.max_frequency_Hz,
                             sampling_rate_Hz, false);
}

// The rail's 2D BEM depends on the case, not on the solution: solved on another thread while the
// time loop runs (into the BEM's cache, where the sound stage then finds it). Its errors are left
// to the sound stage, which repeats the computation and reports them in context.
std::future<void> start_rail_radiation(const Model& m) {
  if (m.frequency_domain() || !m.resolved.sound.enabled) return {};
  const auto& S = m.settings;
  const std::size_t samples = S.steps / static_cast<std::size_t>(S.record_every) + 1;  // as the recorder
  const signal::BandSet bands = time_field_bands(m, samples, 1.0 / (S.dt_s * S.record_every));
  // The train pass-by's bands (one revolution) next, when the case has a train.
  const signal::BandSet passby = m.resolved.train.enabled ? passby_bands(m) : signal::BandSet{};
  return std::async(std::launch::async, [geometry = source_geometry(m), options = m.resolved.sound, bands, passby] {
    try {
      acoustics::precompute_rail_radiation(geometry, options, bands, 1);
      acoustics::precompute_rail_radiation(geometry, options, passby, 1);
    } catch (const std::exception&) {
    }
  });
}
}  // namespace

field::VibrationField vibration_field(const Model& m, const dynamics::InteractionResult& r) {
  const auto& h = r.field;
  return field::from_histories(h, time_field_bands(m, h.samples(), h.sampling_rate_Hz), m.spectrum_window());
}

acoustics::SoundResult sound(const Model& m, const field::VibrationField& f, const dynamics::InteractionResult* time,
                             const std::function<void(double)>& bem_progress) {
  check_field(m, f);
  auto out = acoustics::compute_sound(f, source_geometry(m), m.resolved.sound, receivers(m.resolved),
                                      time ? &time->field : nullptr, bem_progress);
  if (time) out.track_input_power_W = dynamics::track_input_power(*time);
  return out;
}

acoustics::SoundResult sound(const Model& m, const Solution& s, const field::VibrationField& f,
                             const std::function<void(double)>& bem_progress) {
  check_same_model(m, s);
  return sound(m, f, s.time ? &*s.time : nullptr, bem_progress);
}

acoustics::SoundResult sound(const Model& m, const dynamics::InteractionResult& r) {
  return sound(m, vibration_field(m, r), &r);
}

namespace {
// The case again without its wheel flats, keeping its roughness (item 7 of issue 13): the baseline
// of sound.compare_without_flats (its sound into r when `compare`) and the wheels without flats
// of the train pass-by.
Solution run_without_flats(RunResult& r, const RunOptions& o, bool compare) {
  config::Case smooth = r.model.resolved;
  smooth.vehicle.flats.clear();
  if (o.message) o.message("second run without the wheel flats (the case's roughness kept)");
  const Model m2 = build(smooth);
  Solution s2 = solve(m2);
  if (compare) r.sound_without_defects = sound(m2, s2, vibration_field(m2, s2));
  return s2;
}
}  // namespace

RunResult run(const config::Case& c, const RunOptions& o) {
  if (!c.run.speeds_m_per_s.empty())
    throw InputError(at_key(c, "run.speeds", "this case is a speed study: run it as one (railnoise run, "
                                             "pipeline::run_speed_study, railnoise.speed_study) or set run.speeds = []"));
  return run_with_spectra(c, o, nullptr);
}

RunResult run_with_spectra(const config::Case& c, const RunOptions& o, std::optional<CaseSpectra>* spectra) {
  const auto t0 = std::chrono::steady_clock::now();
  return run_built(build(c, o.geometry_progress), o, spectra, t0);
}

RunResult run_built(Model model, const RunOptions& o, std::optional<CaseSpectra>* spectra,
                    std::chrono::steady_clock::time_point t0) {
  RunResult r{std::move(model), {}, {}, {}, {}, {}, {}, 0};
  r.warnings = r.model.warnings;
  if (o.built) o.built(r.model);
  std::future<void> rail_radiation;
  if (!o.single_thread) rail_radiation = start_rail_radiation(r.model);
  r.solution = solve(r.model, o.progress, spectra);
  if (rail_radiation.valid()) rail_radiation.get();
  if (r.model.resolved.sound.enabled || r.model.frequency_domain()) {
    r.field = vibration_field(r.model, r.solution);
    r.sound = sound(r.model, r.solution, *r.field, o.bem_progress);
    r.warnings.insert(r.warnings.end(), r.sound->warnings.begin(), r.sound->warnings.end());
  }
  const config::Case& c = r.model.resolved;
  const bool compare = r.sound && r.solution.time && c.sound.compare_without_flats;
  const bool passby = r.sound && r.solution.time && c.train.enabled;
  std::optional<Solution> without_flats;
  if (compare || (passby && passby_needs_run_without_flats(c)))
    without_flats = run_without_flats(r, o, compare);
  if (passby) {
    r.passby = train_passby(r.model, *r.solution.time, without_flats ? &*without_flats->time : nullptr);
    r.warnings.insert(r.warnings.end(), r.passby->warnings.begin(), r.passby->warnings.end());
  }
  r.wall_time_s = seconds_since(t0);
  return r;
}

std::vector<Diagnostic> check(const config::Case& c, std::vector<std::string>* warnings) {
  auto problems = validate_case(c);
  if (!problems.empty()) return problems;
  try {
    const Model m = build(c);
    if (warnings) *warnings = m.warnings;
  } catch (const InputError& e) {
    return e.diagnostics();
  }
  return {};
}

}  // namespace railnoise::pipeline
