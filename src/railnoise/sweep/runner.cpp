// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/sweep/runner.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <nlohmann/json.hpp>

#include <signal.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "railnoise/config/case_io.hpp"
#include "railnoise/output/folder_lock.hpp"
#include "railnoise/output/results.hpp"
#include "railnoise/report/report.hpp"
#include "railnoise/pipeline/pipeline.hpp"
#include "railnoise/sweep/record.hpp"

namespace railnoise::sweep {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string points_folder(const std::string& dir) { return dir + "/points"; }
std::string point_folder(const std::string& dir, const Point& p) { return points_folder(dir) + "/" + p.id; }
std::string record_path(const std::string& dir, const Point& p) { return points_folder(dir) + "/" + p.id + ".json"; }

std::uint32_t case_crc32(const Study& s) { return text_crc32(config::read_case_file_text(s.case_file)); }

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(fmt::format("{}: cannot read", path));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A sweep writes into an empty folder or one of its own (points/ or sweep_manifest.json).
void check_sweep_folder(const std::string& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) throw IoError(fmt::format("{}: is not a folder", dir));
  if (fs::is_directory(dir, ec) && !fs::is_empty(dir, ec) && !fs::is_directory(points_folder(dir), ec) &&
      !fs::exists(dir + "/sweep_manifest.json", ec))
    throw IoError(fmt::format("{}: holds files that are not a railnoise sweep's; choose another --out or empty it",
                              dir));
  fs::create_directories(points_folder(dir), ec);
  if (ec) throw IoError(fmt::format("{}: cannot create ({})", points_folder(dir), ec.message()));
}

// The staging folders of point writes whose process has died (a killed sweep): never a point's
// results (a point counts only with its record), removed so that they do not pile up. A staging
// folder is ".<id>.partial-<pid>" (output::StagedFolder); one of a live process is left alone.
void remove_dead_staging(const std::string& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(points_folder(dir), ec)) {
    const std::string name = e.path().filename().string();
    const auto at = name.rfind(".partial-");
    if (name.front() != '.' || at == std::string::npos) continue;
    const long pid = std::strtol(name.c_str() + at + 9, nullptr, 10);
    if (pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH)) continue;
    fs::remove_all(e.path(), ec);
  }
}

// Threads here: each takes the next point until none is left.
std::vector<PointOutcome> run_on_threads(std::size_t threads, const std::vector<std::size_t>& todo,
                                         const PointWork& work) {
  std::vector<PointOutcome> out(todo.size());
  std::atomic<std::size_t> next{0};
  auto loop = [&] {
    for (std::size_t k = next++; k < todo.size(); k = next++) out[k] = work(todo[k]);
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < std::min(threads, todo.size()); ++t) pool.emplace_back(loop);
  loop();
  for (auto& t : pool) t.join();
  return out;
}

// How many points at a time: the jobs asked for, as many as the memory budget holds (sized by
// building the first point to run).
std::size_t points_at_once(const Study& s, const Point& first, std::size_t jobs,
                           const std::function<void(const std::string&)>& message) {
  if (jobs <= 1) return 1;
  const config::Case c = config::read_case_file(s.case_file, first.overrides(s));
  const double each = pipeline::build(c).estimate.memory_bytes, budget = pipeline::memory_budget_bytes(c);
  const auto fit = static_cast<std::size_t>(std::max(1.0, std::floor(budget / std::max(each, 1.0))));
  if (fit < jobs && message)
    message(fmt::format("sweep: {} point(s) at a time, not {}: each needs about {} of the memory budget of {} "
                        "(run.max_memory)", fit, jobs, pipeline::format_bytes(each), pipeline::format_bytes(budget)));
  return std::min(jobs, fit);
}

// The message of a failed point: its id and inputs first.
std::string failure_text(const Point& p, const std::exception& e) {
  std::string what = e.what();
  if (const auto* ie = dynamic_cast<const InputError*>(&e)) {
    std::vector<std::string> lines;
    for (const auto& d : ie->diagnostics()) lines.push_back(d.format());
    what = fmt::format("{}", fmt::join(lines, "; "));
  }
  return fmt::format("{} ({}): {}", p.id, p.describe(), what);
}

json manifest_json(const Study& s, const std::string& dir, const std::vector<Point>& points,
                   const std::vector<PointOutcome>& outcomes, std::uint32_t case_crc) {
  json j;
  j["study"] = {{"file", s.file}, {"name", s.name}, {"description", s.description}, {"case", s.case_file},
                {"case_crc32", fmt::format("{:08x}", case_crc)}, {"method", s.method}, {"fixed", s.fixed}};
  j["points"] = json::array();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    const auto& o = outcomes[i];
    json inputs = json::object();
    for (const auto& a : p.inputs) inputs[a.key] = a.value.label;
    const char* status = o.status == PointOutcome::Status::failed ? "failed"
                         : o.status == PointOutcome::Status::reused ? "reused" : "ran";
    json e = {{"id", p.id}, {"inputs", inputs}, {"overrides", p.overrides(s)}, {"status", status},
              {"folder", "points/" + p.id}, {"record", "points/" + p.id + ".json"}};
    if (o.status == PointOutcome::Status::failed) e["error"] = o.error;
    else e["record_crc32"] = fmt::format("{:08x}", file_crc32(record_path(dir, p)));
    j["points"].push_back(e);
  }
  return j;
}

}  // namespace

std::size_t SweepResult::failed() const {
  return static_cast<std::size_t>(std::count_if(outcomes.begin(), outcomes.end(), [](const PointOutcome& o) {
    return o.status == PointOutcome::Status::failed;
  }));
}

std::string sweep_directory(const Study& s, const std::string& out) {
  if (!out.empty()) return out;
  if (!s.output_directory.empty()) return s.output_directory;
  return "results/" + s.name;
}

void check_points(const Study& s, const std::vector<Point>& points) {
  const std::string text = config::read_case_file_text(s.case_file);
  // The same problem at many points is listed once, with the first point and how many more.
  std::map<std::string, std::pair<Diagnostic, std::vector<std::string>>> seen;
  std::vector<std::string> order;
  for (const auto& p : points) {
    auto read = config::try_read_case_text(text, s.case_file, p.overrides(s));
    std::vector<Diagnostic> problems = read.problems;
    if (problems.empty()) problems = pipeline::validate_case(read.c);
    if (problems.empty() && !read.c.run.speeds_m_per_s.empty())
      problems.push_back(Diagnostic{s.case_file, 0, 0, "run.speeds", "", "the base case is a speed study: vary "
                                                                          "run.speed in the study instead"});
    for (const auto& d : problems) {
      const std::string k = d.key + "\n" + d.rule + "\n" + d.value;
      if (!seen.count(k)) order.push_back(k);
      auto& entry = seen.try_emplace(k, d, std::vector<std::string>{}).first->second;
      entry.second.push_back(fmt::format("{} ({})", p.id, p.describe()));
    }
  }
  if (order.empty()) return;
  std::vector<Diagnostic> out;
  for (const auto& k : order) {
    auto [d, where] = seen[k];
    const std::string more = where.size() > 1 ? fmt::format(" and {} more point(s)", where.size() - 1) : "";
    d.rule = fmt::format("{}{}: {}", where.front(), more, d.rule);
    out.push_back(d);
  }
  throw InputError(out);
}

PointOutcome run_point(const Study& s, const Point& p, const std::string& dir) {
  const auto t0 = std::chrono::steady_clock::now();
  PointOutcome o{p.index, p.id, PointOutcome::Status::ran, "", 0, {}};
  const std::vector<std::string> overrides = p.overrides(s);
  const config::Case c = config::read_case_file(s.case_file, overrides);
  pipeline::RunOptions ro;
  ro.single_thread = true;
  const auto r = pipeline::run(c, ro);
  const std::string folder = point_folder(dir, p);
  pipeline::write(r, folder, true);
  o.warnings = r.warnings;
  PointRecord rec{p.id, overrides, case_crc32(s), folder_checksums(folder), 0};
  o.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rec.wall_time_s = o.wall_time_s;
  write_record(record_path(dir, p), rec);
  return o;
}

Figures point_figures(const std::string& dir, const Point& p) {
  const std::string path = point_folder(dir, p) + "/summary.json";
  return summary_figures(read_text(path), path);
}

namespace {

// Which points are complete already (their records match); notes why the others with a record
// run again.
std::vector<std::size_t> points_to_run(const Study& s, const std::vector<Point>& points, const std::string& dir,
                                       std::vector<PointOutcome>& outcomes,
                                       const std::function<void(const std::string&)>& message) {
  const std::uint32_t crc = case_crc32(s);
  std::vector<std::size_t> todo;
  for (const auto& p : points) {
    std::string why;
    outcomes[p.index] = PointOutcome{p.index, p.id, PointOutcome::Status::reused, "", 0, {}};
    if (record_matches(record_path(dir, p), point_folder(dir, p), p.id, p.overrides(s), crc, &why)) continue;
    todo.push_back(p.index);
    if (why != "not finished" && message) message(fmt::format("sweep: {} runs again: {}", p.id, why));
  }
  return todo;
}

// One point, every error kept as its outcome; the progress line once it has ended.
PointOutcome guarded_point(const Study& s, const Point& p, const std::string& dir, std::size_t total,
                           std::atomic<std::size_t>& ended, const std::function<void(const std::string&)>& message) {
  PointOutcome o{p.index, p.id, PointOutcome::Status::failed, "", 0, {}};
  try {
    o = run_point(s, p, dir);
  } catch (const std::exception& e) {
    o.error = failure_text(p, e);
  }
  const std::size_t k = ++ended;
  if (message)
    message(o.status == PointOutcome::Status::failed
                ? fmt::format("sweep: [{}/{}] {} failed: {}", k, total, p.id, o.error)
                : fmt::format("sweep: [{}/{}] {} ({}) done in {:.2f} s", k, total, p.id, p.describe(), o.wall_time_s));
  return o;
}

void write_tables(const Study& s, const std::string& dir, SweepResult& r, std::uint32_t crc) {
  std::vector<Row> rows;
  for (const auto& o : r.outcomes)
    if (o.status != PointOutcome::Status::failed) rows.push_back(Row{r.points[o.index], point_figures(dir, r.points[o.index])});
  r.table = make_table(s, std::move(rows));
  output::write_file_atomic(dir + "/sweep.csv", sweep_csv(r.table));
  output::write_file_atomic(dir + "/sweep_fits.csv", fits_csv(fits(s, r.table)));
  r.files = {"sweep.csv", "sweep_fits.csv"};
  if (s.monte_carlo) {
    output::write_file_atomic(dir + "/sweep_statistics.csv", statistics_csv(statistics(s, r.table)));
    r.files.push_back("sweep_statistics.csv");
  }
  output::write_file_atomic(dir + "/sweep_manifest.json", manifest_json(s, dir, r.points, r.outcomes, crc).dump(2) + "\n");
  r.files.push_back("sweep_manifest.json");
  report::write_report(dir);
  r.files.push_back("report.html");
}

}  // namespace

SweepResult run_sweep(const Study& s, const SweepOptions& o) {
  SweepResult r;
  r.points = make_points(s);
  check_points(s, r.points);
  std::mutex message_mutex;
  const std::function<void(const std::string&)> message = [&](const std::string& m) {
    std::lock_guard<std::mutex> lock(message_mutex);
    if (o.message) o.message(m);
  };
  const std::string& dir = o.directory;
  std::atomic<std::size_t> ended{0};
  if (o.only_point) {
    if (*o.only_point >= r.points.size())
      throw InputError(Diagnostic{s.file, 0, 0, "--point", fmt::format("{}", *o.only_point + 1),
                                  fmt::format("the study has points 1 .. {}", r.points.size())});
    check_sweep_folder(dir);
    r.outcomes.push_back(guarded_point(s, r.points[*o.only_point], dir, 1, ended, message));
    return r;
  }
  check_sweep_folder(dir);
  const output::FolderLock lock(dir);
  remove_dead_staging(dir);
  const std::uint32_t crc = case_crc32(s);
  r.outcomes.resize(r.points.size());
  const std::vector<std::size_t> todo = points_to_run(s, r.points, dir, r.outcomes, message);
  const std::size_t jobs = o.jobs ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  message(fmt::format("sweep {}: {} point(s), {} complete already, {} to run", s.name, r.points.size(),
                      r.points.size() - todo.size(), todo.size()));
  const PointWork work = [&](std::size_t i) { return guarded_point(s, r.points[i], dir, todo.size(), ended, message); };
  std::vector<PointOutcome> ran;
  if (o.scheduler) ran = o.scheduler(todo, work);
  else if (!todo.empty()) ran = run_on_threads(points_at_once(s, r.points[todo.front()], jobs, message), todo, work);
  for (auto& x : ran) r.outcomes[x.index] = std::move(x);
  write_tables(s, dir, r, crc);
  return r;
}

}  // namespace railnoise::sweep
