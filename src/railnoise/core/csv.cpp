// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/core/csv.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "railnoise/core/error.hpp"

namespace railnoise {

namespace {
std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\"");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r\"");
  return s.substr(a, b - a + 1);
}
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}
}  // namespace

int CsvTable::column_index(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(Diagnostic{path, 0, 0, "", "", "cannot open the CSV file"});
  CsvTable t;
  t.path = path;
  std::string line;
  int line_no = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string s = trim(line);
    if (s.empty() || s[0] == '#') continue;
    auto cells = split(line);
    if (!header) {
      t.names = cells;
      t.columns.assign(cells.size(), {});
      header = true;
      continue;
    }
    if (cells.size() != t.names.size())
      throw InputError(Diagnostic{path, line_no, 0, "", line,
                                  fmt::format("has {} cells, the header has {}", cells.size(), t.names.size())});
    for (std::size_t c = 0; c < cells.size(); ++c) {
      double v = 0;
      const auto& cell = cells[c];
      auto res = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      if (cell.empty() || res.ec != std::errc() || res.ptr != cell.data() + cell.size() || !std::isfinite(v))
        throw InputError(Diagnostic{path, line_no, static_cast<int>(c + 1), t.names[c], cell,
                                    "is not a finite number"});
      t.columns[c].push_back(v);
    }
  }
  if (!header) throw InputError(Diagnostic{path, 0, 0, "", "", "the file is empty (no header row)"});
  if (t.rows() == 0) throw InputError(Diagnostic{path, 0, 0, "", "", "the file has a header but no data rows"});
  return t;
}

Profile read_profile_csv(const std::string& path, const std::string& key) {
  CsvTable t;
  try {
    t = read_csv(path);
  } catch (const InputError& e) {
    auto ds = e.diagnostics();
    for (auto& d : ds) d.rule += fmt::format(" (file named by {})", key);
    throw InputError(ds);
  }
  if (t.names.size() < 2)
    throw InputError(Diagnostic{path, 1, 0, key, "", "a profile needs two columns: position (m) and height (m)"});
  Profile p{t.columns[0], t.columns[1]};
  for (std::size_t i = 1; i < p.x.size(); ++i)
    if (!(p.x[i] > p.x[i - 1]))
      throw InputError(Diagnostic{path, 0, 0, key, fmt::format("{} after {}", p.x[i], p.x[i - 1]),
                                  "the position column must increase strictly"});
  if (p.x.size() < 2) throw InputError(Diagnostic{path, 0, 0, key, "", "a profile needs at least two rows"});
  return p;
}

}  // namespace railnoise
