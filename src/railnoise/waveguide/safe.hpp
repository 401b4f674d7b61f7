// SPDX-License-Identifier: GPL-3.0-or-later
// Semi-analytical finite elements (SAFE, "waveguide FE") of a prismatic elastic bar of arbitrary
// cross-section: Gavric, JSV 185 (1995) 531; Hayashi, Song & Rose, Ultrasonics 41 (2003) 175;
// Nilsson, Jones, Thompson & Ryue, JSV 321 (2009) 813. Displacement u(y,z) e^{i(omega t - kappa x)},
// 3 DOF per node of the 6-node triangles, and
//   [K2 kappa^2 + i K1 kappa + K0 - omega^2 M] U = F,
// with K0 = int B1^T D B1, K2 = int B2^T D B2, K1 = int (B2^T D B1 - B1^T D B2) (skew),
// M = int rho N^T N; hysteretic loss: D -> D (1 + i eta). See docs/waveguide.md §2.
//
// Here the axial DOFs are scaled, u_x = i u~_x (Hayashi et al. 2003), which makes every matrix
// real symmetric: [K2 kappa^2 + K1s kappa + K0 - omega^2 M] U~ = F~, K1s = [[0, C], [C^T, 0]],
// F~ = [-i F_x; F_y, F_z]. DOF order: u_x of all nodes first (the "axial" block a, n DOF), then
// (u_y, u_z) node by node (the "in-plane" block b, 2n DOF).
#pragma once

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <complex>
#include <string>
#include <vector>

#include "railnoise/waveguide/section_mesh.hpp"

namespace railnoise::waveguide {

using cplx = std::complex<double>;

struct Material {
  double youngs_modulus_Pa = 210e9;
  double poisson_ratio = 0.3;
  double density_kg_per_m3 = 7850;
  double loss_factor = 0.0;  // hysteretic: E* = E (1 + i eta), G* = G (1 + i eta)
  double shear_modulus_Pa() const { return youngs_modulus_Pa / (2.0 * (1.0 + poisson_ratio)); }
};
// Throws InputError naming waveguide.* / track.rail.* keys for a bad material.
void check_material(const Material& m);

// DOF numbers (see the header comment).
inline int dof_ux(int node) { return node; }
inline int dof_uy(int nodes, int node) { return nodes + 2 * node; }
inline int dof_uz(int nodes, int node) { return nodes + 2 * node + 1; }

// Lossless matrices of the scaled form (multiply K0, K1s, K2 by 1 + i eta for the loss), in
// the nodal DOFs (basis empty) or in a reduced basis (reduce_safe): generalised coordinates
// q with U~ = basis q, the first `axial` of them spanning the axial block only and the rest the
// in-plane block only, so that the block structure (K0, K2, M block-diagonal, K1s off-diagonal)
// holds in both.
struct SafeMatrices {
  int nodes = 0;      // mesh nodes (3 nodes DOF)
  int axial = 0;      // size of the axial block a
  int inplane = 0;    // size of the in-plane block b
  Eigen::SparseMatrix<double> K0, K1s, K2, M;
  Eigen::MatrixXd basis;  // 3 nodes x (axial + inplane); empty: the nodal DOFs
  int dofs() const { return axial + inplane; }
  bool reduced() const { return basis.size() > 0; }
  // Nodal shape of a vector of this model's coordinates.
  Eigen::VectorXcd expand(const Eigen::VectorXcd& q) const;
  // A nodal load (or weight) vector in this model's coordinates: basis^T p.
  Eigen::VectorXd restrict_vector(const Eigen::VectorXd& nodal) const;
  Eigen::SparseMatrix<cplx> restrict_matrix(const Eigen::SparseMatrix<cplx>& nodal) const;
};
SafeMatrices assemble_safe(const SectionMesh& mesh, const Material& material);

// Ritz reduction (docs/waveguide.md §3.3): the lossless cross-section modes below
// mode_frequency_factor * f_max at wavenumbers 0, kappa_max/3, 2 kappa_max/3, kappa_max, and the
// static shapes K(kappa)^{-1} p of the given load vectors at those wavenumbers (kappa > 0), split
// into their axial and in-plane parts and orthonormalised block by block.
struct ReductionOptions {
  double f_max_Hz = 10e3;
  double kappa_max_rad_per_m = 40.0;
  double mode_frequency_factor = 3.0;
  int max_modes_per_wavenumber = 40;
};
SafeMatrices reduce_safe(const SafeMatrices& full, const ReductionOptions& options,
                         const std::vector<Eigen::VectorXd>& loads);

// Lossless free waves at a real wavenumber: the `count` lowest frequencies (Hz) of
// [K0 + kappa K1s + kappa^2 K2] U = omega^2 M U. Optional extra (real) stiffness, e.g. a support.
std::vector<double> frequencies_at_wavenumber_Hz(const SafeMatrices& m, double kappa_rad_per_m, int count,
                                                 const Eigen::SparseMatrix<double>* extra_stiffness = nullptr);

// The 3n positive-going waves at one frequency: kappa_j with Im kappa_j < 0 (or, lossless, Im 0 and
// Re kappa_j > 0), their shapes phi_j (scaled variables) and the residue factors
//   r_j = -i / (phi_j^T D'(kappa_j) phi_j),  D' = (1 + i eta)(K1s + 2 kappa_j K2),
// so that the response to a force F at x = 0 is U~(x) = sum_j r_j phi_j phi_j^T F~ e^{-i kappa_j |x|}
// for the in-plane block (even in x), Nilsson et al. (2009) eq. 17.
struct WaveBasis {
  double omega = 0.0;
  std::vector<cplx> kappa;
  Eigen::MatrixXcd shapes;  // column j: phi_j (3n)
  std::vector<cplx> residue;
  // sum_j r_j (q^T phi_j)(p^T phi_j) e^{-i kappa_j |x|} for real in-plane weight vectors p (force),
  // q (response), both zero on the axial block (the in-plane Green's function projected).
  cplx transfer(const Eigen::VectorXd& response, const Eigen::VectorXd& force, double x_m) const;
  // The projections p^T phi_j, once per weight vector, for many x.
  Eigen::VectorXcd project(const Eigen::VectorXd& weights) const;
  cplx transfer(const Eigen::VectorXcd& response_proj, const Eigen::VectorXcd& force_proj, double x_m) const;
  // Force spread uniformly over a length l along x centred on 0 and the response averaged over
  // a length l centred on x: each wave weighted by the overlap of the two patches (closed form,
  // docs/waveguide.md eq. 5.4). Regularises the point load (a line load of zero length in x gives
  // a logarithmically unbounded displacement under it).
  cplx transfer_patch(const Eigen::VectorXcd& response_proj, const Eigen::VectorXcd& force_proj, double x_m,
                      double length_m) const;
};
// The overlap factor of one wave: (1/l^2) int int e^{-i kappa |x + s - t|} ds dt over [-l/2, l/2]^2.
cplx patch_overlap(cplx kappa, double x_m, double length_m);
// extra_stiffness: complex in-plane stiffness added to K0 (a support layer), or null.
WaveBasis waves_at_frequency(const SafeMatrices& m, double loss_factor, double omega,
                             const Eigen::SparseMatrix<cplx>* extra_stiffness = nullptr);

// Independent check (docs/waveguide.md §7.1): the `count` lowest frequencies (Hz) of a 3D solid FE model
// of a segment of length L (the section mesh extruded into `layers` 18-node wedges) with the
// Bloch-periodic ends u(L) = e^{-i kappa L} u(0). Converges to frequencies_at_wavenumber_Hz of the
// same section mesh as L / layers -> 0; branches of kappa + 2 pi m / L appear too (keep L short).
std::vector<double> periodic_segment_frequencies_Hz(const SectionMesh& mesh, const Material& material, double length_m,
                                                    int layers, double kappa_rad_per_m, int count);

// Wave-type label from the dominant motion of the section (docs/waveguide.md §4): "vertical bending",
// "lateral bending", "torsion", "longitudinal", or "higher order (...)". `coordinates`: a shape in
// m's coordinates; nodal_mass: the diagonal of the nodal mass matrix (assemble_safe's M).
std::string wave_label(const SectionMesh& mesh, const SafeMatrices& m, const Eigen::VectorXcd& coordinates,
                       const Eigen::VectorXd& nodal_mass);

}  // namespace railnoise::waveguide
