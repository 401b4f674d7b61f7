// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/report/table.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <set>

#include <fmt/format.h>

#include "railnoise/core/error.hpp"

namespace railnoise::report {
namespace {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (ch == '"') {
      if (quoted && i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else {
        quoted = !quoted;
      }
    } else if (ch == ',' && !quoted) {
      cells.emplace_back();
    } else if (ch != '\r') {
      cells.back() += ch;
    }
  }
  return cells;
}

}  // namespace

int TextTable::column(const std::string& name) const {
  for (std::size_t c = 0; c < names.size(); ++c)
    if (names[c] == name) return static_cast<int>(c);
  return -1;
}

std::vector<int> TextTable::columns_starting(const std::string& prefix) const {
  std::vector<int> out;
  for (std::size_t c = 0; c < names.size(); ++c)
    if (names[c].rfind(prefix, 0) == 0) out.push_back(static_cast<int>(c));
  return out;
}

std::optional<double> TextTable::number(std::size_t row, int column) const {
  if (column < 0) return std::nullopt;
  return parse_number(rows[row][static_cast<std::size_t>(column)]);
}

int TextTable::require(const std::string& name) const {
  const int c = column(name);
  if (c < 0) {
    std::string have;
    for (const auto& n : names) have += (have.empty() ? "" : ", ") + n;
    throw IoError(fmt::format("{}: no column '{}' (the columns are: {}); was the file written by this version of "
                              "railnoise?",
                              path, name, have));
  }
  return c;
}

std::optional<double> parse_number(const std::string& cell) {
  double v = 0;
  const char* first = cell.data();
  const char* last = cell.data() + cell.size();
  while (first < last && *first == ' ') ++first;
  const auto [end, ec] = std::from_chars(first, last, v);
  if (ec != std::errc() || end != last || !std::isfinite(v)) return std::nullopt;
  return v;
}

TextTable read_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError(fmt::format("{}: cannot be read", path));
  TextTable t;
  t.path = path;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    if (t.names.empty() && line[0] == '#') {
      t.comments.push_back(line.substr(line.size() > 1 && line[1] == ' ' ? 2 : 1));
      continue;
    }
    auto cells = split_csv_line(line);
    if (t.names.empty()) {
      t.names = std::move(cells);
      continue;
    }
    if (cells.size() != t.names.size())
      throw IoError(fmt::format("{}:{}: {} cells, the header has {}", path, line_no, cells.size(), t.names.size()));
    t.rows.push_back(std::move(cells));
  }
  if (t.names.empty()) throw IoError(fmt::format("{}: no header line", path));
  return t;
}

std::vector<std::string> distinct(const TextTable& t, int column) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  if (column < 0) return out;
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    if (seen.insert(t.text(r, column)).second) out.push_back(t.text(r, column));
  return out;
}

}  // namespace railnoise::report
