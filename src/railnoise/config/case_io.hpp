// SPDX-License-Identifier: GPL-3.0-or-later
// Reading case files (TOML), --set overrides, the resolved-case echo and the format reference.
#pragma once

#include <string>
#include <vector>

#include "railnoise/config/case.hpp"
#include "railnoise/core/error.hpp"

namespace railnoise::config {

// Reads a case from TOML text. `file` names it in messages. `overrides` are "a.b.c=value"
// strings applied on top (same parsing and validation as the file). Every problem is collected;
// if there are any, InputError carries all of them.
Case read_case_text(const std::string& toml_text, const std::string& file,
                    const std::vector<std::string>& overrides = {});
Case read_case_file(const std::string& path, const std::vector<std::string>& overrides = {});
// The text of a case file: InputError for a path that is not a regular file (a directory, a
// device such as /dev/null), an unreadable file or an empty one.
std::string read_case_file_text(const std::string& path);

// The same, but returns the problems instead of throwing (for `railnoise check`).
struct ReadResult {
  Case c;
  std::vector<Diagnostic> problems;
};
ReadResult try_read_case_text(const std::string& toml_text, const std::string& file,
                              const std::vector<std::string>& overrides = {});

// A case argument: a file path, or the name of a bundled case (with or without .toml), looked up
// in extra_folders and then in the source tree's cases/. InputError if none exists.
std::string find_case_file(const std::string& arg, const std::vector<std::string>& extra_folders = {});
// The folders bundled cases are looked up in (extra_folders first).
std::vector<std::string> case_folders(const std::vector<std::string>& extra_folders = {});

// Every value of the case in SI, with units as comments: case.resolved.toml.
// `notes`: lines written as comments under the header (the engine's automatic choices and why).
std::string write_resolved_case(Case c, const std::vector<std::string>& notes = {});

// Markdown reference of every key (docs/case-format.md is this text).
std::string case_format_reference();

// Closest candidate to `word` within a small edit distance, or "".
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace railnoise::config
