// SPDX-License-Identifier: GPL-3.0-or-later
// The results folder's tidy tables as the report reads them: '#' comment lines (the method and
// validity notes, shown as captions), one header, rows of text cells (numbers, -inf, names).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace railnoise::report {

struct TextTable {
  std::string path;
  std::vector<std::string> comments;  // without the leading '#'
  std::vector<std::string> names;
  std::vector<std::vector<std::string>> rows;

  int column(const std::string& name) const;                     // -1 if absent
  std::vector<int> columns_starting(const std::string& prefix) const;
  // The cell as a finite number; nullopt for text, -inf, inf or nan (a level of zero power).
  std::optional<double> number(std::size_t row, int column) const;
  const std::string& text(std::size_t row, int column) const { return rows[row][static_cast<std::size_t>(column)]; }
  // Column `name` or an IoError naming the file and the columns it has.
  int require(const std::string& name) const;
};

// Reads a CSV written by railnoise (quoted cells allowed). IoError if it cannot be read or a row
// has a different number of cells from the header (file and line named).
TextTable read_table(const std::string& path);

std::optional<double> parse_number(const std::string& cell);

// Distinct values of a text column, in order of first appearance.
std::vector<std::string> distinct(const TextTable& t, int column);

}  // namespace railnoise::report
