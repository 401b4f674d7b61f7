// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/acoustics/propagation/air_absorption.hpp"

#include <cmath>

#include <fmt/format.h>

#include "railnoise/acoustics/sources/quadrature.hpp"
#include "railnoise/signal/checks.hpp"

namespace railnoise::acoustics {
namespace {
constexpr double p_ref = 101.325;  // kPa
constexpr double t_ref = 293.15;   // K
constexpr double t_01 = 273.16;    // K, triple-point isotherm
}  // namespace

void require_valid(const Atmosphere& atm) {
  if (!(std::isfinite(atm.temperature_c) && atm.temperature_c > -100 && atm.temperature_c < 100))
    signal::throw_input_error("air temperature", fmt::format("{} °C", atm.temperature_c),
                              "the air temperature must lie between −100 °C and 100 °C (ISO 9613-1 "
                              "is accurate to ±10 % from −20 °C to 50 °C)");
  if (!(std::isfinite(atm.relative_humidity) && atm.relative_humidity >= 0 &&
        atm.relative_humidity <= 100))
    signal::throw_input_error("relative humidity", fmt::format("{} %", atm.relative_humidity),
                              "the relative humidity must lie between 0 % and 100 %");
  signal::require_positive(atm.pressure_kpa, "air pressure (kPa)");
}

double molar_water_vapour_concentration(const Atmosphere& atm) {
  require_valid(atm);
  const double t = atm.temperature_c + 273.15;
  const double c = -6.8346 * std::pow(t_01 / t, 1.261) + 4.6151;
  return atm.relative_humidity * std::pow(10.0, c) / (atm.pressure_kpa / p_ref);
}

RelaxationFrequencies relaxation_frequencies(const Atmosphere& atm) {
  const double h = molar_water_vapour_concentration(atm);
  const double pa = atm.pressure_kpa / p_ref;
  const double tr = (atm.temperature_c + 273.15) / t_ref;
  RelaxationFrequencies r;
  r.oxygen = pa * (24.0 + 4.04e4 * h * (0.02 + h) / (0.391 + h));
  r.nitrogen = pa / std::sqrt(tr) * (9.0 + 280.0 * h * std::exp(-4.170 * (std::pow(tr, -1.0 / 3.0) - 1.0)));
  return r;
}

double air_absorption_db_per_m(double frequency, const Atmosphere& atm) {
  if (!(std::isfinite(frequency) && frequency >= 0))
    signal::throw_input_error("frequency", fmt::format("{} Hz", frequency), "must be a finite number ≥ 0 Hz");
  // The relaxation frequencies depend on the atmosphere only: keep the last one (this is called
  // for every frequency of every band transfer).
  thread_local Atmosphere last{-1e9, -1e9, -1e9};
  thread_local RelaxationFrequencies last_fr{};
  if (atm.temperature_c != last.temperature_c || atm.relative_humidity != last.relative_humidity ||
      atm.pressure_kpa != last.pressure_kpa) {
    last_fr = relaxation_frequencies(atm);
    last = atm;
  }
  const RelaxationFrequencies& fr = last_fr;
  const double t = atm.temperature_c + 273.15;
  const double pa = atm.pressure_kpa / p_ref;
  const double tr = t / t_ref;
  const double f2 = frequency * frequency;
  const double classical = 1.84e-11 / pa * std::sqrt(tr);
  const double o2 = 0.01275 * std::exp(-2239.1 / t) / (fr.oxygen + f2 / fr.oxygen);
  const double n2 = 0.1068 * std::exp(-3352.0 / t) / (fr.nitrogen + f2 / fr.nitrogen);
  return 8.686 * f2 * (classical + std::pow(tr, -2.5) * (o2 + n2));
}

double air_absorption_db(double frequency, double distance, const Atmosphere& atm) {
  if (!(std::isfinite(distance) && distance >= 0))
    signal::throw_input_error("propagation distance", fmt::format("{} m", distance),
                              "must be a finite number ≥ 0 m");
  return air_absorption_db_per_m(frequency, atm) * distance;
}

double air_absorption_band_db(const signal::Band& band, double distance, const Atmosphere& atm) {
  auto g = [&](double f) { return std::pow(10.0, -0.1 * air_absorption_db(f, distance, atm)); };
  const double mean = quad::adaptive(g, band.lower, band.upper, 1e-10, 0.0, 8, 10) / (band.upper - band.lower);
  return -10.0 * std::log10(mean);
}

}  // namespace railnoise::acoustics
