// SPDX-License-Identifier: GPL-3.0-or-later
// Independent check of the SAFE dispersion (docs/waveguide.md §7.1): a 3D solid finite-element model
// of a rail segment of length L, the section mesh extruded along x into `layers` 18-node wedges
// (the 6-node triangle times the 3-node line: a complete quadratic in x), assembled from the full
// 3D strain-displacement matrix (no e^{-i kappa x} assumed anywhere), and closed by the Bloch-periodic
// condition u(x = L) = e^{-i kappa L} u(x = 0) (Floquet; e.g. Mead, JSV 190 (1996) 495). For a wave
// kappa the reduced problem T^H K T q = w^2 T^H M T q is Hermitian; written as the real symmetric
// problem [[Re, -Im], [Im, Re]] of twice the size (every eigenvalue twice) it is solved by
// shift-invert Lanczos (Spectra). As the wedges shorten, its frequencies converge to the SAFE
// model's of the same section mesh (the SAFE model is the limit of exact x-dependence).
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/MatOp/SymShiftInvert.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "railnoise/core/error.hpp"
#include "railnoise/waveguide/safe.hpp"

namespace railnoise::waveguide {
namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

// Dunavant degree 4 on the triangle (L1, L2, weight; weights sum to 1) and 3-point Gauss on [-1, 1].
constexpr std::array<std::array<double, 3>, 6> kTri = {{
    {0.445948490915965, 0.445948490915965, 0.223381589678011}, {0.108103018168070, 0.445948490915965, 0.223381589678011},
    {0.445948490915965, 0.108103018168070, 0.223381589678011}, {0.091576213509771, 0.091576213509771, 0.109951743655322},
    {0.816847572980459, 0.091576213509771, 0.109951743655322}, {0.091576213509771, 0.816847572980459, 0.109951743655322},
}};
constexpr std::array<double, 3> kLineX = {-0.7745966692414834, 0.0, 0.7745966692414834};
constexpr std::array<double, 3> kLineW = {5.0 / 9, 8.0 / 9, 5.0 / 9};

struct Wedge {
  std::array<int, 18> node;  // global node numbers: triangle node i on x-plane a is node[3 i + a]
};

// Triangle shape functions and their y, z derivatives (straight sides: an affine map) at (L1, L2).
void triangle_shapes(const SectionMesh& m, const std::array<int, 6>& t, double a, double b, std::array<double, 6>& N,
                     std::array<double, 6>& dy, std::array<double, 6>& dz, double& area) {
  const double L0 = 1 - a - b;
  N = {L0 * (2 * L0 - 1), a * (2 * a - 1), b * (2 * b - 1), 4 * L0 * a, 4 * a * b, 4 * b * L0};
  const std::array<double, 6> da = {-(4 * L0 - 1), 4 * a - 1, 0.0, 4 * (L0 - a), 4 * b, -4 * b};
  const std::array<double, 6> db = {-(4 * L0 - 1), 0.0, 4 * b - 1, -4 * a, 4 * a, 4 * (L0 - b)};
  const Point p0 = m.nodes[t[0]], p1 = m.nodes[t[1]], p2 = m.nodes[t[2]];
  const double ya = p1.y - p0.y, yb = p2.y - p0.y, za = p1.z - p0.z, zb = p2.z - p0.z, det = ya * zb - yb * za;
  for (int i = 0; i < 6; ++i) dy[i] = (zb * da[i] - za * db[i]) / det, dz[i] = (-yb * da[i] + ya * db[i]) / det;
  area = 0.5 * det;
}

// One wedge's stiffness and mass into the triplets (DOF 3 node + direction, direction 0 = x).
void add_wedge(const SectionMesh& m, const std::array<int, 6>& t, const Wedge& w, double h, const Material& mat,
               Triplets& K, Triplets& M) {
  const double E = mat.youngs_modulus_Pa, nu = mat.poisson_ratio;
  const double mu = E / (2 * (1 + nu)), lam = E * nu / ((1 + nu) * (1 - 2 * nu));
  Eigen::Matrix<double, 6, 6> D = Eigen::Matrix<double, 6, 6>::Zero();
  D.topLeftCorner<3, 3>().setConstant(lam);
  for (int i = 0; i < 3; ++i) D(i, i) += 2 * mu, D(3 + i, 3 + i) = mu;
  Eigen::Matrix<double, 54, 54> ke = Eigen::Matrix<double, 54, 54>::Zero(), me = ke;
  for (const auto& g : kTri)
    for (int q = 0; q < 3; ++q) {
      std::array<double, 6> N, dy, dz;
      double area;
      triangle_shapes(m, t, g[0], g[1], N, dy, dz, area);
      const double s = kLineX[q];
      const std::array<double, 3> L = {0.5 * s * (s - 1), 1 - s * s, 0.5 * s * (s + 1)};
      const std::array<double, 3> dL = {(s - 0.5) * 2 / h, -2 * s * 2 / h, (s + 0.5) * 2 / h};  // d/dx
      const double wq = g[2] * area * kLineW[q] * 0.5 * h;
      Eigen::Matrix<double, 6, 54> B = Eigen::Matrix<double, 6, 54>::Zero();
      Eigen::Matrix<double, 18, 1> Nv;
      for (int i = 0; i < 6; ++i)
        for (int a = 0; a < 3; ++a) {
          const int k = 3 * i + a, c = 3 * k;
          const double n = N[i] * L[a], nx = N[i] * dL[a], ny = dy[i] * L[a], nz = dz[i] * L[a];
          Nv(k) = n;
          // strains: xx, yy, zz, yz, xz, xy
          B(0, c) = nx, B(1, c + 1) = ny, B(2, c + 2) = nz;
          B(3, c + 1) = nz, B(3, c + 2) = ny, B(4, c) = nz, B(4, c + 2) = nx, B(5, c) = ny, B(5, c + 1) = nx;
        }
      ke += wq * B.transpose() * D * B;
      const Eigen::Matrix<double, 18, 18> mm = wq * mat.density_kg_per_m3 * Nv * Nv.transpose();
      for (int d = 0; d < 3; ++d)
        for (int k = 0; k < 18; ++k)
          for (int l = 0; l < 18; ++l) me(3 * k + d, 3 * l + d) += mm(k, l);
    }
  for (int k = 0; k < 54; ++k)
    for (int l = 0; l < 54; ++l) {
      const int r = 3 * w.node[k / 3] + k % 3, c = 3 * w.node[l / 3] + l % 3;
      K.emplace_back(r, c, ke(k, l)), M.emplace_back(r, c, me(k, l));
    }
}

// T^H A T as the real symmetric [[Re, -Im], [Im, Re]]: full DOF d of node plane P < planes - 1 is
// reduced DOF d; the last plane's DOF equal plane 0's times phase = e^{-i kappa L}.
Eigen::SparseMatrix<double> periodic_real(const Eigen::SparseMatrix<double>& A, int plane_dofs, int planes,
                                          std::complex<double> phase) {
  const int N = plane_dofs * (planes - 1);
  Triplets t;
  for (int k = 0; k < A.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, k); it; ++it) {
      int r = static_cast<int>(it.row()), c = static_cast<int>(it.col());
      std::complex<double> v = it.value();
      if (r >= N) r -= N, v *= std::conj(phase);  // T^H: conjugate phase on the row
      if (c >= N) c -= N, v *= phase;
      t.emplace_back(r, c, v.real()), t.emplace_back(r + N, c + N, v.real());
      t.emplace_back(r, c + N, -v.imag()), t.emplace_back(r + N, c, v.imag());
    }
  Eigen::SparseMatrix<double> out(2 * N, 2 * N);
  out.setFromTriplets(t.begin(), t.end());
  return out;
}

}  // namespace

std::vector<double> periodic_segment_frequencies_Hz(const SectionMesh& mesh, const Material& mat, double length_m,
                                                    int layers, double kappa, int count) {
  check_material(mat);
  if (!(length_m > 0) || layers < 1 || count < 1 || !std::isfinite(kappa))
    throw_input_error("periodic segment", fmt::format("L = {:g} m, {} layers, {} frequencies", length_m, layers, count),
                      "needs L > 0, at least one layer and one frequency");
  const int n = static_cast<int>(mesh.nodes.size()), planes = 2 * layers + 1, dofs = 3 * n * planes;
  const double h = length_m / layers;
  Triplets kt, mt;
  for (int e = 0; e < layers; ++e)
    for (const auto& t : mesh.triangles) {
      Wedge w;
      for (int i = 0; i < 6; ++i)
        for (int a = 0; a < 3; ++a) w.node[3 * i + a] = t[i] + n * (2 * e + a);
      add_wedge(mesh, t, w, h, mat, kt, mt);
    }
  Eigen::SparseMatrix<double> K(dofs, dofs), M(dofs, dofs);
  K.setFromTriplets(kt.begin(), kt.end()), M.setFromTriplets(mt.begin(), mt.end());
  const std::complex<double> phase = std::exp(std::complex<double>(0, -kappa * length_m));
  const Eigen::SparseMatrix<double> Kr = periodic_real(K, 3 * n, planes, phase), Mr = periodic_real(M, 3 * n, planes, phase);
  using Op = Spectra::SymShiftInvert<double, Eigen::Sparse, Eigen::Sparse>;
  Op op(Kr, Mr);
  Spectra::SparseSymMatProd<double> bop(Mr);
  const int nev = std::min(2 * count + 2, static_cast<int>(Kr.rows()) / 2 - 1);
  Spectra::SymGEigsShiftSolver<Op, Spectra::SparseSymMatProd<double>, Spectra::GEigsMode::ShiftInvert> solver(
      op, bop, nev, std::min(static_cast<int>(Kr.rows()), 3 * nev + 1), -std::pow(2 * std::numbers::pi, 2));
  solver.init();
  solver.compute(Spectra::SortRule::LargestMagn, 2000, 1e-10);
  if (solver.info() != Spectra::CompInfo::Successful)
    throw NumericalError(fmt::format("periodic segment: the modes at kappa = {:g} rad/m did not converge", kappa));
  const Eigen::VectorXd ev = solver.eigenvalues();  // returned by value
  std::vector<double> w2(ev.data(), ev.data() + ev.size());
  std::sort(w2.begin(), w2.end());
  std::vector<double> f;
  for (std::size_t i = 0; i + 1 < w2.size() && static_cast<int>(f.size()) < count; i += 2)  // each one twice
    f.push_back(std::sqrt(std::max(0.0, w2[i])) / (2 * std::numbers::pi));
  return f;
}

}  // namespace railnoise::waveguide
