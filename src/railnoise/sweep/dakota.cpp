// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/sweep/dakota.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>

#include "railnoise/config/keys.hpp"
#include "railnoise/config/units.hpp"
#include "railnoise/output/results.hpp"
#include "railnoise/sweep/runner.hpp"

namespace railnoise::sweep {

namespace {

[[noreturn]] void bad(const std::string& file, int line, const std::string& key, const std::string& value,
                      const std::string& rule) {
  throw InputError(Diagnostic{file, line, 0, key, value, rule});
}

// The lines as (value, label) pairs: "value label" (standard) or "{ label = value }" (APREPRO).
std::vector<std::pair<std::string, std::string>> tokens(const std::string& text, const std::string& file) {
  static const std::regex aprepro(R"(^\s*\{\s*(\S+)\s*=\s*(.*?)\s*\}\s*$)");
  static const std::regex standard(R"(^\s*(\S+)\s+(\S+)\s*$)");
  std::vector<std::pair<std::string, std::string>> out;
  std::istringstream in(text);
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::smatch m;
    if (std::regex_match(line, m, aprepro)) {
      std::string v = m[2];
      if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);
      out.emplace_back(v, m[1]);
    } else if (std::regex_match(line, m, standard)) {
      out.emplace_back(m[1], m[2]);
    } else {
      bad(file, n, "", line, "not a line of a Dakota parameters file (\"value descriptor\" or \"{ name = value }\")");
    }
  }
  return out;
}

std::size_t count_of(const std::pair<std::string, std::string>& t, const std::string& file) {
  try {
    return static_cast<std::size_t>(std::stoul(t.first));
  } catch (const std::exception&) {
    bad(file, 0, t.second, t.first, "expected a count");
  }
}

// The label of a counted section: "variables" / "DAKOTA_VARS", "functions" / "DAKOTA_FNS".
bool is_header(const std::string& label, const char* standard, const char* aprepro) {
  return label == standard || label == aprepro;
}

}  // namespace

DakotaParameters read_dakota_parameters(const std::string& text, const std::string& file) {
  const auto t = tokens(text, file);
  DakotaParameters p;
  std::size_t i = 0;
  auto section = [&](const char* standard, const char* aprepro) -> std::size_t {
    if (i >= t.size() || !is_header(t[i].second, standard, aprepro))
      bad(file, 0, standard, i < t.size() ? t[i].second : "end of file",
          fmt::format("expected the \"{}\" count of a Dakota parameters file", standard));
    const std::size_t n = count_of(t[i++], file);
    if (i + n > t.size()) bad(file, 0, standard, fmt::format("{}", n), "the file ends inside this section");
    return n;
  };
  for (std::size_t n = section("variables", "DAKOTA_VARS"), k = 0; k < n; ++k, ++i)
    p.variables.emplace_back(t[i].second, t[i].first);
  for (std::size_t n = section("functions", "DAKOTA_FNS"), k = 0; k < n; ++k, ++i) {
    const std::string& label = t[i].second;
    const auto colon = label.find(':');
    int asv = 0;
    try {
      asv = std::stoi(t[i].first);
    } catch (const std::exception&) {
      bad(file, 0, label, t[i].first, "an active set value is a whole number");
    }
    p.functions.emplace_back(colon == std::string::npos ? label : label.substr(colon + 1), asv);
  }
  for (; i < t.size(); ++i)
    if (is_header(t[i].second, "eval_id", "DAKOTA_EVAL_ID")) p.eval_id = t[i].first;
  if (p.eval_id.empty()) bad(file, 0, "eval_id", "", "the parameters file names no evaluation (eval_id)");
  return p;
}

namespace {

// The point of an evaluation: each variable through its [dakota.variables] entry.
Point dakota_point(const Study& s, const DakotaParameters& p, const std::string& file) {
  const DakotaMap& map = *s.dakota;
  Point pt;
  pt.id = "dakota_" + std::regex_replace(p.eval_id, std::regex("[^A-Za-z0-9_.-]"), "_");
  for (const auto& [descriptor, value] : p.variables) {
    const auto it = map.variables.find(descriptor);
    if (it == map.variables.end())
      bad(file, 0, descriptor, value, fmt::format("Dakota variable {} is not mapped in {} [dakota.variables]",
                                                  descriptor, s.file));
    const auto& var = it->second;
    const bool number = std::regex_match(value, std::regex(R"([-+]?[0-9.]+([eE][-+]?[0-9]+)?)"));
    std::string literal = number ? (var.unit.empty() ? value : fmt::format("\"{} {}\"", value, var.unit))
                                 : fmt::format("\"{}\"", value);
    std::optional<double> si;
    if (number) {
      std::string error;
      const auto q = units::parse_quantity(value + (var.unit.empty() ? "" : " " + var.unit), &error);
      if (q) si = q->value_in_si;
    }
    pt.inputs.push_back(Assignment{var.key, Value{literal, number ? value + (var.unit.empty() ? "" : " " + var.unit) : value, si}});
  }
  for (const auto& [descriptor, var] : map.variables)
    if (std::none_of(p.variables.begin(), p.variables.end(), [&](const auto& v) { return v.first == descriptor; }))
      bad(s.file, 0, "dakota.variables." + descriptor, var.key,
          fmt::format("Dakota's parameters file {} has no variable {}", file, descriptor));
  return pt;
}

std::string results_text(const Study& s, const DakotaParameters& p, const Figures& figures,
                         std::vector<std::pair<std::string, double>>& written, const std::string& file) {
  std::string out;
  for (const auto& [descriptor, asv] : p.functions) {
    if (asv & 6)
      bad(file, 0, descriptor, fmt::format("{}", asv), "railnoise gives function values only: let Dakota estimate "
                                                       "gradients and Hessians (numerical_gradients)");
    const auto it = s.dakota->responses.find(descriptor);
    if (it == s.dakota->responses.end())
      bad(file, 0, descriptor, "", fmt::format("Dakota response {} is not mapped in {} [dakota.responses]", descriptor,
                                               s.file));
    if (!(asv & 1)) continue;
    const auto f = std::find_if(figures.begin(), figures.end(), [&](const auto& x) { return x.first == it->second; });
    if (f == figures.end()) {
      std::vector<std::string> names;
      for (const auto& x : figures) names.push_back(x.first);
      bad(s.file, 0, "dakota.responses." + descriptor, it->second,
          fmt::format("the run has no such figure; it has: {}", fmt::join(names, ", ")));
    }
    out += fmt::format("{:.17e} {}\n", f->second, descriptor);
    written.emplace_back(descriptor, f->second);
  }
  return out;
}

}  // namespace

DakotaEvaluation run_dakota_evaluation(const Study& s, const std::string& parameters_file,
                                       const std::string& results_file, const std::string& dir) {
  if (!s.dakota) throw InputError(Diagnostic{s.file, 0, 0, "dakota", "", "the study has no [dakota] table"});
  std::ifstream in(parameters_file, std::ios::binary);
  if (!in) throw InputError(Diagnostic{parameters_file, 0, 0, "", "", "cannot read Dakota's parameters file"});
  std::stringstream ss;
  ss << in.rdbuf();
  const DakotaParameters p = read_dakota_parameters(ss.str(), parameters_file);
  const Point pt = dakota_point(s, p, parameters_file);
  check_points(s, {pt});
  const PointOutcome o = run_point(s, pt, dir);
  (void)o;
  DakotaEvaluation e{p.eval_id, pt.describe(), {}};
  const std::string text = results_text(s, p, point_figures(dir, pt), e.responses, parameters_file);
  output::write_file_atomic(results_file, text);
  return e;
}

}  // namespace railnoise::sweep
