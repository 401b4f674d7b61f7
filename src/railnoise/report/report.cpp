// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/report/report.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "railnoise/core/error.hpp"
#include "railnoise/output/results.hpp"
#include "railnoise/report/sections.hpp"

namespace railnoise::report {

namespace fs = std::filesystem;
using json = nlohmann::json;

json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError(fmt::format("{}: cannot be read", path));
  json j = json::parse(in, nullptr, false);
  if (j.is_discarded()) throw IoError(fmt::format("{}: not valid JSON", path));
  return j;
}

bool exists(const std::string& path) { return fs::exists(path); }

std::string caption_of(const TextTable& t) {
  std::string out;
  for (const auto& c : t.comments) out += (out.empty() ? "" : "\n") + c;
  return out;
}

std::string fmt_number(double v, int digits) {
  if (std::isfinite(v) && v == std::round(v) && std::abs(v) < 1e9) return fmt::format("{:.0f}", v);
  if (std::isfinite(v) && std::abs(v) >= 1e-3 && std::abs(v) < 1e6) {
    const int decimals = std::max(0, digits - 1 - static_cast<int>(std::floor(std::log10(std::abs(v)))));
    return fmt::format("{:.{}f}", v, decimals);
  }
  return fmt::format("{:.{}g}", v, digits);
}

json band_records(const TextTable& t, const std::vector<std::pair<std::string, std::string>>& series,
                  const std::string& centre_column) {
  const int centre = t.require(centre_column);
  json values = json::array();
  for (const auto& [column, name] : series) {
    const int c = t.require(column);
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      const auto x = t.number(r, centre);
      const auto y = t.number(r, c);
      if (x) values.push_back({{"x", *x}, {"y", y ? json(*y) : json(nullptr)}, {"s", name}});
    }
  }
  return values;
}

namespace {

std::vector<std::string> folder_files(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    const auto name = e.path().filename().string();
    if (name != "report.html" && name.find(".tmp") == std::string::npos) files.push_back(name + (e.is_directory() ? "/" : ""));
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::string> warnings_of(const json& summary) {
  std::vector<std::string> out;
  for (const char* key : {"warnings", "notes"})
    if (summary.contains(key) && summary[key].is_array())
      for (const auto& w : summary[key]) out.push_back(w.is_string() ? w.get<std::string>() : w.dump());
  if (summary.contains("sound") && summary["sound"].contains("warnings"))
    for (const auto& w : summary["sound"]["warnings"]) out.push_back(w.is_string() ? w.get<std::string>() : w.dump());
  return out;
}

}  // namespace

Page build_page(const std::string& dir_in, const ReportOptions& o) {
  const std::string dir = dir_in.size() > 1 && dir_in.back() == '/' ? dir_in.substr(0, dir_in.size() - 1) : dir_in;
  if (!fs::is_directory(dir)) throw IoError(fmt::format("{}: not a folder (railnoise report takes a results folder)", dir));
  Page page;
  page.files = folder_files(dir);
  const std::string name = fs::path(dir).filename().string();
  auto titled = [&](const std::string& kind, const std::string& what) {
    page.title = fmt::format("railnoise report: {}", what.empty() ? name : what);
    // The folder's name only: a folder written inside a staging folder (a speed of a study) would
    // otherwise show the staging path.
    page.subtitle = kind + " · " + fs::path(o.label.empty() ? dir : o.label).filename().string();
  };
  if (exists(dir + "/speed_study.csv")) {
    titled("speed study", name);
    page.sections = speed_study_sections(dir);
  } else if (exists(dir + "/sweep.csv")) {
    titled("sweep", name);
    page.sections = sweep_sections(dir);
  } else if (exists(dir + "/compare.json")) {
    const json j = read_json(dir + "/compare.json");
    titled("comparison with measurements (" + j.value("kind", "") + ")", name);
    page.warnings = warnings_of(j);
    page.sections = compare_sections(dir, j);
  } else if (exists(dir + "/frf_summary.json")) {
    const json j = read_json(dir + "/frf_summary.json");
    titled("hammer test (railnoise frf)", j.value("case", name));
    page.warnings = warnings_of(j);
    page.sections = frf_sections(dir, j);
  } else if (exists(dir + "/bands.csv") && exists(dir + "/levels.csv")) {
    const json j = exists(dir + "/summary.json") ? read_json(dir + "/summary.json") : json::object();
    titled("analysis of measured data (railnoise analyze)", name);
    page.warnings = warnings_of(j);
    page.sections = analysis_sections(dir, j);
  } else if (exists(dir + "/summary.json")) {
    const json j = read_json(dir + "/summary.json");
    titled("run", j.value("case", name));
    page.warnings = warnings_of(j);
    page.sections = run_sections(dir, j, o);
  } else {
    throw IoError(fmt::format("{}: not a railnoise results folder (no summary.json, speed_study.csv, sweep.csv, "
                              "compare.json, frf_summary.json or bands.csv)",
                              dir));
  }
  return page;
}

Report write_report(const std::string& dir, const ReportOptions& o) {
  Page page = build_page(dir, o);
  Report r;
  r.path = (fs::path(dir) / "report.html").string();
  r.kind = page.subtitle.substr(0, page.subtitle.find(" · "));
  for (const auto& s : page.sections)
    for (const auto& p : s.plots) {
      r.plots.push_back(p.id);
      r.lowpass_used = r.lowpass_used || p.lowpassed;
    }
  const std::string html = render_page(std::move(page));
  r.bytes = html.size();
  output::write_file_atomic(r.path, html);
  return r;
}

}  // namespace railnoise::report
