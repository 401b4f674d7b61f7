// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/acoustics/sources/power.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "railnoise/signal/checks.hpp"

namespace railnoise::acoustics {
namespace {
void require_non_negative(double v, const char* what) {
  if (!(std::isfinite(v) && v >= 0))
    signal::throw_input_error(what, fmt::format("{}", v), "must be a finite number ≥ 0");
}
}  // namespace

double sound_power(double rho_c, double sigma, double area, double mean_square_velocity) {
  signal::require_positive(rho_c, "characteristic impedance ρc (Pa·s/m)");
  require_non_negative(sigma, "radiation efficiency σ");
  signal::require_positive(area, "radiating area (m²)");
  require_non_negative(mean_square_velocity, "mean-square velocity (m²/s²)");
  return rho_c * sigma * area * mean_square_velocity;
}

std::vector<double> sound_power_bands(double rho_c, std::span<const double> sigma, double area,
                                      std::span<const double> mean_square_velocity) {
  if (sigma.size() != mean_square_velocity.size())
    signal::throw_input_error("band count", fmt::format("{} vs {}", sigma.size(), mean_square_velocity.size()),
                              "the radiation efficiency and the mean-square velocity must have one "
                              "value per band each (same number of bands)");
  std::vector<double> w(sigma.size());
  for (std::size_t i = 0; i < sigma.size(); ++i)
    w[i] = sound_power(rho_c, sigma[i], area, mean_square_velocity[i]);
  return w;
}

double sound_power_level_db(double power) {
  if (power <= 0) return -std::numeric_limits<double>::infinity();
  return 10.0 * std::log10(power / 1e-12);
}

ComponentPower make_component_power(std::string name, double rho_c, double area,
                                    std::vector<double> efficiency,
                                    std::vector<double> mean_square_velocity) {
  ComponentPower c;
  c.power = sound_power_bands(rho_c, efficiency, area, mean_square_velocity);
  c.name = std::move(name);
  c.area = area;
  c.efficiency = std::move(efficiency);
  c.mean_square_velocity = std::move(mean_square_velocity);
  return c;
}

}  // namespace railnoise::acoustics
