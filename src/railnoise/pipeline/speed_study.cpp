// SPDX-License-Identifier: GPL-3.0-or-later
// The speed study of a case (seed 002): one run per speed of run.speeds, then the fits.
//
// The points run on up to run.threads worker threads. Each point is an ordinary run of its own
// case (nothing is shared but the frequency-domain receptances, computed by the first point before
// the others start), so the numbers and the files are those of one point after the other. A study
// is reported as the serial one would be: the first failing point in speed order gives the error,
// and the points before it are the finished ones that are kept; once a point has failed, the later
// points are skipped or stopped at their next progress report.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>

#include "railnoise/output/results.hpp"
#include "railnoise/report/report.hpp"
#include "railnoise/pipeline/pipeline.hpp"

namespace railnoise::pipeline {

namespace {

double kmh_value(double v) { return std::round(v * 36e3) / 1e4; }  // m/s -> km/h, to 1e-4
std::string kmh(double v) { return fmt::format("{:g} km/h", kmh_value(v)); }
std::string subfolder_of(double v) { return fmt::format("speed_{:g}kmh", std::round(v * 36) / 10); }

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

// run.threads: "auto" (the hardware threads) or a whole number (the reader checked 1..1024).
std::size_t requested_threads(const config::Case& c) {
  if (!c.run.threads) return std::max(1u, std::thread::hardware_concurrency());
  const double t = *c.run.threads;
  if (t != std::floor(t))
    throw InputError(at_key(c, "run.threads", "must be a whole number of threads (1 or more) or \"auto\""));
  return static_cast<std::size_t>(t);
}

// Thrown from a point's callbacks to stop it once an earlier point has failed; it never leaves
// the study.
struct PointStopped {};

// The points that failed (the first exception of each), and the first of them in speed order.
class Failures {
 public:
  explicit Failures(std::size_t points) : errors_(points) {}
  void record(std::size_t i, std::exception_ptr e) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!errors_[i]) errors_[i] = std::move(e);
    if (i < first_.load()) first_.store(i);
  }
  // Point i is not to go on: it or a point before it failed.
  bool stops(std::size_t i) const { return first_.load() <= i; }
  std::optional<std::size_t> first() const {
    const std::size_t f = first_.load();
    return f == kNone ? std::nullopt : std::optional<std::size_t>(f);
  }
  std::exception_ptr error(std::size_t i) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return errors_[i];
  }

 private:
  static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  mutable std::mutex mutex_;
  std::vector<std::exception_ptr> errors_;
  std::atomic<std::size_t> first_{kNone};
};

// The caller's callbacks for the points, one call at a time. Notes (message, built) pass as they
// come. Progress (geometry, solver, BEM) follows the points in speed order as a serial study's
// does: the first unfinished point's reports pass at once; of a later point the latest report of
// each kind is held, and passed once every point before it has ended.
class Reports {
 public:
  Reports(const RunOptions& o, const Failures& failures, std::size_t points)
      : o_(o), failures_(failures), held_(points), ended_(points, false) {}

  void message(const std::string& text) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (o_.message) o_.message(text);
  }
  void built(const Model& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (o_.built) o_.built(m);
  }
  void geometry(std::size_t i, double f) { report(i, kGeometry, {true, f, 0, 0}); }
  void solver(std::size_t i, double f, double t, double wall) { report(i, kSolver, {true, f, t, wall}); }
  void bem(std::size_t i, double f) { report(i, kBem, {true, f, 0, 0}); }

  // Point i has ended (done, failed or skipped): the held reports of the next points pass. A
  // callback that throws then is a failure of the point whose report it was: on_error(j, error).
  template <class OnError>
  void ended(std::size_t i, OnError&& on_error) {
    std::lock_guard<std::mutex> lock(mutex_);
    ended_[i] = true;
    while (front_ < ended_.size() && ended_[front_]) {
      if (++front_ == ended_.size() || failures_.stops(front_)) continue;
      try {
        for (int k = 0; k < kKinds; ++k)
          if (held_[front_][k].given) pass(k, held_[front_][k]);
      } catch (...) {
        on_error(front_, std::current_exception());
      }
    }
  }

 private:
  enum Kind { kGeometry, kSolver, kBem, kKinds };
  struct Report {
    bool given = false;
    double fraction = 0, simulated_s = 0, wall_s = 0;
  };

  void report(std::size_t i, int kind, const Report& r) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (i == front_)
      pass(kind, r);
    else
      held_[i][kind] = r;
  }
  void pass(int kind, const Report& r) const {
    if (kind == kGeometry && o_.geometry_progress) o_.geometry_progress(r.fraction);
    if (kind == kSolver && o_.progress) o_.progress(r.fraction, r.simulated_s, r.wall_s);
    if (kind == kBem && o_.bem_progress) o_.bem_progress(r.fraction);
  }

  const RunOptions& o_;  // never copied: its callbacks may hold objects of the caller's (Python)
  const Failures& failures_;
  std::mutex mutex_;
  std::vector<std::array<Report, kKinds>> held_;
  std::vector<bool> ended_;
  std::size_t front_ = 0;  // the first point that has not ended
};

class StudyRun {
 public:
  StudyRun(const config::Case& c, const std::string& dir, output::StagedFolder* folder, const RunOptions& o)
      : c_(c), dir_(dir), folder_(folder), failures_(c.run.speeds_m_per_s.size()),
        reports_(o, failures_, c.run.speeds_m_per_s.size()), points_(c.run.speeds_m_per_s.size()) {}

  study::SpeedStudy run(std::size_t requested);

 private:
  std::size_t size_points_at_once(std::size_t wanted);
  void run_on(std::size_t threads);
  void work() noexcept;
  void run_point(std::size_t i);
  RunResult point_run(std::size_t i);
  RunOptions point_options(std::size_t i);
  void keep(std::size_t i, const RunResult& r);
  study::SpeedStudy finish();
  [[noreturn]] void rethrow_failure(std::size_t f, const study::SpeedStudy& st);

  config::Case point_case(std::size_t i) const {
    config::Case ci = c_;
    ci.run.speed_m_per_s = c_.run.speeds_m_per_s[i];
    ci.run.speeds_m_per_s.clear();
    return ci;
  }
  std::string announce(std::size_t i) const {
    return fmt::format("speed study: {:.1f} km/h", c_.run.speeds_m_per_s[i] * 3.6);
  }
  void stop_if_failed(std::size_t i) const {
    if (failures_.stops(i)) throw PointStopped{};
  }

  const config::Case& c_;
  const std::string& dir_;
  output::StagedFolder* folder_;
  Failures failures_;
  Reports reports_;
  std::vector<std::optional<study::SpeedPoint>> points_;  // each written by its point's thread only
  std::optional<CaseSpectra> spectra_;  // frequency domain: speed independent, once (by point 0)
  std::vector<std::size_t> order_;      // the order in which the points start
  std::atomic<std::size_t> next_{0};    // the next of order_ to start
  // The point built to size the study (run first), its model and when its build began.
  std::size_t sized_ = std::numeric_limits<std::size_t>::max();
  std::optional<Model> sized_model_;
  std::chrono::steady_clock::time_point sized_started_;
  std::mutex escaped_mutex_;
  std::exception_ptr escaped_;  // an exception from outside any point's run (see work)
};

study::SpeedStudy StudyRun::run(std::size_t requested) {
  const std::size_t n = c_.run.speeds_m_per_s.size();
  const std::size_t wanted = std::min(requested, n);
  const std::size_t threads = wanted > 1 ? size_points_at_once(wanted) : 1;
  if (threads > 1)
    reports_.message(fmt::format("speed study: {} points, {} at a time (run.threads = {})", n, threads,
                                 c_.run.threads ? fmt::format("{:g}", *c_.run.threads) : "auto"));
  for (std::size_t i = 0; i < n; ++i)
    if (i != sized_) order_.push_back(i);
  if (sized_ < n) {
    // The sized point first (it holds its model already); in the frequency domain it is point 0,
    // whose receptances the others read, so it runs alone before them.
    if (c_.run.domain == "frequency")
      run_point(sized_);
    else
      order_.insert(order_.begin(), sized_);
  }
  run_on(threads);
  return finish();
}

// Builds the largest point (the slowest speed: the most time steps; in the frequency domain the
// first) and returns how many points the memory budget holds at once, at most `wanted`.
std::size_t StudyRun::size_points_at_once(std::size_t wanted) {
  const auto& v = c_.run.speeds_m_per_s;
  const auto slowest = static_cast<std::size_t>(std::min_element(v.begin(), v.end()) - v.begin());
  sized_ = c_.run.domain == "frequency" ? 0 : slowest;
  sized_started_ = std::chrono::steady_clock::now();
  try {
    reports_.message(announce(sized_));
    sized_model_.emplace(build(point_case(sized_), point_options(sized_).geometry_progress));
  } catch (...) {
    failures_.record(sized_, std::current_exception());  // reported if no earlier point fails
    return 1;
  }
  const double each = sized_model_->estimate.memory_bytes, budget = memory_budget_bytes(c_);
  const auto fit = static_cast<std::size_t>(std::max(1.0, std::floor(budget / each)));
  if (fit < wanted)
    reports_.message(fmt::format("speed study: {} point(s) at a time, not {}: each needs up to {} of the memory "
                                 "budget of {} (run.max_memory)",
                                 fit, wanted, format_bytes(each), format_bytes(budget)));
  return std::min(wanted, fit);
}

// This thread and threads - 1 more take the points in order_ until none is left.
void StudyRun::run_on(std::size_t threads) {
  std::vector<std::thread> workers;
  try {
    workers.reserve(threads);
    for (std::size_t t = 1; t < threads; ++t) workers.emplace_back([this] { work(); });
  } catch (...) {
    // No more threads to be had: the ones that started (and this one) do all the points.
  }
  work();
  for (auto& w : workers) w.join();
}

// Takes points until none is left. run_point catches what a point throws; anything else (the
// locks) is kept for finish() to throw: nothing may leave a thread.
void StudyRun::work() noexcept {
  try {
    for (std::size_t k = next_++; k < order_.size(); k = next_++) run_point(order_[k]);
  } catch (...) {
    std::lock_guard<std::mutex> lock(escaped_mutex_);
    if (!escaped_) escaped_ = std::current_exception();
  }
}

// One point, every exception caught: recorded as the point's failure (or, PointStopped, dropped).
void StudyRun::run_point(std::size_t i) {
  try {
    stop_if_failed(i);
    const RunResult r = point_run(i);
    stop_if_failed(i);
    keep(i, r);
  } catch (const PointStopped&) {
  } catch (...) {
    failures_.record(i, std::current_exception());
  }
  reports_.ended(i, [this](std::size_t j, std::exception_ptr e) { failures_.record(j, std::move(e)); });
}

RunResult StudyRun::point_run(std::size_t i) {
  const RunOptions po = point_options(i);
  if (i == sized_) return run_built(std::move(*sized_model_), po, &spectra_, sized_started_);
  reports_.message(announce(i));
  return run_with_spectra(point_case(i), po, &spectra_);
}

// The point's callbacks: through reports_ (one at a time, progress in speed order), each first
// stopping the point if an earlier one has failed.
RunOptions StudyRun::point_options(std::size_t i) {
  RunOptions po;
  po.progress = [this, i](double f, double t, double wall) {
    stop_if_failed(i);
    reports_.solver(i, f, t, wall);
  };
  po.geometry_progress = [this, i](double f) {
    stop_if_failed(i);
    reports_.geometry(i, f);
  };
  po.bem_progress = [this, i](double f) {
    stop_if_failed(i);
    reports_.bem(i, f);
  };
  po.message = [this](const std::string& text) { reports_.message(text); };
  po.built = [this, i](const Model& m) {
    stop_if_failed(i);
    reports_.built(m);
  };
  return po;
}

// The point's results folder, and its row of the study.
void StudyRun::keep(std::size_t i, const RunResult& r) {
  const double v = c_.run.speeds_m_per_s[i];
  study::SpeedPoint p;
  p.speed_m_per_s = v;
  p.directory = dir_.empty() ? std::string() : dir_ + "/" + subfolder_of(v);
  p.sound = *r.sound;
  if (r.solution.time && !r.solution.time->wheels.empty()) p.peak_force_N = r.solution.time->wheels[0].peak_force_N;
  if (folder_) write(r, folder_->path() + "/" + subfolder_of(v));
  points_[i] = std::move(p);
}

// The points in speed order, or the first failure's error with the points before it kept.
study::SpeedStudy StudyRun::finish() {
  if (escaped_) std::rethrow_exception(escaped_);
  study::SpeedStudy st;
  const auto failed = failures_.first();
  const std::size_t end = failed ? *failed : points_.size();
  for (std::size_t i = 0; i < end; ++i) {
    RAILNOISE_ASSERT(points_[i].has_value(), "every point before the first failure has finished");
    st.points.push_back(std::move(*points_[i]));
  }
  if (!failed) return st;
  // Points after the failed one that finished meanwhile are not the study's: a serial study would
  // not have run them (study_status.json's rerun_the_rest includes them).
  for (std::size_t i = *failed; i < points_.size() && folder_; ++i)
    if (points_[i]) {
      std::error_code ec;
      std::filesystem::remove_all(folder_->path() + "/" + subfolder_of(c_.run.speeds_m_per_s[i]), ec);
    }
  rethrow_failure(*failed, st);
}

void StudyRun::rethrow_failure(std::size_t f, const study::SpeedStudy& st) {
  const std::string point = "speed study, point " + kmh(c_.run.speeds_m_per_s[f]);
  try {
    std::rethrow_exception(failures_.error(f));
  } catch (const InputError& e) {
    rethrow_for_point(e, point, keep_finished_points(folder_, dir_, c_, st, point + ": " + e.what()));
  } catch (const NumericalError& e) {
    const std::string what = point + ": " + e.what();
    throw NumericalError(what + keep_finished_points(folder_, dir_, c_, st, what));
  }
}

}  // namespace

study::SpeedStudy run_speed_study(const config::Case& c, const std::string& dir, const RunOptions& o) {
  if (!c.sound.enabled)
    throw InputError(at_key(c, "run.speeds", "a speed study reports sound levels: set sound.enabled = true"));
  const std::size_t threads = requested_threads(c);
  std::optional<output::StagedFolder> folder;  // the study's folder is replaced as a whole
  if (!dir.empty()) folder.emplace(dir);
  study::SpeedStudy st = StudyRun(c, dir, folder ? &*folder : nullptr, o).run(threads);
  study::fit_series(st);
  if (folder && !st.points.empty()) {
    output::write_file_atomic(folder->path() + "/speed_study.csv", study::speed_study_csv(st));
    output::write_file_atomic(folder->path() + "/speed_study_fits.csv", study::speed_study_fits_csv(st));
    output::write_file_atomic(folder->path() + "/speed_study.json", study::speed_study_json(st));
    if (c.output.report) {
      report::ReportOptions ro;
      ro.label = dir;
      report::write_report(folder->path(), ro);
    }
    folder->commit();
  }
  return st;
}

}  // namespace railnoise::pipeline
