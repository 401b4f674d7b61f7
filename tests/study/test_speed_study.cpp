// SPDX-License-Identifier: GPL-3.0-or-later
// Speed-study fits against seed 002's own table and fit (physics-and-standards.md §8, [C]):
// 120 -> 89.62, 140 -> 91.46, 160 -> 93.25, 200 -> 97.93 dB(A) give L = 76.92 + 0.1041 V and
// L = 11.16 + 37.5 lg V.
#include <gtest/gtest.h>

#include <cmath>

#include "railnoise/core/error.hpp"
#include "railnoise/study/speed_study.hpp"

using namespace railnoise;

TEST(SpeedStudy, FitsReproduceSeed002) {
  const std::vector<double> V = {120, 140, 160, 200}, L = {89.62, 91.46, 93.25, 97.93};
  const auto lin = study::fit_line(V, L);
  EXPECT_NEAR(lin.intercept, 76.92, 0.01);
  EXPECT_NEAR(lin.slope, 0.1041, 0.0001);
  // The reference's residuals (+0.24, 0.00, -0.29, +0.23) are those of the rounded fit
  // 76.9 + 0.104 V; the least-squares residuals sum to zero and stay within 0.35 dB.
  double sum = 0;
  for (double r : lin.residuals) {
    sum += r;
    EXPECT_LT(std::abs(r), 0.35);
  }
  EXPECT_NEAR(sum, 0.0, 1e-9);
  std::vector<double> lg;
  for (double v : V) lg.push_back(std::log10(v));
  const auto lo = study::fit_line(lg, L);
  EXPECT_NEAR(lo.intercept, 11.16, 0.05);
  EXPECT_NEAR(lo.slope, 37.5, 0.05);
}

TEST(SpeedStudy, FitNeedsTwoDifferentSpeeds) {
  EXPECT_THROW(study::fit_line({100}, {90}), InputError);
  try {
    study::fit_line({100, 100}, {90, 91});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("two different speeds"), std::string::npos);
  }
}
