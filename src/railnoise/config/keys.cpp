// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/config/keys.hpp"

#include <regex>

#include "railnoise/config/case.hpp"

namespace railnoise::config {

namespace {

// Walks a default Case and records every key with its path; each array of tables is entered
// with one item so that the keys of its items are listed ("a.b[].c").
class KeyCollector final : public FieldVisitor {
 public:
  std::vector<KeyInfo> keys;

  void quantity(const char* key, double&, units::Dimension dim, Rule, const char*) override {
    add(key, KeyInfo::Kind::quantity, dim);
  }
  void optional_quantity(const char* key, std::optional<double>&, units::Dimension dim, Rule,
                         const char*) override {
    add(key, KeyInfo::Kind::optional_quantity, dim);
  }
  void integer(const char* key, int&, Rule, const char*) override { add(key, KeyInfo::Kind::integer, {}); }
  void boolean(const char* key, bool&, const char*) override { add(key, KeyInfo::Kind::boolean, {}); }
  void text(const char* key, std::string&, const std::vector<std::string>& choices, const char*) override {
    add(key, KeyInfo::Kind::text, {});
    keys.back().choices = choices;
  }
  void quantity_list(const char* key, std::vector<double>&, units::Dimension dim, Rule, const char*) override {
    add(key, KeyInfo::Kind::quantity_list, dim);
  }
  void integer_list(const char* key, std::vector<int>&, const char*) override {
    add(key, KeyInfo::Kind::integer_list, {});
  }
  bool begin_table(const char* key, const char*) override {
    path_.push_back(key);
    return true;
  }
  void end_table() override { path_.pop_back(); }
  std::size_t begin_array(const char* key, std::size_t, const char*) override {
    add(key, KeyInfo::Kind::table_array, {});
    path_.push_back(std::string(key) + "[]");
    return 1;
  }
  void begin_item(std::size_t) override {}
  void end_item() override {}
  void end_array() override { path_.pop_back(); }

 private:
  void add(const char* key, KeyInfo::Kind kind, units::Dimension dim) {
    std::string dotted;
    for (const auto& p : path_) dotted += p + ".";
    keys.push_back(KeyInfo{dotted + key, kind, dim, {}});
  }
  std::vector<std::string> path_;
};

}  // namespace

std::vector<KeyInfo> case_keys() {
  Case c;
  KeyCollector k;
  visit(k, c);
  return std::move(k.keys);
}

std::string key_pattern(const std::string& dotted) {
  static const std::regex index(R"(\[[0-9]+\])");
  return std::regex_replace(dotted, index, "[]");
}

std::optional<KeyInfo> find_case_key(const std::string& dotted) {
  const std::string pattern = key_pattern(dotted);
  for (auto& k : case_keys())
    if (k.key == pattern) return k;
  return std::nullopt;
}

}  // namespace railnoise::config
