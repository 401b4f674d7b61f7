// SPDX-License-Identifier: GPL-3.0-or-later
// Newmark average-acceleration integrator (beta = 1/4, gamma = 1/2) for M a + C v + K u = f with
// constant sparse matrices, factored once. A step is split so that contact forces can be solved
// inside it: predict() gives the displacement without the unknown forces, solve() applies
// Keff^{-1} to a force pattern, correct() takes the final displacement. For a linear system it
// conserves E = v'Mv/2 + u'Ku/2 exactly when C = 0, and E_{n+1} - E_n = -dt v_h' C v_h with
// v_h = (v_n + v_{n+1})/2 otherwise (trapezoidal rule).
#pragma once

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "railnoise/core/band_matrix.hpp"

namespace railnoise::dynamics {

class NewmarkIntegrator {
 public:
  NewmarkIntegrator(const SymmetricBandMatrix& K, const SymmetricBandMatrix& M,
                    const SymmetricBandMatrix& C, Eigen::VectorXd constant_load, double dt);

  void set_state(const Eigen::VectorXd& u, const Eigen::VectorXd& v, const Eigen::VectorXd& a);
  // u* = Keff^{-1} [f + M(a0 u + a2 v + a) + C(a1 u + v)]
  const Eigen::VectorXd& predict();
  void solve_in_place(Eigen::VectorXd& x) const;  // x <- Keff^{-1} x
  // Accepts u_{n+1} and updates a and v by the Newmark relations.
  void correct(const Eigen::VectorXd& u_next);

  const Eigen::VectorXd& u() const { return u_; }
  const Eigen::VectorXd& v() const { return v_; }
  const Eigen::VectorXd& a() const { return a_; }
  double dt() const { return dt_; }

 private:
  using SpMat = Eigen::SparseMatrix<double>;
  double dt_, a0_, a1_, a2_;
  DiagonalBandOperator M_, C_;
  Eigen::SimplicialLLT<SpMat, Eigen::Lower, Eigen::NaturalOrdering<int>> chol_;
  Eigen::VectorXd f_, u_, v_, a_, predicted_, tmp_;
};

}  // namespace railnoise::dynamics
