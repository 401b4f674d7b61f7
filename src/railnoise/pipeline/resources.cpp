// SPDX-License-Identifier: GPL-3.0-or-later
// The estimates count what the stages allocate (see dynamics/simulate.cpp's Recorder, the
// trajectories of excitation/rolling_circle and its table of rail heights,
// output::time_history_csv) and time it with costs measured on the bundled cases
// (bench/README.md: "Resource estimates"). They are meant to be within a factor of two of the
// measured peak, and on the high side; tests/pipeline/test_resources.cpp checks that against the
// peak resident memory the operating system reports.
#include "railnoise/pipeline/resources.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>

#include "railnoise/acoustics/bem2d/bands.hpp"
#include "railnoise/acoustics/sound_model.hpp"
#include "railnoise/core/error.hpp"
#include "railnoise/excitation/rail_height_table.hpp"
#include "railnoise/pipeline/model.hpp"

namespace railnoise::pipeline {

namespace {

constexpr double kMiB = 1024.0 * 1024.0;
constexpr double kProcessBaseBytes = 40 * kMiB;  // libraries, BEM tables, band sets
// Seconds per DOF and time step (measured: bundled cases, 4.6k DOFs, 2 cores of a 2020s x86; the
// band L D L^T solve of issue 14 halved Newmark's).
constexpr double kNewmarkSecondsPerDofStep = 12e-9;
constexpr double kCentralDifferenceSecondsPerDofStep = 4e-9;
// Sound stage and writing, per recorded value (FFT in bands, pass-by, CSV text): measured 72 ns at
// 144 k recorded instants rising to 320 ns at 829 k (memory traffic of the long histories).
double post_seconds_per_value(double rows) { return 40e-9 + 3e-16 * rows; }
// Harmonic solve of the track per DOF and frequency (complex band factorisation and solves).
constexpr double kFrfSecondsPerDofFrequency = 450e-9;

// Memory of the assembled track: K, C, M, the rail stiffness, the effective matrix and its
// factor, and the band operators of the explicit scheme; plus the state vectors.
double track_bytes(int dofs, int half_bandwidth) {
  return static_cast<double>(dofs) * (8.0 * (half_bandwidth + 1) * 10 + 8.0 * 24);
}

// The rail's 2D BEM up to f_max: a dense complex system per frequency, 3 frequencies per band,
// each band meshed for its highest (memory: the matrix and its factor; time: dominated by the
// N^2 boundary integrals, about 1 us each, measured 0.2 s at 10 kHz and 2.5 s at 40 kHz).
struct BemCost {
  double bytes = 0, seconds = 0;
  std::size_t top_elements = 0;
};
BemCost bem_cost(const config::Case& c) {
  std::string section;
  std::vector<std::string> ignored;
  const auto polygon = acoustics::rail_polygon(c.track.rail.section, c.sound, section, ignored);
  BemCost cost;
  for (int band : acoustics::bem2d::third_octave_bands(50.0, c.run.max_frequency_Hz)) {
    const double f = acoustics::bem2d::band_frequencies(band, 3).back();
    const auto n = static_cast<double>(acoustics::bem2d::make_mesh(polygon, f).elements.size());
    cost.seconds += 3 * n * n * 1e-6;
    cost.bytes = std::max(cost.bytes, 48 * n * n);
    cost.top_elements = static_cast<std::size_t>(n);
  }
  return cost;
}

std::string count(double n);

std::string bem_driver(const BemCost& bem) {
  return fmt::format("the rail's 2D BEM: {} elements in the highest band (run.max_frequency, sound.rail_section_y/z)",
                     bem.top_elements);
}

std::string count(double n) {
  if (n < 1e4) return fmt::format("{:.0f}", n);
  if (n < 1e6) return fmt::format("{:.1f} k", n / 1e3);
  if (n < 1e9) return fmt::format("{:.2f} M", n / 1e6);
  return fmt::format("{:.3g}", n);
}

std::string value_of(const config::Case& c, const std::string& key, const std::string& fallback) {
  const auto loc = c.locate(key);
  return loc.text.empty() ? fallback : loc.text;
}

// The machine's memory: physical pages, or a lower cgroup limit (containers).
double machine_memory_bytes() {
  double bytes = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
  std::ifstream cg("/sys/fs/cgroup/memory.max");
  std::string limit;
  if (cg >> limit && limit != "max") {
    double v = 0;
    const auto [p, ec] = std::from_chars(limit.data(), limit.data() + limit.size(), v);
    if (ec == std::errc() && v > 0) bytes = std::min(bytes, v);
  }
  return bytes > 0 ? bytes : 4096 * kMiB;
}

}  // namespace

std::string ResourceEstimate::summary() const {
  const std::string t = seconds < 1    ? "under a second"
                        : seconds < 120 ? fmt::format("about {:.0f} s", seconds)
                        : seconds < 7200 ? fmt::format("about {:.0f} min", seconds / 60)
                                         : fmt::format("about {:.1f} h", seconds / 3600);
  return fmt::format("{} of memory, {}", format_bytes(memory_bytes), t);
}

double seconds_per_dof_step(bool explicit_scheme) {
  return explicit_scheme ? kCentralDifferenceSecondsPerDofStep : kNewmarkSecondsPerDofStep;
}

ResourceEstimate estimate_time_domain(const config::Case& c, const TimeDomainSize& n) {
  ResourceEstimate e;
  e.stage = "time-domain run";
  const double W = static_cast<double>(n.wheels), P = static_cast<double>(n.probes);
  const double field = static_cast<double>(n.field_rail_points + n.field_sleepers);
  const double rows = std::floor(n.steps / n.record_every) + 1;
  // The recorder: time, 10 histories per wheel, 3 per probe, one per field point; the field's
  // copies of time and the wheel velocities; time_history.csv is written through a 1 MiB buffer.
  const double channels = 2 + 11 * W + 3 * P + field;
  const double recorded = 8 * rows * channels + kMiB;
  const double trajectories = 16 * W * (n.steps + 1);
  const double run = recorded + trajectories + track_bytes(n.dofs, n.half_bandwidth) + 48 * rows;
  // The rolling-circle search's table of rail heights while the trajectories are sampled (one
  // at a time, at most this size: a longer stretch takes several in turn).
  const double geometry_table = excitation::RailHeightTable::kMaxBytes;
  const BemCost bem = n.sound ? bem_cost(c) : BemCost{};
  // report.html re-reads the time history while the run's own is still held (report/history.cpp:
  // numbers only), plus a low-passed copy of one column at a time, and the plots' data and the page
  // (about 20 MiB, measured with /usr/bin/time on the urban case: 31 MiB for `railnoise report`).
  const double report = c.output.report ? 8 * rows * (1 + 10 * W + 3 * P + 2) + 24 * kMiB : 0;
  e.memory_bytes = kProcessBaseBytes + (n.second_run ? 2 : 1) * run + geometry_table + bem.bytes + report;
  const double per_step = seconds_per_dof_step(n.explicit_scheme);
  e.seconds = (n.second_run ? 2 : 1) * (n.steps * n.dofs * per_step + post_seconds_per_value(rows) * rows * channels) +
              bem.seconds;

  e.drivers.push_back(fmt::format("{} time steps of {:.3g} s: run.travel_distance = {} at run.speed = {}, the step "
                                  "from run.max_frequency = {} (run.time_step = {})",
                                  count(n.steps), n.time_step_s, value_of(c, "run.travel_distance", "2.4 m"),
                                  value_of(c, "run.speed", "100 km/h"), value_of(c, "run.max_frequency", "10 kHz"),
                                  value_of(c, "run.time_step", "auto")));
  e.drivers.push_back(fmt::format("{} DOFs of the track (run.max_frequency, track.elements_per_wavelength or "
                                  "track.element_length, run.track_extension)", count(n.dofs)));
  e.drivers.push_back(fmt::format("{} recorded instants (every output.sample_every = {} step) of {:.0f} channels: "
                                  "{} wheel(s), {} probe(s) (output.probes), {} rail points and {} sleepers of the "
                                  "sound field (sound.enabled, sound.field_spacing)",
                                  count(rows), n.record_every, channels, n.wheels, n.probes, n.field_rail_points,
                                  n.field_sleepers));
  if (n.second_run) e.drivers.push_back("a second run without the flats (sound.compare_without_flats)");
  if (n.sound) e.drivers.push_back(bem_driver(bem));
  return e;
}

ResourceEstimate estimate_frequency_domain(const config::Case& c, const FrequencyDomainSize& n) {
  ResourceEstimate e;
  e.stage = "frequency-domain run";
  const double values = static_cast<double>(n.bands) * static_cast<double>(n.field_points);
  const BemCost bem = bem_cost(c);
  e.memory_bytes = kProcessBaseBytes + track_bytes(n.dofs, n.half_bandwidth) + 8 * 8 * values + bem.bytes;
  e.seconds = 0.5 + 1e-6 * values + bem.seconds;
  e.drivers.push_back(fmt::format("{} third-octave bands to run.max_frequency = {} at {} field points (sound.field_"
                                  "spacing, track length)", n.bands, value_of(c, "run.max_frequency", "10 kHz"),
                                  count(static_cast<double>(n.field_points))));
  e.drivers.push_back(fmt::format("{} DOFs of the track (run.max_frequency, run.track_extension)", count(n.dofs)));
  e.drivers.push_back(bem_driver(bem));
  return e;
}

ResourceEstimate estimate_frf(const config::Case& c, const FrfSize& n) {
  ResourceEstimate e;
  e.stage = "virtual hammer test";
  const double curves = static_cast<double>(n.curves);
  // Results (frequency and one complex receptance per curve), CSV text, the complex band solver.
  e.memory_bytes = kProcessBaseBytes + n.frequencies * (8 + 16 * curves + 20 * (1 + 3 * curves)) +
                   track_bytes(n.dofs, n.half_bandwidth) + 16.0 * n.dofs * (3 * n.half_bandwidth + 4);
  e.seconds = n.frequencies * n.dofs * kFrfSecondsPerDofFrequency;
  e.drivers.push_back(fmt::format("{} frequencies: frf.f_min = {} to frf.f_max = {} in frf.f_step = {}",
                                  count(n.frequencies), value_of(c, "frf.f_min", "10 Hz"),
                                  value_of(c, "frf.f_max", "5 kHz"), value_of(c, "frf.f_step", "10 Hz")));
  e.drivers.push_back(fmt::format("{} DOFs of the track (the element length from frf.f_max; frf.points)",
                                  count(n.dofs)));
  return e;
}

std::optional<double> parse_memory_size(const std::string& text) {
  static constexpr std::array<std::pair<std::string_view, double>, 9> kUnits{{{"B", 1},
                                                                             {"kB", 1e3},
                                                                             {"MB", 1e6},
                                                                             {"GB", 1e9},
                                                                             {"TB", 1e12},
                                                                             {"KiB", 1024.0},
                                                                             {"MiB", kMiB},
                                                                             {"GiB", 1024 * kMiB},
                                                                             {"TiB", 1024 * 1024 * kMiB}}};
  const char* b = text.data();
  const char* end = b + text.size();
  while (b < end && *b == ' ') ++b;
  double v = 0;
  const auto [p, ec] = std::from_chars(b, end, v);
  if (ec != std::errc() || !std::isfinite(v) || v <= 0) return std::nullopt;
  std::string_view unit(p, static_cast<std::size_t>(end - p));
  while (!unit.empty() && unit.front() == ' ') unit.remove_prefix(1);
  while (!unit.empty() && unit.back() == ' ') unit.remove_suffix(1);
  for (const auto& [sym, scale] : kUnits)
    if (unit == sym) return v * scale;
  return std::nullopt;
}

double memory_budget_bytes(const config::Case& c) {
  if (const auto v = parse_memory_size(c.run.max_memory)) return *v;
  return 0.5 * machine_memory_bytes();
}

std::string format_bytes(double bytes) {
  if (bytes < 1024 * kMiB) return fmt::format("{:.0f} MiB", bytes / kMiB);
  return fmt::format("{:.3g} GiB", bytes / (1024 * kMiB));
}

void check_budget(const config::Case& c, const ResourceEstimate& e) {
  const double budget = memory_budget_bytes(c);
  if (e.memory_bytes <= budget) return;
  const bool automatic = !parse_memory_size(c.run.max_memory).has_value();
  std::string rule = fmt::format("the {} needs {} of memory, more than the budget of {}{}. What makes it that large:",
                                 e.stage, format_bytes(e.memory_bytes), format_bytes(budget),
                                 automatic ? " (auto: half of this machine's memory)" : "");
  for (const auto& d : e.drivers) rule += "\n      - " + d;
  rule += "\n    Reduce one of these, or raise run.max_memory if the machine has the memory.";
  throw ResourceError(at_key(c, "run.max_memory", rule, fmt::format("\"{}\"", c.run.max_memory)));
}

}  // namespace railnoise::pipeline
