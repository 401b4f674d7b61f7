// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/config/schema.hpp"

#include <cmath>
#include <fmt/format.h>

namespace railnoise::config {

bool Rule::check(double x) const {
  if (!std::isfinite(x)) return false;
  const bool lo_ok = lo_inclusive ? x >= lo : x > lo;
  const bool hi_ok = hi_inclusive ? x <= hi : x < hi;
  return lo_ok && hi_ok;
}

std::string Rule::describe() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi)
    return fmt::format("must be in {}{:g}, {:g}{}", lo_inclusive ? "[" : "(", lo, hi,
                       hi_inclusive ? "]" : ")");
  if (has_lo) return fmt::format("must be {} {:g}", lo_inclusive ? ">=" : ">", lo);
  if (has_hi) return fmt::format("must be {} {:g}", hi_inclusive ? "<=" : "<", hi);
  return "must be a finite number";
}

Rule positive() { return Rule{0.0, std::numeric_limits<double>::infinity(), false, true}; }
Rule non_negative() { return Rule{0.0, std::numeric_limits<double>::infinity(), true, true}; }
Rule any_value() { return Rule{}; }
Rule in_range(double lo, double hi, bool lo_inclusive, bool hi_inclusive) {
  return Rule{lo, hi, lo_inclusive, hi_inclusive};
}

}  // namespace railnoise::config
