// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/report/history.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <algorithm>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "railnoise/core/error.hpp"
#include "railnoise/report/table.hpp"

namespace railnoise::report {
namespace {

namespace fs = std::filesystem;

// Reads the columns as numbers straight into their vectors (a long run's history has millions of
// cells: no text is kept). A cell that is not a finite number reads as NaN (a gap in the plot).
Histories from_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError(fmt::format("{}: cannot be read", path));
  Histories h;
  h.source = "time_history.csv";
  std::string line;
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    if (names.empty()) {
      std::stringstream header(line);
      for (std::string cell; std::getline(header, cell, ',');) names.push_back(cell);
      columns.resize(names.size());
      continue;
    }
    std::size_t c = 0, start = 0;
    for (; c < names.size() && start <= line.size(); ++c) {
      const std::size_t end = std::min(line.find(',', start), line.size());
      const auto v = parse_number(line.substr(start, end - start));
      columns[c].push_back(v ? *v : std::nan(""));
      start = end + 1;
    }
    if (c != names.size() || start <= line.size())
      throw IoError(fmt::format("{}:{}: the row does not have the header's {} cells", path, line_no, names.size()));
  }
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (names[c] == "t_s") {
      h.t_s = std::move(columns[c]);
    } else {
      h.names.push_back(names[c]);
      h.columns[names[c]] = std::move(columns[c]);
    }
  }
  if (h.t_s.empty() && !names.empty() && std::find(names.begin(), names.end(), "t_s") == names.end())
    throw IoError(fmt::format("{}: no column 't_s'", path));
  return h;
}

// A 1-D little-endian float64 .npy file as railnoise writes it (output/npy.cpp).
std::vector<double> read_npy(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  if (!in || std::memcmp(magic, "\x93NUMPY", 6) != 0) throw IoError(fmt::format("{}: not a .npy file", path));
  unsigned char len_bytes[2] = {};
  in.read(reinterpret_cast<char*>(len_bytes), 2);
  const std::size_t header_len = len_bytes[0] | (len_bytes[1] << 8);
  std::string header(header_len, '\0');
  in.read(header.data(), static_cast<std::streamsize>(header_len));
  if (header.find("'<f8'") == std::string::npos || header.find("'fortran_order': False") == std::string::npos)
    throw IoError(fmt::format("{}: expected a 1-D '<f8' array (as railnoise writes)", path));
  std::vector<double> values;
  double v = 0;
  while (in.read(reinterpret_cast<char*>(&v), sizeof v)) values.push_back(v);
  return values;
}

Histories from_npy(const std::string& folder) {
  std::ifstream in(folder + "/columns.json");
  const auto index = nlohmann::json::parse(in, nullptr, false);
  if (index.is_discarded()) throw IoError(fmt::format("{}/columns.json: not valid JSON", folder));
  Histories h;
  h.source = "time_history/";
  for (const auto& c : index.at("columns")) {
    auto values = read_npy(folder + "/" + c.at("file").get<std::string>());
    const auto name = c.at("name").get<std::string>();
    if (name == "t_s") {
      h.t_s = std::move(values);
    } else {
      h.names.push_back(name);
      h.columns[name] = std::move(values);
    }
  }
  return h;
}

}  // namespace

double Histories::sampling_rate_Hz() const {
  if (t_s.size() < 2) return 0;
  const double dt = (t_s.back() - t_s.front()) / static_cast<double>(t_s.size() - 1);
  return dt > 0 ? 1.0 / dt : 0;
}

std::optional<Histories> read_histories(const std::string& dir) {
  if (fs::exists(dir + "/time_history.csv")) return from_csv(dir + "/time_history.csv");
  if (fs::exists(dir + "/time_history/columns.json")) return from_npy(dir + "/time_history");
  return std::nullopt;
}

Decimated min_max_decimate(const std::vector<double>& t, const std::vector<double>& v, std::size_t buckets) {
  Decimated d;
  const std::size_t n = std::min(t.size(), v.size());
  if (buckets == 0 || n <= 2 * buckets) {
    d.t.assign(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(n));
    d.v.assign(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n));
    return d;
  }
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t first = b * n / buckets, last = (b + 1) * n / buckets;
    std::size_t lo = first, hi = first;
    for (std::size_t i = first; i < last; ++i) {
      if (v[i] < v[lo]) lo = i;
      if (v[i] > v[hi]) hi = i;
    }
    for (std::size_t i : {std::min(lo, hi), std::max(lo, hi)}) {
      d.t.push_back(t[i]);
      d.v.push_back(v[i]);
    }
  }
  return d;
}

}  // namespace railnoise::report
