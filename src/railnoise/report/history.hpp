// SPDX-License-Identifier: GPL-3.0-or-later
// Time histories for display: read from time_history.csv or the time_history/ .npy folder,
// decimated to a min/max pair per pixel column so that a long history keeps its peaks (every
// local extreme of a bucket is drawn) and a report stays small.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace railnoise::report {

struct Histories {
  std::string source;                         // the file or folder read
  std::vector<double> t_s;
  std::map<std::string, std::vector<double>> columns;  // by column name, as in time_history.csv
  std::vector<std::string> names;             // in file order
  double sampling_rate_Hz() const;            // 0 if fewer than 2 samples or uneven
};

// The run's time history in `dir` (CSV first, then the .npy folder); nullopt if it has none.
std::optional<Histories> read_histories(const std::string& dir);

struct Decimated {
  std::vector<double> t, v;
};

// Splits [0, n) into `buckets` equal runs of samples and keeps each bucket's minimum and maximum
// in time order (a history of n ≤ 2·buckets samples is kept whole).
Decimated min_max_decimate(const std::vector<double>& t, const std::vector<double>& v, std::size_t buckets);

}  // namespace railnoise::report
