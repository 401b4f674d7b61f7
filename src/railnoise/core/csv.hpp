// SPDX-License-Identifier: GPL-3.0-or-later
// Numeric CSV tables with a header row (inputs: profiles, measured signals).
#pragma once

#include <string>
#include <vector>

namespace railnoise {

struct CsvTable {
  std::string path;
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;  // columns[c][row]
  int column_index(const std::string& name) const;  // -1 if absent
  std::size_t rows() const { return columns.empty() ? 0 : columns[0].size(); }
};

// Reads a comma-separated table: first non-comment line is the header; lines starting with '#'
// are comments. Every cell must be a finite number. InputError names the file, line and cell.
CsvTable read_csv(const std::string& path);

// Reads two columns as a profile (first column strictly increasing).
struct Profile {
  std::vector<double> x, z;
};
Profile read_profile_csv(const std::string& path, const std::string& key);

}  // namespace railnoise
