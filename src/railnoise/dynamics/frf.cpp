// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/dynamics/frf.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "railnoise/core/error.hpp"

namespace railnoise::dynamics {

namespace {

constexpr double kTol = 1e-9;

// One bay of the track at an end: mid-span to mid-span around its outermost support.
track::FeTrack end_bay(const track::FeTrack& T, bool right) {
  const auto& L = T.layout();
  const auto& sup = L.supports;
  if (sup.size() < 2)
    throw InputError(Diagnostic{"", 0, 0, "frf.ends", "non_reflecting",
                                "non-reflecting ends need a track of at least two supports"});
  const track::Support& outer = right ? sup.back() : sup.front();
  const double s = right ? sup.back().x_m - sup[sup.size() - 2].x_m : sup[1].x_m - sup[0].x_m;
  const double end = right ? T.x_max() : T.x_min();
  if (std::abs(std::abs(end - outer.x_m) - 0.5 * s) > 1e-6 || L.rail_pieces.empty())
    throw InputError(Diagnostic{"", 0, 0, "frf.ends", "non_reflecting",
                                fmt::format("non-reflecting ends need the track to end at mid-span: the end at "
                                            "{:.4f} m is {:.4f} m from its support (half a bay is {:.4f} m)",
                                            end, std::abs(end - outer.x_m), 0.5 * s)});
  if (L.fishplate && (L.fishplate->x_begin_m < T.x_min() + s || L.fishplate->x_end_m > T.x_max() - s))
    throw InputError(Diagnostic{"", 0, 0, "frf.ends", "non_reflecting",
                                "the fishplate reaches into an end bay: extend the track (frf.track_extension)"});
  track::TrackLayout bay = L;
  bay.fishplate.reset();
  bay.absorbing_length_m = 0;
  bay.rail_pieces = {{outer.x_m - 0.5 * s, outer.x_m + 0.5 * s}};
  bay.supports = {outer};
  return track::FeTrack(std::move(bay));
}

}  // namespace

// The track's stiffness at omega with its material damping (track/material_damping.hpp): the real
// part K + sum (Re K*/K - e0) K_nominal, the imaginary part sum Im K*/K K_nominal per damped part,
// the same complex stiffness the time integrators realise.
std::pair<SymmetricBandMatrix, SymmetricBandMatrix> dynamic_stiffness(const track::FeTrack& T, double omega) {
  SymmetricBandMatrix re = T.stiffness(), im = SymmetricBandMatrix::combination(0.0, re, 0.0, re);
  for (const auto& d : T.damped_parts()) {
    const auto m = d.fit.modulus_factor(omega);
    re.add_scaled(m.real() - d.fit.relaxed_fraction, d.nominal);
    im.add_scaled(m.imag(), d.nominal);
  }
  return {std::move(re), std::move(im)};
}

namespace {

// Dense D(w) = K*(w) + i w C - w^2 M of a (small) FE track.
Eigen::MatrixXcd dense_dynamic_stiffness(const track::FeTrack& T, double w) {
  const auto [K_re, K_im] = dynamic_stiffness(T, w);
  const int n = T.dof_count();
  Eigen::MatrixXcd D(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      D(i, j) = std::complex<double>(K_re(i, j) - w * w * T.mass()(i, j), w * T.damping()(i, j) + K_im(i, j));
  return D;
}

// The bay condensed to its end DOFs (left first, then right): D_bb - D_bi D_ii^-1 D_ib.
Eigen::MatrixXcd condensed_bay(const track::FeTrack& bay, double w) {
  const Eigen::MatrixXcd D = dense_dynamic_stiffness(bay, w);
  std::vector<int> b = bay.outer_end_dofs(false), r = bay.outer_end_dofs(true), in;
  b.insert(b.end(), r.begin(), r.end());
  for (int i = 0; i < bay.dof_count(); ++i)
    if (std::find(b.begin(), b.end(), i) == b.end()) in.push_back(i);
  const auto nb = static_cast<Eigen::Index>(b.size()), ni = static_cast<Eigen::Index>(in.size());
  Eigen::MatrixXcd Dbb(nb, nb), Dbi(nb, ni), Dii(ni, ni);
  for (Eigen::Index p = 0; p < nb; ++p) {
    for (Eigen::Index q = 0; q < nb; ++q) Dbb(p, q) = D(b[p], b[q]);
    for (Eigen::Index q = 0; q < ni; ++q) Dbi(p, q) = D(b[p], in[q]);
  }
  for (Eigen::Index p = 0; p < ni; ++p)
    for (Eigen::Index q = 0; q < ni; ++q) Dii(p, q) = D(in[p], in[q]);
  // D is complex symmetric: D_ib = D_bi^T.
  return Dbb - Dbi * Eigen::PartialPivLU<Eigen::MatrixXcd>(Dii).solve(Dbi.transpose());
}

}  // namespace

NonReflectingEnds::NonReflectingEnds(const track::FeTrack& T) {
  for (bool right : {false, true}) ends_.push_back(End{T.outer_end_dofs(right), end_bay(T, right), right});
}

Eigen::MatrixXcd NonReflectingEnds::continuation_stiffness(const End& e, double w) const {
  const Eigen::MatrixXcd S = condensed_bay(e.bay, w);
  const Eigen::Index m = S.rows() / 2;
  Eigen::MatrixXcd A = S.topLeftCorner(m, m), B = S.topRightCorner(m, m), C = S.bottomLeftCorner(m, m),
                   D = S.bottomRightCorner(m, m);
  // Cyclic reduction: after n steps the chain of 2^n bays; the coupling B of its two ends falls
  // as the waves' decay over the chain (with any damping, geometrically in 2^n).
  for (last_doublings_ = 1; last_doublings_ <= 64; ++last_doublings_) {
    const Eigen::MatrixXcd X = Eigen::PartialPivLU<Eigen::MatrixXcd>(D + A).inverse();
    const Eigen::MatrixXcd BX = B * X, CX = C * X;
    const Eigen::MatrixXcd A2 = A - BX * C, B2 = -BX * B, C2 = -CX * C, D2 = D - CX * B;
    A = A2, B = B2, C = C2, D = D2;
    if (B.norm() <= 1e-13 * A.norm() && C.norm() <= 1e-13 * D.norm()) break;
  }
  // The continuation beyond the right end extends to the right (seen at its first node: A); the
  // one beyond the left end extends to the left (seen at its last node: D).
  return e.right ? A : D;
}

std::vector<ComplexBandSolver::Entry> NonReflectingEnds::at(double w) const {
  std::vector<ComplexBandSolver::Entry> out;
  for (const auto& e : ends_) {
    const Eigen::MatrixXcd Z = continuation_stiffness(e, w);
    for (std::size_t p = 0; p < e.track_dofs.size(); ++p)
      for (std::size_t q = 0; q < e.track_dofs.size(); ++q)
        out.push_back({e.track_dofs[p], e.track_dofs[q], Z(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(q))});
  }
  return out;
}

std::vector<double> receptance_peaks(const std::vector<double>& f, const std::vector<std::complex<double>>& H) {
  std::vector<double> peaks;
  for (std::size_t i = 1; i + 1 < H.size(); ++i)
    if (std::abs(H[i]) > std::abs(H[i - 1]) && std::abs(H[i]) >= std::abs(H[i + 1])) peaks.push_back(f[i]);
  return peaks;
}

namespace {

// The harmonic matrix of the track at w: material damping of rail and pads, viscous pads, ballast
// and layer, the ends.
ComplexBandSolver harmonic_solver(const track::FeTrack& T, double w, const NonReflectingEnds* ends) {
  const auto [K_real, K_imag] = dynamic_stiffness(T, w);
  return ComplexBandSolver(K_real, T.damping(), T.mass(), w, &K_imag,
                           ends ? ends->at(w) : std::vector<ComplexBandSolver::Entry>{});
}

// u(x)/F at a rail point from the solution for a unit force at `force` (the static local
// deflection of the loaded element added at the load point: zero at nodes).
std::complex<double> response_at(const track::RailPoint& p, const std::vector<std::complex<double>>& u, bool at_load) {
  std::complex<double> r = 0;
  for (int q = 0; q < 4; ++q) r += p.shape(q) * u[p.dofs[q]];
  return at_load ? r + p.local_compliance : r;
}

void load_at(const track::RailPoint& p, std::vector<std::complex<double>>& b) {
  std::fill(b.begin(), b.end(), 0.0);
  for (int q = 0; q < 4; ++q) b[p.dofs[q]] += p.shape(q);
}

}  // namespace

std::vector<FrfCurve> harmonic_receptances(const track::FeTrack& T, const std::vector<double>& pts, const std::vector<std::string>& names,
                                           const std::vector<double>& f_Hz,
                                           const std::function<void(double)>& progress, const NonReflectingEnds* ends) {
  std::vector<track::RailPoint> rp;
  for (double x : pts) rp.push_back(T.rail_point(x));
  std::vector<FrfCurve> curves;
  for (std::size_t i = 0; i < pts.size(); ++i) curves.push_back({names[i], pts[i], pts[i], {}});
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = 0; j < pts.size(); ++j)
      if (i != j) curves.push_back({names[i] + "->" + names[j], pts[i], pts[j], {}});

  std::vector<std::complex<double>> b(T.dof_count());
  for (std::size_t k = 0; k < f_Hz.size(); ++k) {
    if (progress) progress(static_cast<double>(k) / static_cast<double>(f_Hz.size()));
    const ComplexBandSolver solver = harmonic_solver(T, 2 * std::numbers::pi * f_Hz[k], ends);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      load_at(rp[i], b);
      solver.solve_in_place(b.data());
      for (auto& cv : curves) {
        if (cv.x_force_m != pts[i]) continue;
        const std::size_t j = std::find(pts.begin(), pts.end(), cv.x_response_m) - pts.begin();
        cv.receptance.push_back(response_at(rp[j], b, i == j));
      }
    }
  }
  if (progress) progress(1.0);
  return curves;
}

std::vector<std::vector<std::complex<double>>> transfer_receptances(
    const track::FeTrack& T, double x_force_m, const std::vector<double>& x_response_m,
    const std::vector<double>& f_Hz, const NonReflectingEnds* ends) {
  const track::RailPoint load = T.rail_point(x_force_m);
  std::vector<track::RailPoint> rp;
  for (double x : x_response_m) rp.push_back(T.rail_point(x));
  std::vector<std::vector<std::complex<double>>> out;
  std::vector<std::complex<double>> b(T.dof_count());
  for (double f : f_Hz) {
    const ComplexBandSolver solver = harmonic_solver(T, 2 * std::numbers::pi * f, ends);
    load_at(load, b);
    solver.solve_in_place(b.data());
    std::vector<std::complex<double>> row;
    for (std::size_t r = 0; r < rp.size(); ++r)
      row.push_back(response_at(rp[r], b, std::abs(x_response_m[r] - x_force_m) < kTol));
    out.push_back(std::move(row));
  }
  return out;
}

std::vector<track::analytic::Mat2> lateral_receptances(const track::FeLateralTrack& T, double xF,
                                                       const std::vector<double>& xr, double w) {
  SymmetricBandMatrix re = T.stiffness(), im = SymmetricBandMatrix::combination(0.0, re, 0.0, re);
  for (const auto& d : T.damped_parts()) {
    const auto m = d.fit.modulus_factor(w);
    re.add_scaled(m.real() - d.fit.relaxed_fraction, d.nominal);
    im.add_scaled(m.imag(), d.nominal);
  }
  const ComplexBandSolver solver(re, T.damping(), T.mass(), w, &im);
  const track::LateralPoint load = T.point(xF);
  std::vector<track::LateralPoint> rp;
  for (double x : xr) rp.push_back(T.point(x));
  std::vector<track::analytic::Mat2> out(xr.size());
  std::vector<std::complex<double>> b(T.dof_count());
  for (int column = 0; column < 2; ++column) {
    std::fill(b.begin(), b.end(), 0.0);
    for (int q = 0; q < 8; ++q) b[load.dofs[q]] += column == 0 ? load.v(q) : load.phi(q);
    solver.solve_in_place(b.data());
    for (std::size_t r = 0; r < rp.size(); ++r) {
      std::complex<double> v = 0, phi = 0;
      for (int q = 0; q < 8; ++q) v += rp[r].v(q) * b[rp[r].dofs[q]], phi += rp[r].phi(q) * b[rp[r].dofs[q]];
      (column == 0 ? out[r].vv : out[r].vp) = v;
      (column == 0 ? out[r].pv : out[r].pp) = phi;
    }
  }
  return out;
}

}  // namespace railnoise::dynamics
