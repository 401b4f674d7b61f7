// SPDX-License-Identifier: GPL-3.0-or-later
// What a run will need before it runs: an estimate of its peak memory and wall time from the sizes
// that drive them (time steps, DOFs, recorded channels, frequency points), checked against the
// memory budget run.max_memory. `railnoise check` prints the estimate; build() and frf() refuse a
// run above the budget with a ResourceError that names the keys to change.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "railnoise/config/case.hpp"

namespace railnoise::pipeline {

struct ResourceEstimate {
  std::string stage;                 // "time-domain run", "frequency-domain run", "virtual hammer test"
  double memory_bytes = 0;           // estimated peak resident memory of the process
  double seconds = 0;                // estimated wall time on one core of a current x86 machine (rough)
  std::vector<std::string> drivers;  // what makes it that large, each naming its keys
  // "1.2 GiB of memory, about 14 s"
  std::string summary() const;
};

// Sizes of a time-domain run, known once its track is meshed and its time step chosen.
struct TimeDomainSize {
  double steps = 0;  // kept in double: an absurd case must not overflow before it is refused
  int record_every = 1;
  double time_step_s = 0;
  bool explicit_scheme = false;
  int dofs = 0;
  int half_bandwidth = 0;
  std::size_t wheels = 0, probes = 0, field_rail_points = 0, field_sleepers = 0;
  bool second_run = false;  // sound.compare_without_flats: a second run while the first is held
  bool sound = false;       // sound.enabled: the rail's 2D BEM up to run.max_frequency
};
ResourceEstimate estimate_time_domain(const config::Case& c, const TimeDomainSize& n);
// Measured time of the coupled time loop per DOF and step (bench/README.md): the cost model of
// the estimate and of run.scheme = "auto".
double seconds_per_dof_step(bool explicit_scheme);

struct FrequencyDomainSize {
  int dofs = 0;
  int half_bandwidth = 0;
  std::size_t bands = 0, field_points = 0;
};
ResourceEstimate estimate_frequency_domain(const config::Case& c, const FrequencyDomainSize& n);

struct FrfSize {
  double frequencies = 0;
  int dofs = 0;
  int half_bandwidth = 0;
  std::size_t curves = 0;
};
ResourceEstimate estimate_frf(const config::Case& c, const FrfSize& n);

// "8 GiB", "512 MB", "2e9 B" -> bytes (binary and decimal prefixes); nullopt if not such a text.
std::optional<double> parse_memory_size(const std::string& text);
// The budget: run.max_memory, or for "auto" half of this machine's physical memory.
double memory_budget_bytes(const config::Case& c);
std::string format_bytes(double bytes);  // "1.21 GiB", "350 MiB"

// ResourceError at run.max_memory when the estimate exceeds the budget; the message lists the
// estimate's drivers so that the user sees which keys to change.
void check_budget(const config::Case& c, const ResourceEstimate& e);

}  // namespace railnoise::pipeline
