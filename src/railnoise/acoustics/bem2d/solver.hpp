// railnoise — wheel/rail noise prediction.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// 2D exterior Helmholtz BEM (cross-section of a long radiator, axial wavenumber k_x = 0).
//
// Conventions (docs/bem2d.md, reference bem.md §3.0):
//  * time dependence e^{-i omega t}; k = omega / c; G(x, y) = (i/4) H_0^(1)(k |x - y|);
//  * the normal n points out of the body into the fluid; dp/dn = i omega rho v_n;
//  * CBIE at the element midpoints: (1/2 I - M) p = -L q, with L q = int G q, M p = int dG/dn_y p;
//  * CHIEF (default): plus rows M p = L q at interior points (where the exterior representation
//    gives zero), solved in the least-squares sense (Householder QR);
//  * Burton–Miller (option): (1/2 I - M - alpha N) p = -(L + alpha M' + alpha/2 I) q, alpha = i/k,
//    M' q = d/dn_x int G q, N p = d/dn_x int dG/dn_y p, with N through Maue's identity (no
//    hypersingular quadrature) for constant elements:
//    N[1_j](x) = k^2 (n_x . n_j) L[1_j](x) + t_x . (grad_x G(x, a_j) - grad_x G(x, b_j)).
//    With constant elements its hypersingular rows are only first-order consistent on faceted
//    curves: the error in sigma is about +2 % at 6 elements per wavelength on a cylinder (and grows
//    with 1/(kh) at low frequency), against ~0.1 % for CBIE/CHIEF; see docs/bem2d.md;
//  * optional ground plane z = z_g (rigid: image coefficient R = +1, pressure release: R = -1):
//    G_H(x, y) = G(x, y) + R G(x, y'), y' the mirror image of y, in all four operators and in the
//    field evaluation.
#pragma once

#include <complex>
#include <vector>

#include <Eigen/Dense>

#include "railnoise/acoustics/bem2d/geometry.hpp"

namespace railnoise::acoustics::bem2d {

using cdouble = std::complex<double>;

enum class GroundType { none, rigid, pressure_release };

struct Ground {
  GroundType type = GroundType::none;
  double z = 0.0;  // height of the plane [m]; the whole section must lie above it
};

// Plane `distance` [m] below the lowest vertex of the polygon (distance > 0, else InputError).
Ground ground_below(const Polygon& polygon, double distance, GroundType type = GroundType::rigid);

struct Fluid {
  double density = 1.21;      // [kg/m^3]
  double sound_speed = 343.0;  // [m/s]
};

enum class Formulation {
  chief,          // default: CBIE + CHIEF interior points (least squares)
  burton_miller,  // CBIE + (i/k) HBIE; unique at every frequency, less accurate with constant elements
  cbie,           // conventional BIE only: fails near the interior Dirichlet eigenfrequencies
};

struct SolverOptions {
  Fluid fluid;
  Ground ground;
  Formulation formulation = Formulation::chief;
  double coupling = 1.0;  // Burton–Miller alpha = i * coupling / k
  // CHIEF points: 0 = automatic, 10 + k D (D = bounding-box diagonal), at most 80, placed by a
  // Halton sequence inside the section, at least one element length from the boundary.
  int chief_points = 0;
  std::vector<Point> chief_locations;  // explicit CHIEF points (override the automatic ones)
  int threads = 2;  // assembly threads (rows are split between them)
};

// Rigid-body motion of the section with unit velocity amplitude.
enum class Motion {
  vertical,  // v = (0, 1): v_n = n_z
  lateral,   // v = (1, 0): v_n = n_y
};
const char* motion_name(Motion m);

// Normal velocity per element for a unit rigid-body motion.
std::vector<cdouble> rigid_body_velocity(const Mesh& mesh, Motion motion);

struct Solution {
  double frequency = 0.0;
  std::vector<cdouble> normal_velocity;  // v_n per element [m/s]
  std::vector<cdouble> pressure;         // surface pressure per element (at the midpoint) [Pa]
  double power = 0.0;                    // W' = 1/2 Re sum p v_n* l_j [W/m]
  double mean_square_velocity = 0.0;     // <v_n^2> = (1/P) sum 1/2 |v_n|^2 l_j [m^2/s^2]
  double sigma = 0.0;                    // W' / (rho c P <v_n^2>)  (TWINS-type, normal velocity)
  double sigma_unit_amplitude = 0.0;     // W' / (rho c P 1/2 |U|^2) with |U| = 1 m/s (rigid motion)
};

// One frequency: assembles and LU-factorises the system once; solve() then costs one
// back-substitution per right-hand side.
class Solver {
 public:
  Solver(Mesh mesh, double frequency, SolverOptions options = {});

  const Mesh& mesh() const { return mesh_; }
  double frequency() const { return frequency_; }
  double wavenumber() const { return k_; }

  // Surface pressure and radiated power for the normal velocity v_n (one value per element).
  Solution solve(const std::vector<cdouble>& normal_velocity) const;
  Solution solve(Motion motion) const { return solve(rigid_body_velocity(mesh_, motion)); }

  // Pressure at field points in the fluid (outside the section, above the ground; else InputError).
  std::vector<cdouble> field_pressure(const Solution& solution, const std::vector<Point>& points) const;

  // Reciprocal-condition estimate of the square system (Burton–Miller, CBIE; via LU), or the
  // ratio of the largest to the smallest |diagonal of R| of the QR factorisation (CHIEF).
  double condition_estimate() const;
  const std::vector<Point>& chief_points() const { return chief_; }

 private:
  Mesh mesh_;
  double frequency_;
  SolverOptions options_;
  double k_;
  Eigen::MatrixXcd rhs_operator_;  // B, with A p = B q (least squares for CHIEF)
  Eigen::PartialPivLU<Eigen::MatrixXcd> lu_;
  Eigen::HouseholderQR<Eigen::MatrixXcd> qr_;
  std::vector<Point> chief_;
};

// Automatic CHIEF points for a mesh at wavenumber k (see SolverOptions::chief_points).
std::vector<Point> automatic_chief_points(const Mesh& mesh, double k, int count = 0);

// Exact 2D radiation efficiency of an infinite cylinder vibrating as v_n = V cos(n phi), k_x = 0:
// sigma_n = 2 / (pi ka |H_n^(1)'(ka)|^2) (reference bem.md §3.5).
double cylinder_sigma_exact(int n, double ka);

}  // namespace railnoise::acoustics::bem2d
