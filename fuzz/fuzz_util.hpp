// SPDX-License-Identifier: GPL-3.0-or-later
// Shared by the fuzz targets (docs/fuzzing.md): a scratch file for the readers that take a path,
// and the rule for exceptions. railnoise's own error types (InputError, NumericalError, IoError)
// are expected answers to bad input; anything else escaping a reader (InternalError, bad_alloc,
// a toml++ or standard-library exception) is a finding and aborts, so libFuzzer reports it.
// RAILNOISE_FUZZ_VERBOSE=1 prints what each input gave (for curating the corpus).
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>
#include <typeinfo>

#include "railnoise/core/error.hpp"

namespace railnoise::fuzz {

// One scratch file per process (in $TMPDIR or /tmp), rewritten for every input, removed at exit.
class ScratchFile {
 public:
  explicit ScratchFile(const char* suffix) {
    const char* dir = std::getenv("TMPDIR");
    path_ = std::string(dir && *dir ? dir : "/tmp") + "/railnoise-fuzz-" + std::to_string(::getpid()) + suffix;
  }
  ~ScratchFile() { std::remove(path_.c_str()); }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;

  const std::string& write(const std::uint8_t* data, std::size_t size) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    out.close();
    if (!out) {
      std::fprintf(stderr, "fuzz: cannot write the scratch file %s\n", path_.c_str());
      std::abort();
    }
    return path_;
  }

 private:
  std::string path_;
};

// Runs f(); railnoise's error types are expected; anything else is reported and aborts.
template <class F>
void expect_railnoise_errors_only(F&& f) {
  static const bool verbose = std::getenv("RAILNOISE_FUZZ_VERBOSE") != nullptr;
  try {
    f();
    if (verbose) std::fprintf(stderr, "fuzz: read\n");
  } catch (const InputError& e) {
    if (verbose) std::fprintf(stderr, "fuzz: InputError: %s\n", e.what());
  } catch (const NumericalError& e) {
    if (verbose) std::fprintf(stderr, "fuzz: NumericalError: %s\n", e.what());
  } catch (const IoError& e) {
    if (verbose) std::fprintf(stderr, "fuzz: IoError: %s\n", e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: unexpected exception %s: %s\n", typeid(e).name(), e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz: unexpected exception of a non-std type\n");
    std::abort();
  }
}

}  // namespace railnoise::fuzz
