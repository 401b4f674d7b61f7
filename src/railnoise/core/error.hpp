// railnoise — wheel/rail noise prediction.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace railnoise {

// One problem with user input: where it is (file, line, column, dotted key),
// what was given (value) and which rule it breaks.
struct Diagnostic {
  std::string file;   // path of the case file ("" for --set overrides or the built-in case)
  int line = 0;       // 1-based, 0 when unknown
  int column = 0;     // 1-based, 0 when unknown
  std::string key;    // dotted key, e.g. "track.pad.stiffness"
  std::string value;  // the value as the user wrote it
  std::string rule;   // the rule it breaks, in words, with the fix where one is known

  // "case.toml:12:3: track.pad.stiffness = "-5 MN/m": must be > 0", with control characters
  // from the input shown as \xNN (never sent raw to a terminal); the rule keeps its line breaks.
  std::string format() const;

 private:
  std::string format_raw() const;
};

// Text from the input made safe to print: control characters (and DEL) as \xNN; line breaks kept
// when keep_newlines (messages of several lines).
std::string escape_control_characters(std::string_view text, bool keep_newlines = false);

// Anything a user can cause: bad case files, bad CSV inputs, bad options.
// Carries every problem found, so `railnoise check` can list them all.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diagnostics);
  explicit InputError(Diagnostic diagnostic);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

// A run too large for its resource budget (run.max_memory): the diagnostics name the keys that
// drive its size. An InputError (the input asks for it), with its own exit code (5).
class ResourceError : public InputError {
 public:
  using InputError::InputError;
};

// A numerical condition that makes a result untrustworthy (unstable step, solver failure).
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reading or writing files failed (results folder not writable, disk full): not the input's
// fault and not a numerical one. The message names the path.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Internal invariant violated: a bug in railnoise, never a user error.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

// InputError with only key, value and rule (library code that does not know the case file; the
// caller can add the location).
[[noreturn]] void throw_input_error(std::string_view key, std::string value, std::string rule);

[[noreturn]] void throw_internal_error(const char* condition, const char* file, int line,
                                       const std::string& message);

}  // namespace railnoise

#define RAILNOISE_ASSERT(condition, message)                                      \
  do {                                                                            \
    if (!(condition)) ::railnoise::throw_internal_error(#condition, __FILE__, __LINE__, (message)); \
  } while (false)
