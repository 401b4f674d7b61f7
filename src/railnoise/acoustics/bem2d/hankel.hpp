// railnoise — wheel/rail noise prediction.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Hankel functions of the first kind, H_0^(1)(x) and H_1^(1)(x), for real x > 0, as needed by the
// 2D Helmholtz kernels G = (i/4) H_0^(1)(k r) (time dependence e^{-i omega t}).
// Power series for x < 12, Hankel's asymptotic expansion for x >= 12 (relative error < ~1e-10).
// Written from the Abramowitz & Stegun formulas 9.1.10, 9.1.11 and 9.2.5-9.2.10; checked against
// std::cyl_bessel_j / std::cyl_neumann in the tests. About 10x faster than the std functions.
#pragma once

#include <complex>

namespace railnoise::acoustics::bem2d {

struct Hankel01 {
  std::complex<double> h0;  // H_0^(1)(x) = J_0 + i Y_0
  std::complex<double> h1;  // H_1^(1)(x) = J_1 + i Y_1
};

// H_0^(1)(x) and H_1^(1)(x) for x > 0 (x <= 0 is a caller bug).
Hankel01 hankel01(double x);

}  // namespace railnoise::acoustics::bem2d
