// SPDX-License-Identifier: GPL-3.0-or-later
// railnoise dakota STUDY PARAMS RESULTS: an analysis driver for Dakota (fork interface,
// `analysis_drivers = 'railnoise dakota study.toml'`, Dakota appending its parameters and
// results file names). The study's [dakota] table maps Dakota's variable descriptors to case keys
// (with the unit Dakota's numbers are in) and its response descriptors to figures (columns of
// sweep.csv). One evaluation is one point: the base case with the study's [set] and the
// variables, run into <sweep folder>/points/dakota_<eval id>/ like a sweep point. Dakota's
// parameters file is read in its standard and its APREPRO format; the results file gets one
// "value descriptor" line per response whose active-set value bit (1) is on. Gradients and
// Hessians (bits 2, 4) are refused: let Dakota estimate them (numerical_gradients).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "railnoise/sweep/study.hpp"

namespace railnoise::sweep {

struct DakotaParameters {
  std::vector<std::pair<std::string, std::string>> variables;  // descriptor, value as written
  std::vector<std::pair<std::string, int>> functions;          // response descriptor, active set vector
  std::string eval_id;                                          // "1", "1:3" (nested)
};
DakotaParameters read_dakota_parameters(const std::string& text, const std::string& file);

struct DakotaEvaluation {
  std::string evaluation;         // eval id
  std::string point_description;  // the point's inputs
  std::vector<std::pair<std::string, double>> responses;  // written, in Dakota's order
};
// Runs the evaluation and writes the results file (atomically). InputError for a variable or a
// response the study does not map, a figure the run does not have, or a gradient request.
DakotaEvaluation run_dakota_evaluation(const Study& s, const std::string& parameters_file,
                                       const std::string& results_file, const std::string& dir);

}  // namespace railnoise::sweep
