// SPDX-License-Identifier: GPL-3.0-or-later
// The time history of a run as files (output.time_history_format): time_history.csv (text, ten
// significant digits, as fmt's "{:.10g}") and the folder time_history/ with one NumPy .npy file of
// exact doubles per column and columns.json (column name -> file, unit).
#pragma once

#include <string>
#include <vector>

#include "railnoise/dynamics/interaction.hpp"

namespace railnoise::output {

struct TimeHistoryColumn {
  std::string name;                   // as in the CSV header, e.g. "contact_force_N[wheel1]"
  std::string unit;                   // SI unit of the values, e.g. "N", "m/s^2"
  const std::vector<double>* values;  // points into the InteractionResult
};

// The columns in the CSV's order: t_s, ten per wheel, three per probe.
std::vector<TimeHistoryColumn> time_history_columns(const dynamics::InteractionResult& r);

// The note on the first line of time_history.csv (after "# ") and in columns.json.
extern const char* const kTimeHistoryNote;

// The text of time_history.csv (what write_time_history_csv writes).
std::string time_history_csv(const dynamics::InteractionResult& r);
// Writes time_history.csv at path atomically, formatting about 1 MiB of rows at a time.
void write_time_history_csv(const std::string& path, const dynamics::InteractionResult& r);

// The file name in time_history/ of a column: letters, digits, '_', '-' and '.' kept, "[" as "-",
// a final "]" dropped, anything else as "_" (contact_force_N[wheel1] -> contact_force_N-wheel1.npy).
std::string npy_file_name(const std::string& column);
// Writes <folder>/<file>.npy for every column (npy_file_name, with "-2", "-3", ... where two names
// map to one file) and <folder>/columns.json; returns their names relative to folder, as written.
std::vector<std::string> write_time_history_npy(const std::string& folder, const dynamics::InteractionResult& r);

}  // namespace railnoise::output
