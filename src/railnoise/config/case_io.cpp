// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/config/case_io.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <toml++/toml.h>

namespace railnoise::config {

namespace {

std::string node_text(const toml::node& n) {
  if (auto s = n.as_string()) return fmt::format("\"{}\"", s->get());
  std::ostringstream os;
  n.visit([&os](const auto& x) { os << toml::toml_formatter{x}; });
  std::string text = os.str();
  // A whole table (e.g. a misspelt [table]) is named, not dumped; a short inline value is shown.
  const bool long_text = text.find('\n') != std::string::npos || text.size() > 60;
  if (long_text && n.is_table()) return fmt::format("[a table of {} key(s)]", n.as_table()->size());
  if (long_text && n.is_array_of_tables()) return fmt::format("[[{} table(s)]]", n.as_array()->size());
  return text;
}

std::string join_key(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string last_segment(const std::string& dotted) {
  auto p = dotted.rfind('.');
  return p == std::string::npos ? dotted : dotted.substr(p + 1);
}

// ---------------------------------------------------------------------------------------------
// Reader: walks the schema and takes values from the TOML tree.
std::string trimmed(const std::string& s) {
  const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

// A string that is a number and nothing else ("900", " 1e3 ").
bool is_bare_number(const std::string& s) {
  const std::string t = trimmed(s);
  if (t.empty()) return false;
  char* end = nullptr;
  (void)std::strtod(t.c_str(), &end);
  return end && *end == '\0';
}

// An integer of the file that an int holds (4294967296 must not wrap to 0).
bool fits_int(std::int64_t v) {
  return v >= std::numeric_limits<int>::min() && v <= std::numeric_limits<int>::max();
}

class Reader final : public FieldVisitor {
 public:
  Reader(const toml::table& root, std::string file, std::map<std::string, SourceLocation>& sources,
         std::vector<Diagnostic>& problems)
      : file_(std::move(file)), sources_(sources), problems_(problems) {
    frames_.push_back(Frame{&root, "", {}});
  }

  // All dotted keys the schema knows (filled as we go), for "did you mean".
  std::vector<std::string> known_keys;
  // Keys set on the command line: their messages name "--set", not the case file.
  std::set<std::string> overridden;

  void quantity(const char* key, double& value, units::Dimension dim, Rule rule,
                const char*) override {
    const toml::node* n = take(key);
    if (!n) return;
    if (auto v = to_quantity(*n, key, dim, false)) {
      if (check_rule(*n, key, *v, rule)) value = *v;
    }
  }

  void optional_quantity(const char* key, std::optional<double>& value, units::Dimension dim,
                         Rule rule, const char*) override {
    const toml::node* n = take(key);
    if (!n) return;
    if (auto s = n->as_string(); s && s->get() == "auto") {
      value.reset();
      return;
    }
    if (auto v = to_quantity(*n, key, dim, true)) {
      if (check_rule(*n, key, *v, rule)) value = *v;
    }
  }

  void integer(const char* key, int& value, Rule rule, const char*) override {
    const toml::node* n = take(key);
    if (!n) return;
    auto i = n->as_integer();
    if (!i) {
      report(*n, key, "must be an integer");
      return;
    }
    const double x = static_cast<double>(i->get());
    if (!rule.check(x) || !fits_int(i->get())) {
      report(*n, key, fits_int(i->get()) ? rule.describe() : "is out of the range of an integer here");
      return;
    }
    value = static_cast<int>(i->get());
  }

  void boolean(const char* key, bool& value, const char*) override {
    const toml::node* n = take(key);
    if (!n) return;
    if (auto b = n->as_boolean())
      value = b->get();
    else
      report(*n, key, "must be true or false");
  }

  void text(const char* key, std::string& value, const std::vector<std::string>& choices,
            const char*) override {
    const toml::node* n = take(key);
    if (!n) return;
    auto s = n->as_string();
    if (!s) {
      report(*n, key, "must be a string (in quotes)");
      return;
    }
    if (!choices.empty() && std::find(choices.begin(), choices.end(), s->get()) == choices.end()) {
      std::string list;
      for (auto& c : choices) list += (list.empty() ? "" : ", ") + c;
      std::string hint;
      if (auto m = closest_match(s->get(), choices); !m.empty())
        hint = fmt::format(" (did you mean \"{}\"?)", m);
      report(*n, key, fmt::format("must be one of: {}{}", list, hint));
      return;
    }
    value = s->get();
  }

  void quantity_list(const char* key, std::vector<double>& values, units::Dimension dim, Rule rule,
                     const char*) override {
    const toml::node* n = take(key);
    if (!n) return;
    auto arr = n->as_array();
    if (!arr) {
      report(*n, key, "must be a list, e.g. [\"-0.24 m\", \"0.24 m\"]");
      return;
    }
    std::vector<double> out;
    bool ok = true;
    for (const auto& item : *arr) {
      auto v = to_quantity(item, key, dim, false);
      if (!v || !check_rule(item, key, *v, rule)) {
        ok = false;
        continue;
      }
      out.push_back(*v);
    }
    if (ok) values = out;
  }

  void integer_list(const char* key, std::vector<int>& values, const char*) override {
    const toml::node* n = take(key);
    if (!n) return;
    auto arr = n->as_array();
    if (!arr) {
      report(*n, key, "must be a list of integers, e.g. [-1, 0]");
      return;
    }
    std::vector<int> out;
    for (const auto& item : *arr) {
      auto i = item.as_integer();
      if (!i || !fits_int(i->get())) {
        report(item, key, i ? "holds an integer out of range (a sleeper index is a few thousand at most)"
                            : "must be a list of integers, e.g. [-1, 0]");
        return;
      }
      out.push_back(static_cast<int>(i->get()));
    }
    values = out;
  }

  bool begin_table(const char* key, const char*) override {
    const toml::node* n = take(key);
    if (n && !n->as_table()) {
      report(*n, key, "must be a table ([section] or { ... })");
      frames_.push_back(Frame{nullptr, join_key(frames_.back().path, key), {}});
      return true;
    }
    frames_.push_back(Frame{n ? n->as_table() : nullptr, join_key(frames_.back().path, key), {}});
    return true;
  }

  void end_table() override { pop_frame(); }

  std::size_t begin_array(const char* key, std::size_t current_size, const char*) override {
    const toml::node* n = take(key);
    array_stack_.push_back(ArrayFrame{nullptr, join_key(frames_.back().path, key)});
    if (!n) return current_size == 0 ? 0 : current_size;
    auto arr = n->as_array();
    if (!arr || !arr->is_array_of_tables()) {
      if (!(arr && arr->empty())) {
        report(*n, key, fmt::format("must be an array of tables ([[{}]])",
                                    join_key(frames_.back().path, key)));
      }
      return 0;
    }
    array_stack_.back().array = arr;
    return arr->size();
  }

  void begin_item(std::size_t index) override {
    const auto& af = array_stack_.back();
    const toml::table* t = af.array ? (*af.array)[index].as_table() : nullptr;
    frames_.push_back(Frame{t, fmt::format("{}[{}]", af.path, index), {}});
  }
  void end_item() override { pop_frame(); }
  void end_array() override { array_stack_.pop_back(); }

  void finish() { check_unknown(frames_.front()); }

 private:
  struct Frame {
    const toml::table* table;
    std::string path;
    std::set<std::string> known;
  };
  struct ArrayFrame {
    const toml::array* array;
    std::string path;
  };

  const toml::node* take(const char* key) {
    Frame& f = frames_.back();
    f.known.insert(key);
    std::string dotted = join_key(f.path, key);
    known_keys.push_back(strip_indices(dotted));
    if (!f.table) return nullptr;
    const toml::node* n = f.table->get(key);
    if (n) {
      const auto& src = n->source();
      if (overridden.count(dotted))
        sources_[dotted] = SourceLocation{"--set", 0, 0, node_text(*n)};
      else
        sources_[dotted] = SourceLocation{location_file(*n), static_cast<int>(src.begin.line),
                                          static_cast<int>(src.begin.column), node_text(*n)};
    }
    return n;
  }

  static std::string strip_indices(const std::string& s) {
    std::string out;
    bool skip = false;
    for (char c : s) {
      if (c == '[') skip = true;
      if (!skip) out += c;
      if (c == ']') skip = false;
    }
    return out;
  }

  std::string location_file(const toml::node& n) const {
    const auto& p = n.source().path;
    if (p && !p->empty()) return *p;
    return file_;
  }

  std::optional<double> to_quantity(const toml::node& n, const char* key, units::Dimension dim,
                                    bool allow_auto) {
    if (auto i = n.as_integer()) return static_cast<double>(i->get());
    if (auto d = n.as_floating_point()) {
      if (!std::isfinite(d->get())) {
        report(n, key, "must be a finite number");
        return std::nullopt;
      }
      return d->get();
    }
    if (auto s = n.as_string()) {
      if (dim != units::kDimensionless && is_bare_number(s->get())) {
        // "900" in quotes: meant with a unit, or as the SI number? Refuse to guess.
        report(n, key, fmt::format("a quoted value needs a unit (e.g. \"{} {}\"); for SI write the bare number {}",
                                   trimmed(s->get()), units::si_unit_name(dim), trimmed(s->get())));
        return std::nullopt;
      }
      std::string err;
      if (auto v = units::parse_as(s->get(), dim, &err)) return v;
      report(n, key, err + (allow_auto ? " (or \"auto\")" : ""));
      return std::nullopt;
    }
    report(n, key,
           fmt::format("must be a number in SI ({}) or a string with a unit",
                       units::si_unit_name(dim)));
    return std::nullopt;
  }

  bool check_rule(const toml::node& n, const char* key, double v, const Rule& rule) {
    if (rule.check(v)) return true;
    report(n, key, rule.describe());
    return false;
  }

  void report(const toml::node& n, const char* key, const std::string& rule) {
    const auto& src = n.source();
    const std::string dotted = join_key(frames_.back().path, key);
    if (overridden.count(dotted)) {
      problems_.push_back(Diagnostic{"--set", 0, 0, dotted, node_text(n), rule});
      return;
    }
    problems_.push_back(Diagnostic{location_file(n), static_cast<int>(src.begin.line),
                                   static_cast<int>(src.begin.column), dotted, node_text(n), rule});
  }

  void pop_frame() {
    check_unknown(frames_.back());
    frames_.pop_back();
  }

  void check_unknown(const Frame& f) {
    if (!f.table) return;
    for (auto&& [k, node] : *f.table) {
      const std::string key(k.str());
      if (f.known.count(key)) continue;
      const std::string dotted = join_key(f.path, key);
      std::vector<std::string> local(f.known.begin(), f.known.end());
      std::string hint;
      if (auto m = closest_match(key, local); !m.empty()) {
        hint = fmt::format(" (did you mean \"{}\"?)", join_key(f.path, m));
      } else {
        for (const auto& full : known_keys) {
          if (last_segment(full) == key) {
            hint = fmt::format(" (did you mean \"{}\"?)", full);
            break;
          }
        }
      }
      const auto& src = k.source();
      problems_.push_back(Diagnostic{location_file(node), static_cast<int>(src.begin.line),
                                     static_cast<int>(src.begin.column), dotted, node_text(node),
                                     "unknown key" + hint});
    }
  }

  std::string file_;
  std::map<std::string, SourceLocation>& sources_;
  std::vector<Diagnostic>& problems_;
  std::vector<Frame> frames_;
  std::vector<ArrayFrame> array_stack_;
};

// The value of --set key=value as {v = value}: a TOML literal if it parses as one (number, bool,
// array, quoted string), else a string; nullopt (and a problem) if it is neither.
std::optional<toml::table> parse_override_value(const std::string& key, const std::string& value,
                                                std::vector<Diagnostic>& problems) {
  try {
    return toml::parse("v = " + value, std::string_view("--set"));
  } catch (const toml::parse_error&) {
    std::string esc;
    for (char ch : value) {
      if (ch == '"' || ch == '\\') esc += '\\';
      esc += ch;
    }
    try {
      return toml::parse("v = \"" + esc + "\"", std::string_view("--set"));
    } catch (const toml::parse_error& e) {  // control characters, bytes that are not UTF-8
      problems.push_back(Diagnostic{"--set", 0, 0, key, value, fmt::format("not a valid value: {}", e.description())});
      return std::nullopt;
    }
  }
}

// Applies "a.b[0].c=value" onto the TOML tree.
void apply_override(toml::table& root, const std::string& text, std::vector<Diagnostic>& problems,
                    std::set<std::string>& overridden) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    problems.push_back(Diagnostic{"--set", 0, 0, "", text, "expected key=value, e.g. run.speed=\"120 km/h\""});
    return;
  }
  std::string key = text.substr(0, eq);
  std::string value = text.substr(eq + 1);
  auto trim = [](std::string s) {
    s.erase(0, s.find_first_not_of(" \t"));
    s.erase(s.find_last_not_of(" \t") + 1);
    return s;
  };
  key = trim(key);
  value = trim(value);

  const auto parsed = parse_override_value(key, value, problems);
  if (!parsed) return;

  // Walk the dotted path, with optional [index] for arrays of tables.
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string seg; std::getline(ss, seg, '.');) parts.push_back(seg);
  if (parts.empty() || key.back() == '.' ||
      std::any_of(parts.begin(), parts.end(), [](const std::string& p) { return p.empty(); })) {
    problems.push_back(Diagnostic{"--set", 0, 0, key, value, "a dotted key with an empty part (e.g. run..speed): "
                                                             "write table.key, e.g. run.speed"});
    return;
  }
  toml::table* t = &root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    std::string seg = parts[i];
    std::optional<std::size_t> index;
    if (auto lb = seg.find('['); lb != std::string::npos && seg.back() == ']') {
      const std::string digits = seg.substr(lb + 1, seg.size() - lb - 2);
      std::size_t idx = 0;
      const bool ok = !digits.empty() && digits.size() <= 4 &&
                      digits.find_first_not_of("0123456789") == std::string::npos;
      if (ok) idx = std::stoul(digits);
      if (!ok || idx > 1000) {
        problems.push_back(Diagnostic{"--set", 0, 0, key, value,
                                      fmt::format("\"{}\" is not an array index (0 .. 1000)", digits)});
        return;
      }
      index = idx;
      seg = seg.substr(0, lb);
    }
    if (!t->contains(seg)) {
      if (index) t->insert(seg, toml::array{});
      else t->insert(seg, toml::table{});
    }
    toml::node* next = t->get(seg);
    if (index) {
      auto* arr = next->as_array();
      if (!arr) {
        problems.push_back(Diagnostic{"--set", 0, 0, key, value, fmt::format("{} is not an array of tables", seg)});
        return;
      }
      while (arr->size() <= *index) arr->push_back(toml::table{});
      next = arr->get(*index);
    }
    if (!next->as_table()) {
      problems.push_back(Diagnostic{"--set", 0, 0, key, value, fmt::format("{} is not a table", seg)});
      return;
    }
    t = next->as_table();
  }
  t->insert_or_assign(parts.back(), *parsed->get("v"));
  overridden.insert(key);
}

// ---------------------------------------------------------------------------------------------
// Writer: the resolved case as TOML, values in SI with the unit as a comment.
// Tables and arrays of tables by key: named structs, as a std::pair of the incomplete TomlTree does
// not compile with clang and libstdc++ (the fuzzing build, fuzz/).
struct TomlTree {
  struct Table;
  struct Array;
  std::vector<std::string> lines;  // "key = value  # unit"
  std::vector<Table> tables;
  std::vector<Array> arrays;
};
struct TomlTree::Table {
  std::string first;
  TomlTree second;
};
struct TomlTree::Array {
  std::string first;
  std::vector<TomlTree> second;
};

// Shortest text that reads back as the same double: re-running case.resolved.toml reproduces the run.
std::string number(double x) { return fmt::format("{}", x); }
// Defaults in the reference, for reading: 12 significant digits.
std::string doc_number(double x) { return fmt::format("{:.12g}", x); }

// A TOML basic string: quotes and backslashes escaped, control characters as \uXXXX (TOML allows
// none unescaped but the tab), so that case.resolved.toml reads back.
std::string toml_quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') out += '\\';
    if (u < 0x20 || u == 0x7f) out += fmt::format("\\u{:04X}", u);
    else out += c;
  }
  return out + "\"";
}

class Writer final : public FieldVisitor {
 public:
  explicit Writer(TomlTree& root) { stack_.push_back(&root); }
  void quantity(const char* key, double& value, units::Dimension dim, Rule, const char*) override {
    add(key, number(value), units::si_unit_name(dim));
  }
  void optional_quantity(const char* key, std::optional<double>& value, units::Dimension dim, Rule,
                         const char*) override {
    if (value) add(key, number(*value), units::si_unit_name(dim));
    else add(key, "\"auto\"", "");
  }
  void integer(const char* key, int& value, Rule, const char*) override {
    add(key, std::to_string(value), "");
  }
  void boolean(const char* key, bool& value, const char*) override {
    add(key, value ? "true" : "false", "");
  }
  void text(const char* key, std::string& value, const std::vector<std::string>&, const char*) override {
    add(key, toml_quoted(value), "");
  }
  void quantity_list(const char* key, std::vector<double>& values, units::Dimension dim, Rule,
                     const char*) override {
    std::string s = "[";
    for (std::size_t i = 0; i < values.size(); ++i) s += (i ? ", " : "") + number(values[i]);
    add(key, s + "]", units::si_unit_name(dim));
  }
  void integer_list(const char* key, std::vector<int>& values, const char*) override {
    std::string s = "[";
    for (std::size_t i = 0; i < values.size(); ++i) s += (i ? ", " : "") + std::to_string(values[i]);
    add(key, s + "]", "");
  }
  bool begin_table(const char* key, const char*) override {
    stack_.back()->tables.push_back({key, TomlTree{}});
    stack_.push_back(&stack_.back()->tables.back().second);
    return true;
  }
  void end_table() override { stack_.pop_back(); }
  std::size_t begin_array(const char* key, std::size_t n, const char*) override {
    stack_.back()->arrays.push_back({key, std::vector<TomlTree>(n)});
    arrays_.push_back(&stack_.back()->arrays.back().second);
    return n;
  }
  void begin_item(std::size_t i) override { stack_.push_back(&(*arrays_.back())[i]); }
  void end_item() override { stack_.pop_back(); }
  void end_array() override { arrays_.pop_back(); }

 private:
  void add(const char* key, const std::string& value, const std::string& unit) {
    std::string line = fmt::format("{} = {}", key, value);
    if (!unit.empty() && unit != "1") line += fmt::format("  # {}", unit);
    stack_.back()->lines.push_back(line);
  }
  std::vector<TomlTree*> stack_;
  std::vector<std::vector<TomlTree>*> arrays_;
};

void print_tree(const TomlTree& t, const std::string& path, bool is_array_item, std::string& out) {
  if (!path.empty()) out += is_array_item ? fmt::format("\n[[{}]]\n", path) : fmt::format("\n[{}]\n", path);
  for (const auto& l : t.lines) out += l + "\n";
  for (const auto& [k, sub] : t.tables) print_tree(sub, join_key(path, k), false, out);
  for (const auto& [k, items] : t.arrays)
    for (const auto& item : items) print_tree(item, join_key(path, k), true, out);
}

// ---------------------------------------------------------------------------------------------
// Reference documentation of every key.
class DocWriter final : public FieldVisitor {
 public:
  std::string out;
  void quantity(const char* key, double& value, units::Dimension dim, Rule rule, const char* doc) override {
    row(key, units::si_unit_name(dim), doc_number(value), doc, rule);
  }
  void optional_quantity(const char* key, std::optional<double>& value, units::Dimension dim, Rule rule,
                         const char* doc) override {
    row(key, units::si_unit_name(dim), value ? doc_number(*value) : "auto", doc, rule);
  }
  void integer(const char* key, int& value, Rule rule, const char* doc) override {
    row(key, "integer", std::to_string(value), doc, rule);
  }
  void boolean(const char* key, bool& value, const char* doc) override {
    row(key, "true/false", value ? "true" : "false", doc, Rule{});
  }
  void text(const char* key, std::string& value, const std::vector<std::string>& choices,
            const char* doc) override {
    std::string d = doc;
    if (!choices.empty()) {
      std::string list;
      for (auto& c : choices) list += (list.empty() ? "" : ", ") + fmt::format("`{}`", c);
      d += fmt::format(" One of {}.", list);
    }
    row(key, "string", value.empty() ? "\"\"" : toml_quoted(value), d.c_str(), Rule{});
  }
  void quantity_list(const char* key, std::vector<double>& values, units::Dimension dim, Rule rule,
                     const char* doc) override {
    std::string s = "[";
    for (std::size_t i = 0; i < values.size(); ++i) s += (i ? ", " : "") + doc_number(values[i]);
    row(key, "list of " + units::si_unit_name(dim), values.empty() ? "auto" : s + "]", doc, rule);
  }
  void integer_list(const char* key, std::vector<int>& values, const char* doc) override {
    row(key, "list of integers", values.empty() ? "[]" : "…", doc, Rule{});
  }
  bool begin_table(const char* key, const char* doc) override {
    path_.push_back(key);
    pending_heading_ = true;
    heading_doc_ = doc;
    is_array_.push_back(false);
    return true;
  }
  void end_table() override {
    path_.pop_back();
    is_array_.pop_back();
    pending_heading_ = true;
    heading_doc_.clear();
  }
  std::size_t begin_array(const char* key, std::size_t, const char* doc) override {
    path_.push_back(key);
    is_array_.push_back(true);
    pending_heading_ = true;
    heading_doc_ = doc;
    array_item_.emplace();  // one representative item with defaults
    return 1;
  }
  void begin_item(std::size_t) override {}
  void end_item() override {}
  void end_array() override {
    path_.pop_back();
    is_array_.pop_back();
    pending_heading_ = true;
    heading_doc_.clear();
  }

 private:
  void heading() {
    if (!pending_heading_) return;
    pending_heading_ = false;
    std::string p;
    for (auto& s : path_) p = join_key(p, s);
    const bool arr = !is_array_.empty() && is_array_.back();
    out += fmt::format("\n## {}\n\n", p.empty() ? "top level" : (arr ? "[[" + p + "]]" : "[" + p + "]"));
    if (!heading_doc_.empty()) out += heading_doc_ + ".\n\n";
    out += "| key | unit | default | meaning |\n|---|---|---|---|\n";
  }
  void row(const char* key, const std::string& unit, const std::string& def, const char* doc,
           const Rule& rule) {
    heading();
    std::string meaning = doc;
    if (std::isfinite(rule.lo) || std::isfinite(rule.hi)) meaning += "; " + rule.describe();
    out += fmt::format("| `{}` | {} | {} | {} |\n", key, unit, def, meaning);
  }
  std::vector<std::string> path_;
  std::vector<bool> is_array_;
  bool pending_heading_ = true;
  std::string heading_doc_;
  std::optional<int> array_item_;
};

// The case name names the results folder (results/<name>): a file name, never a path.
void check_case_name(const Case& c, std::vector<Diagnostic>& problems) {
  const std::string& n = c.name;
  std::string rule;
  if (n.empty() || n == "." || n == "..") rule = "must be a file name (it names the results folder results/<name>)";
  else if (n.find_first_of("/\\") != std::string::npos)
    rule = "must not contain / or \\: it is a file name, not a path (use output.directory or --out for the folder)";
  else if (std::any_of(n.begin(), n.end(), [](unsigned char ch) { return ch < 0x20 || ch == 0x7f; }))
    rule = "must not contain control characters";
  if (rule.empty()) return;
  const auto loc = c.locate("name");
  std::string shown;
  for (unsigned char ch : n) shown += ch < 0x20 || ch == 0x7f ? fmt::format("\\x{:02x}", ch) : std::string(1, ch);
  problems.push_back(Diagnostic{loc.file.empty() ? c.source_file : loc.file, loc.line, loc.column, "name", shown, rule});
}

}  // namespace

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  return best_d <= limit ? best : std::string();
}

ReadResult try_read_case_text(const std::string& toml_text, const std::string& file,
                              const std::vector<std::string>& overrides) {
  ReadResult r;
  r.c.source_file = file;
  toml::table root;
  try {
    root = toml::parse(toml_text, std::string_view(file));
  } catch (const toml::parse_error& e) {
    const auto& src = e.source();
    r.problems.push_back(Diagnostic{file, static_cast<int>(src.begin.line),
                                    static_cast<int>(src.begin.column), "", "",
                                    fmt::format("not valid TOML: {}", e.description())});
    return r;
  }
  if (root.empty()) {
    r.problems.push_back(Diagnostic{file, 0, 0, "", "", "the case sets no key (only comments or blank lines): "
                                                        "every value would be a default; give at least a name"});
    return r;
  }
  std::set<std::string> overridden;
  for (const auto& o : overrides) apply_override(root, o, r.problems, overridden);
  Reader reader(root, file, r.c.sources, r.problems);
  reader.overridden = overridden;
  visit(reader, r.c);
  reader.finish();
  check_case_name(r.c, r.problems);
  return r;
}

Case read_case_text(const std::string& toml_text, const std::string& file,
                    const std::vector<std::string>& overrides) {
  auto r = try_read_case_text(toml_text, file, overrides);
  if (!r.problems.empty()) throw InputError(r.problems);
  return r.c;
}

std::string read_case_file_text(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(Diagnostic{path, 0, 0, "", "", "no such case file"});
  if (!fs::is_regular_file(path, ec))
    throw InputError(Diagnostic{path, 0, 0, "", "", "is not a case file (a directory or a device): give a .toml file"});
  std::ifstream in(path);
  if (!in) throw InputError(Diagnostic{path, 0, 0, "", "", "cannot open the case file (permissions?)"});
  std::stringstream ss;
  ss << in.rdbuf();
  if (ss.str().find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError(Diagnostic{path, 0, 0, "", "", "the case file is empty: every value would be a default"});
  return ss.str();
}

Case read_case_file(const std::string& path, const std::vector<std::string>& overrides) {
  return read_case_text(read_case_file_text(path), path, overrides);
}

std::vector<std::string> case_folders(const std::vector<std::string>& extra_folders) {
  std::vector<std::string> dirs = extra_folders;
  dirs.push_back(std::string(RAILNOISE_SOURCE_DIR) + "/cases");
  return dirs;
}

std::string find_case_file(const std::string& arg, const std::vector<std::string>& extra_folders) {
  namespace fs = std::filesystem;
  if (fs::exists(arg)) return arg;
  for (const auto& d : case_folders(extra_folders)) {
    const fs::path p = fs::path(d) / (arg + (arg.ends_with(".toml") ? "" : ".toml"));
    if (fs::exists(p)) return p.string();
  }
  throw InputError(Diagnostic{arg, 0, 0, "", "",
                              "no such case file, and no bundled case of that name (see `railnoise cases`)"});
}

std::string write_resolved_case(Case c, const std::vector<std::string>& notes) {
  TomlTree root;
  Writer w(root);
  visit(w, c);
  std::string out =
      "# railnoise resolved case: every value used by the run, in SI units (unit in the comment).\n";
  for (const auto& n : notes) out += "# " + escape_control_characters(n) + "\n";
  print_tree(root, "", false, out);
  return out;
}

std::string case_format_reference() {
  Case c;
  DocWriter d;
  visit(d, c);
  return "# Case file format\n\n"
         "Case files are TOML. Numbers are SI; strings with units are accepted everywhere a "
         "quantity is expected (`\"100 km/h\"`, `\"1300 MN/m\"`, `\"45000 N s/m\"`, `\"6 mm\"`, "
         "`\"8000 kg\"`, `\"10 kHz\"`). `--set a.b.c=value` overrides any key with the same "
         "parsing and validation (arrays of tables by index: `--set vehicle.flats[0].length=\"30 mm\"`). "
         "Unknown keys are errors. `\"auto\"` lets the engine choose; the choice is written to "
         "`case.resolved.toml`.\n\n"
         "This page is generated from the schema (`railnoise case-format`); a test keeps it current.\n" +
         d.out;
}

}  // namespace railnoise::config
