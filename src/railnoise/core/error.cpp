// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/core/error.hpp"

#include <fmt/format.h>

namespace railnoise {

std::string escape_control_characters(std::string_view text, bool keep_newlines) {
  std::string out;
  out.reserve(text.size());
  for (unsigned char ch : text) {
    if ((ch < 0x20 && !(keep_newlines && ch == '\n')) || ch == 0x7f) out += fmt::format("\\x{:02x}", ch);
    else out += static_cast<char>(ch);
  }
  return out;
}

std::string Diagnostic::format() const {
  const Diagnostic d{escape_control_characters(file), line, column, escape_control_characters(key),
                     escape_control_characters(value), escape_control_characters(rule, true)};
  return d.format_raw();
}

std::string Diagnostic::format_raw() const {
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
