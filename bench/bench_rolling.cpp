// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 5 speed benchmark: the four-speed study of cases/urban_rolling_noise.toml (car on slab
// track, FRA 5 + Sato roughness, 120/140/160/200 km/h, sound at 7.5 m), frequency-domain and
// time-domain paths, without writing files. Targets: frequency < 1 s, time < 30 s (2 cores).
#include <benchmark/benchmark.h>

#include "railnoise/config/case_io.hpp"
#include "railnoise/pipeline/pipeline.hpp"

using namespace railnoise;

static void speed_study(benchmark::State& state, const char* domain) {
  const auto c = config::read_case_file(RAILNOISE_SOURCE_DIR "/cases/urban_rolling_noise.toml",
                                        {std::string("run.domain=\"") + domain + "\""});
  double level = 0;
  for (auto _ : state) {
    const auto st = pipeline::run_speed_study(c, "");  // the CLI's study, without writing files
    level = st.points.back().sound.receivers.at(0).LAeq_dB;
  }
  state.counters["LAeq_200kmh_dB"] = level;
}

BENCHMARK_CAPTURE(speed_study, frequency_domain, "frequency")->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(speed_study, time_domain, "time")->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_MAIN();
