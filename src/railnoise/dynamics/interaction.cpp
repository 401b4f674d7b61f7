// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/dynamics/interaction.hpp"

#include <fmt/format.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>

#include "railnoise/core/error.hpp"
#include "railnoise/dynamics/lateral_step.hpp"
#include "railnoise/dynamics/newmark.hpp"
#include "railnoise/dynamics/rail_point.hpp"

namespace railnoise::dynamics {

using Eigen::VectorXd;

double solve_hertz_scalar(double C_H, double delta0, double a, double delta_guess) {
  if (delta0 <= 0.0) return 0.0;
  if (a <= 0.0) return C_H * delta0 * std::sqrt(delta0);
  double d = (delta_guess > 0.0 && delta_guess < delta0) ? delta_guess : delta0;
  for (int it = 0; it < 100; ++it) {
    const double sq = std::sqrt(d);
    const double psi = d + a * C_H * d * sq - delta0;
    const double dpsi = 1.0 + 1.5 * a * C_H * sq;
    double next = d - psi / dpsi;
    if (next <= 0.0) next = 0.5 * d;
    if (next > delta0) next = delta0;
    const bool done = std::abs(next - d) <= 1e-15 * delta0 + 1e-300;
    d = next;
    if (done) break;
  }
  return C_H * d * std::sqrt(d);
}

namespace {

// Series stiffness of Hertz spring and local rail compliance at force F.
double contact_tangent(double C_H, double F, double local_compliance) {
  const double kH = 1.5 * std::cbrt(C_H * C_H * std::max(F, 1e-3));
  return 1.0 / (1.0 / kH + local_compliance);
}

}  // namespace

namespace {

// The static stiffness of track, lateral rail (when coupled) and vehicle in one sparse matrix:
// track DOFs first, then the lateral rail's, then the vehicle's.
Eigen::SparseMatrix<double> static_stiffness(const InteractionModel& m, int nl) {
  const auto& V = *m.vehicle;
  const int nt = m.track->dof_count(), nv = V.dof_count(), n = nt + nl + nv;
  std::vector<Eigen::Triplet<double>> trip;
  auto add = [&](const Eigen::SparseMatrix<double>& A, int offset) {
    for (int k = 0; k < A.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(A, k); it; ++it)
        trip.emplace_back(offset + it.row(), offset + it.col(), it.value());
  };
  add(m.track->stiffness().to_sparse(), 0);
  if (nl > 0) add(m.lateral->track->stiffness().to_sparse(), nt);
  for (int i = 0; i < nv; ++i)
    for (int j = 0; j < nv; ++j)
      if (V.K(i, j) != 0.0) trip.emplace_back(nt + nl + i, nt + nl + j, V.K(i, j));
  Eigen::SparseMatrix<double> K(n, n);
  K.setFromTriplets(trip.begin(), trip.end());
  return K;
}

}  // namespace

StaticState static_equilibrium(const InteractionModel& m, const std::vector<double>& contact_x,
                               const std::vector<double>& drops) {
  const auto& T = *m.track;
  const auto& V = *m.vehicle;
  const int nl = m.lateral ? m.lateral->track->dof_count() : 0;
  const int nt = T.dof_count(), nv = V.dof_count(), n = nt + nl + nv, ov = nt + nl;
  const int nw = static_cast<int>(V.wheel_dofs.size());
  const Eigen::SparseMatrix<double> K = static_stiffness(m, nl);

  VectorXd f = VectorXd::Zero(n);
  for (int i = 0; i < nt; ++i) f(i) = T.gravity_load()[i];
  f.tail(nv) = V.gravity;

  std::vector<track::RailPoint> pts;
  std::vector<LateralContactPoint> lpts;
  for (int w = 0; w < nw; ++w) pts.push_back(T.rail_point(contact_x[w]));
  if (m.lateral)
    for (int w = 0; w < nw; ++w) lpts.push_back(lateral_contact_point(*m.lateral, contact_x[w]));

  // b_w = [N on the rail DOFs; e N_phi on the lateral rail's; -1 on the wheel DOF]: the contact
  // force F_w acts as +b_w F_w, and the gap is -b_w . y - drop.
  auto contact_vector = [&](int w) {
    std::vector<std::pair<int, double>> b;
    for (int q = 0; q < 4; ++q) b.emplace_back(pts[w].dofs[q], pts[w].shape(q));
    if (m.lateral)
      for (int q = 0; q < 8; ++q) b.emplace_back(nt + lpts[w].p.dofs[q], lpts[w].torque(q));
    b.emplace_back(ov + V.wheel_dofs[w], -1.0);
    return b;
  };
  auto gap = [&](int w, const VectorXd& yy) {
    double g = -drops[w];
    for (auto [i, bi] : contact_vector(w)) g -= bi * yy(i);
    return g;
  };
  auto solve = [&](const std::vector<double>& k, const VectorXd& rhs) {
    std::vector<Eigen::Triplet<double>> jt;
    for (int w = 0; w < nw; ++w)
      for (auto [i, bi] : contact_vector(w))
        for (auto [j, bj] : contact_vector(w)) jt.emplace_back(i, j, k[w] * bi * bj);
    Eigen::SparseMatrix<double> J(n, n);
    J.setFromTriplets(jt.begin(), jt.end());
    J += K;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(J);
    if (ldlt.info() != Eigen::Success)
      throw NumericalError("static equilibrium: the system matrix could not be factored");
    return VectorXd(ldlt.solve(rhs));
  };

  // Start: contacts as linear springs k0 (linearised Hertz at an equal share of the weight),
  // (K + sum k0 b b^T) y = f - sum k0 e b.
  const double share = V.total_weight_N() / nw;
  std::vector<double> k(nw, contact_tangent(m.hertz_constant, share, 0.0));
  VectorXd rhs0 = f;
  for (int w = 0; w < nw; ++w)
    for (auto [i, bi] : contact_vector(w)) rhs0(i) -= k[w] * drops[w] * bi;
  VectorXd y = solve(k, rhs0);

  // Newton with the exact law (and the local rail compliance in series).
  VectorXd F(nw);
  for (int iter = 0;; ++iter) {
    VectorXd r = K * y - f;
    for (int w = 0; w < nw; ++w) {
      F(w) = solve_hertz_scalar(m.hertz_constant, gap(w, y), pts[w].local_compliance, 0.0);
      k[w] = contact_tangent(m.hertz_constant, F(w), pts[w].local_compliance);
      for (auto [i, bi] : contact_vector(w)) r(i) -= bi * F(w);
    }
    const VectorXd dy = solve(k, -r);
    y += dy;
    if (dy.norm() <= 1e-12 * std::max(1e-9, y.norm())) break;
    if (iter == 100) throw NumericalError("static equilibrium did not converge in 100 Newton steps");
  }
  StaticState s;
  s.u = y.head(nt);
  s.lateral_u = y.segment(nt, nl);
  s.z = y.tail(nv);
  s.force.resize(nw);
  for (int w = 0; w < nw; ++w)
    s.force(w) = solve_hertz_scalar(m.hertz_constant, gap(w, y), pts[w].local_compliance, 0.0);
  return s;
}

double highest_natural_frequency(const track::FeTrack& track, double contact_stiffness) {
  // With material damping, the unrelaxed stiffness (the branches' whole weight) sets the limit.
  SymmetricBandMatrix Ku = track.stiffness();
  for (const auto& d : track.damped_parts())
    Ku.add_scaled(d.fit.unrelaxed_fraction() - d.fit.relaxed_fraction, d.nominal);
  const DiagonalBandOperator K(Ku);
  const auto mdiag = track.mass().diagonal();
  const int n = track.dof_count();
  // Power iteration on M^{-1/2} K M^{-1/2} (symmetric), Rayleigh quotient.
  VectorXd x = VectorXd::Ones(n), y(n), s(n);
  for (int i = 0; i < n; ++i) s(i) = 1.0 / std::sqrt(mdiag[i]);
  for (int i = 0; i < n; ++i) x(i) = (i % 2 ? 1.0 : -1.0) * (1.0 + 0.1 * std::sin(i));
  x.normalize();
  double lambda = 0;
  for (int it = 0; it < 3000; ++it) {
    VectorXd t = s.cwiseProduct(x);
    K.apply(t, y);
    y = s.cwiseProduct(y);
    const double l = x.dot(y);
    x = y.normalized();
    if (it > 50 && std::abs(l - lambda) <= 1e-10 * l) {
      lambda = l;
      break;
    }
    lambda = l;
  }
  // Weyl: adding k e e^T raises the largest eigenvalue of M^{-1/2} K M^{-1/2} by at most k / m_min.
  double m_min = 1e300;
  for (double x0 : track.rail_node_x()) {
    const auto p = track.rail_point(x0);
    m_min = std::min({m_min, mdiag[p.dofs[0]], mdiag[p.dofs[2]]});
  }
  return std::sqrt(lambda * 1.0001 + contact_stiffness / m_min);
}

}  // namespace railnoise::dynamics
