// SPDX-License-Identifier: GPL-3.0-or-later
// SAFE matrices, free waves at a wavenumber and at a frequency (docs/waveguide.md §2-§3).
#include "railnoise/waveguide/safe.hpp"

#include <fmt/format.h>
#include <lapacke.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "railnoise/core/error.hpp"

namespace railnoise::waveguide {
namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

// Dunavant degree-4 rule on the reference triangle (weights sum to 1): exact for the mass matrix
// of quadratic triangles with straight sides.
struct GaussPoint {
  double xi, eta, w;
};
constexpr std::array<GaussPoint, 6> kGauss = {{
    {0.445948490915965, 0.445948490915965, 0.223381589678011},
    {0.108103018168070, 0.445948490915965, 0.223381589678011},
    {0.445948490915965, 0.108103018168070, 0.223381589678011},
    {0.091576213509771, 0.091576213509771, 0.109951743655322},
    {0.816847572980459, 0.091576213509771, 0.109951743655322},
    {0.091576213509771, 0.816847572980459, 0.109951743655322},
}};

struct ShapeValues {
  std::array<double, 6> N, dy, dz;
  double weight = 0.0;  // Gauss weight times area
};

ShapeValues shape_at(const SectionMesh& mesh, const std::array<int, 6>& t, const GaussPoint& g) {
  const double L1 = 1.0 - g.xi - g.eta, L2 = g.xi, L3 = g.eta;
  ShapeValues s;
  s.N = {L1 * (2 * L1 - 1), L2 * (2 * L2 - 1), L3 * (2 * L3 - 1), 4 * L1 * L2, 4 * L2 * L3, 4 * L3 * L1};
  const std::array<double, 6> dxi = {-(4 * L1 - 1), 4 * L2 - 1, 0.0, 4 * (L1 - L2), 4 * L3, -4 * L3};
  const std::array<double, 6> deta = {-(4 * L1 - 1), 0.0, 4 * L3 - 1, -4 * L2, 4 * L2, 4 * (L1 - L3)};
  double y_xi = 0, y_eta = 0, z_xi = 0, z_eta = 0;
  for (int i = 0; i < 6; ++i) {
    const Point p = mesh.nodes[t[i]];
    y_xi += dxi[i] * p.y, y_eta += deta[i] * p.y, z_xi += dxi[i] * p.z, z_eta += deta[i] * p.z;
  }
  const double det = y_xi * z_eta - y_eta * z_xi;
  if (!(det > 0)) throw NumericalError("waveguide mesh: a triangle with a non-positive Jacobian");
  for (int i = 0; i < 6; ++i) {
    s.dy[i] = (z_eta * dxi[i] - z_xi * deta[i]) / det;
    s.dz[i] = (-y_eta * dxi[i] + y_xi * deta[i]) / det;
  }
  s.weight = 0.5 * det * g.w;
  return s;
}

// Isotropic D with Lame constants; products of the B matrices written out per node pair i, j.
void add_element(const SectionMesh& mesh, const std::array<int, 6>& t, const Material& mat, int n,
                 Triplets& k0, Triplets& k1, Triplets& k2, Triplets& mm) {
  const double E = mat.youngs_modulus_Pa, nu = mat.poisson_ratio;
  const double mu = E / (2 * (1 + nu)), lam = E * nu / ((1 + nu) * (1 - 2 * nu)), l2m = lam + 2 * mu;
  for (const GaussPoint& g : kGauss) {
    const ShapeValues s = shape_at(mesh, t, g);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        const double w = s.weight, Ni = s.N[i], Nj = s.N[j];
        const double yy = s.dy[i] * s.dy[j], zz = s.dz[i] * s.dz[j], yz = s.dy[i] * s.dz[j], zy = s.dz[i] * s.dy[j];
        const int xi = dof_ux(t[i]), xj = dof_ux(t[j]);
        const int yi = dof_uy(n, t[i]), yj = dof_uy(n, t[j]), zi = dof_uz(n, t[i]), zj = dof_uz(n, t[j]);
        // K0 = int B1^T D B1 (gamma_xy, gamma_xz from u_x; eps_yy, eps_zz, gamma_yz from u_y, u_z).
        k0.emplace_back(xi, xj, w * mu * (yy + zz));
        k0.emplace_back(yi, yj, w * (l2m * yy + mu * zz));
        k0.emplace_back(zi, zj, w * (l2m * zz + mu * yy));
        k0.emplace_back(yi, zj, w * (lam * yz + mu * zy));
        k0.emplace_back(zi, yj, w * (lam * zy + mu * yz));
        // K2 = int B2^T D B2 (eps_xx, gamma_xy, gamma_xz from the x-derivative).
        k2.emplace_back(xi, xj, w * l2m * Ni * Nj);
        k2.emplace_back(yi, yj, w * mu * Ni * Nj);
        k2.emplace_back(zi, zj, w * mu * Ni * Nj);
        // C = K1(a, b) = lam N_i N_j,y - mu N_j N_i,y (and z); K1s = [[0, C], [C^T, 0]].
        const double cy = w * (lam * Ni * s.dy[j] - mu * Nj * s.dy[i]);
        const double cz = w * (lam * Ni * s.dz[j] - mu * Nj * s.dz[i]);
        k1.emplace_back(xi, yj, cy), k1.emplace_back(yj, xi, cy);
        k1.emplace_back(xi, zj, cz), k1.emplace_back(zj, xi, cz);
        const double m = w * mat.density_kg_per_m3 * Ni * Nj;
        mm.emplace_back(xi, xj, m), mm.emplace_back(yi, yj, m), mm.emplace_back(zi, zj, m);
      }
  }
}

// Square root with Im k <= 0; a real k (a lossless propagating wave, up to the eigensolver's
// rounding) is taken with Re k > 0 (positive phase velocity).
cplx outgoing_sqrt(cplx k2) {
  cplx k = std::sqrt(k2);
  const bool real = std::abs(k.imag()) <= 1e-9 * std::abs(k);
  if (real ? k.real() < 0.0 : k.imag() > 0.0) k = -k;
  return k;
}

Eigen::MatrixXcd dense(const Eigen::SparseMatrix<double>& s) { return Eigen::MatrixXd(s).cast<cplx>(); }

// Q = -B^{-1} A of the linear eigenproblem in lambda = kappa^2 (docs/waveguide.md eq. 3.2):
//   A = [[A_aa, e C], [0, A_bb]],  B = e [[K2_aa, 0], [C^T, K2_bb]],  A = e K0 - w^2 M + S.
Eigen::MatrixXcd lambda_matrix(const SafeMatrices& m, cplx e, double omega, const Eigen::SparseMatrix<cplx>* extra) {
  const int n = m.axial, nb = m.inplane, N = m.dofs();
  Eigen::MatrixXcd A = e * dense(m.K0) - omega * omega * dense(m.M);
  if (extra) A += Eigen::MatrixXcd(*extra);
  A.block(0, n, n, nb) = e * dense(m.K1s).block(0, n, n, nb);
  A.block(n, 0, nb, n).setZero();
  const Eigen::MatrixXcd K2 = dense(m.K2);
  const Eigen::MatrixXcd Ct = dense(m.K1s).block(n, 0, nb, n);
  Eigen::MatrixXcd Q(N, N);
  Q.topRows(n) = K2.topLeftCorner(n, n).llt().solve(A.topRows(n)) / e;
  const Eigen::MatrixXcd rb = A.bottomRows(nb) / e - Ct * Q.topRows(n);
  Q.bottomRows(nb) = K2.bottomRightCorner(nb, nb).llt().solve(rb);
  return -Q;
}

}  // namespace

void check_material(const Material& m) {
  auto bad = [](const char* key, double v, const char* rule) {
    throw_input_error(key, fmt::format("{:g}", v), rule);
  };
  if (!(m.youngs_modulus_Pa > 0) || !std::isfinite(m.youngs_modulus_Pa)) bad("track.rail.youngs_modulus", m.youngs_modulus_Pa, "must be > 0");
  if (!(m.poisson_ratio > -1 && m.poisson_ratio < 0.5)) bad("track.rail.poisson_ratio", m.poisson_ratio, "must lie in (-1, 0.5)");
  if (!(m.density_kg_per_m3 > 0) || !std::isfinite(m.density_kg_per_m3)) bad("track.rail.density", m.density_kg_per_m3, "must be > 0");
  if (!(m.loss_factor >= 0 && m.loss_factor < 1)) bad("track.rail.loss_factor", m.loss_factor, "must lie in [0, 1)");
}

SafeMatrices assemble_safe(const SectionMesh& mesh, const Material& material) {
  check_material(material);
  SafeMatrices m;
  m.nodes = static_cast<int>(mesh.nodes.size());
  m.axial = m.nodes, m.inplane = 2 * m.nodes;
  Triplets k0, k1, k2, mm;
  for (const auto& t : mesh.triangles) add_element(mesh, t, material, m.nodes, k0, k1, k2, mm);
  const int N = m.dofs();
  for (auto* p : {&m.K0, &m.K1s, &m.K2, &m.M}) p->resize(N, N);
  m.K0.setFromTriplets(k0.begin(), k0.end());
  m.K1s.setFromTriplets(k1.begin(), k1.end());
  m.K2.setFromTriplets(k2.begin(), k2.end());
  m.M.setFromTriplets(mm.begin(), mm.end());
  return m;
}

std::vector<double> frequencies_at_wavenumber_Hz(const SafeMatrices& m, double kappa, int count,
                                                 const Eigen::SparseMatrix<double>* extra) {
  if (!std::isfinite(kappa)) throw_input_error("wavenumber", fmt::format("{:g}", kappa), "must be finite");
  Eigen::SparseMatrix<double> K = m.K0 + kappa * m.K1s + kappa * kappa * m.K2;
  if (extra) K += *extra;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(K), Eigen::MatrixXd(m.M),
                                                               Eigen::EigenvaluesOnly);
  std::vector<double> f;
  for (int i = 0; i < std::min<int>(count, static_cast<int>(es.eigenvalues().size())); ++i)
    f.push_back(std::sqrt(std::max(0.0, es.eigenvalues()(i))) / (2 * std::numbers::pi));
  return f;
}

WaveBasis waves_at_frequency(const SafeMatrices& m, double loss_factor, double omega,
                             const Eigen::SparseMatrix<cplx>* extra) {
  if (!(omega > 0) || !std::isfinite(omega))
    throw_input_error("frequency", fmt::format("{:g} Hz", omega / (2 * std::numbers::pi)), "must be a finite value > 0");
  const cplx e(1.0, loss_factor);
  const int n = m.axial, N = m.dofs();
  Eigen::MatrixXcd Q = lambda_matrix(m, e, omega, extra);
  Eigen::VectorXcd lambda(N);
  Eigen::MatrixXcd V(N, N);
  lapack_complex_double vl_dummy;
  const lapack_int info = LAPACKE_zgeev(LAPACK_COL_MAJOR, 'N', 'V', N, reinterpret_cast<lapack_complex_double*>(Q.data()), N,
                                        reinterpret_cast<lapack_complex_double*>(lambda.data()), &vl_dummy, 1,
                                        reinterpret_cast<lapack_complex_double*>(V.data()), N);
  if (info != 0) throw NumericalError(fmt::format("waveguide: zgeev failed (info {})", info));
  WaveBasis w;
  w.omega = omega;
  w.shapes.resize(N, N);
  const Eigen::SparseMatrix<cplx> K1s = m.K1s.cast<cplx>(), K2 = m.K2.cast<cplx>();
  for (int j = 0; j < N; ++j) {
    const cplx k = outgoing_sqrt(lambda(j));
    Eigen::VectorXcd phi = V.col(j);
    phi.head(n) *= k;  // u~_x = kappa v_a
    const Eigen::VectorXcd d = e * (K1s * phi + 2.0 * k * (K2 * phi));
    const cplx denom = phi.transpose() * d;
    w.kappa.push_back(k);
    w.shapes.col(j) = phi;
    w.residue.push_back(cplx(0, -1) / denom);
  }
  return w;
}

Eigen::VectorXcd WaveBasis::project(const Eigen::VectorXd& weights) const {
  return shapes.transpose() * weights.cast<cplx>();
}

Eigen::VectorXcd SafeMatrices::expand(const Eigen::VectorXcd& q) const {
  return reduced() ? Eigen::VectorXcd(basis.cast<cplx>() * q) : q;
}

Eigen::VectorXd SafeMatrices::restrict_vector(const Eigen::VectorXd& nodal) const {
  return reduced() ? Eigen::VectorXd(basis.transpose() * nodal) : nodal;
}

Eigen::SparseMatrix<cplx> SafeMatrices::restrict_matrix(const Eigen::SparseMatrix<cplx>& nodal) const {
  if (!reduced()) return nodal;
  const Eigen::MatrixXcd B = basis.cast<cplx>();
  return Eigen::MatrixXcd(B.transpose() * (nodal * B)).sparseView();
}

cplx WaveBasis::transfer(const Eigen::VectorXcd& q, const Eigen::VectorXcd& p, double x_m) const {
  const double ax = std::abs(x_m);
  cplx sum = 0;
  for (std::size_t j = 0; j < kappa.size(); ++j) {
    if (kappa[j].imag() * ax < -40.0) continue;  // decayed by more than e^{-40}
    const cplx decay = std::exp(cplx(0, -1) * kappa[j] * ax);
    if (std::abs(decay) < 1e-300) continue;
    sum += residue[j] * q(static_cast<Eigen::Index>(j)) * p(static_cast<Eigen::Index>(j)) * decay;
  }
  return sum;
}

cplx patch_overlap(cplx kappa, double x_m, double l) {
  const double ax = std::abs(x_m);
  const cplx c = cplx(0, 1) * kappa;
  if (l <= 0) return std::exp(-c * ax);
  if (std::abs(c * l) < 1e-4) return std::exp(-c * ax);  // both patches shorter than the wave
  if (ax >= l) {
    // Disjoint patches: e^{-c x} (sinh(c l / 2) / (c l / 2))^2, written without overflow.
    const cplx h = c * l;
    const cplx g = (1.0 - std::exp(-h)) / h;  // e^{-c l/2} sinh(c l/2)/(c l/2)
    return std::exp(-c * (ax - l)) * g * g;
  }
  // Overlapping patches (|x| < l): (1/l^2) int_{-l}^{l} (l - |u|) e^{-c |x + u|} du, split at u = -x.
  auto tri = [&](double a, double b, double sgn_u, double sgn_v) {
    // int_a^b (l - sgn_u u) e^{-c sgn_v (x + u)} du, for the piece where |u| = sgn_u u, |x+u| = sgn_v (x+u).
    const cplx q = c * sgn_v;
    auto F = [&](double u) { return -std::exp(-q * (ax + u)) * ((l - sgn_u * u) / q - sgn_u / (q * q)); };
    return F(b) - F(a);
  };
  cplx sum = tri(-l, -ax, -1, -1) + tri(-ax, 0.0, -1, 1) + tri(0.0, l, 1, 1);
  return sum / (l * l);
}

cplx WaveBasis::transfer_patch(const Eigen::VectorXcd& q, const Eigen::VectorXcd& p, double x_m, double l) const {
  cplx sum = 0;
  // A wave decayed by e^{-40} (4e-18) over the gap between the patches adds nothing: skipped before
  // its exponentials are formed (most of the basis's waves are strongly evanescent; this is what makes
  // the discrete supports' Green's-function sums cheap).
  const double gap = std::abs(x_m) - l;
  for (std::size_t j = 0; j < kappa.size(); ++j) {
    if (gap > 0 && kappa[j].imag() * gap < -40.0) continue;
    const cplx f = patch_overlap(kappa[j], x_m, l);
    if (std::abs(f) < 1e-300) continue;
    sum += residue[j] * q(static_cast<Eigen::Index>(j)) * p(static_cast<Eigen::Index>(j)) * f;
  }
  return sum;
}

cplx WaveBasis::transfer(const Eigen::VectorXd& response, const Eigen::VectorXd& force, double x_m) const {
  return transfer(project(response), project(force), x_m);
}

}  // namespace railnoise::waveguide
