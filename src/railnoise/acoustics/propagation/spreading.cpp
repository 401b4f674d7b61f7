// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/acoustics/propagation/spreading.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "railnoise/signal/checks.hpp"

namespace railnoise::acoustics {
namespace {
constexpr double pi = std::numbers::pi;
void require_non_negative(double v, const char* what) {
  if (!(std::isfinite(v) && v >= 0))
    signal::throw_input_error(what, fmt::format("{}", v), "must be a finite number ≥ 0");
}
}  // namespace

double spherical_spreading(double power, double distance, double rho_c, double directivity) {
  require_non_negative(power, "sound power (W)");
  signal::require_positive(distance, "source–receiver distance (m)");
  signal::require_positive(rho_c, "characteristic impedance ρc (Pa·s/m)");
  require_non_negative(directivity, "directivity factor");
  return rho_c * power * directivity / (4.0 * pi * distance * distance);
}

double cylindrical_spreading(double power_per_length, double distance, double rho_c) {
  require_non_negative(power_per_length, "sound power per length (W/m)");
  signal::require_positive(distance, "source line–receiver distance (m)");
  signal::require_positive(rho_c, "characteristic impedance ρc (Pa·s/m)");
  return rho_c * power_per_length / (4.0 * distance);
}

double finite_line_spreading(double power_per_length, double distance, double x1, double x2,
                             double rho_c) {
  if (!(x2 >= x1))
    signal::throw_input_error("line source ends", fmt::format("{} … {} m", x1, x2),
                              "the line source must run from x₁ to x₂ ≥ x₁");
  return cylindrical_spreading(power_per_length, distance, rho_c) / pi *
         (std::atan(x2 / distance) - std::atan(x1 / distance));
}

double spherical_spreading_loss_db(double distance) {
  signal::require_positive(distance, "source–receiver distance (m)");
  return 10.0 * std::log10(4.0 * pi * distance * distance);
}

double cylindrical_spreading_loss_db(double distance) {
  signal::require_positive(distance, "source line–receiver distance (m)");
  return 10.0 * std::log10(4.0 * distance);
}

}  // namespace railnoise::acoustics
