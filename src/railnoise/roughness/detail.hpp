// SPDX-License-Identifier: GPL-3.0-or-later
// Internal helpers of the roughness library (not part of its API).
#pragma once

#include <string>
#include <vector>

namespace railnoise::roughness::detail {

// Throws railnoise::InputError{file, line, 0, key, value, rule}.
[[noreturn]] void input_error(const std::string& key, const std::string& value,
                              const std::string& rule, const std::string& file = "", int line = 0);
// Value must be finite and > 0.
void require_positive(double value, const std::string& key);

// n-point Gauss–Legendre nodes and weights on [−1, 1] (Newton on P_n, computed once per n).
struct GaussLegendre {
  std::vector<double> x, w;
};
const GaussLegendre& gauss_legendre(int n);

}  // namespace railnoise::roughness::detail
