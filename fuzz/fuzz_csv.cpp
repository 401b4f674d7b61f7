// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target: the CSV readers. The first byte of the input picks the reader (byte % 8, so the
// seeds start with a digit), the rest is the file:
//   '0' read_csv (the table reader under all of them)
//   '1' read_profile_csv (joint profiles, track.roughness_csv, vehicle.wheel_roughness_csv)
//   '2' roughness::read_band_levels_csv (roughness band levels, CNOSSOS-style)
//   '3' analysis::read_time_series (measured signals for `railnoise analyze`)
//   '4' the measured FRF table of `railnoise compare`
//   '5' the measured third-octave spectrum of `railnoise compare`
//   '6' the text tables of a results folder that `railnoise compare` reads (frf.csv, sound.csv)
//   '7' a .npy column of a results folder's time_history/
#include <cstdint>

#include "fuzz_util.hpp"
#include "railnoise/analysis/analyze.hpp"
#include "railnoise/analysis/compare_inputs.hpp"
#include "railnoise/core/csv.hpp"
#include "railnoise/roughness/bands.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static railnoise::fuzz::ScratchFile scratch(".csv");
  const std::string& path = scratch.write(data + 1, size - 1);
  railnoise::fuzz::expect_railnoise_errors_only([&] {
    namespace compare = railnoise::analysis::compare_detail;
    switch (data[0] % 8) {
      case 0: (void)railnoise::read_csv(path); break;
      case 1: (void)railnoise::read_profile_csv(path, "track.roughness_csv"); break;
      case 2: (void)railnoise::roughness::read_band_levels_csv(path, "roughness.rail_csv"); break;
      case 3: (void)railnoise::analysis::read_time_series(path); break;
      case 4: (void)compare::read_measured_frf(path, {}, ""); break;
      case 5: (void)compare::read_measured_spectrum(path, {}); break;
      case 6: (void)compare::read_text_table(path); break;
      default: (void)compare::read_npy(path); break;
    }
  });
  return 0;
}
