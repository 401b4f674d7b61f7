// SPDX-License-Identifier: GPL-3.0-or-later
// Reading a study file: every problem is collected with its file, line, key, value and rule.
#include "railnoise/sweep/study.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "railnoise/config/case_io.hpp"
#include "railnoise/config/keys.hpp"
#include "railnoise/config/units.hpp"

namespace railnoise::sweep {

namespace fs = std::filesystem;
using config::KeyInfo;

namespace {

// The value as TOML text (the form --set takes; floats round-trip).
std::string toml_literal(const toml::node& n) {
  std::ostringstream s;
  n.visit([&](auto&& x) { s << toml::toml_formatter{x, toml::format_flags::none}; });
  return s.str();
}

// The value as a user reads it in a table: a string's text, a number's shortest form.
std::string label_of(const toml::node& n) {
  if (auto s = n.value<std::string>()) return *s;
  if (n.is_integer()) return fmt::format("{}", *n.value<std::int64_t>());
  if (n.is_floating_point()) return fmt::format("{}", *n.value<double>());
  return toml_literal(n);
}

// "not a key of the case format; did you mean run.speed?"
std::string unknown_case_key(const std::string& key) {
  std::vector<std::string> names;
  for (const auto& k : config::case_keys()) names.push_back(k.key);
  const std::string near = config::closest_match(config::key_pattern(key), names);
  return "not a key of the case format" + (near.empty() ? std::string(" (railnoise case-format lists them)")
                                                        : fmt::format("; did you mean {}?", near));
}

class Reader {
 public:
  Reader(std::string file, std::vector<std::string> case_folders)
      : file_(std::move(file)), folders_(std::move(case_folders)) {}

  Study read(const std::string& text);

 private:
  void problem(const toml::node* n, const std::string& key, const std::string& rule) {
    const int line = n ? static_cast<int>(n->source().begin.line) : 0;
    const int col = n ? static_cast<int>(n->source().begin.column) : 0;
    problems_.push_back(Diagnostic{file_, line, col, key, n ? label_of(*n) : std::string(), rule});
  }
  void unknown_keys(const toml::table& t, const std::string& prefix, const std::vector<std::string>& known);
  std::optional<std::string> text(const toml::table& t, const std::string& prefix, const char* key);
  std::optional<std::int64_t> integer(const toml::table& t, const std::string& prefix, const char* key,
                                      std::int64_t lo, std::int64_t hi);

  void read_case(const toml::table& root, Study& s);
  void add_point_output_defaults(Study& s);
  void read_fixed(const toml::table& t, const std::string& prefix, Study& s);
  void read_varied(const toml::table& t, const std::string& where, Study& s);
  void read_values(const toml::table& t, const std::string& where, const KeyInfo& info, Varied& v);
  void read_steps(const toml::table& t, const std::string& where, const KeyInfo& info, Varied& v);
  void read_range(const toml::table& t, const std::string& where, const KeyInfo& info, Varied& v);
  std::optional<double> si_value(const toml::node& n, const std::string& where, const KeyInfo& info);
  void read_sampling(const toml::table& root, Study& s);
  void read_monte_carlo(const toml::table& root, Study& s);
  void read_fits(const toml::table& root, Study& s);
  void read_dakota(const toml::table& root, Study& s);
  void check_together(const toml::table& root, Study& s);

  std::string file_;
  std::vector<std::string> folders_;
  std::vector<Diagnostic> problems_;
};

void Reader::unknown_keys(const toml::table& t, const std::string& prefix, const std::vector<std::string>& known) {
  for (auto&& [k, v] : t) {
    const std::string key(k.str());
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    const std::string near = config::closest_match(key, known);
    problem(&v, prefix + key,
            near.empty() ? fmt::format("unknown key (known: {})", fmt::join(known, ", "))
                         : fmt::format("unknown key; did you mean {}?", near));
  }
}

std::optional<std::string> Reader::text(const toml::table& t, const std::string& prefix, const char* key) {
  const toml::node* n = t.get(key);
  if (!n) return std::nullopt;
  if (auto s = n->value<std::string>()) return *s;
  problem(n, prefix + key, "must be a string");
  return std::nullopt;
}

std::optional<std::int64_t> Reader::integer(const toml::table& t, const std::string& prefix, const char* key,
                                            std::int64_t lo, std::int64_t hi) {
  const toml::node* n = t.get(key);
  if (!n) return std::nullopt;
  if (!n->is_integer()) {
    problem(n, prefix + key, "must be a whole number");
    return std::nullopt;
  }
  const auto v = *n->value<std::int64_t>();
  if (v < lo || v > hi) {
    problem(n, prefix + key, fmt::format("must be in [{}, {}]", lo, hi));
    return std::nullopt;
  }
  return v;
}

// The points of a sweep write their tables and summaries but not the large extras of a run
// (report.html, the VTK animation, the WAV: about 7 MB a point, 700 MB for 100 points). The
// sweep's own folder has the study's report; the study's [set] or the base case can ask for them
// (output.report = true, ...), and the keys left at these values are listed in
// Study::point_output_defaults (the sweep says so).
void Reader::add_point_output_defaults(Study& s) {
  static const std::pair<const char*, const char*> kDefaults[] = {
      {"output.report", "false"}, {"output.vtk", "\"none\""}, {"output.passby_wav", "false"}};
  if (s.case_file.empty()) return;
  std::map<std::string, config::SourceLocation> set_in_case;
  try {
    set_in_case = config::read_case_file(s.case_file, {}).sources;
  } catch (const std::exception&) {
    return;  // the base case's own problems are reported when its points are checked
  }
  auto named = [](const std::vector<std::string>& list, const std::string& key) {
    return std::any_of(list.begin(), list.end(), [&](const std::string& o) { return o.rfind(key + "=", 0) == 0; });
  };
  for (const auto& [key, value] : kDefaults) {
    const bool varied = std::any_of(s.varied.begin(), s.varied.end(), [&](const auto& v) { return v.key == key; });
    if (varied || named(s.fixed, key) || set_in_case.count(key)) continue;
    s.fixed.insert(s.fixed.begin(), std::string(key) + "=" + value);
    s.point_output_defaults.push_back(key);
  }
}

void Reader::read_case(const toml::table& root, Study& s) {
  const auto c = text(root, "", "case");
  if (!c) {
    if (!root.get("case"))
      problems_.push_back(Diagnostic{file_, 0, 0, "case", "", "missing: the base case, a file or a bundled name "
                                                              "(e.g. case = \"wheel_flat_150kmh\")"});
    return;
  }
  s.case_argument = *c;
  std::vector<std::string> folders;
  if (!file_.empty()) folders.push_back(fs::path(file_).parent_path().string());
  folders.insert(folders.end(), folders_.begin(), folders_.end());
  const fs::path beside = fs::path(file_).parent_path() / *c;
  try {
    s.case_file = fs::is_regular_file(beside) ? beside.string() : config::find_case_file(*c, folders);
  } catch (const InputError& e) {
    problem(root.get("case"), "case", e.diagnostics().front().rule);
  }
}

// [set]: "key" = value, or nested tables of keys (flattened to dotted keys).
void Reader::read_fixed(const toml::table& t, const std::string& prefix, Study& s) {
  for (auto&& [k, v] : t) {
    const std::string key = prefix + std::string(k.str());
    if (auto* sub = v.as_table(); sub && !sub->is_inline()) {
      read_fixed(*sub, key + ".", s);
      continue;
    }
    if (!config::find_case_key(key)) {
      problem(&v, "set." + key, unknown_case_key(key));
      continue;
    }
    s.fixed.push_back(key + "=" + toml_literal(v));
  }
}

std::optional<double> Reader::si_value(const toml::node& n, const std::string& where, const KeyInfo& info) {
  using K = KeyInfo::Kind;
  if (info.kind == K::integer) {
    if (!n.is_integer()) problem(&n, where, fmt::format("{} takes whole numbers", info.key));
    return n.is_integer() ? std::optional<double>(static_cast<double>(*n.value<std::int64_t>())) : std::nullopt;
  }
  if (info.kind != K::quantity && info.kind != K::optional_quantity) return std::nullopt;
  if (n.is_number()) return *n.value<double>();
  const auto s = n.value<std::string>();
  if (!s) {
    problem(&n, where, fmt::format("{} takes a number or a quantity with its unit", info.key));
    return std::nullopt;
  }
  if (*s == "auto" && info.kind == K::optional_quantity) return std::nullopt;
  std::string error;
  const auto v = units::parse_as(*s, info.dimension, &error);
  if (!v) problem(&n, where, error);
  return v;
}

void Reader::read_values(const toml::table& t, const std::string& where, const KeyInfo& info, Varied& v) {
  const toml::array* values = t.get_as<toml::array>("values");
  if (!values || values->empty()) {
    problem(t.get("values"), where + ".values", "must be a non-empty array of the key's values");
    return;
  }
  const toml::array* labels = t.get_as<toml::array>("labels");
  if (t.get("labels") && (!labels || labels->size() != values->size()))
    problem(t.get("labels"), where + ".labels", fmt::format("must be an array of {} strings, one per value",
                                                            values->size()));
  for (std::size_t i = 0; i < values->size(); ++i) {
    const toml::node& n = *values->get(i);
    Value x{toml_literal(n), label_of(n), si_value(n, where + ".values", info)};
    if (labels && labels->size() == values->size()) {
      if (auto l = labels->get(i)->value<std::string>()) x.label = *l;
      else problem(labels->get(i), where + ".labels", "must be strings");
    }
    v.values.push_back(std::move(x));
  }
}

// from, to, count (and spacing = linear | log): evenly spaced values in SI.
void Reader::read_steps(const toml::table& t, const std::string& where, const KeyInfo& info, Varied& v) {
  const auto* from = t.get("from");
  const auto* to = t.get("to");
  const auto count = integer(t, where + ".", "count", 2, 100000);
  if (!from || !to || !count) {
    if (!from || !to) problem(from ? from : to, where, "from and to go together (with count)");
    else if (!t.get("count")) problem(nullptr, where + ".count", "from and to need count (2 or more values)");
    return;
  }
  const auto a = si_value(*from, where + ".from", info), b = si_value(*to, where + ".to", info);
  const std::string spacing = text(t, where + ".", "spacing").value_or("linear");
  if (spacing != "linear" && spacing != "log")
    problem(t.get("spacing"), where + ".spacing", "must be linear or log");
  if (!a || !b) return;
  if (spacing == "log" && (*a <= 0 || *b <= 0)) problem(from, where + ".from", "log spacing needs from, to > 0");
  const std::string unit = units::si_unit_name(info.dimension);
  for (std::int64_t i = 0; i < *count; ++i) {
    const double f = static_cast<double>(i) / static_cast<double>(*count - 1);
    double x = spacing == "log" ? *a * std::pow(*b / *a, f) : *a + (*b - *a) * f;
    x = std::stod(fmt::format("{:.15g}", x));  // 0.04, not 0.039999999999999994: the table reads as typed
    if (info.kind == KeyInfo::Kind::integer) x = std::round(x);
    const std::string lit = info.kind == KeyInfo::Kind::integer ? fmt::format("{}", static_cast<std::int64_t>(x))
                            : unit.empty()                      ? fmt::format("{}", x)
                                                                : fmt::format("\"{} {}\"", x, unit);
    v.values.push_back(Value{lit, lit.front() == '"' ? lit.substr(1, lit.size() - 2) : lit, x});
  }
}

// min, max (distribution = uniform | log_uniform): the range sampled by latin_hypercube / random.
void Reader::read_range(const toml::table& t, const std::string& where, const KeyInfo& info, Varied& v) {
  const auto a = si_value(*t.get("min"), where + ".min", info);
  const toml::node* mx = t.get("max");
  if (!mx) {
    problem(t.get("min"), where + ".max", "min needs max");
    return;
  }
  const auto b = si_value(*mx, where + ".max", info);
  const std::string dist = text(t, where + ".", "distribution").value_or("uniform");
  if (dist != "uniform" && dist != "log_uniform")
    problem(t.get("distribution"), where + ".distribution", "must be uniform or log_uniform");
  if (!a || !b) return;
  if (!(*a < *b)) problem(mx, where + ".max", "must be greater than min");
  if (dist == "log_uniform" && *a <= 0) problem(t.get("min"), where + ".min", "log_uniform needs min > 0");
  v.range = Varied::Range{*a, *b, units::si_unit_name(info.dimension), dist == "log_uniform",
                          info.kind == KeyInfo::Kind::integer};
}

void Reader::read_varied(const toml::table& t, const std::string& where, Study& s) {
  unknown_keys(t, where + ".", {"key", "values", "labels", "from", "to", "count", "spacing", "min", "max",
                                "distribution"});
  const auto key = text(t, where + ".", "key");
  if (!key) {
    if (!t.get("key")) problem(nullptr, where + ".key", "missing: the case key to vary, e.g. key = \"run.speed\"");
    return;
  }
  const auto info = config::find_case_key(*key);
  if (!info) {
    problem(t.get("key"), where + ".key", unknown_case_key(*key));
    return;
  }
  Varied v;
  v.key = *key;
  v.line = static_cast<int>(t.source().begin.line);
  const int forms = (t.get("values") ? 1 : 0) + (t.get("from") || t.get("to") ? 1 : 0) + (t.get("min") ? 1 : 0);
  if (forms != 1) {
    problem(t.get("key"), where, "give one of: values = [...]; from, to and count; min and max (for sampling)");
    return;
  }
  const bool numeric = info->kind == KeyInfo::Kind::quantity || info->kind == KeyInfo::Kind::optional_quantity ||
                       info->kind == KeyInfo::Kind::integer;
  if (!numeric && !t.get("values")) {
    problem(t.get("key"), where, fmt::format("{} is not a number: give its values = [...]", *key));
    return;
  }
  if (t.get("values")) read_values(t, where, *info, v);
  else if (t.get("from") || t.get("to")) read_steps(t, where, *info, v);
  else read_range(t, where, *info, v);
  s.varied.push_back(std::move(v));
}

void Reader::read_sampling(const toml::table& root, Study& s) {
  const toml::table* t = root.get_as<toml::table>("sampling");
  if (!t) return;
  unknown_keys(*t, "sampling.", {"method", "samples", "seed"});
  s.sampling_given = true;
  s.method = text(*t, "sampling.", "method").value_or("grid");
  if (s.method != "grid" && s.method != "zip" && s.method != "latin_hypercube" && s.method != "random")
    problem(t->get("method"), "sampling.method", "must be grid, zip, latin_hypercube or random");
  s.samples = static_cast<int>(integer(*t, "sampling.", "samples", 1, 1000000).value_or(0));
  s.seed = static_cast<std::uint64_t>(integer(*t, "sampling.", "seed", 0, INT64_MAX).value_or(1));
  if (t->get("samples") && (s.method == "grid" || s.method == "zip"))
    problem(t->get("samples"), "sampling.samples", fmt::format("sampling.method = {} takes every value: samples "
                                                               "is for latin_hypercube and random", s.method));
}

void Reader::read_monte_carlo(const toml::table& root, Study& s) {
  const toml::table* t = root.get_as<toml::table>("monte_carlo");
  if (!t) return;
  unknown_keys(*t, "monte_carlo.", {"key", "realisations", "first_seed", "confidence"});
  MonteCarlo mc;
  mc.key = text(*t, "monte_carlo.", "key").value_or(mc.key);
  const auto info = config::find_case_key(mc.key);
  if (!info || info->kind != KeyInfo::Kind::integer)
    problem(t->get("key"), "monte_carlo.key", "must be a whole-number key of the case (a seed), e.g. "
                                              "track.roughness_seed");
  mc.realisations = static_cast<int>(integer(*t, "monte_carlo.", "realisations", 2, 100000).value_or(0));
  if (!t->get("realisations")) problem(nullptr, "monte_carlo.realisations", "missing: how many seeds (2 or more)");
  mc.first_seed = integer(*t, "monte_carlo.", "first_seed", 0, 2000000000).value_or(1);
  if (const toml::node* c = t->get("confidence")) {
    const auto v = c->value<double>();
    if (!v || !(*v > 0 && *v < 1)) problem(c, "monte_carlo.confidence", "must be a number in (0, 1), e.g. 0.95");
    else mc.confidence = *v;
  }
  s.monte_carlo = mc;
}

void Reader::read_fits(const toml::table& root, Study& s) {
  const toml::node* n = root.get("fit");
  if (!n) return;
  const toml::array* a = n->as_array();
  if (!a) {
    problem(n, "fit", "must be an array of tables: [[fit]]");
    return;
  }
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::string where = fmt::format("fit[{}]", i);
    const toml::table* t = a->get(i)->as_table();
    if (!t) {
      problem(a->get(i), where, "must be a table: [[fit]] parameter = \"run.speed\"");
      continue;
    }
    unknown_keys(*t, where + ".", {"parameter", "unit"});
    FitRequest f;
    f.parameter = text(*t, where + ".", "parameter").value_or("");
    if (f.parameter.empty()) problem(t->get("parameter"), where + ".parameter", "missing: a varied key");
    f.unit = text(*t, where + ".", "unit").value_or("");
    if (!f.unit.empty()) {
      std::string error;
      const auto q = units::parse_quantity("1 " + f.unit, &error);
      if (!q) problem(t->get("unit"), where + ".unit", error);
      else f.unit_scale = q->value_in_si;
    }
    s.fits.push_back(f);
  }
}

void Reader::read_dakota(const toml::table& root, Study& s) {
  const toml::table* t = root.get_as<toml::table>("dakota");
  if (!t) return;
  unknown_keys(*t, "dakota.", {"variables", "responses"});
  DakotaMap d;
  if (const auto* vars = t->get_as<toml::table>("variables"))
    for (auto&& [k, v] : *vars) {
      const std::string where = "dakota.variables." + std::string(k.str());
      const toml::table* vt = v.as_table();
      const auto key = vt ? text(*vt, where + ".", "key") : std::nullopt;
      if (!key || !config::find_case_key(*key)) {
        problem(&v, where, "must be { key = \"<case key>\", unit = \"<unit of Dakota's value>\" }");
        continue;
      }
      unknown_keys(*vt, where + ".", {"key", "unit"});
      d.variables[std::string(k.str())] = DakotaMap::Variable{*key, text(*vt, where + ".", "unit").value_or("")};
    }
  if (const auto* res = t->get_as<toml::table>("responses"))
    for (auto&& [k, v] : *res) {
      if (auto f = v.value<std::string>()) d.responses[std::string(k.str())] = *f;
      else problem(&v, "dakota.responses." + std::string(k.str()), "must be a figure name (a column of sweep.csv)");
    }
  if (d.variables.empty()) problem(t, "dakota.variables", "needs at least one descriptor = { key = ... }");
  if (d.responses.empty()) problem(t, "dakota.responses", "needs at least one descriptor = \"<figure>\"");
  s.dakota = std::move(d);
}

// Rules across tables: one form of vary per method, keys varied once and not also fixed, fits of
// numeric varied keys.
void Reader::check_together(const toml::table& root, Study& s) {
  std::set<std::string> seen;
  for (const auto& v : s.varied) {
    if (!seen.insert(v.key).second)
      problems_.push_back(Diagnostic{file_, v.line, 0, v.key, "", "varied twice: one [[vary]] per key"});
    for (const auto& f : s.fixed)
      if (f.substr(0, f.find('=')) == v.key)
        problems_.push_back(Diagnostic{file_, v.line, 0, v.key, "", "both varied and in [set]: remove one"});
    const bool sampled = s.method == "latin_hypercube" || s.method == "random";
    if (sampled && !v.range)
      problems_.push_back(Diagnostic{file_, v.line, 0, v.key, "",
                                     fmt::format("sampling.method = {} samples ranges: give min and max", s.method)});
    if (!sampled && v.range)
      problems_.push_back(Diagnostic{file_, v.line, 0, v.key, "",
                                     "min and max are sampled by sampling.method = latin_hypercube or random; "
                                     "for a grid give values or from/to/count"});
  }
  if (s.method == "zip")
    for (const auto& v : s.varied)
      if (v.values.size() != s.varied.front().values.size())
        problems_.push_back(Diagnostic{file_, v.line, 0, v.key, "",
                                       fmt::format("sampling.method = zip pairs the i-th values: {} has {} values, "
                                                   "{} has {}", v.key, v.values.size(), s.varied.front().key,
                                                   s.varied.front().values.size())});
  if ((s.method == "latin_hypercube" || s.method == "random") && s.samples == 0)
    problem(root.get("sampling"), "sampling.samples", "missing: how many points to sample");
  if (s.monte_carlo && seen.count(s.monte_carlo->key))
    problem(root.get("monte_carlo"), "monte_carlo.key", "is also varied: the seeds are the Monte-Carlo's");
  if (!root.get("vary") && !s.monte_carlo && !s.dakota)
    problems_.push_back(Diagnostic{file_, 0, 0, "vary", "", "nothing varies: add [[vary]] or [monte_carlo]"});
  for (const auto& f : s.fits)
    if (!f.parameter.empty() && !seen.count(f.parameter))
      problem(nullptr, "fit.parameter", fmt::format("{} is not varied (varied: {})", f.parameter,
                                                    fmt::join(seen, ", ")));
}

Study Reader::read(const std::string& text) {
  toml::table root;
  try {
    root = toml::parse(text, std::string_view(file_));
  } catch (const toml::parse_error& e) {
    throw InputError(Diagnostic{file_, static_cast<int>(e.source().begin.line),
                                static_cast<int>(e.source().begin.column), "", "",
                                fmt::format("not valid TOML: {}", e.description())});
  }
  unknown_keys(root, "", {"name", "description", "case", "directory", "set", "vary", "sampling", "monte_carlo",
                          "fit", "dakota"});
  Study s;
  s.file = file_;
  s.name = this->text(root, "", "name").value_or(fs::path(file_).stem().string());
  s.description = this->text(root, "", "description").value_or("");
  s.output_directory = this->text(root, "", "directory").value_or("");
  read_case(root, s);
  if (const auto* set = root.get_as<toml::table>("set")) read_fixed(*set, "", s);
  if (const toml::node* vary = root.get("vary")) {
    const toml::array* a = vary->as_array();
    if (!a) problem(vary, "vary", "must be an array of tables: [[vary]]");
    for (std::size_t i = 0; a && i < a->size(); ++i) {
      if (const auto* t = a->get(i)->as_table()) read_varied(*t, fmt::format("vary[{}]", i), s);
      else problem(a->get(i), fmt::format("vary[{}]", i), "must be a table");
    }
  }
  read_sampling(root, s);
  read_monte_carlo(root, s);
  read_fits(root, s);
  read_dakota(root, s);
  add_point_output_defaults(s);
  check_together(root, s);
  if (!problems_.empty()) throw InputError(problems_);
  return s;
}

}  // namespace

Study read_study_text(const std::string& text, const std::string& file, const std::vector<std::string>& folders) {
  return Reader(file, folders).read(text);
}

std::vector<std::string> unused_study_tables(const Study& s, bool dakota) {
  std::vector<std::string> out;
  if (!dakota) {
    if (s.dakota)
      out.push_back(fmt::format("{}: [dakota] is used by railnoise dakota only; railnoise sweep runs the points of "
                                "[[vary]] and [monte_carlo]", s.file));
    return out;
  }
  std::vector<std::string> unused;
  if (!s.varied.empty()) unused.push_back("[[vary]]");
  if (s.sampling_given) unused.push_back("[sampling]");
  if (s.monte_carlo) unused.push_back("[monte_carlo]");
  if (!s.fits.empty()) unused.push_back("[[fit]]");
  if (!unused.empty())
    out.push_back(fmt::format("{}: railnoise dakota runs the point Dakota gives and does not use {}", s.file,
                              fmt::join(unused, ", ")));
  return out;
}

Study read_study_file(const std::string& path, const std::vector<std::string>& folders) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw InputError(Diagnostic{path, 0, 0, "", "", "no such study file (railnoise sweep STUDY.toml)"});
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  if (!in && !in.eof()) throw IoError(fmt::format("{}: cannot read the study file", path));
  return read_study_text(ss.str(), path, folders);
}

}  // namespace railnoise::sweep
