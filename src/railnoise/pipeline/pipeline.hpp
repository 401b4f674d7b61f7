// SPDX-License-Identifier: GPL-3.0-or-later
// The run pipeline: the one place that knows the case and every stage. The command line, the
// speed study and the Python bindings all go through it.
//
//   Case ──build──▶ Model ──solve──▶ Solution ──vibration_field──▶ VibrationField
//        ──sound──▶ SoundResult ──write──▶ results folder
//
// run() does all of it; a script can drive it stage by stage and change a value between stages
// (e.g. a model's Hertz constant before solve, or the field before sound). Library code does not
// print: progress and notes go to the callbacks of RunOptions.
#pragma once

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "railnoise/acoustics/sound_model.hpp"
#include "railnoise/acoustics/train_passby.hpp"
#include "railnoise/config/case.hpp"
#include "railnoise/dynamics/frf.hpp"
#include "railnoise/dynamics/interaction.hpp"
#include "railnoise/field/vibration_field.hpp"
#include "railnoise/frequency/rolling.hpp"
#include "railnoise/pipeline/frequency_path.hpp"
#include "railnoise/pipeline/model.hpp"
#include "railnoise/study/speed_study.hpp"

namespace railnoise::pipeline {

// (fraction done, simulated time in s, wall time in s), every 2000 steps and at the end.
using Progress = dynamics::ProgressCallback;

struct RunOptions {
  Progress progress;                                   // time-domain solver progress
  std::function<void(const std::string&)> message;     // notes for the user (e.g. a second run)
  std::function<void(const Model&)> built;             // after build, before solve (warnings, sizes)
  std::function<void(double)> geometry_progress;       // rolling-circle precomputation (fraction)
  std::function<void(double)> bem_progress;            // 2D BEM of the rail's radiation (fraction)
  // One thread only: the rail's BEM is not solved beside the time loop (a sweep's points run on
  // all cores at once, one thread each).
  bool single_thread = false;
};

// Stage 2: the solver's result, by domain.
struct Solution {
  std::optional<dynamics::InteractionResult> time;               // run.domain = "time"
  std::optional<frequency::FrequencyDomainVibration> frequency;  // run.domain = "frequency"
  std::string frequency_rail_model;                              // frequency: the rail model used
  std::string frequency_rail_note;                               // frequency, waveguide rail: its validity note
  double frequency_rail_wall_time_s = 0;                         // frequency, waveguide rail: its receptances' time
  double wall_time_s = 0;
  std::uint64_t model_id = 0;                                    // Model::id of the model solved
};

// Runs the solver of the model's domain. Frequency domain: the speed-independent receptances are
// taken from *spectra if it holds them, else computed (and stored there when spectra is given).
Solution solve(const Model& m, const Progress& progress = {}, std::optional<CaseSpectra>* spectra = nullptr);

// InputError unless the solution was solved from this model (stages of different runs must not be
// mixed: the field and the histories index the model's points).
void check_same_model(const Model& m, const Solution& s);

// Stage 3: band mean squares of the surface velocities (third octaves up to run.max_frequency).
field::VibrationField vibration_field(const Model& m, const Solution& s);

// Stage 4: sound at the case's receivers (with the pass-by history for a time-domain solution).
acoustics::SoundResult sound(const Model& m, const Solution& s, const field::VibrationField& f,
                             const std::function<void(double)>& bem_progress = {});
// The same from a field alone (no pass-by history), or with the time-domain result it came from.
acoustics::SoundResult sound(const Model& m, const field::VibrationField& f,
                             const dynamics::InteractionResult* time = nullptr,
                             const std::function<void(double)>& bem_progress = {});

// Shortcuts for a time-domain result (tests, scripts): its field, and its sound.
field::VibrationField vibration_field(const Model& m, const dynamics::InteractionResult& r);
acoustics::SoundResult sound(const Model& m, const dynamics::InteractionResult& r);

struct RunResult {
  Model model;  // holds the resolved case and the model warnings
  Solution solution;
  std::optional<field::VibrationField> field;                   // computed when there is sound
  std::optional<acoustics::SoundResult> sound;                  // sound.enabled (always in frequency)
  std::optional<acoustics::SoundResult> sound_without_defects;  // sound.compare_without_flats
  std::optional<acoustics::TrainPassby> passby;                 // train.enabled
  std::vector<std::string> warnings;                            // the model's, then the sound stage's
  double wall_time_s = 0;                                       // the whole run
  const config::Case& resolved() const { return model.resolved; }
};

// The whole run of a case without run.speeds (a case with run.speeds is a study: an InputError
// at run.speeds says so).
RunResult run(const config::Case& c, const RunOptions& options = {});
// The same for any case (run.speeds is not looked at), reusing the frequency-domain receptances
// held in *spectra (see solve); the speed study runs each speed through it.
RunResult run_with_spectra(const config::Case& c, const RunOptions& options, std::optional<CaseSpectra>* spectra);
// The rest of run_with_spectra for a model already built (options.built is called first);
// `started`: when its build began (the run's wall time counts from there). The speed study sizes
// its largest point by building it, then runs it through this.
RunResult run_built(Model model, const RunOptions& options, std::optional<CaseSpectra>* spectra,
                    std::chrono::steady_clock::time_point started);

// The train pass-by (train.enabled, issue 13): one wheel revolution of each wheel state, the
// window of revolution_window(), from the run with the case's flats and (where some axle has none)
// the run without them; the train of the case assembled from them at the case's receivers.
acoustics::TrainPassby train_passby(const Model& m, const dynamics::InteractionResult& with_flats,
                                    const dynamics::InteractionResult* without_flats);
// The third-octave bands of the pass-by (those of a field of one revolution's duration).
signal::BandSet passby_bands(const Model& m);
// Whether the pass-by needs the run without the flats (train.enabled and the case has flats: for
// the axles without flats and for the same train without any, model "efficiency_without_flats").
bool passby_needs_run_without_flats(const config::Case& c);
// The note on the baseline of a comparison "with vs without flats" (which roughness it keeps).
std::string without_flats_baseline_note(const config::Case& c);

// The results folder: --out, else output.directory, else results/<name>.
std::string results_directory(const config::Case& c, const std::string& out_option = "");
// Writes the run's files into dir and returns their names, in the order written. The folder is
// replaced as a whole (output::StagedFolder): no file of an earlier run survives.
// single_thread: the time history is not written on a second thread (the files are the same).
std::vector<std::string> write(const RunResult& r, const std::string& dir, bool single_thread = false);
// The same from the stages (sound may be null for a time-domain run without sound).
std::vector<std::string> write(const Model& m, const Solution& s, const acoustics::SoundResult* sound,
                               const acoustics::SoundResult* sound_without_defects, const std::string& dir,
                               bool single_thread = false);
// The same with the train pass-by (passby.csv, passby_spectra.csv, passby_history.csv).
std::vector<std::string> write(const Model& m, const Solution& s, const acoustics::SoundResult* sound,
                               const acoustics::SoundResult* sound_without_defects,
                               const acoustics::TrainPassby* passby, const std::string& dir,
                               bool single_thread = false);
// summary.json of a run, as written.
std::string summary_json(const Model& m, const Solution& s, const acoustics::SoundResult* sound,
                         const acoustics::SoundResult* sound_without_defects,
                         const acoustics::TrainPassby* passby = nullptr);

// The case at each speed of run.speeds (sound must be enabled): each run's results into
// <dir>/speed_<V>kmh/, then speed_study.csv, speed_study_fits.csv and speed_study.json into dir
// (dir "": no files).
// The points run on up to run.threads threads, as many as the memory budget holds at once
// (speed_study.cpp); the results, the files and the errors are those of one point after the
// other. The callbacks of `options` are called from one thread at a time (not always the
// caller's): notes as they come, progress in speed order (see speed_study.cpp).
study::SpeedStudy run_speed_study(const config::Case& c, const std::string& dir, const RunOptions& options = {});

// The virtual hammer test of the track of a case (railnoise frf).
struct FrfRun {
  config::Case resolved;
  dynamics::FrfResult result;
  ResourceEstimate estimate;  // memory and time of the harmonic solves
};
// progress(fraction of the frequencies done); sized(estimate) once the track is built, before the
// solves. A ResourceError above run.max_memory; an InputError for a point off the case's track
// (more than 10 m beyond the stretch its run travels).
FrfRun frf(const config::Case& c, const std::function<void(double)>& progress = {},
           const std::function<void(const ResourceEstimate&)>& sized = {});
// The hammer test's folder: --out, else the run's results folder with "-frf" (so that frf and run
// never write into one folder).
std::string frf_directory(const config::Case& c, const std::string& out_option = "");
// frf.csv, frf_summary.json, case.resolved.toml; returns their names.
std::vector<std::string> write_frf(const FrfRun& r, const std::string& dir);

// Every problem of a case that can be found without solving it (railnoise check): the cross-field
// checks, then whatever building the models finds. The model warnings go to *warnings.
std::vector<Diagnostic> check(const config::Case& c, std::vector<std::string>* warnings = nullptr);

}  // namespace railnoise::pipeline
