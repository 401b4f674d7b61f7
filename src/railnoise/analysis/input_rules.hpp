// SPDX-License-Identifier: GPL-3.0-or-later
// Small helpers that analyze and compare share for reporting bad input.
#pragma once

#include <cctype>
#include <string>

#include "railnoise/core/error.hpp"

namespace railnoise::analysis::detail {

// An InputError about a file (the measured record, a results file) or an option.
[[noreturn]] inline void fail(const std::string& path, const std::string& rule, const std::string& key = "",
                              const std::string& value = "") {
  throw InputError(Diagnostic{path, 0, 0, key, value, rule});
}

// ASCII lower case (column names, option values).
inline std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace railnoise::analysis::detail
