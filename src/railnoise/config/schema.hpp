// SPDX-License-Identifier: GPL-3.0-or-later
// One list of fields per options struct drives reading, validation, echoing the resolved case and
// the documentation (docs/case-format.md). For each options struct, config/case.hpp declares
//     void visit(FieldVisitor& v, Options& o);
// that names every field once, with its unit, default (the member initialiser), rule and meaning.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "railnoise/config/units.hpp"

namespace railnoise::config {

// Admissible range of a number: lo < x (or <=) and x < hi (or <=).
struct Rule {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_inclusive = true;
  bool hi_inclusive = true;
  bool check(double x) const;
  std::string describe() const;  // "must be > 0", "must be in [0, 1)"
};
Rule positive();
Rule non_negative();
Rule any_value();
Rule in_range(double lo, double hi, bool lo_inclusive = true, bool hi_inclusive = true);

class FieldVisitor {
 public:
  virtual ~FieldVisitor() = default;
  // A physical quantity in SI (strings with units accepted on input).
  virtual void quantity(const char* key, double& value, units::Dimension dim, Rule rule,
                        const char* doc) = 0;
  // A quantity that may be "auto" (std::nullopt): the engine chooses it and records the choice.
  virtual void optional_quantity(const char* key, std::optional<double>& value,
                                 units::Dimension dim, Rule rule, const char* doc) = 0;
  virtual void integer(const char* key, int& value, Rule rule, const char* doc) = 0;
  virtual void boolean(const char* key, bool& value, const char* doc) = 0;
  // A string; when `choices` is non-empty the value must be one of them.
  virtual void text(const char* key, std::string& value, const std::vector<std::string>& choices,
                    const char* doc) = 0;
  // A list of numbers (quantities of one dimension).
  virtual void quantity_list(const char* key, std::vector<double>& values, units::Dimension dim,
                             Rule rule, const char* doc) = 0;
  virtual void integer_list(const char* key, std::vector<int>& values, const char* doc) = 0;

  // Sub-tables and arrays of tables.
  virtual bool begin_table(const char* key, const char* doc) = 0;  // false: skip its body
  virtual void end_table() = 0;
  // Returns the number of items to visit (a reader resizes to what the file has).
  virtual std::size_t begin_array(const char* key, std::size_t current_size, const char* doc) = 0;
  virtual void begin_item(std::size_t index) = 0;
  virtual void end_item() = 0;
  virtual void end_array() = 0;
};

template <class T>
void visit_table(FieldVisitor& v, const char* key, T& item, const char* doc) {
  if (v.begin_table(key, doc)) {
    visit(v, item);
    v.end_table();
  }
}

template <class T>
void visit_array(FieldVisitor& v, const char* key, std::vector<T>& items, const char* doc) {
  const std::size_t n = v.begin_array(key, items.size(), doc);
  items.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    v.begin_item(i);
    visit(v, items[i]);
    v.end_item();
  }
  v.end_array();
}

}  // namespace railnoise::config
