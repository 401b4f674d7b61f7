// SPDX-License-Identifier: GPL-3.0-or-later
// Forced response of the waveguide rail (docs/waveguide.md §5).
//  - Continuous support: the pad/sleeper/ballast foundation of track/analytic (s(w) per metre,
//    Thompson 2024 eq. 3.34, smeared over the sleeper spacing) as a Winkler layer of s/b per unit
//    area under the foot (vertical; lateral: lateral_stiffness_ratio times it) in the SAFE matrix.
//  - Discrete supports: Heckl (1995), as track/analytic timoshenko_discrete_receptance, with the
//    free waveguide's Green's function between rigid-foot coordinates (mean vertical
//    displacement, rotation, mean lateral displacement of the foot bottom) at each support.
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "railnoise/core/error.hpp"
#include "railnoise/waveguide/response.hpp"

namespace railnoise::waveguide {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr double kDbPerNeper = 20.0 / std::numbers::ln10;

}  // namespace

void check_support(const SupportModel& s) {
  if (s.type != "continuous" && s.type != "discrete" && s.type != "free")
    throw_input_error("waveguide.support", s.type, "must be \"continuous\", \"discrete\" or \"free\"");
  if (!(s.sleeper_spacing_m > 0)) throw_input_error("track.sleeper_spacing", fmt::format("{:g} m", s.sleeper_spacing_m), "must be > 0");
  if (!(s.lateral_stiffness_ratio >= 0) || !std::isfinite(s.lateral_stiffness_ratio))
    throw_input_error("waveguide.lateral_stiffness_ratio", fmt::format("{:g}", s.lateral_stiffness_ratio), "must be a finite value >= 0");
  if (s.supports_each_side < 1 || s.supports_each_side > 500)
    throw_input_error("waveguide.supports_each_side", fmt::format("{}", s.supports_each_side), "must be in 1 .. 500");
  if (!(s.pad_length_m > 0 && s.pad_length_m < s.sleeper_spacing_m))
    throw_input_error("waveguide.pad_length", fmt::format("{:g} m", s.pad_length_m),
                      fmt::format("must lie in (0, sleeper_spacing = {:g} m)", s.sleeper_spacing_m));
  if (!(s.load_offset_m >= 0 && s.load_offset_m <= s.sleeper_spacing_m))
    throw_input_error("waveguide.load_offset", fmt::format("{:g} m", s.load_offset_m),
                      fmt::format("must lie in 0 .. sleeper_spacing ({:g} m)", s.sleeper_spacing_m));
}

WaveguideTrack::WaveguideTrack(const SectionMesh& mesh, const SafeMatrices& full, const SafeMatrices& model, double eta,
                               SupportModel support, double load_width_m, ResponsePatch response)
    : response_(response), mesh_(mesh), model_(model), eta_(eta), load_length_(load_width_m), support_(std::move(support)),
      patches_(section_patches(mesh, load_width_m)) {
  check_support(support_);
  if (!(eta >= 0 && eta < 1)) throw_input_error("track.rail.loss_factor", fmt::format("{:g}", eta), "must lie in [0, 1)");
  nodal_mass_ = Eigen::VectorXd(full.M.diagonal());
  const bool mean = response_ == ResponsePatch::section_mean;
  hv_ = model.restrict_vector(mean ? patches_.section_vertical : patches_.head_vertical);
  hl_ = model.restrict_vector(mean ? patches_.section_lateral : patches_.head_lateral);
  fv_ = model.restrict_vector(patches_.foot_vertical), fr_ = model.restrict_vector(patches_.foot_rocking);
  fl_ = model.restrict_vector(patches_.foot_lateral);
  layer_v_ = model.restrict_matrix(patches_.foot_layer.cast<cplx>());
  layer_l_ = model.restrict_matrix(patches_.foot_layer_lateral.cast<cplx>());
}

Eigen::SparseMatrix<cplx> WaveguideTrack::continuous_layer(double omega) const {
  const cplx s = track::analytic::continuous_foundation_stiffness(support_.support, support_.sleeper_spacing_m, omega);
  return s * layer_v_ + (support_.lateral_stiffness_ratio * s) * layer_l_;
}

WaveBasis WaveguideTrack::solve(double omega) const {
  if (support_.type != "continuous") return waves_at_frequency(model_, eta_, omega);
  const Eigen::SparseMatrix<cplx> S = continuous_layer(omega);
  return waves_at_frequency(model_, eta_, omega, &S);
}

std::vector<WaveResult> WaveguideTrack::labelled(const WaveBasis& w) const {
  std::vector<WaveResult> out;
  for (std::size_t j = 0; j < w.kappa.size(); ++j) {
    const cplx k = w.kappa[j];
    const bool propagating = std::abs(k.imag()) < k.real();
    // Labels cost a nodal expansion each: only the propagating waves get one.
    out.push_back({k, propagating ? wave_label(mesh_, model_, w.shapes.col(static_cast<Eigen::Index>(j)), nodal_mass_) : "evanescent",
                   kDbPerNeper * std::abs(k.imag()), propagating});
  }
  return out;
}

std::vector<WaveResult> WaveguideTrack::waves(double f_Hz) const { return labelled(solve(kTwoPi * f_Hz)); }

FrequencyResponse WaveguideTrack::response(double f_Hz, const std::vector<double>& x_m, std::vector<WaveResult>* waves_out) const {
  if (support_.type == "discrete") return discrete_response(f_Hz, x_m, waves_out);
  const WaveBasis w = solve(kTwoPi * f_Hz);
  if (waves_out) *waves_out = labelled(w);
  FrequencyResponse r;
  r.f_Hz = f_Hz;
  const Eigen::VectorXcd pv = w.project(hv_), pl = w.project(hl_);
  for (double x : x_m)
    r.vertical.push_back(w.transfer_patch(pv, pv, x, load_length_)), r.lateral.push_back(w.transfer_patch(pl, pl, x, load_length_));
  r.kappa = w.kappa;
  for (std::size_t j = 0; j < w.kappa.size(); ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    r.vertical_amplitude.push_back(w.residue[j] * pv(i) * pv(i));
    r.lateral_amplitude.push_back(w.residue[j] * pl(i) * pl(i));
  }
  return r;
}

}  // namespace railnoise::waveguide
