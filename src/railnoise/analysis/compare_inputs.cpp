// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/analysis/compare_inputs.hpp"
#include "railnoise/analysis/input_rules.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "railnoise/core/csv.hpp"
#include "railnoise/core/error.hpp"

namespace railnoise::analysis::compare_detail {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& rule, const std::string& key = "",
                       const std::string& value = "", int line = 0) {
  throw InputError(Diagnostic{path, line, 0, key, value, rule});
}

using detail::lower;

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\"");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r\"") - a + 1);
}

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

// The name without a unit suffix " [Hz]", "(Hz)", ... and lower-cased.
std::string bare_name(const std::string& name) {
  std::string n = lower(trim(name));
  const auto bracket = n.find_first_of("[(");
  if (bracket != std::string::npos && bracket > 0) n = trim(n.substr(0, bracket));
  return n;
}

bool is_frequency_name(const std::string& name) {
  const std::string n = bare_name(name);
  return n == "f" || n == "f_hz" || n == "freq" || n == "freq_hz" || n == "frequency" || n == "frequency_hz";
}

bool is_band_name(const std::string& name) {
  const std::string n = bare_name(name);
  return n == "band" || n == "band_hz" || n == "band_nominal_hz" || n == "band_centre_hz" || n == "band_center_hz";
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open the file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

int TextTable::column(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

std::size_t TextTable::required(const std::string& name) const {
  const int c = column(name);
  if (c < 0) fail(path, fmt::format("has no column '{}' (its columns: {})", name, fmt::join(names, ", ")), name);
  return static_cast<std::size_t>(c);
}

double TextTable::number(std::size_t row, std::size_t col) const {
  const std::string& cell = rows[row][col];
  double v = 0;
  const auto res = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (cell.empty() || res.ec != std::errc() || res.ptr != cell.data() + cell.size() || std::isnan(v))
    fail(path, fmt::format("data row {}: is not a number", row + 1), names[col], cell);
  return v;
}

TextTable read_text_table(const std::string& path) {
  if (!fs::exists(path)) fail(path, "no such file");
  std::stringstream in(read_all(path));
  TextTable t;
  t.path = path;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    const std::string s = trim(line);
    if (s.empty() || s[0] == '#') continue;
    auto cells = split_cells(line);
    if (t.names.empty()) {
      t.names = std::move(cells);
      continue;
    }
    if (cells.size() != t.names.size())
      fail(path, fmt::format("has {} cells, the header has {}", cells.size(), t.names.size()), "", line, line_no);
    t.rows.push_back(std::move(cells));
  }
  if (t.names.empty()) fail(path, "the file is empty (no header row)");
  if (t.rows.empty()) fail(path, "the file has a header but no data rows");
  return t;
}

std::vector<double> read_npy(const std::string& path) {
  const std::string bytes = read_all(path);
  auto bad = [&](const std::string& why) -> void { fail(path, "is not a 1-D float64 .npy array: " + why); };
  if (bytes.size() < 10 || bytes.compare(0, 6, "\x93NUMPY") != 0) bad("no NumPy magic");
  const int major = static_cast<unsigned char>(bytes[6]);
  const std::size_t len_bytes = major == 1 ? 2 : 4;
  if (major < 1 || major > 3 || bytes.size() < 8 + len_bytes) bad(fmt::format("version {}", major));
  std::size_t header_len = 0;
  for (std::size_t i = 0; i < len_bytes; ++i)
    header_len |= static_cast<std::size_t>(static_cast<unsigned char>(bytes[8 + i])) << (8 * i);
  const std::size_t data = 8 + len_bytes + header_len;
  if (bytes.size() < data) bad("truncated header");
  const std::string header = bytes.substr(8 + len_bytes, header_len);
  if (header.find("'<f8'") == std::string::npos) bad("the dtype is not '<f8'");
  if (header.find("'fortran_order': False") == std::string::npos) bad("not C order");
  const auto shape = header.find("'shape': (");
  if (shape == std::string::npos) bad("no shape");
  const std::size_t count = std::strtoull(header.c_str() + shape + 10, nullptr, 10);
  if (header.find(",)", shape) == std::string::npos) bad("not one-dimensional");
  if (count > (bytes.size() - data) / 8 || bytes.size() - data != 8 * count) bad(fmt::format("{} values announced, {} bytes of data", count, bytes.size() - data));
  static_assert(std::endian::native == std::endian::little, "the .npy reader assumes a little-endian machine");
  std::vector<double> out(count);
  std::memcpy(out.data(), bytes.data() + data, 8 * count);
  return out;
}

namespace {

double max_frequency_of(const std::string& dir) {
  const std::string path = dir + "/summary.json";
  if (!fs::exists(path))
    fail(dir, "has no summary.json: give the results folder of `railnoise run`");
  const auto j = nlohmann::json::parse(read_all(path), nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || !j.contains("run") || !j["run"].contains("max_frequency_Hz") ||
      !j["run"]["max_frequency_Hz"].is_number())
    fail(path, "has no run.max_frequency_Hz (a frequency-domain run has no time history to compare with)",
         "run.max_frequency_Hz");
  return j["run"]["max_frequency_Hz"].get<double>();
}

// time_history/columns.json and its .npy files as a TimeSeries (t_s is the time).
TimeSeries read_npy_history(const std::string& folder) {
  const std::string index_path = folder + "/columns.json";
  const auto j = nlohmann::json::parse(read_all(index_path), nullptr, false);
  if (!j.is_object() || !j.contains("columns") || !j["columns"].is_array())
    fail(index_path, "is not a railnoise columns.json (no \"columns\" list)", "columns");
  TimeSeries s;
  s.path = folder;
  s.format = "NumPy .npy";
  s.time_column = "t_s";
  std::vector<double> t;
  for (const auto& c : j["columns"]) {
    if (!c.contains("name") || !c.contains("file")) fail(index_path, "a column without name or file", "columns");
    auto values = read_npy(folder + "/" + c["file"].get<std::string>());
    if (c["name"] == "t_s") t = std::move(values);
    else {
      s.names.push_back(c["name"].get<std::string>());
      s.columns.push_back(std::move(values));
    }
  }
  if (t.size() < 2) fail(index_path, "has no time column t_s of two samples or more", "t_s");
  for (const auto& c : s.columns)
    if (c.size() != t.size()) fail(index_path, "the columns differ in length from t_s", "t_s");
  s.t0 = t.front();
  s.sampling_rate = static_cast<double>(t.size() - 1) / (t.back() - t.front());
  return s;
}

}  // namespace

RunTimeHistory read_run_time_history(const std::string& dir) {
  if (!fs::is_directory(dir)) fail(dir, "is not a folder: give the results folder of `railnoise run`");
  RunTimeHistory r;
  r.max_frequency_Hz = max_frequency_of(dir);
  if (fs::exists(dir + "/time_history.csv")) {
    r.file = "time_history.csv";
    r.series = read_time_series(dir + "/time_history.csv");
  } else if (fs::exists(dir + "/time_history/columns.json")) {
    r.file = "time_history/columns.json";
    r.series = read_npy_history(dir + "/time_history");
  } else {
    fail(dir, "has neither time_history.csv nor time_history/columns.json (output.time_history_format)");
  }
  return r;
}

std::vector<RunFrfCurve> read_run_frf(const std::string& dir) {
  const std::string path = dir + "/frf.csv";
  if (!fs::exists(path))
    fail(dir, "has no frf.csv: compare an FRF with the results folder of `railnoise frf CASE`");
  const TextTable t = read_text_table(path);
  const std::size_t f = t.required("f_Hz"), point = t.required("point"),
                    abs = t.required("receptance_abs_m_per_N");
  std::vector<RunFrfCurve> curves;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::string& name = t.rows[r][point];
    auto it = std::find_if(curves.begin(), curves.end(), [&](const auto& c) { return c.point == name; });
    if (it == curves.end()) it = curves.insert(curves.end(), RunFrfCurve{name, {}, {}});
    const double fr = t.number(r, f);
    if (!it->f_Hz.empty() && !(fr > it->f_Hz.back()))
      fail(path, fmt::format("data row {}: the frequencies of point {} must increase", r + 1, name), "f_Hz", t.rows[r][f]);
    it->f_Hz.push_back(fr);
    it->receptance_abs.push_back(t.number(r, abs));
  }
  for (const auto& c : curves)
    if (c.f_Hz.size() < 2) fail(path, fmt::format("point {} has fewer than two frequencies", c.point), "point", c.point);
  return curves;
}

std::vector<RunSoundSpectrum> read_run_sound(const std::string& dir) {
  const std::string path = dir + "/sound.csv";
  if (!fs::exists(path))
    fail(dir, "has no sound.csv: compare a pass-by with the results of a run with sound (acoustics section)");
  const TextTable t = read_text_table(path);
  const std::size_t rec = t.required("receiver"), model = t.required("model"), comp = t.required("component"),
                    centre = t.required("band_centre_Hz"), lp = t.required("Lp_dB_re_20uPa");
  std::vector<RunSoundSpectrum> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (t.rows[r][comp] != "total") continue;
    const auto& row = t.rows[r];
    auto it = std::find_if(out.begin(), out.end(), [&](const auto& s) { return s.receiver == row[rec] && s.model == row[model]; });
    if (it == out.end()) it = out.insert(out.end(), RunSoundSpectrum{row[rec], row[model], {}, {}});
    it->band_index.push_back(signal::band_index_containing(signal::BandKind::third_octave, t.number(r, centre)));
    it->lp_db.push_back(t.number(r, lp));
  }
  if (out.empty()) fail(path, "has no row of the component 'total'", "component");
  return out;
}

std::string frf_quantity_name(FrfQuantity q) {
  switch (q) {
    case FrfQuantity::inertance: return "inertance";
    case FrfQuantity::mobility: return "mobility";
    case FrfQuantity::receptance: return "receptance";
  }
  return "";
}

std::string frf_quantity_unit(FrfQuantity q) {
  switch (q) {
    case FrfQuantity::inertance: return "m_per_s2_per_N";
    case FrfQuantity::mobility: return "m_per_s_per_N";
    case FrfQuantity::receptance: return "m_per_N";
  }
  return "";
}

std::optional<FrfQuantity> frf_quantity_from_name(const std::string& name) {
  const std::string n = lower(name);
  auto has = [&](const char* s) { return n.find(s) != std::string::npos; };
  if (has("inertance") || has("accelerance") || has("m_per_s2_per_n") || has("m/s2/n") || has("m/s^2/n"))
    return FrfQuantity::inertance;
  if (has("mobility") || has("m_per_s_per_n") || has("m/s/n")) return FrfQuantity::mobility;
  if (has("receptance") || has("compliance") || has("m_per_n") || has("m/n")) return FrfQuantity::receptance;
  return std::nullopt;
}

MeasuredLayout measured_layout(const std::string& path) {
  const CsvTable t = read_csv(path);
  for (const auto& n : t.names)
    if (is_band_name(n)) return MeasuredLayout::bands;
  for (const auto& n : t.names)
    if (is_frequency_name(n)) return MeasuredLayout::frequency;
  return MeasuredLayout::time_series;
}

}  // namespace railnoise::analysis::compare_detail
