// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/core/error.hpp"

#include <fmt/format.h>

namespace railnoise {

std::string Diagnostic::format() const {
  std::string where = file.empty() ? std::string("<input>") : file;
  if (line > 0) where += fmt::format(":{}", line);
  if (line > 0 && column > 0) where += fmt::format(":{}", column);
  std::string what;
  if (!key.empty() && !value.empty())
    what = fmt::format("{} = {}", key, value);
  else if (!key.empty())
    what = key;
  else
    what = value;
  if (what.empty()) return fmt::format("{}: {}", where, rule);
  return fmt::format("{}: {}: {}", where, what, rule);
}

static std::string join_messages(const std::vector<Diagnostic>& ds) {
  std::string out;
  for (std::size_t i = 0; i < ds.size(); ++i) {
    if (i) out += "\n";
    out += ds[i].format();
  }
  return out;
}

InputError::InputError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(join_messages(diagnostics)), diagnostics_(std::move(diagnostics)) {}

InputError::InputError(Diagnostic diagnostic)
    : InputError(std::vector<Diagnostic>{std::move(diagnostic)}) {}

void throw_input_error(std::string_view key, std::string value, std::string rule) {
  Diagnostic d;
  d.key = std::string(key);
  d.value = std::move(value);
  d.rule = std::move(rule);
  throw InputError(std::move(d));
}

void throw_internal_error(const char* condition, const char* file, int line,
                          const std::string& message) {
  throw InternalError(fmt::format("internal error (a bug in railnoise) at {}:{}: {} — {}", file,
                                  line, condition, message));
}

}  // namespace railnoise
