// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target: the case reader (TOML, the schema, the units parser) with --set overrides.
//
// Input: TOML text. Leading lines of the form
//   #set key=value;key=value
// are --set overrides (each line split at ';'), applied in order; they are blanked in the case
// text (line numbers stay those of the input), so a value may hold what a TOML comment may not.
// A case that reads is written as case.resolved.toml and read back: that must succeed too.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fuzz_util.hpp"
#include "railnoise/config/case_io.hpp"

namespace {

// The overrides of the leading #set lines; those lines are left empty in text.
std::vector<std::string> take_overrides(std::string& text) {
  std::vector<std::string> out;
  std::size_t pos = 0;  // start of the current line
  while (text.compare(pos, 5, "#set ") == 0) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string line = text.substr(pos + 5, end - pos - 5);
    for (std::size_t a = 0;;) {
      const std::size_t b = line.find(';', a);
      out.push_back(line.substr(a, b == std::string::npos ? std::string::npos : b - a));
      if (b == std::string::npos) break;
      a = b + 1;
    }
    text.erase(pos, end - pos);  // the line, not its newline
    if (pos >= text.size()) break;
    pos += 1;
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  const std::vector<std::string> overrides = take_overrides(text);
  railnoise::fuzz::expect_railnoise_errors_only([&] {
    const railnoise::config::Case c = railnoise::config::read_case_text(text, "fuzz.toml", overrides);
    const std::string resolved = railnoise::config::write_resolved_case(c);
    try {
      (void)railnoise::config::read_case_text(resolved, "case.resolved.toml");
    } catch (const railnoise::InputError& e) {
      std::fprintf(stderr, "fuzz: the resolved case does not read back: %s\n--- resolved case:\n%s\n", e.what(),
                   resolved.c_str());
      for (const auto& d : e.diagnostics()) std::fprintf(stderr, "  %s\n", d.format().c_str());
      std::abort();
    }
  });
  return 0;
}
