// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/acoustics/sources/piston.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "railnoise/acoustics/sources/quadrature.hpp"
#include "railnoise/signal/checks.hpp"

namespace railnoise::acoustics {
namespace {

constexpr double pi = std::numbers::pi;

// I_m(R) = ∫_0^R ρ^m sin(kρ) dρ, m = 0, 1, 2.
struct Moments {
  double i0, i1, i2;
};

Moments moments(double k, double r) {
  const double x = k * r;
  if (x < 0.5) {
    // sin(kρ) = Σ (−1)^n (kρ)^{2n+1}/(2n+1)!  →  I_m = Σ (−1)^n k^{2n+1} R^{2n+2+m} / ((2n+1)! (2n+2+m)).
    Moments m{0, 0, 0};
    double term = k * r;  // (−1)^n (kR)^{2n+1}/(2n+1)! · R^0 ... times R below
    for (int n = 0; n < 14; ++n) {
      if (n > 0) term *= -(x * x) / ((2.0 * n) * (2.0 * n + 1.0));
      m.i0 += term * r / (2.0 * n + 2.0);
      m.i1 += term * r * r / (2.0 * n + 3.0);
      m.i2 += term * r * r * r / (2.0 * n + 4.0);
    }
    return m;
  }
  const double s = std::sin(x), c = std::cos(x);
  return {(1.0 - c) / k, s / (k * k) - r * c / k,
          -r * r * c / k + 2.0 * r * s / (k * k) + 2.0 * (c - 1.0) / (k * k * k)};
}

}  // namespace

void require_valid(const RectangularPiston& p) {
  signal::require_positive(p.length, "piston length (m)");
  signal::require_positive(p.width, "piston width (m)");
}

double piston_low_frequency_efficiency(double area, double k) { return k * k * area / (2.0 * pi); }

double rectangular_piston_efficiency(const RectangularPiston& piston, double k) {
  require_valid(piston);
  if (!(std::isfinite(k) && k >= 0))
    signal::throw_input_error("wavenumber", fmt::format("{}", k),
                              "the acoustic wavenumber must be a finite number ≥ 0");
  if (k == 0) return 0.0;
  const double a = piston.length, b = piston.width;
  const double corner = std::atan2(b, a);
  auto integrand = [&](double phi) {
    const double c = std::cos(phi), s = std::sin(phi);
    const double r = phi <= corner ? a / c : b / s;
    const Moments m = moments(k, r);
    return a * b * m.i0 - (a * s + b * c) * m.i1 + s * c * m.i2;
  };
  // Oscillation in φ: R varies over [min(a,b), diagonal]; resolve ≈ 4 panels per cycle of kR.
  const double cycles = k * std::hypot(a, b) / (2.0 * pi);
  const int n = 12;
  // The integrand is smooth (analytic) on each side of the corner: a fixed 12-point rule on panels of
  // ≤ 1/4 cycle is accurate to ≈ 1e-13 (checked against the Cartesian form P2 in the tests).
  auto part = [&](double lo, double hi) {
    const int panels = 2 + static_cast<int>(std::ceil(4.0 * cycles * (hi - lo) / (0.5 * pi)));
    return quad::composite(integrand, lo, hi, panels, n);
  };
  const double integral = part(0.0, corner) + part(corner, 0.5 * pi);
  return 2.0 * k / (pi * a * b) * integral;
}

double rectangular_piston_efficiency_cartesian(const RectangularPiston& piston, double k, int panels,
                                               int n) {
  require_valid(piston);
  if (k == 0) return 0.0;
  const double a = piston.length, b = piston.width;
  const quad::Rule& rule = quad::gauss_legendre(n);
  double sum = 0.0;
  const double hu = a / panels, hv = b / panels;
  for (int pu = 0; pu < panels; ++pu)
    for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
      const double u = hu * (pu + 0.5 + 0.5 * rule.nodes[i]);
      const double wu = 0.5 * hu * rule.weights[i];
      for (int pv = 0; pv < panels; ++pv)
        for (std::size_t j = 0; j < rule.nodes.size(); ++j) {
          const double v = hv * (pv + 0.5 + 0.5 * rule.nodes[j]);
          const double wv = 0.5 * hv * rule.weights[j];
          const double rho = std::hypot(u, v);
          sum += wu * wv * (a - u) * (b - v) * std::sin(k * rho) / rho;
        }
    }
  return 2.0 * k / (pi * a * b) * sum;
}

double circular_piston_efficiency(double radius, double k) {
  signal::require_positive(radius, "piston radius (m)");
  const double x = k * radius;
  if (x < 1e-3) return x * x / 2.0 - x * x * x * x / 12.0;  // 1 − J1(2x)/x = x²/2 − x⁴/12 + …
  return 1.0 - std::cyl_bessel_j(1.0, 2.0 * x) / x;
}

double rectangular_piston_efficiency_at(const RectangularPiston& piston, double frequency,
                                        const Air& air) {
  return rectangular_piston_efficiency(piston, air.wavenumber(frequency));
}

double rectangular_piston_band_efficiency(const RectangularPiston& piston, const signal::Band& band,
                                          const Air& air) {
  require_valid(piston);
  auto f = [&](double freq) { return rectangular_piston_efficiency_at(piston, freq, air); };
  // σ(f) oscillates in k with period ≈ 2π/(largest dimension): one 8-point panel per period.
  const double dk = air.wavenumber(band.upper) - air.wavenumber(band.lower);
  const double size = std::max(piston.length, piston.width);
  const int panels = 1 + static_cast<int>(std::ceil(dk * size / (2.0 * pi)));
  return quad::composite(f, band.lower, band.upper, panels, 8) / (band.upper - band.lower);
}

std::vector<double> rectangular_piston_band_efficiencies(const RectangularPiston& piston,
                                                         const signal::BandSet& bands,
                                                         const Air& air) {
  std::vector<double> out;
  out.reserve(bands.size());
  for (const auto& b : bands.bands) out.push_back(rectangular_piston_band_efficiency(piston, b, air));
  return out;
}

}  // namespace railnoise::acoustics
