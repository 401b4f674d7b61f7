// SPDX-License-Identifier: GPL-3.0-or-later
// The train pass-by of a case (issue 13, items 6 and 7): which revolution of the run represents a
// wheel state, the states the train needs, and the baseline note of "with vs without flats".
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "railnoise/output/spectra.hpp"
#include "railnoise/pipeline/pipeline.hpp"

namespace railnoise::pipeline {

namespace {

// Where the flats of wheel 1 strike within a revolution: flat angle a is at the bottom when the
// wheel centre is at flat_reference_x + a R (+ k C). Sorted, in [0, C).
std::vector<double> impact_phases(const config::Case& c, double C) {
  std::vector<double> p;
  for (const auto& f : c.vehicle.flats) {
    if (f.wheel != 1) continue;
    const double x = c.vehicle.flat_reference_x_m + f.angle_rad * c.vehicle.wheel_radius_m;
    p.push_back(x - C * std::floor(x / C));
  }
  std::sort(p.begin(), p.end());
  return p;
}

}  // namespace

// The revolution's ends lie midway in the largest gap between impacts (for one flat: half a
// revolution from it), so that no impact straddles them; of the largest gaps, the one giving the
// earliest revolution at or after run.start_position.
RevolutionWindow revolution_window(const config::Case& c) {
  const double C = 2 * std::numbers::pi * c.vehicle.wheel_radius_m;
  const double start = c.run.start_position_m;
  RevolutionWindow w;
  w.x_start_m = start;
  const auto p = impact_phases(c, C);
  if (!p.empty()) {
    double largest = 0;
    for (std::size_t i = 0; i < p.size(); ++i) largest = std::max(largest, (i + 1 < p.size() ? p[i + 1] : p[0] + C) - p[i]);
    w.x_start_m = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double gap = (i + 1 < p.size() ? p[i + 1] : p[0] + C) - p[i];
      if (gap < largest * (1 - 1e-9)) continue;
      const double mid = p[i] + 0.5 * gap;
      w.x_start_m = std::min(w.x_start_m, mid + C * std::ceil((start - mid) / C - 1e-9));
    }
    w.impact_gap_m = largest;
  }
  w.x_end_m = w.x_start_m + C;
  return w;
}

// The axles without flats roll as the run without them; the baseline train has no flat at all.
bool passby_needs_run_without_flats(const config::Case& c) { return c.train.enabled && !c.vehicle.flats.empty(); }

namespace {

std::string roughness_of(const config::Case& c) {
  std::vector<std::string> parts;
  if (c.track.roughness != "none") parts.push_back(fmt::format("track.roughness = \"{}\"", c.track.roughness));
  if (c.track.irregularity != "none") parts.push_back(fmt::format("track.irregularity = \"{}\"", c.track.irregularity));
  if (!c.track.roughness_csv.empty()) parts.push_back("track.roughness_csv");
  if (c.vehicle.wheel_roughness != "none")
    parts.push_back(fmt::format("vehicle.wheel_roughness = \"{}\"", c.vehicle.wheel_roughness));
  if (!c.vehicle.wheel_roughness_csv.empty()) parts.push_back("vehicle.wheel_roughness_csv");
  if (c.track.joint.enabled) parts.push_back("track.joint");
  return fmt::format("{}", fmt::join(parts, ", "));
}

// The window's samples of a run (wheel 1 only), with the wheel centre's x at its first sample.
acoustics::WheelRevolution wheel_revolution(const config::Case& c, const dynamics::InteractionResult& r,
                                            const RevolutionWindow& w, const std::string& state) {
  const auto& h = r.field;
  const double V = c.run.speed_m_per_s, fs = h.sampling_rate_Hz;
  const auto first = static_cast<std::size_t>(std::lround((w.x_start_m - c.run.start_position_m) / V * fs));
  auto count = static_cast<std::size_t>(std::lround((w.x_end_m - w.x_start_m) / V * fs));
  if (first >= h.samples())
    throw InputError(at_key(c, "run.travel_distance", "the run does not reach the wheel revolution of the train pass-by"));
  count = std::min(count, h.samples() - first);
  auto cut = [&](const std::vector<double>& v) {
    return std::vector<double>(v.begin() + static_cast<std::ptrdiff_t>(first),
                               v.begin() + static_cast<std::ptrdiff_t>(first + count));
  };
  acoustics::WheelRevolution rev;
  rev.state = state;
  rev.contact_x0_m = c.run.start_position_m + V * h.t_s[first];
  auto& s = rev.histories;
  s.sampling_rate_Hz = fs;
  s.t_s = cut(h.t_s);
  s.rail_x_m = h.rail_x_m;
  s.sleeper_x_m = h.sleeper_x_m;
  for (const auto& v : h.rail_v) s.rail_v.push_back(cut(v));
  for (const auto& v : h.sleeper_v) s.sleeper_v.push_back(cut(v));
  s.wheel_v.push_back(cut(h.wheel_v.at(0)));
  return rev;
}

}  // namespace

std::string without_flats_baseline_note(const config::Case& c) {
  const std::string rough = roughness_of(c);
  return rough.empty() ? "baseline: the same case without vehicle.flats; the case has no roughness, so the baseline "
                         "is a smooth wheel on a smooth rail (the flat's effect is then an upper bound)"
                       : "baseline: the same case without vehicle.flats, keeping its roughness (" + rough + ")";
}

// As the run's field (pipeline.cpp): from 2 / T to max_frequency, T the revolution's duration.
signal::BandSet passby_bands(const Model& m) {
  const auto& c = m.resolved;
  const RevolutionWindow w = revolution_window(c);
  const double fs = 1.0 / (m.settings.dt_s * m.settings.record_every);
  const double samples = std::round((w.x_end_m - w.x_start_m) / c.run.speed_m_per_s * fs);
  return output::valid_bands(signal::BandKind::third_octave, 2.0 * fs / samples, c.run.max_frequency_Hz, fs, false);
}

acoustics::TrainPassby train_passby(const Model& m, const dynamics::InteractionResult& with_flats,
                                    const dynamics::InteractionResult* without_flats) {
  const config::Case& c = m.resolved;
  const RevolutionWindow w = revolution_window(c);
  const bool flats = !c.vehicle.flats.empty();
  const auto layout = acoustics::train_layout(c.train, flats);
  std::vector<acoustics::WheelRevolution> revs{wheel_revolution(c, with_flats, w, flats ? "with_flats" : "case")};
  RAILNOISE_ASSERT(without_flats != nullptr || !passby_needs_run_without_flats(c),
                   "the pass-by needs the run without the flats");
  // The same train without any flat (item 7: the baseline keeps the case's roughness).
  std::optional<acoustics::TrainLayout> baseline;
  if (flats && without_flats) {
    revs.push_back(wheel_revolution(c, *without_flats, w, "without_flats"));
    baseline = layout;
    for (auto& a : baseline->axles) a.state = 1;
  }
  const auto bands = passby_bands(m);
  auto p = acoustics::compute_train_passby(revs, layout, source_geometry(m), c.sound, receivers(c), bands,
                                           baseline ? &*baseline : nullptr, "efficiency_without_flats");
  p.revolutions = std::move(revs);
  if (baseline) p.notes.push_back("model efficiency_without_flats: the same train with no flat on any axle; " +
                                  without_flats_baseline_note(c));
  p.notes.push_back(fmt::format("the simulated revolution: wheel centre from x = {:.4f} to {:.4f} m{} (the same "
                                "stretch for every wheel state); independent of run.travel_distance",
                                w.x_start_m, w.x_end_m,
                                w.impact_gap_m ? fmt::format(", its ends midway between flat impacts {:.4f} m apart",
                                                             *w.impact_gap_m)
                                               : std::string()));
  const std::string rough = roughness_of(c);
  p.notes.push_back(rough.empty() ? "every wheel rolls on a smooth rail (the case has no roughness)"
                                  : "every wheel rolls on the case's roughness (" + rough + ")" +
                                        (flats ? "; the axles without flats have it too" : ""));
  return p;
}

}  // namespace railnoise::pipeline
