// SPDX-License-Identifier: GPL-3.0-or-later
// A study file (railnoise sweep STUDY.toml): a base case, the keys it varies and how, and what is
// fitted. Every point of a study is the base case with a list of overrides, exactly the
// `--set key=value` strings of `railnoise run`, so a point's results are those of that run.
//
//   name = "flat_length"            # results/<name>/ unless --out
//   case = "wheel_flat_150kmh"      # a case file (relative to the study file) or a bundled name
//   [set]                           # overrides of every point ("key" = TOML value)
//   "run.travel_distance" = "2.64 m"
//   [[vary]]                        # a key and its values ...
//   key = "vehicle.flats[0].length"
//   values = ["20 mm", "40 mm", "60 mm"]      # or from/to/count, or min/max for sampling
//   [sampling]                      # grid (default) | zip | latin_hypercube | random
//   [monte_carlo]                   # realisations over a seed key (default track.roughness_seed)
//   [[fit]]                         # fits of the figures in a numeric parameter
//   [dakota]                        # railnoise dakota: descriptors -> keys, responses -> figures
// docs/sweep.md is the reference.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "railnoise/core/error.hpp"

namespace railnoise::sweep {

// One value of a varied key: the override's value (a TOML literal, as --set takes it), the label
// in the table and, for a number or quantity, its SI value.
struct Value {
  std::string literal;            // e.g. "\"20 mm\"", "3", "[{ wheel = 1, length = \"40 mm\" }]"
  std::string label;              // as the user wrote it, or the vary's labels[i]
  std::optional<double> si;       // 0.02 for "20 mm"; 3 for 3; none for tables and text
};

// A key varied over a list of values (grid, zip) or over a range (latin_hypercube, random).
struct Varied {
  std::string key;                // dotted case key, with [i] for arrays of tables
  std::vector<Value> values;      // list form
  struct Range {
    double min_si = 0, max_si = 0;
    std::string unit;             // SI unit the samples are written in ("" for a bare number)
    bool log = false;             // log-uniform
    bool integer = false;         // whole numbers (rounded)
  };
  std::optional<Range> range;     // sampled form
  int line = 0;                   // where [[vary]] is, for messages
};

struct MonteCarlo {
  std::string key = "track.roughness_seed";
  int realisations = 0;
  std::int64_t first_seed = 1;    // seeds first_seed, first_seed + 1, ...
  double confidence = 0.95;       // of the mean's interval (Student t)
};

// A fit of every figure in one numeric parameter, within each group of points where the other
// inputs are equal: L = a + b x and L = a + k lg x, x in `unit`.
struct FitRequest {
  std::string parameter;          // a varied key
  std::string unit;               // x axis unit, e.g. "km/h" (default: SI)
  double unit_scale = 1.0;        // SI value of one `unit`
};

// railnoise dakota: Dakota's variable descriptors and response descriptors mapped to the case.
struct DakotaMap {
  struct Variable {
    std::string key;              // case key
    std::string unit;             // the Dakota value is in this unit ("" : SI or a bare number)
  };
  std::map<std::string, Variable> variables;   // descriptor -> key
  std::map<std::string, std::string> responses;  // descriptor -> figure (a column of sweep.csv)
};

struct Study {
  std::string file;               // the study file
  std::string name;
  std::string description;
  std::string case_argument;      // as written: path relative to the study file, or bundled name
  std::string case_file;          // resolved path of the base case
  std::vector<std::string> fixed; // overrides of every point, "key=value"
  std::vector<std::string> point_output_defaults;  // output keys the sweep turned off in its points (study.cpp)
  std::vector<Varied> varied;
  std::string method = "grid";    // grid | zip | latin_hypercube | random
  int samples = 0;                // latin_hypercube / random
  std::uint64_t seed = 1;         // of the sampling
  std::optional<MonteCarlo> monte_carlo;
  std::vector<FitRequest> fits;   // empty: every numeric varied key, in SI
  bool sampling_given = false;    // the file has a [sampling] table
  std::optional<DakotaMap> dakota;
  std::string output_directory;   // output.directory of the study ("" : results/<name>)
};

// Reads and checks a study file; the base case is found like railnoise run's argument (relative
// to the study file first), `case_folders` are the bundled case folders. Every problem is an
// InputError diagnostic with the file, line, key, value and rule.
Study read_study_file(const std::string& path, const std::vector<std::string>& case_folders = {});
Study read_study_text(const std::string& text, const std::string& file,
                      const std::vector<std::string>& case_folders = {});

// The tables of a study that a command does not use, as warnings that name them: railnoise sweep
// (dakota = false) does not use [dakota]; railnoise dakota (true) runs the point Dakota gives and
// uses neither [[vary]], [sampling], [monte_carlo] nor [[fit]].
std::vector<std::string> unused_study_tables(const Study& s, bool dakota);

}  // namespace railnoise::sweep
