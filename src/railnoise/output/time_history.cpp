// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/output/time_history.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string_view>

#include "railnoise/core/error.hpp"
#include "railnoise/output/npy.hpp"
#include "railnoise/output/results.hpp"

namespace railnoise::output {

const char* const kTimeHistoryNote =
    "railnoise time history: displacements positive downward; rail values at each wheel's contact point; "
    "excitation_drop_m is the rigid-wheel centre drop over the defects";

std::vector<TimeHistoryColumn> time_history_columns(const dynamics::InteractionResult& r) {
  std::vector<TimeHistoryColumn> cols = {{"t_s", "s", &r.t_s}};
  auto add = [&](const std::string& quantity, const std::string& of, const char* unit, const std::vector<double>& v) {
    cols.push_back({fmt::format("{}[{}]", quantity, of), unit, &v});
  };
  for (const auto& w : r.wheels) {
    add("x_wheel_m", w.name, "m", w.x_wheel_m);
    add("x_contact_m", w.name, "m", w.x_contact_m);
    add("excitation_drop_m", w.name, "m", w.drop_m);
    add("contact_force_N", w.name, "N", w.force_N);
    add("wheel_displacement_m", w.name, "m", w.wheel.u);
    add("wheel_velocity_m_per_s", w.name, "m/s", w.wheel.v);
    add("wheel_acceleration_m_per_s2", w.name, "m/s^2", w.wheel.a);
    add("rail_displacement_m", w.name, "m", w.rail.u);
    add("rail_velocity_m_per_s", w.name, "m/s", w.rail.v);
    add("rail_acceleration_m_per_s2", w.name, "m/s^2", w.rail.a);
  }
  for (std::size_t k = 0; k < r.probes.size(); ++k) {
    add("displacement_m", r.probe_names[k], "m", r.probes[k].u);
    add("velocity_m_per_s", r.probe_names[k], "m/s", r.probes[k].v);
    add("acceleration_m_per_s2", r.probe_names[k], "m/s^2", r.probes[k].a);
  }
  for (const auto& c : cols)
    RAILNOISE_ASSERT(c.values->size() == r.t_s.size(), "every time history has the length of the time axis");
  return cols;
}

namespace {

// The longest text of one value: sign, ten digits, point, "e-308".
constexpr std::size_t kMaxValueChars = 18;
constexpr std::size_t kChunkBytes = std::size_t{1} << 20;

// fmt's "{:.10g}": std::to_chars in general format with precision 10 gives the same text (printf's
// %.10g: trailing zeros dropped, a two-digit exponent at least, inf, nan; checked in
// tests/output over random doubles of every magnitude) at about 60 % of fmt's cost (fmt 9).
char* format_value(char* p, double v) {
  const auto [end, error] = std::to_chars(p, p + kMaxValueChars, v, std::chars_format::general, 10);
  RAILNOISE_ASSERT(error == std::errc(), "a value fits in kMaxValueChars characters");
  return end;
}

char* format_row(char* p, const std::vector<const double*>& cols, std::size_t i) {
  for (std::size_t c = 0; c < cols.size(); ++c) {
    if (c) *p++ = ',';
    p = format_value(p, cols[c][i]);
  }
  *p++ = '\n';
  return p;
}

std::string header_lines(const std::vector<TimeHistoryColumn>& cols) {
  std::string out = fmt::format("# {}\n", kTimeHistoryNote);
  for (std::size_t c = 0; c < cols.size(); ++c) out += (c ? "," : "") + cols[c].name;
  return out + '\n';
}

// The CSV text in pieces: sink(std::string_view) gets the header, then about kChunkBytes of rows
// at a time, from one buffer (no text of the whole file is held).
template <class Sink>
void format_csv(const dynamics::InteractionResult& r, Sink&& sink) {
  const auto columns = time_history_columns(r);
  sink(std::string_view(header_lines(columns)));
  std::vector<const double*> cols;
  for (const auto& c : columns) cols.push_back(c.values->data());
  // Room for one more row past kChunkBytes.
  const auto buf = std::make_unique_for_overwrite<char[]>(kChunkBytes + cols.size() * (kMaxValueChars + 1) + 1);
  char* p = buf.get();
  for (std::size_t i = 0; i < r.t_s.size(); ++i) {
    p = format_row(p, cols, i);
    if (static_cast<std::size_t>(p - buf.get()) < kChunkBytes) continue;
    sink(std::string_view(buf.get(), static_cast<std::size_t>(p - buf.get())));
    p = buf.get();
  }
  sink(std::string_view(buf.get(), static_cast<std::size_t>(p - buf.get())));
}

}  // namespace

std::string time_history_csv(const dynamics::InteractionResult& r) {
  std::string out;
  format_csv(r, [&](std::string_view piece) { out += piece; });
  return out;
}

void write_time_history_csv(const std::string& path, const dynamics::InteractionResult& r) {
  AtomicFile f(path);
  format_csv(r, [&](std::string_view piece) { f.write(piece); });
  f.commit();
}

std::string npy_file_name(const std::string& column) {
  std::string out;
  for (std::size_t i = 0; i < column.size(); ++i) {
    const unsigned char ch = static_cast<unsigned char>(column[i]);
    if (std::isalnum(ch) || ch == '_' || ch == '-' || ch == '.') out += static_cast<char>(ch);
    else if (ch == '[') out += '-';
    else if (ch != ']' || i + 1 != column.size()) out += '_';
  }
  // Room for a "-N" suffix and ".npy" within the 255 bytes most file systems allow.
  if (out.size() > 200) out.resize(200);
  return out;
}

namespace {

// npy_file_name(column).npy, or with "-2", "-3", ... when that is taken. Compared without case:
// two columns must not share a file on a case-insensitive file system either.
std::string unique_file(const std::string& column, std::set<std::string>& taken) {
  const std::string base = npy_file_name(column);
  for (int n = 1;; ++n) {
    std::string name = n == 1 ? base + ".npy" : fmt::format("{}-{}.npy", base, n);
    std::string folded = name;
    std::transform(folded.begin(), folded.end(), folded.begin(), [](unsigned char c) { return std::tolower(c); });
    if (taken.insert(folded).second) return name;
  }
}

}  // namespace

std::vector<std::string> write_time_history_npy(const std::string& folder, const dynamics::InteractionResult& r) {
  const auto columns = time_history_columns(r);
  std::vector<std::string> files;
  std::set<std::string> taken = {"columns.json"};
  nlohmann::json listed = nlohmann::json::array();
  for (const auto& c : columns) {
    files.push_back(unique_file(c.name, taken));
    write_npy(folder + "/" + files.back(), *c.values);
    listed.push_back({{"name", c.name}, {"file", files.back()}, {"unit", c.unit}});
  }
  const nlohmann::json index = {
      {"note", kTimeHistoryNote},
      {"format", "one NumPy .npy file (version 1.0) per column: a 1-D array of little-endian float64 ('<f8')"},
      {"rows", r.t_s.size()},
      {"columns", listed}};
  write_file_atomic(folder + "/columns.json", index.dump(2) + "\n");
  files.push_back("columns.json");
  return files;
}

}  // namespace railnoise::output
