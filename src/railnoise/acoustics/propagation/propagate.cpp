// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/acoustics/propagation/propagate.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include <fmt/format.h>

#include "railnoise/acoustics/sources/quadrature.hpp"
#include "railnoise/signal/checks.hpp"

namespace railnoise::acoustics {
namespace {

constexpr double pi = std::numbers::pi;

Point3 unit(const Point3& a) {
  const double n = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
  if (!(n > 0 && std::isfinite(n)))
    signal::throw_input_error("dipole axis", fmt::format("({}, {}, {})", a.x, a.y, a.z),
                              "the dipole axis must be a non-zero finite vector");
  return {a.x / n, a.y / n, a.z / n};
}

double cos_between(const Point3& axis, const Point3& from, const Point3& to, double r) {
  return (axis.x * (to.x - from.x) + axis.y * (to.y - from.y) + axis.z * (to.z - from.z)) / r;
}

}  // namespace

PropagationSettings propagation_settings(const Atmosphere& atm, const Ground& ground,
                                         bool ground_reflection, bool air_absorption) {
  require_valid(atm);
  require_valid(ground);
  PropagationSettings s;
  s.air = air_at(atm.temperature_c, atm.pressure_kpa);
  s.atmosphere = atm;
  s.ground = ground;
  s.ground_reflection = ground_reflection;
  s.air_absorption = air_absorption;
  return s;
}

double point_source_transfer(const PointSource& source, const Point3& receiver, double frequency,
                             const PropagationSettings& s) {
  signal::require_positive(frequency, "frequency (Hz)");
  const double k = s.air.wavenumber(frequency);
  const double alpha = s.air_absorption ? air_absorption_db_per_m(frequency, s.atmosphere) : 0.0;
  auto att = [&](double r) { return std::pow(10.0, -alpha * r / 20.0); };
  const Point3 axis = source.kind == SourceKind::dipole ? unit(source.axis) : Point3{0, 0, 1};
  std::complex<double> sum;
  double r1 = 0.0;
  if (s.ground_reflection) {
    const ImageGeometry geo = image_geometry(source.position, receiver, s.ground.height);
    r1 = geo.direct;
    const double d1 = directivity_normalised_amplitude(source.kind, cos_between(axis, source.position, receiver, geo.direct));
    const Point3 axis_image{axis.x, axis.y, -axis.z};
    const double d2 = directivity_normalised_amplitude(source.kind, cos_between(axis_image, geo.image, receiver, geo.reflected));
    const std::complex<double> q = reflection_coefficient(s.ground, frequency, geo.cos_incidence);
    sum = d1 * att(geo.direct) / geo.direct +
          q * d2 * att(geo.reflected) / geo.reflected * std::polar(1.0, k * (geo.reflected - geo.direct));
  } else {
    r1 = distance(source.position, receiver);
    if (!(r1 > 0))
      signal::throw_input_error("receiver position", "", "the receiver must not coincide with the source");
    const double d1 = directivity_normalised_amplitude(source.kind, cos_between(axis, source.position, receiver, r1));
    sum = d1 * att(r1) / r1;
  }
  return s.air.impedance() / (4.0 * pi) * std::norm(sum);
}

double point_source_band_transfer(const PointSource& source, const Point3& receiver,
                                  const signal::Band& band, const PropagationSettings& s) {
  auto f = [&](double freq) { return point_source_transfer(source, receiver, freq, s); };
  return quad::adaptive(f, band.lower, band.upper, 1e-8, 0.0, 8, 14) / (band.upper - band.lower);
}

std::vector<double> point_source_band_pressure_squared(const PointSource& source,
                                                       const Point3& receiver,
                                                       const signal::BandSet& bands,
                                                       std::span<const double> band_power,
                                                       const PropagationSettings& s) {
  if (band_power.size() != bands.size())
    signal::throw_input_error("band sound power", fmt::format("{} values", band_power.size()),
                              fmt::format("needs one value per band ({} bands)", bands.size()));
  std::vector<double> out(bands.size());
  for (std::size_t i = 0; i < bands.size(); ++i)
    out[i] = band_power[i] * point_source_band_transfer(source, receiver, bands.bands[i], s);
  return out;
}

double line_source_transfer(const LineSource& source, const Point3& receiver, double frequency,
                            const PropagationSettings& s) {
  if (!(source.x_end > source.x_start))
    signal::throw_input_error("line source ends", fmt::format("{} … {} m", source.x_start, source.x_end),
                              "the line source must run from x_start to x_end > x_start");
  auto f = [&](double x) {
    return point_source_transfer({{x, source.y, source.z}, source.kind, source.axis}, receiver, frequency, s);
  };
  const double d = std::hypot(receiver.y - source.y, receiver.z - source.z);
  std::vector<double> pts{source.x_start, source.x_end};
  for (double m : {-16.0, -4.0, -1.0, 0.0, 1.0, 4.0, 16.0}) {
    const double x = receiver.x + m * d;
    if (x > source.x_start && x < source.x_end) pts.push_back(x);
  }
  std::sort(pts.begin(), pts.end());
  return quad::adaptive_piecewise(f, pts, 1e-8, 10);
}

double line_source_band_transfer(const LineSource& source, const Point3& receiver,
                                 const signal::Band& band, const PropagationSettings& s) {
  auto f = [&](double freq) { return line_source_transfer(source, receiver, freq, s); };
  return quad::adaptive(f, band.lower, band.upper, 1e-6, 0.0, 6, 10) / (band.upper - band.lower);
}

}  // namespace railnoise::acoustics
