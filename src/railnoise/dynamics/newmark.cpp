// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/dynamics/newmark.hpp"

#include "railnoise/core/error.hpp"

namespace railnoise::dynamics {

NewmarkIntegrator::NewmarkIntegrator(const SymmetricBandMatrix& K, const SymmetricBandMatrix& M,
                                     const SymmetricBandMatrix& C, Eigen::VectorXd constant_load,
                                     double dt)
    : dt_(dt), a0_(4.0 / (dt * dt)), a1_(2.0 / dt), a2_(4.0 / dt), M_(M), C_(C),
      f_(std::move(constant_load)) {
  const int n = K.size();
  const SpMat Keff = SpMat(K.to_sparse() + a0_ * M.to_sparse() + a1_ * C.to_sparse());
  // Natural ordering keeps the band: the factor has no fill outside it.
  chol_.compute(Keff);
  if (chol_.info() != Eigen::Success)
    throw NumericalError("the track system matrix is not positive definite; check that every part "
                         "of the track is supported");
  u_ = v_ = a_ = predicted_ = tmp_ = Eigen::VectorXd::Zero(n);
}

void NewmarkIntegrator::set_state(const Eigen::VectorXd& u, const Eigen::VectorXd& v,
                                  const Eigen::VectorXd& a) {
  u_ = u;
  v_ = v;
  a_ = a;
}

const Eigen::VectorXd& NewmarkIntegrator::predict() {
  tmp_.noalias() = a0_ * u_ + a2_ * v_ + a_;
  M_.apply(tmp_, predicted_);
  tmp_.noalias() = a1_ * u_ + v_;
  C_.apply(tmp_, predicted_, 1.0, 1.0);
  predicted_ += f_;
  solve_in_place(predicted_);
  return predicted_;
}

void NewmarkIntegrator::solve_in_place(Eigen::VectorXd& x) const {
  chol_.matrixL().solveInPlace(x);
  chol_.matrixU().solveInPlace(x);
}

void NewmarkIntegrator::correct(const Eigen::VectorXd& u_next) {
  tmp_.noalias() = a0_ * (u_next - u_) - a2_ * v_ - a_;  // a_{n+1}
  v_.noalias() += 0.5 * dt_ * (a_ + tmp_);
  a_ = tmp_;
  u_ = u_next;
}

}  // namespace railnoise::dynamics
