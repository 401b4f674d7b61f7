// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/acoustics/sources/passby.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "railnoise/acoustics/sources/quadrature.hpp"
#include "railnoise/signal/checks.hpp"

namespace railnoise::acoustics {
namespace {

constexpr double pi = std::numbers::pi;

void require_non_negative(double v, const char* what) {
  if (!(std::isfinite(v) && v >= 0))
    signal::throw_input_error(what, fmt::format("{}", v), "must be a finite number ≥ 0");
}

void require_bands(std::size_t expected, std::size_t got, const char* what) {
  if (expected != got)
    signal::throw_input_error(what, fmt::format("{} values", got),
                              fmt::format("must have one value per band ({} bands, as the rail's "
                                          "radiation efficiency)",
                                          expected));
}

// Sorted, unique breakpoints inside [lo, hi] (always containing lo and hi).
std::vector<double> breakpoints(double lo, double hi, std::vector<double> inner) {
  std::vector<double> p{lo, hi};
  for (double x : inner)
    if (x > lo && x < hi) p.push_back(x);
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  return p;
}

}  // namespace

void require_valid(const PassbyGeometry& g) {
  signal::require_positive(g.distance, "pass-by distance d (m)");
  signal::require_positive(g.speed, "train speed V (m/s)");
  signal::require_positive(g.duration, "pass-by averaging time T (s)");
}

double rail_radiating_width(double head_width, double foot_width) {
  signal::require_positive(head_width, "rail head width ω_h (m)");
  signal::require_positive(foot_width, "rail foot width ω_f (m)");
  return 2.0 * (head_width + foot_width);
}

double rail_radiating_area(double length, double head_width, double foot_width) {
  signal::require_positive(length, "rail source length L (m)");
  return length * rail_radiating_width(head_width, foot_width);
}

double sleeper_radiating_area(int count, double bottom_width, double effective_length) {
  if (count < 1)
    signal::throw_input_error("sleeper count n", fmt::format("{}", count),
                              "at least one sleeper must take part in the vibration");
  signal::require_positive(bottom_width, "sleeper bottom width l_b (m)");
  signal::require_positive(effective_length, "sleeper effective supporting length l_e (m)");
  return 2.0 * count * bottom_width * effective_length;
}

double line_source_passby_mean_square(double sigma, double rho_c, double area,
                                      double mean_square_velocity, const PassbyGeometry& g) {
  require_valid(g);
  require_non_negative(sigma, "radiation efficiency σ");
  signal::require_positive(rho_c, "characteristic impedance ρc (Pa·s/m)");
  signal::require_positive(area, "radiating area A (m²)");
  require_non_negative(mean_square_velocity, "mean-square velocity (m²/s²)");
  return sigma * rho_c * rho_c * area * mean_square_velocity /
         (4.0 * g.distance * g.speed * g.duration);
}

double wheel_passby_mean_square(double sigma_w, double rho_c, std::span<const WheelPassbyTerm> wheels,
                                const PassbyGeometry& g) {
  require_valid(g);
  require_non_negative(sigma_w, "wheel radiation efficiency σ_w");
  signal::require_positive(rho_c, "characteristic impedance ρc (Pa·s/m)");
  double sum = 0.0;
  for (const auto& w : wheels) {
    require_non_negative(w.radial_area, "wheel radial area A_WR (m²)");
    require_non_negative(w.axial_area, "wheel axial area A_WA (m²)");
    require_non_negative(w.radial_mean_square_velocity, "wheel radial mean-square velocity (m²/s²)");
    sum += (w.radial_area + w.axial_area) * w.radial_mean_square_velocity;
  }
  return sigma_w * rho_c * rho_c * sum / (4.0 * g.distance * g.speed * g.duration);
}

std::vector<PassbyPressures> seed001_passby(const Seed001Rail& rail, const Seed001Sleepers& sleepers,
                                            const Seed001Wheels& wheels, double rho_c,
                                            const PassbyGeometry& g) {
  const std::size_t nb = rail.efficiency.size();
  require_bands(nb, rail.mean_square_velocity.size(), "rail mean-square velocity");
  require_bands(nb, sleepers.efficiency.size(), "sleeper radiation efficiency");
  require_bands(nb, sleepers.mean_square_velocity.size(), "sleeper mean-square velocity");
  require_bands(nb, wheels.efficiency.size(), "wheel radiation efficiency");
  for (const auto& w : wheels.wheels)
    require_bands(nb, w.radial_mean_square_velocity.size(), "wheel radial mean-square velocity");
  const double a_r = rail_radiating_area(rail.length, rail.head_width, rail.foot_width);
  const double a_s = sleeper_radiating_area(sleepers.count, sleepers.bottom_width, sleepers.effective_length);
  std::vector<PassbyPressures> out(nb);
  std::vector<WheelPassbyTerm> terms(wheels.wheels.size());
  for (std::size_t b = 0; b < nb; ++b) {
    out[b].rail = line_source_passby_mean_square(rail.efficiency[b], rho_c, a_r,
                                                 rail.mean_square_velocity[b], g);
    out[b].sleepers = line_source_passby_mean_square(sleepers.efficiency[b], rho_c, a_s,
                                                     sleepers.mean_square_velocity[b], g);
    for (std::size_t i = 0; i < terms.size(); ++i)
      terms[i] = {wheels.wheels[i].radial_area, wheels.wheels[i].axial_area,
                  wheels.wheels[i].radial_mean_square_velocity[b]};
    out[b].wheels = wheel_passby_mean_square(wheels.efficiency[b], rho_c, terms, g);
  }
  return out;
}

// ---- direct evaluation ------------------------------------------------------------------------

double LineSourceProfile::at(double xi) const {
  const double half = 0.5 * length;
  if (xi < -half || xi > half || power_per_length.empty()) return 0.0;
  const std::size_t n = power_per_length.size();
  if (n == 1) return power_per_length[0];
  const double s = (xi + half) / length * static_cast<double>(n - 1);
  const std::size_t j = std::min<std::size_t>(static_cast<std::size_t>(s), n - 2);
  const double w = s - static_cast<double>(j);
  return (1.0 - w) * power_per_length[j] + w * power_per_length[j + 1];
}

double LineSourceProfile::total_power() const {
  const std::size_t n = power_per_length.size();
  if (n == 1) return power_per_length[0] * length;
  double s = 0.0;
  for (std::size_t j = 0; j + 1 < n; ++j) s += 0.5 * (power_per_length[j] + power_per_length[j + 1]);
  return s * length / static_cast<double>(n - 1);
}

void require_valid(const LineSourceProfile& p) {
  signal::require_positive(p.length, "line source length L (m)");
  if (p.power_per_length.empty())
    signal::throw_input_error("line source power per length", "",
                              "at least one sample of W(ξ) is needed");
  for (double w : p.power_per_length) require_non_negative(w, "line source power per length W(ξ) (W/m)");
}

double line_power_per_length(double sigma, double rho_c, double h, double mean_square_velocity) {
  require_non_negative(sigma, "radiation efficiency σ");
  signal::require_positive(rho_c, "characteristic impedance ρc (Pa·s/m)");
  signal::require_positive(h, "radiating width h (m)");
  require_non_negative(mean_square_velocity, "mean-square velocity (m²/s²)");
  return sigma * rho_c * h * mean_square_velocity;
}

namespace {

// ∫_{−L/2}^{L/2} W(ξ)/(d² + (Vt + ξ)²) dξ: breakpoints at the profile samples and around the peak
// ξ = −Vt (width d).
double xi_integral(const LineSourceProfile& s, double d, double v, double t, double rel_tol) {
  const double half = 0.5 * s.length;
  std::vector<double> inner;
  const std::size_t n = s.power_per_length.size();
  if (n > 2 && n < 2000)
    for (std::size_t j = 1; j + 1 < n; ++j) inner.push_back(-half + s.length * j / (n - 1.0));
  const double peak = -v * t;
  for (double m : {-4.0, -1.0, 0.0, 1.0, 4.0}) inner.push_back(peak + m * d);
  auto f = [&](double xi) {
    const double x = v * t + xi;
    return s.at(xi) / (d * d + x * x);
  };
  return quad::adaptive_piecewise(f, breakpoints(-half, half, inner), rel_tol, 10);
}

}  // namespace

double line_source_pressure_squared(const LineSourceProfile& source, double rho_c, double distance,
                                    double speed, double t) {
  require_valid(source);
  signal::require_positive(rho_c, "characteristic impedance ρc (Pa·s/m)");
  signal::require_positive(distance, "receiver distance d (m)");
  if (!(std::isfinite(speed) && speed >= 0))
    signal::throw_input_error("train speed V (m/s)", fmt::format("{}", speed), "must be a finite number ≥ 0");
  return rho_c / (4.0 * pi) * xi_integral(source, distance, speed, t, 1e-10);
}

double line_source_passby_mean_square_direct(const LineSourceProfile& source, double rho_c,
                                             const PassbyGeometry& g, double rel_tol) {
  require_valid(source);
  require_valid(g);
  signal::require_positive(rho_c, "characteristic impedance ρc (Pa·s/m)");
  const double d = g.distance, v = g.speed, half_t = 0.5 * g.duration;
  auto p2 = [&](double t) { return xi_integral(source, d, v, t, 0.1 * rel_tol); };
  // The source covers the receiver's foot for |t| ≤ L/(2V); the tails fall off over d/V.
  const double tl = 0.5 * source.length / v, td = d / v;
  std::vector<double> inner{0.0};
  for (double s : {-1.0, 1.0})
    for (double m : {0.0, 1.0, 4.0, 16.0, 64.0}) inner.push_back(s * (tl + m * td));
  const double integral = quad::adaptive_piecewise(p2, breakpoints(-half_t, half_t, inner), rel_tol, 10);
  return rho_c / (4.0 * pi * g.duration) * integral;
}

double passby_time_window_factor(double length, double distance, double speed, double duration) {
  signal::require_positive(length, "line source length L (m)");
  require_valid(PassbyGeometry{distance, speed, duration});
  auto G = [](double u) { return u * std::atan(u) - 0.5 * std::log1p(u * u); };
  const double a = 0.5 * speed * duration;
  const double u1 = (a - 0.5 * length) / distance, u2 = (a + 0.5 * length) / distance;
  if (length < 1e-9 * distance) return 2.0 / pi * std::atan(a / distance);
  return 2.0 * distance / (pi * length) * (G(u2) - G(u1));
}

double point_source_pressure_squared(double power, double rho_c, double distance, double speed,
                                     double t, double x0) {
  require_non_negative(power, "source sound power W");
  signal::require_positive(rho_c, "characteristic impedance ρc (Pa·s/m)");
  signal::require_positive(distance, "receiver distance d (m)");
  const double x = speed * t + x0;
  return rho_c * power / (4.0 * pi * (distance * distance + x * x));
}

double point_source_passby_mean_square_direct(double power, double rho_c, const PassbyGeometry& g,
                                              double rel_tol) {
  require_valid(g);
  const double half_t = 0.5 * g.duration, td = g.distance / g.speed;
  std::vector<double> inner{0.0};
  for (double m : {1.0, 4.0, 16.0, 64.0}) {
    inner.push_back(m * td);
    inner.push_back(-m * td);
  }
  auto f = [&](double t) { return point_source_pressure_squared(power, rho_c, g.distance, g.speed, t); };
  return quad::adaptive_piecewise(f, breakpoints(-half_t, half_t, inner), rel_tol, 10) / g.duration;
}

std::vector<double> line_source_passby_history(const LineSourceProfile& source, double rho_c,
                                               double distance, double speed,
                                               std::span<const double> times) {
  std::vector<double> out;
  out.reserve(times.size());
  for (double t : times) out.push_back(line_source_pressure_squared(source, rho_c, distance, speed, t));
  return out;
}

std::vector<double> point_sources_passby_history(std::span<const double> powers,
                                                 std::span<const double> offsets, double rho_c,
                                                 double distance, double speed,
                                                 std::span<const double> times) {
  if (powers.size() != offsets.size())
    signal::throw_input_error("point sources", fmt::format("{} powers, {} offsets", powers.size(), offsets.size()),
                              "every point source needs one power and one offset along the train");
  std::vector<double> out(times.size(), 0.0);
  for (std::size_t k = 0; k < times.size(); ++k)
    for (std::size_t i = 0; i < powers.size(); ++i)
      out[k] += point_source_pressure_squared(powers[i], rho_c, distance, speed, times[k], offsets[i]);
  return out;
}

}  // namespace railnoise::acoustics
