// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/acoustics/sources/wheel.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "railnoise/acoustics/sources/quadrature.hpp"
#include "railnoise/signal/checks.hpp"

namespace railnoise::acoustics {
namespace {
constexpr double pi = std::numbers::pi;

void require_ka(double ka) {
  if (!(std::isfinite(ka) && ka >= 0))
    signal::throw_input_error("ka", fmt::format("{}", ka), "ka must be a finite number ≥ 0");
}
}  // namespace

double pulsating_sphere_efficiency(double ka) {
  require_ka(ka);
  const double x2 = ka * ka;
  return x2 / (1.0 + x2);
}

double oscillating_sphere_efficiency(double ka) {
  require_ka(ka);
  const double x4 = ka * ka * ka * ka;
  return x4 / (4.0 + x4);
}

double sphere_mode_efficiency(int n, double ka) {
  if (n < 0) signal::throw_input_error("sphere mode order", fmt::format("{}", n), "must be ≥ 0");
  require_ka(ka);
  if (ka == 0) return 0.0;
  const unsigned un = static_cast<unsigned>(n);
  // h_n′ = j_n′ + i y_n′, with f_n′(x) = f_{n−1}(x) − (n+1)/x f_n(x) (n ≥ 1), f_0′ = −f_1.
  double jp, yp;
  if (n == 0) {
    jp = -std::sph_bessel(1, ka);
    yp = -std::sph_neumann(1, ka);
  } else {
    jp = std::sph_bessel(un - 1, ka) - (n + 1.0) / ka * std::sph_bessel(un, ka);
    yp = std::sph_neumann(un - 1, ka) - (n + 1.0) / ka * std::sph_neumann(un, ka);
  }
  return 1.0 / (ka * ka * (jp * jp + yp * yp));
}

const char* to_string(WheelModeFamily family) {
  return family == WheelModeFamily::radial ? "radial" : "axial";
}

SourceKind source_kind(WheelModeFamily family) {
  return family == WheelModeFamily::radial ? SourceKind::monopole : SourceKind::dipole;
}

double WheelGeometry::radial_area() const { return 2.0 * pi * radius * tread_width; }
double WheelGeometry::axial_area() const { return 2.0 * pi * radius * radius; }

void require_valid(const WheelGeometry& wheel) {
  signal::require_positive(wheel.radius, "wheel radius (m)");
  signal::require_positive(wheel.tread_width, "wheel tread width (m)");
}

double wheel_equivalent_radius(const WheelGeometry& wheel, WheelModeFamily family) {
  require_valid(wheel);
  if (family == WheelModeFamily::radial) return std::sqrt(wheel.radial_area() / (4.0 * pi));
  return wheel.radius * std::pow(32.0 / (27.0 * pi * pi), 0.25);
}

double wheel_radiating_area(const WheelGeometry& wheel, WheelModeFamily family) {
  require_valid(wheel);
  return family == WheelModeFamily::radial ? wheel.radial_area() : wheel.axial_area();
}

double wheel_radiation_efficiency(const WheelGeometry& wheel, WheelModeFamily family, double frequency,
                                  const Air& air) {
  const double ka = air.wavenumber(frequency) * wheel_equivalent_radius(wheel, family);
  return family == WheelModeFamily::radial ? pulsating_sphere_efficiency(ka)
                                           : oscillating_sphere_efficiency(ka);
}

double wheel_band_efficiency(const WheelGeometry& wheel, WheelModeFamily family,
                             const signal::Band& band, const Air& air) {
  auto f = [&](double freq) { return wheel_radiation_efficiency(wheel, family, freq, air); };
  return quad::adaptive(f, band.lower, band.upper, 1e-9, 0.0, 8, 10) / (band.upper - band.lower);
}

std::vector<double> wheel_band_efficiencies(const WheelGeometry& wheel, WheelModeFamily family,
                                            const signal::BandSet& bands, const Air& air) {
  std::vector<double> out;
  for (const auto& b : bands.bands) out.push_back(wheel_band_efficiency(wheel, family, b, air));
  return out;
}

}  // namespace railnoise::acoustics
