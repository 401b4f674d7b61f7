// SPDX-License-Identifier: GPL-3.0-or-later
// The time loop's band L D L^T solve against a dense LU solve (Eigen), for every half-bandwidth
// it specialises (1..8), beyond (generic) and a diagonal matrix, on small and large systems.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "railnoise/core/band_matrix.hpp"
#include "railnoise/core/error.hpp"

using namespace railnoise;

namespace {

// A random symmetric band matrix made positive definite by diagonal dominance, with entries
// spread over 6 decades (like K + a0 M of a track: stiff rail rotations, soft sleepers).
SymmetricBandMatrix random_spd_band(int n, int kd, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), e(0.0, 6.0);
  SymmetricBandMatrix A(n, kd);
  std::vector<double> row_sum(n, 0.0);
  std::vector<double> scale(n);
  for (int i = 0; i < n; ++i) scale[i] = std::pow(10.0, 0.5 * e(rng));
  for (int j = 0; j < n; ++j)
    for (int i = j + 1; i <= std::min(n - 1, j + kd); ++i) {
      const double v = u(rng) * scale[i] * scale[j];
      A.add(i, j, v);
      row_sum[i] += std::abs(v);
      row_sum[j] += std::abs(v);
    }
  for (int i = 0; i < n; ++i) A.add(i, i, row_sum[i] + scale[i] * scale[i]);
  return A;
}

Eigen::MatrixXd dense(const SymmetricBandMatrix& A) {
  Eigen::MatrixXd D(A.size(), A.size());
  for (int i = 0; i < A.size(); ++i)
    for (int j = 0; j < A.size(); ++j) D(i, j) = A(i, j);
  return D;
}

}  // namespace

TEST(BandLdlt, SolvesLikeADenseLuForEveryHalfBandwidth) {
  for (int kd : {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 12}) {
    for (int n : {1, 3, 9, 200}) {
      const SymmetricBandMatrix A = random_spd_band(n, std::min(kd, std::max(n - 1, 0)), 17u + kd * 31u + n);
      const Eigen::MatrixXd D = dense(A);
      std::mt19937 rng(5u + n);
      std::normal_distribution<double> g;
      Eigen::VectorXd b(n);
      for (int i = 0; i < n; ++i) b(i) = g(rng);
      const Eigen::VectorXd x_ref = D.partialPivLu().solve(b);
      Eigen::VectorXd x = b;
      BandLdlt(A).solve_in_place(x.data());
      EXPECT_LT((x - x_ref).norm(), 1e-12 * x_ref.norm()) << "kd " << kd << ", n " << n;
      EXPECT_LT((D * x - b).norm(), 1e-12 * (D.norm() * x.norm())) << "kd " << kd << ", n " << n;
    }
  }
}

TEST(BandLdlt, AgreesWithLapackBandCholeskyToRoundOff) {
  const SymmetricBandMatrix A = random_spd_band(5000, 4, 3u);
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(5000, -1.0, 2.0);
  Eigen::VectorXd x1 = b, x2 = b;
  BandLdlt(A).solve_in_place(x1.data());
  BandCholesky(A).solve_in_place(x2.data());
  EXPECT_LT((x1 - x2).norm(), 1e-13 * x2.norm());
}

TEST(BandLdlt, RefusesAMatrixThatIsNotPositiveDefinite) {
  SymmetricBandMatrix A(4, 1);
  for (int i = 0; i < 4; ++i) A.add(i, i, 1.0);
  A.add(2, 1, 3.0);  // [[1, 3], [3, 1]] block: eigenvalue -2
  try {
    BandLdlt ldlt(A);
    FAIL() << "no error";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("not positive definite"), std::string::npos) << e.what();
  }
}
