// SPDX-License-Identifier: GPL-3.0-or-later
// Input checks shared by the frequency-domain model (internal).
#pragma once

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "railnoise/core/error.hpp"

namespace railnoise::frequency::detail {

[[noreturn]] inline void input_error(const std::string& key, const std::string& value,
                                     const std::string& rule) {
  Diagnostic d;
  d.key = key;
  d.value = value;
  d.rule = rule;
  throw InputError(std::move(d));
}

[[noreturn]] inline void input_error(const std::string& key, double value, const std::string& rule) {
  input_error(key, fmt::format("{}", value), rule);
}

inline void require_positive(const std::string& key, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) input_error(key, v, "must be a finite value > 0");
}

inline void require_non_negative(const std::string& key, double v) {
  if (!(v >= 0.0) || !std::isfinite(v)) input_error(key, v, "must be a finite value >= 0");
}

inline void require_omega(double omega) {
  if (!(omega > 0.0) || !std::isfinite(omega))
    input_error("frequency", omega / (2.0 * 3.14159265358979323846),
                "the frequency must be a finite value > 0");
}

}  // namespace railnoise::frequency::detail
