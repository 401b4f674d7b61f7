// SPDX-License-Identifier: GPL-3.0-or-later
// Synthetic signals for the signal-library tests.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "railnoise/core/error.hpp"

namespace railnoise::signal::test {

inline constexpr double two_pi = 2.0 * std::numbers::pi;

inline std::vector<double> sine(std::size_t n, double fs, double f, double amplitude = 1.0,
                                double phase = 0.0) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i)
    x[i] = amplitude * std::sin(two_pi * f * static_cast<double>(i) / fs + phase);
  return x;
}

// Gaussian white noise with standard deviation sigma (fixed seed: reproducible on one platform).
inline std::vector<double> white_noise(std::size_t n, double sigma, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> dist(0.0, sigma);
  std::vector<double> x(n);
  for (double& v : x) v = dist(rng);
  return x;
}

inline double mean_sq(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v * v;
  return s / static_cast<double>(x.size());
}

// Runs f, expects railnoise::InputError and returns its message ("" if nothing was thrown).
template <class F>
std::string input_error_message(F f) {
  try {
    f();
  } catch (const railnoise::InputError& e) {
    return e.what();
  } catch (...) {
    return "<other exception>";
  }
  return "";
}

}  // namespace railnoise::signal::test
