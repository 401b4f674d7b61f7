// railnoise — wheel/rail noise prediction.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/acoustics/bem2d/hankel.hpp"

#include <cmath>
#include <numbers>

#include "railnoise/core/error.hpp"

namespace railnoise::acoustics::bem2d {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kEulerGamma = 0.57721566490153286061;
constexpr double kSeriesLimit = 12.0;

// Ascending series (A&S 9.1.10-9.1.11, with psi(m+1) = -gamma + H_m).
Hankel01 series(double x) {
  const double h = 0.5 * x;
  const double q = -h * h;
  double t0 = 1.0;  // (-1)^m (x/2)^{2m} / (m!)^2
  double t1 = h;    // (-1)^m (x/2)^{2m+1} / (m! (m+1)!)
  double j0 = 0, j1 = 0, s0 = 0, s1 = 0;
  double hm = 0.0;  // harmonic number H_m
  for (int m = 0; m < 80; ++m) {
    const double hm1 = hm + 1.0 / (m + 1);  // H_{m+1}
    j0 += t0;
    j1 += t1;
    s0 += t0 * hm;                          // Y0 series: -sum (-1)^m H_m (x/2)^{2m}/(m!)^2 (sign below)
    s1 += t1 * (hm + hm1 - 2 * kEulerGamma);  // psi(m+1) + psi(m+2)
    if (std::abs(t0) < 1e-17 * (std::abs(j0) + 1e-300) && m > 2) break;
    t0 *= q / ((m + 1.0) * (m + 1.0));
    t1 *= q / ((m + 1.0) * (m + 2.0));
    hm = hm1;
  }
  const double lg = std::log(h);
  const double y0 = (2.0 / kPi) * ((lg + kEulerGamma) * j0 - s0);
  const double y1 = -2.0 / (kPi * x) + (2.0 / kPi) * lg * j1 - s1 / kPi;
  return {{j0, y0}, {j1, y1}};
}

// Hankel's expansion H_n(x) ~ sqrt(2/(pi x)) e^{i(x - n pi/2 - pi/4)} sum_k i^k a_k(n) / x^k.
Hankel01 asymptotic(double x) {
  std::complex<double> sum0 = 1.0, sum1 = 1.0;
  std::complex<double> term0 = 1.0, term1 = 1.0;
  const std::complex<double> i(0.0, 1.0);
  double last0 = 1.0, last1 = 1.0;
  bool done0 = false, done1 = false;
  for (int k = 1; k < 60 && !(done0 && done1); ++k) {
    const double odd = 2.0 * k - 1.0;
    if (!done0) {
      const std::complex<double> next = term0 * i * ((0.0 - odd * odd) / (8.0 * k * x));
      const double a = std::abs(next);
      if (a > last0) {
        done0 = true;  // the asymptotic series started to diverge: stop at the smallest term
      } else {
        sum0 += next;
        term0 = next;
        last0 = a;
        done0 = a < 1e-17;
      }
    }
    if (!done1) {
      const std::complex<double> next = term1 * i * ((4.0 - odd * odd) / (8.0 * k * x));
      const double a = std::abs(next);
      if (a > last1) {
        done1 = true;
      } else {
        sum1 += next;
        term1 = next;
        last1 = a;
        done1 = a < 1e-17;
      }
    }
  }
  const double amp = std::sqrt(2.0 / (kPi * x));
  const std::complex<double> e0 = std::polar(amp, x - 0.25 * kPi);
  const std::complex<double> e1 = std::polar(amp, x - 0.75 * kPi);
  return {e0 * sum0, e1 * sum1};
}

}  // namespace

Hankel01 hankel01(double x) {
  RAILNOISE_ASSERT(x > 0.0, "hankel01 needs x > 0");
  return x < kSeriesLimit ? series(x) : asymptotic(x);
}

}  // namespace railnoise::acoustics::bem2d
