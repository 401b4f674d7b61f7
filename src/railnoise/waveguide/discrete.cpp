// SPDX-License-Identifier: GPL-3.0-or-later
// Waveguide rail on discrete supports (docs/waveguide.md §5.4): Heckl's method (Acustica 81 (1995)
// 559; Thompson 2024 eqs. 3.69-3.74) with the free waveguide's Green's function
//   G_pq(x) = sum_j r_j (p^T phi_j)(q^T phi_j) e^{-i kappa_j |x|}
// between three rigid-foot coordinates per support c_n = (v, theta, l): the supports' reactions are
// -K_n c_n with K_n = K(w) diag(1, int y^2 dy / b, lateral ratio); collocation gives
//   (I + G_SS K) c = G_SF,  u(x) = G_hF(x - x_F) - sum_n G_hS(x - x_n) K_n c_n.
// Each support acts over the pad length along x (a point support would add the logarithmically
// unbounded local compliance of the foot under a line load); the terms between the head and a
// support take the pad length for both (WaveBasis::transfer_patch), the head-head term the head
// patch's own length. The system matrix depends on the frequency only: factorised once
// (RailSolution), it serves every load pattern and load position.
#include <array>
#include <cmath>
#include <numbers>

#include "railnoise/waveguide/response.hpp"

namespace railnoise::waveguide {

RailSolution WaveguideTrack::solution(double f_Hz, double x_lo, double x_hi) const {
  RailSolution s;
  s.waves_ = solve(2 * std::numbers::pi * f_Hz);
  s.load_length_ = load_length_, s.pad_length_ = support_.pad_length_m, s.spacing_ = support_.sleeper_spacing_m;
  s.discrete_ = support_.type == "discrete";
  if (!s.discrete_) return s;
  const double L = s.spacing_, ls = s.pad_length_;
  s.n_lo_ = static_cast<int>(std::floor(std::min(x_lo, x_hi) / L)) - support_.supports_each_side;
  const int n_hi = static_cast<int>(std::ceil(std::max(x_lo, x_hi) / L)) + support_.supports_each_side;
  const int ns = s.ns_ = n_hi - s.n_lo_ + 1, dim = 3 * ns;
  const WaveBasis& w = s.waves_;
  s.P_ = {w.project(fv_), w.project(fr_), w.project(fl_)};
  const cplx K = track::analytic::support_dynamic_stiffness(support_.support, 2 * std::numbers::pi * f_Hz);
  s.Kc_ = {K, K * patches_.foot_rocking_arm_m2, K * support_.lateral_stiffness_ratio};
  // G_SS depends on the support distance only: blocks for |m - n| = 0 .. ns - 1.
  std::vector<Eigen::Matrix3cd> block(static_cast<std::size_t>(ns));
  for (int d = 0; d < ns; ++d)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) block[d](a, b) = w.transfer_patch(s.P_[a], s.P_[b], d * L, ls);
  Eigen::MatrixXcd A = Eigen::MatrixXcd::Identity(dim, dim);
  for (int m = 0; m < ns; ++m)
    for (int n = 0; n < ns; ++n)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) A(3 * m + a, 3 * n + b) += block[std::abs(m - n)](a, b) * s.Kc_[b];
  s.lu_.compute(A);
  return s;
}

std::vector<std::vector<cplx>> RailSolution::transfer(const Eigen::VectorXd& force, double xF,
                                                      const std::vector<Eigen::VectorXd>& responses,
                                                      const std::vector<double>& x_m) const {
  const Eigen::VectorXcd h = waves_.project(force);
  std::vector<Eigen::VectorXcd> q;
  for (const auto& r : responses) q.push_back(waves_.project(r));
  std::vector<std::vector<cplx>> out(q.size());
  for (std::size_t k = 0; k < q.size(); ++k)
    for (double x : x_m) out[k].push_back(waves_.transfer_patch(q[k], h, x - xF, load_length_));
  if (!discrete_) return out;
  const double L = spacing_, ls = pad_length_;
  Eigen::VectorXcd rhs(3 * ns_);
  for (int m = 0; m < ns_; ++m)
    for (int a = 0; a < 3; ++a) rhs(3 * m + a) = waves_.transfer_patch(P_[a], h, (n_lo_ + m) * L - xF, ls);
  const Eigen::VectorXcd c = lu_.solve(rhs);
  for (std::size_t k = 0; k < q.size(); ++k)
    for (std::size_t i = 0; i < x_m.size(); ++i)
      for (int n = 0; n < ns_; ++n)
        for (int b = 0; b < 3; ++b)
          out[k][i] -= waves_.transfer_patch(q[k], P_[b], x_m[i] - (n_lo_ + n) * L, ls) * Kc_[b] * c(3 * n + b);
  return out;
}

std::vector<cplx> RailSolution::transfer(const Eigen::VectorXd& force, double xF, const Eigen::VectorXd& response,
                                         const std::vector<double>& x_m) const {
  return transfer(force, xF, std::vector<Eigen::VectorXd>{response}, x_m)[0];
}

FrequencyResponse WaveguideTrack::discrete_response(double f_Hz, const std::vector<double>& x_m,
                                                     std::vector<WaveResult>* waves_out) const {
  const double xF = support_.load_offset_m;
  double x_hi = 0, x_lo = 0;
  for (double x : x_m) x_hi = std::max(x_hi, x), x_lo = std::min(x_lo, x);
  const RailSolution s = solution(f_Hz, xF + x_lo, xF + x_hi);
  if (waves_out) *waves_out = labelled(s.waves());
  std::vector<double> xa;
  for (double x : x_m) xa.push_back(xF + x);
  FrequencyResponse r;
  r.f_Hz = f_Hz;
  r.vertical = s.transfer(hv_, xF, hv_, xa);
  r.lateral = s.transfer(hl_, xF, hl_, xa);
  return r;
}

}  // namespace railnoise::waveguide
