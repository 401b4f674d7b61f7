// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/dynamics/frf.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "railnoise/core/band_matrix.hpp"
#include "railnoise/dynamics/setup.hpp"
#include "railnoise/track/analytic.hpp"
#include "railnoise/track/fe_track.hpp"

namespace railnoise::dynamics {

std::vector<double> receptance_peaks(const std::vector<double>& f, const std::vector<std::complex<double>>& H) {
  std::vector<double> peaks;
  for (std::size_t i = 1; i + 1 < H.size(); ++i)
    if (std::abs(H[i]) > std::abs(H[i - 1]) && std::abs(H[i]) >= std::abs(H[i + 1])) peaks.push_back(f[i]);
  return peaks;
}

FrfResult compute_frf(const config::Case& input) {
  if (auto problems = validate_case(input); !problems.empty()) throw InputError(problems);
  FrfResult r;
  r.resolved = input;
  config::Case& c = r.resolved;
  const double s = c.track.sleeper_spacing_m, o = c.track.sleeper_offset_m;
  // Excitation points: above the first sleeper after the joint (or x = 0), and the next mid-span.
  std::vector<double> pts = c.frf.points_m;
  std::vector<std::string> names;
  if (pts.empty()) {
    const double x_ref = c.track.joint.enabled ? c.track.joint.position_m : 0.0;
    const double xs = o + std::floor((x_ref - o) / s + 1.0) * s;
    pts = {xs, xs + 0.5 * s};
    names = {"above_sleeper", "mid_span"};
    c.frf.points_m = pts;
  } else {
    for (double x : pts) names.push_back(fmt::format("x={:.4f}m", x));
  }
  const auto [lo, hi] = std::minmax_element(pts.begin(), pts.end());
  if (c.track.mass_matrix == "auto") c.track.mass_matrix = "consistent";
  if (!c.run.max_frequency_Hz || c.run.max_frequency_Hz < c.frf.f_max_Hz) c.run.max_frequency_Hz = c.frf.f_max_Hz;
  TrackBuild tb = build_track_layout(c, *lo, *hi, c.track.mass_matrix == "lumped");
  r.warnings = tb.warnings;
  const track::FeTrack T(tb.layout);
  r.dofs = T.dof_count();
  r.element_length_m = T.max_element_length();
  r.track_length_m = T.x_max() - T.x_min();
  std::vector<track::RailPoint> rp;
  for (double x : pts) rp.push_back(T.rail_point(x));

  SymmetricBandMatrix K_imag = T.rail_stiffness();
  K_imag = SymmetricBandMatrix::combination(tb.rail.loss_factor, K_imag, 0.0, K_imag);
  for (double f = c.frf.f_min_Hz; f <= c.frf.f_max_Hz * (1 + 1e-12); f += c.frf.f_step_Hz) r.f_Hz.push_back(f);

  for (std::size_t i = 0; i < pts.size(); ++i)
    r.curves.push_back({names[i], pts[i], pts[i], {}});
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = 0; j < pts.size(); ++j)
      if (i != j) r.curves.push_back({names[i] + "->" + names[j], pts[i], pts[j], {}});

  const int n = T.dof_count();
  std::vector<std::complex<double>> b(n);
  for (double f : r.f_Hz) {
    const double w = 2 * std::numbers::pi * f;
    ComplexBandSolver solver(T.stiffness(), T.damping(), T.mass(), w, &K_imag);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      std::fill(b.begin(), b.end(), 0.0);
      for (int q = 0; q < 4; ++q) b[rp[i].dofs[q]] = rp[i].shape(q);
      solver.solve_in_place(b.data());
      for (auto& cv : r.curves) {
        if (cv.x_force_m != pts[i]) continue;
        const std::size_t j = std::find(pts.begin(), pts.end(), cv.x_response_m) - pts.begin();
        std::complex<double> u = 0;
        for (int q = 0; q < 4; ++q) u += rp[j].shape(q) * b[rp[j].dofs[q]];
        if (i == j) u += rp[i].local_compliance;  // static local deflection (zero at nodes)
        cv.receptance.push_back(u);
      }
    }
  }

  // Resonances: simple-model estimates and the FE peaks nearest to them.
  r.peaks_above_sleeper_Hz = receptance_peaks(r.f_Hz, r.curves[0].receptance);
  if (r.curves.size() > 1 && pts.size() > 1) r.peaks_mid_span_Hz = receptance_peaks(r.f_Hz, r.curves[1].receptance);
  const auto& sup = c.track.support;
  const double mr = tb.rail.mass_per_length();
  const auto beam = analytic_beam(tb.rail);
  auto nearest = [](const std::vector<double>& peaks, double f0) {
    double best = 0;
    for (double p : peaks)
      if (best == 0 || std::abs(std::log(p / f0)) < std::abs(std::log(best / f0))) best = p;
    return best;
  };
  const double f_ballast = std::sqrt(sup.ballast_stiffness_N_per_m / (sup.sleeper_mass_kg + mr * s)) / (2 * std::numbers::pi);
  const double f_pad = std::sqrt(sup.pad_stiffness_N_per_m / (mr * s)) / (2 * std::numbers::pi);
  const double f_pp = track::analytic::pinned_pinned_frequency_timoshenko_Hz(beam, s);
  if (c.track.type == "slab") {
    const auto& so = c.track.slab;
    const double f_slab = std::sqrt(so.layer_stiffness_N_per_m2 / (so.density_kg_per_m3 * so.width_m * so.thickness_m + mr)) /
                          (2 * std::numbers::pi);
    r.resonances.push_back({"slab on layer", f_slab, nearest(r.peaks_above_sleeper_Hz, f_slab), names[0]});
  } else {
    r.resonances.push_back({"track on ballast", f_ballast, nearest(r.peaks_above_sleeper_Hz, f_ballast), names[0]});
  }
  r.resonances.push_back({"rail on pads", f_pad, nearest(r.peaks_above_sleeper_Hz, f_pad), names[0]});
  if (!r.peaks_mid_span_Hz.empty())
    r.resonances.push_back({"pinned-pinned", f_pp, nearest(r.peaks_mid_span_Hz, f_pp), names[1]});
  return r;
}

}  // namespace railnoise::dynamics
