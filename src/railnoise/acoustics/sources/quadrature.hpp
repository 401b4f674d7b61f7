// SPDX-License-Identifier: GPL-3.0-or-later
// Numerical quadrature used by the radiation and propagation code (internal helpers).
//
// Gauss–Legendre rules of any order (nodes by Newton iteration on P_n, Golub–Welsch not needed),
// composite and adaptive (bisection until the n-point rule on [a, b] and the sum of the rules on
// the two halves agree to max(abs_tol, rel_tol·|I|)). Pure functions, no state.
#pragma once

#include <functional>
#include <vector>

namespace railnoise::acoustics::quad {

struct Rule {
  std::vector<double> nodes;    // on [−1, 1]
  std::vector<double> weights;  // sum = 2
};

// n-point Gauss–Legendre rule (n ≥ 1); cached per n, thread-safe.
const Rule& gauss_legendre(int n);

// ∫_a^b f with a fixed n-point rule on `panels` equal panels.
double composite(const std::function<double(double)>& f, double a, double b, int panels, int n = 8);

// Adaptive ∫_a^b f (see header note). `max_depth` bounds the bisection depth.
double adaptive(const std::function<double(double)>& f, double a, double b, double rel_tol = 1e-10,
                double abs_tol = 0.0, int n = 10, int max_depth = 40);

// Adaptive integral over consecutive sub-intervals [points[i], points[i+1]] (sorted breakpoints:
// kinks or peaks of f), each with a tolerance relative to the whole integral's estimate.
double adaptive_piecewise(const std::function<double(double)>& f, const std::vector<double>& points,
                          double rel_tol = 1e-10, int n = 10);

}  // namespace railnoise::acoustics::quad
