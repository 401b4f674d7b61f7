// SPDX-License-Identifier: GPL-3.0-or-later
// The tables of a sweep, from the points' summary.json files (so a resumed, a threaded and an MPI
// sweep give the same table as the points run one by one with railnoise run):
//   sweep.csv             one row per point: its id, every varied input, every summary figure
//   sweep_fits.csv        one row per (parameter, group, figure, model): linear and log-linear fits
//   sweep_statistics.csv  Monte-Carlo: one row per (group, figure): mean, standard deviation and
//                         the confidence interval of the mean over the realisations
// Units are in the column names (LAeq_dBA, peak_contact_force_N, run.speed [m/s]).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "railnoise/sweep/points.hpp"
#include "railnoise/sweep/study.hpp"

namespace railnoise::sweep {

// The scalar figures of one run's summary.json, in a fixed order: per wheel the peak, minimum
// and static contact force and the contact-loss time; per receiver and model L_Aeq (total and by
// component) and L_AFmax; the train pass-by's L_pAeq,Tp, TEL, L_AE and L_pAFmax per receiver
// and model ("passby_TEL_dBA[iso3095_7.5m_1.2m/efficiency]"); the overall band levels of the time-domain signals; the frequency
// domain's summed levels. Names carry the unit: "LAeq_dBA[iso3095_7.5m_1.2m/efficiency]".
using Figures = std::vector<std::pair<std::string, double>>;
Figures summary_figures(const std::string& summary_json_text, const std::string& file);

struct Row {
  Point point;
  Figures figures;
};

struct Table {
  std::vector<std::string> input_columns;   // "run.speed [m/s]", "vehicle.flats[0].shape"
  std::vector<std::string> figure_columns;  // union of the rows' figures, first seen first
  std::vector<Row> rows;                    // in point order
};

// The columns of the varied inputs: "key [SI unit]" for numbers with a unit, "key" otherwise.
std::vector<std::string> input_columns(const Study& s);
Table make_table(const Study& s, std::vector<Row> rows);

std::string sweep_csv(const Table& t);

struct Fit {
  std::string parameter, unit, group, figure, model;  // model: linear (y = a + b x) | log10 (y = a + k lg x)
  double intercept = 0, slope = 0, rms_residual = 0;
  std::size_t points = 0;
  double unit_in_si = 1.0;  // SI value of one `unit` (x = x_SI / unit_in_si)
};
// The fits the study asks for (every numeric varied key in SI when it names none), within each
// group of rows whose other inputs are equal (the Monte-Carlo seed is not part of a group: the
// fit goes through every realisation). A group needs two distinct x; log10 needs x > 0.
std::vector<Fit> fits(const Study& s, const Table& t);
std::string fits_csv(const std::vector<Fit>& f);

struct Statistic {
  std::string group, figure;
  std::size_t realisations = 0;
  double mean = 0, standard_deviation = 0, ci_low = 0, ci_high = 0, confidence = 0.95;
};
// Monte-Carlo statistics per group of rows with equal inputs but the seed: the sample mean, the
// sample standard deviation s, and mean ± t_{(1+c)/2, n-1} s / sqrt(n) (Student t).
std::vector<Statistic> statistics(const Study& s, const Table& t);
std::string statistics_csv(const std::vector<Statistic>& st);

// The value of a figure (a column of sweep.csv) of one row; nullopt if the row lacks it.
std::optional<double> figure_value(const Row& r, const std::string& figure);

}  // namespace railnoise::sweep
