// SPDX-License-Identifier: GPL-3.0-or-later
// Running a study: every point is an ordinary run of its case (config::read_case_file with the
// point's overrides, pipeline::run, pipeline::write), one thread each, into
// <dir>/points/<id>/, then its completion record (record.hpp). Points already complete are
// reused. The tables are made from the points' summary.json files at the end.
//
//   <dir>/sweep.csv, sweep_fits.csv, sweep_statistics.csv (Monte-Carlo), sweep_manifest.json
//   <dir>/points/point_0001/ ...      one results folder per point (as railnoise run writes it)
//   <dir>/points/point_0001.json      its completion record
//
// One sweep at a time writes a folder (FolderLock, released when the process ends, even by
// SIGKILL); a point folder is written through a staging folder, so a killed sweep leaves either
// the complete folder or none.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "railnoise/sweep/points.hpp"
#include "railnoise/sweep/study.hpp"
#include "railnoise/sweep/table.hpp"

namespace railnoise::sweep {

struct PointOutcome {
  std::size_t index = 0;
  std::string id;
  enum class Status { ran, reused, failed } status = Status::ran;
  std::string error;        // failed: the message (the point's id first)
  double wall_time_s = 0;   // ran: the point's run
  std::vector<std::string> warnings;  // ran: the run's warnings (the model's and the sound stage's)
};

// Runs the points it is given (indices into `points`) and calls done() for each, from any thread.
// The sweep's default is jobs threads in this process; mpi.hpp's distributes them over ranks.
using PointWork = std::function<PointOutcome(std::size_t index)>;
using Scheduler = std::function<std::vector<PointOutcome>(const std::vector<std::size_t>& todo, const PointWork& work)>;

struct SweepOptions {
  std::string directory;                      // the sweep's folder
  std::size_t jobs = 0;                       // threads; 0: the hardware threads
  std::optional<std::size_t> only_point;      // run this point only (0-based; job arrays), no tables
  std::function<void(const std::string&)> message;   // notes and per-point progress
  Scheduler scheduler;                        // empty: jobs threads here
};

struct SweepResult {
  std::vector<Point> points;
  std::vector<PointOutcome> outcomes;         // in point order
  Table table;                                // the complete points
  std::vector<std::string> files;             // the tables written
  std::size_t failed() const;
};

// The sweep's folder: --out, else the study's directory, else results/<study name>.
std::string sweep_directory(const Study& s, const std::string& out_option = "");

// Every point's case is read and checked before anything runs: an InputError lists every
// problem, each rule prefixed with the point ("point_0003 (vehicle.flats[0].length = 2 m): ...").
void check_points(const Study& s, const std::vector<Point>& points);

// Runs the study (check_points first) and writes its tables. A failed point does not stop the
// others; the result lists it (the caller exits non-zero) and a rerun tries it again.
SweepResult run_sweep(const Study& s, const SweepOptions& o);

// Runs one point into <dir>/points/<id>/ and writes its record (no lock on the sweep's folder:
// job-array tasks run points side by side). The point's figures come back through its summary.
PointOutcome run_point(const Study& s, const Point& p, const std::string& dir);

// Reads the figures of one point's summary.json.
Figures point_figures(const std::string& dir, const Point& p);

}  // namespace railnoise::sweep
