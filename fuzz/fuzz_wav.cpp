// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target: the WAV reader. The input is the file. A file that reads is also read as a time
// series for `railnoise analyze` (channel names, sampling rate, calibration).
#include <cstdint>

#include "fuzz_util.hpp"
#include "railnoise/analysis/analyze.hpp"
#include "railnoise/analysis/wav.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static railnoise::fuzz::ScratchFile scratch(".wav");
  const std::string& path = scratch.write(data, size);
  railnoise::fuzz::expect_railnoise_errors_only([&] {
    (void)railnoise::analysis::looks_like_wav(path);
    (void)railnoise::analysis::read_wav(path);
    (void)railnoise::analysis::read_time_series(path, 2.0);
  });
  return 0;
}
