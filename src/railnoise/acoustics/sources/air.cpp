// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/acoustics/sources/air.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "railnoise/signal/checks.hpp"

namespace railnoise::acoustics {

double Air::wavenumber(double frequency) const {
  return 2.0 * std::numbers::pi * frequency / sound_speed;
}

Air air_at(double temperature_c, double pressure_kpa) {
  if (!(std::isfinite(temperature_c) && temperature_c > -273.15))
    signal::throw_input_error("air temperature", fmt::format("{} °C", temperature_c),
                              "the air temperature must be a finite number above −273.15 °C");
  signal::require_positive(pressure_kpa, "air pressure (kPa)");
  const double t = temperature_c + 273.15;
  Air a;
  a.density = pressure_kpa * 1e3 / (287.05 * t);
  a.sound_speed = 343.2 * std::sqrt(t / 293.15);
  return a;
}

Air seed001_air() {
  Air a;
  a.sound_speed = 343.2;
  a.density = 420.0 / a.sound_speed;
  return a;
}

}  // namespace railnoise::acoustics
