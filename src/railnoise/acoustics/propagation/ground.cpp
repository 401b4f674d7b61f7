// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/acoustics/propagation/ground.hpp"

#include <cmath>

#include <fmt/format.h>

#include "railnoise/signal/checks.hpp"

namespace railnoise::acoustics {

Ground Ground::rigid(double height) {
  Ground g;
  g.model = GroundModel::rigid;
  g.height = height;
  return g;
}

Ground Ground::with_admittance(std::complex<double> beta, double height) {
  Ground g;
  g.model = GroundModel::admittance;
  g.admittance = beta;
  g.height = height;
  require_valid(g);
  return g;
}

Ground Ground::porous(double flow_resistivity, double height) {
  Ground g;
  g.model = GroundModel::delany_bazley;
  g.flow_resistivity = flow_resistivity;
  g.height = height;
  require_valid(g);
  return g;
}

void require_valid(const Ground& g) {
  if (!std::isfinite(g.height))
    signal::throw_input_error("ground height (m)", fmt::format("{}", g.height), "must be a finite number");
  if (g.model == GroundModel::admittance &&
      !(std::isfinite(g.admittance.real()) && std::isfinite(g.admittance.imag()) && g.admittance.real() >= 0))
    signal::throw_input_error("ground admittance β", fmt::format("{}{:+}i", g.admittance.real(), g.admittance.imag()),
                              "a passive ground needs a normalised admittance with Re β ≥ 0");
  if (g.model == GroundModel::delany_bazley)
    signal::require_positive(g.flow_resistivity, "ground flow resistivity (Pa·s/m²)");
}

std::complex<double> delany_bazley_impedance(double frequency, double flow_resistivity) {
  signal::require_positive(frequency, "frequency (Hz)");
  signal::require_positive(flow_resistivity, "flow resistivity (Pa·s/m²)");
  const double x = frequency / (flow_resistivity / 1000.0);
  return {1.0 + 9.08 * std::pow(x, -0.75), 11.9 * std::pow(x, -0.73)};
}

std::complex<double> surface_admittance(const Ground& g, double frequency) {
  switch (g.model) {
    case GroundModel::rigid: return 0.0;
    case GroundModel::admittance: return g.admittance;
    case GroundModel::delany_bazley: return 1.0 / delany_bazley_impedance(frequency, g.flow_resistivity);
  }
  return 0.0;
}

std::complex<double> plane_wave_reflection_coefficient(std::complex<double> beta, double cos_theta) {
  return (cos_theta - beta) / (cos_theta + beta);
}

std::complex<double> reflection_coefficient(const Ground& g, double frequency, double cos_theta) {
  if (g.model == GroundModel::rigid) return 1.0;
  return plane_wave_reflection_coefficient(surface_admittance(g, frequency), cos_theta);
}

Point3 mirror(const Point3& p, double ground_height) { return {p.x, p.y, 2.0 * ground_height - p.z}; }

ImageGeometry image_geometry(const Point3& source, const Point3& receiver, double ground_height) {
  if (!(source.z >= ground_height))
    signal::throw_input_error("source height (m)", fmt::format("{}", source.z),
                              fmt::format("the source must not lie below the ground plane z = {} m", ground_height));
  if (!(receiver.z >= ground_height))
    signal::throw_input_error("receiver height (m)", fmt::format("{}", receiver.z),
                              fmt::format("the receiver must not lie below the ground plane z = {} m", ground_height));
  ImageGeometry g;
  g.image = mirror(source, ground_height);
  g.direct = distance(source, receiver);
  g.reflected = distance(g.image, receiver);
  g.cos_incidence = (source.z + receiver.z - 2.0 * ground_height) / g.reflected;
  if (!(g.direct > 0))
    signal::throw_input_error("receiver position", "", "the receiver must not coincide with the source");
  return g;
}

std::complex<double> two_path_factor(double k, const ImageGeometry& geo, std::complex<double> q) {
  const std::complex<double> phase = std::polar(1.0, k * (geo.reflected - geo.direct));
  return 1.0 + q * (geo.direct / geo.reflected) * phase;
}

}  // namespace railnoise::acoustics
