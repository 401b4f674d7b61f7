// SPDX-License-Identifier: GPL-3.0-or-later
// Running the railnoise executable from a test: a shell command line of quoted words, its exit
// code and its output (stdout and stderr together). Header only; the test folders that run the
// command line include it (tests/support has no test of its own).
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>
#include <vector>

#ifndef RAILNOISE_BINARY
#error "RAILNOISE_BINARY must give the path of the railnoise executable"
#endif

namespace railnoise::test_support {

struct CliOutput {
  int rc = -1;         // exit code; 128 when the process did not exit normally
  std::string output;  // stdout and stderr
};

// A word for the shell: single-quoted, with ' written as '\''.
inline std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Runs a shell command line, stderr into stdout.
inline CliOutput run_shell(const std::string& command) {
  CliOutput r;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  for (std::size_t n; (n = fread(buf.data(), 1, buf.size(), p)) > 0;) r.output.append(buf.data(), n);
  const int status = pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  return r;
}

// railnoise with these arguments; `prefix` goes before it (environment, a launcher like mpirun).
inline CliOutput run_railnoise_cli(const std::vector<std::string>& args, const std::string& prefix = "") {
  std::string command = prefix + shell_quote(RAILNOISE_BINARY);
  for (const auto& a : args) command += " " + shell_quote(a);
  return run_shell(command);
}

}  // namespace railnoise::test_support
