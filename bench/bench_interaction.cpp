// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 2 speed benchmark: the reference scenario of bench/cases/reference_flat.toml (54E1, 60
// spans, 30 mm rounded flat, 100 km/h, dt 10 us, 24 m of travel). Prints wall time, steps per
// second and the peak force for the Newmark and central-difference schemes, with the mesh that
// keeps the peak force within 1 % of the mesh-converged value (see tests/dynamics).
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "railnoise/config/case_io.hpp"
#include "railnoise/pipeline/pipeline.hpp"

using namespace railnoise;

static void run_reference(benchmark::State& state, const std::vector<std::string>& sets) {
  const auto c = config::read_case_file(RAILNOISE_SOURCE_DIR "/bench/cases/reference_flat.toml", sets);
  const auto pr = pipeline::build(c);
  double peak = 0, wall = 0;
  for (auto _ : state) {
    const auto r = dynamics::simulate(pr.interaction, pr.settings);
    peak = r.wheels[0].peak_force_N;
    wall = r.wall_time_s;
  }
  state.counters["steps_per_s"] = pr.settings.steps / wall;
  state.counters["peak_force_kN"] = peak / 1e3;
  state.counters["dofs"] = pr.track->dof_count();
}

BENCHMARK_CAPTURE(run_reference, newmark_h0p3, std::vector<std::string>{"track.element_length=\"0.3 m\""})
    ->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(run_reference, newmark_h0p15, std::vector<std::string>{})
    ->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(run_reference, central_difference_h0p15,
                  std::vector<std::string>{"run.scheme=\"central_difference\""})
    ->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK_CAPTURE(run_reference, central_difference_h0p1,
                  std::vector<std::string>{"run.scheme=\"central_difference\"", "track.element_length=\"0.1 m\""})
    ->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_MAIN();
