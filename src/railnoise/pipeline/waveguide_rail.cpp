// SPDX-License-Identifier: GPL-3.0-or-later
// The waveguide rail of the rolling path (waveguide_rail.hpp). Directions: the frequency module's
// vertical force pushes the rail down and its displacement is positive downwards, while the SAFE
// model's z is up; the two sign flips cancel in the vertical-vertical entries and leave a minus on
// the vertical-lateral ones (lateral: +y in both).
#include "railnoise/pipeline/waveguide_rail.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "railnoise/frequency/decay.hpp"
#include "railnoise/frequency/rolling.hpp"
#include "railnoise/pipeline/waveguide.hpp"

namespace railnoise::pipeline {
namespace {

// Load positions in a bay: the midpoints of 5 equal parts, as the beam path's span average
// (frequency::DiscreteTrack, LoadPosition::span_averaged); the continuous rail needs one.
std::vector<double> load_positions(const waveguide::SupportModel& s) {
  if (s.type != "discrete") return {0.0};
  std::vector<double> x;
  for (int j = 0; j < 5; ++j) x.push_back((j + 0.5) * s.sleeper_spacing_m / 5);
  return x;
}

struct Patterns {
  Eigen::VectorXd load_v, load_l, head_v, head_l, section_v;
};

frequency::RailSample sample(const waveguide::WaveguideTrack& t, const Patterns& p, const frequency::SampledTrack& st,
                             double f_Hz) {
  double lo = st.grid_load_x_m, hi = st.grid_load_x_m + st.grid_m.back();
  for (double x : st.load_x_m) lo = std::min(lo, x), hi = std::max(hi, x);
  const waveguide::RailSolution s = t.solution(f_Hz, lo, hi);
  frequency::RailSample r;
  r.f_Hz = f_Hz;
  for (double xF : st.load_x_m) {
    const auto v = s.transfer(p.load_v, xF, {p.head_v, p.head_l, p.section_v}, {xF});
    frequency::Mat2c A{};
    A[0][0] = v[0][0];
    std::array<waveguide::cplx, 2> rad = {v[2][0], 0.0};
    if (st.lateral) {
      const auto l = s.transfer(p.load_l, xF, {p.head_v, p.head_l, p.section_v}, {xF});
      A[0][1] = -l[0][0], A[1][0] = -v[1][0], A[1][1] = l[1][0], rad[1] = -l[2][0];
    }
    r.contact.push_back(A), r.radiating.push_back(rad);
  }
  std::vector<double> xg;
  for (double x : st.grid_m) xg.push_back(st.grid_load_x_m + x);
  r.transfer_vertical = s.transfer(p.load_v, st.grid_load_x_m, p.section_v, xg);
  if (st.lateral) r.transfer_lateral = s.transfer(p.load_l, st.grid_load_x_m, p.head_l, xg);
  return r;
}

}  // namespace

WaveguideRail waveguide_rail(const config::Case& c, const signal::BandSet& bands, int points_per_band, bool lateral) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto& w = c.waveguide;
  // The mesh (>= 6 elements per shear wavelength at f_max by default) and the Ritz basis (modes to
  // 3 f_max) carry the top band's upper edge (1.12 f_max) when f_max reaches its centre.
  const double f_top = bands.bands.back().centre;
  if (w.f_max_Hz < 0.98 * f_top)
    throw_input_error("waveguide.f_max", fmt::format("{:g} Hz", w.f_max_Hz),
                      fmt::format("the waveguide rail's mesh and basis must reach the top band, {:.5g} Hz "
                                  "(run.max_frequency = {:g} Hz)", f_top, c.run.max_frequency_Hz));
  const WaveguideModel wm = waveguide_section_model(c);
  const waveguide::ContactPatches cp = waveguide::contact_patches(wm.mesh, w.load_width_m, c.contact.lateral_offset_m);
  const waveguide::SectionPatches sp = waveguide::section_patches(wm.mesh, w.load_width_m);
  const waveguide::SafeMatrices model = waveguide::reduce_safe(
      wm.full, wm.reduction,
      {cp.load_vertical, cp.load_lateral, sp.foot_vertical, sp.foot_rocking, sp.foot_lateral, sp.section_vertical, sp.section_lateral});
  const waveguide::SupportModel support = waveguide_support_model(c);
  const waveguide::WaveguideTrack t(wm.mesh, wm.full, model, wm.material.loss_factor, support, w.load_width_m);
  const Patterns p{t.to_model(cp.load_vertical), t.to_model(cp.load_lateral), t.to_model(cp.head_vertical),
                   t.to_model(cp.head_lateral), t.to_model(cp.section_vertical)};
  WaveguideRail out;
  frequency::SampledTrack& st = out.track;
  st.name = "waveguide_" + support.type;
  st.support = support.support;
  st.sleeper_spacing_m = support.sleeper_spacing_m;
  st.discrete = support.type == "discrete";
  st.lateral = lateral;
  st.load_x_m = load_positions(support);
  st.grid_load_x_m = st.discrete ? 0.5 * st.sleeper_spacing_m : 0.0;
  for (double bays : frequency::en15461_standard_grid_bays()) st.grid_m.push_back(bays * st.sleeper_spacing_m);
  for (double f : frequency::interaction_sample_frequencies(bands, points_per_band)) st.samples.push_back(sample(t, p, st, f));
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.note = fmt::format(
      "waveguide rail (SAFE, docs/waveguide.md): {} nodes, {} DOF, Ritz basis {} DOF, {} support, {} load position(s); "
      "contact point y = {:.4g} m on the head top, its displacement the head's rigid-body motion (the Hertz spring holds "
      "the local compliance); radiating vertical: the section mean; {} frequencies in {:.3g} s",
      wm.mesh.nodes.size(), wm.full.dofs(), model.dofs(), support.type, st.load_x_m.size(), cp.contact_point.y,
      st.samples.size(), out.wall_time_s);
  return out;
}

}  // namespace railnoise::pipeline
