// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/roughness/contact_filter.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "railnoise/roughness/detail.hpp"

namespace railnoise::roughness {

namespace {
constexpr double pi = std::numbers::pi;

void check_line(const LineFilter& f) { detail::require_positive(f.a, "contact.a"); }
void check_dprs(const DprsFilter& f) {
  detail::require_positive(f.a, "contact.a");
  detail::require_positive(f.b, "contact.b");
  detail::require_positive(f.delta0, "contact.delta0");
}

// Composite 8-point Gauss–Legendre of g over [lo, hi] with panels no wider than `max_panel`.
template <class G>
double integrate(const G& g, double lo, double hi, double max_panel) {
  if (!(hi > lo)) return 0;
  const auto& gl = detail::gauss_legendre(8);
  const int panels = std::max(1, static_cast<int>(std::ceil((hi - lo) / max_panel)));
  const double h = (hi - lo) / panels;
  double sum = 0;
  for (int p = 0; p < panels; ++p) {
    const double mid = lo + (p + 0.5) * h;
    for (std::size_t i = 0; i < gl.x.size(); ++i) sum += gl.w[i] * 0.5 * h * g(mid + 0.5 * h * gl.x[i]);
  }
  return sum;
}

// ---- DPRS ------------------------------------------------------------------------------------
// Strip at x (c = √(1 − x²/a²)), compression parameter s = (Δ + r(x))/δ₀. Force of the strip per
// unit x, divided by 2 b k_s δ₀: Φ(c, s) = ∫₀^c max(0, s + √(c² − η²)) dη (η = y/b).
double strip_force(double c, double s) {
  if (s >= 0) return s * c + 0.25 * pi * c * c;
  if (s <= -c) return 0;
  const double e = std::sqrt(c * c - s * s);
  return 0.5 * s * e + 0.5 * c * c * std::asin(std::min(1.0, e / c));
}
double strip_stiffness(double c, double s) {  // ∂Φ/∂s
  if (s >= 0) return c;
  if (s <= -c) return 0;
  return std::sqrt(c * c - s * s);
}

// x = a sin θ, θ ∈ [−π/2, π/2]: dx = a cos θ dθ; Gauss–Legendre in θ.
struct ThetaRule {
  std::vector<double> offset;  // ξ/a = sin θ
  std::vector<double> c;       // cos θ
  std::vector<double> weight;  // (π/2) w cos θ   (∝ dx)
  double target = 0;           // Σ weight Φ(c, 0): the static load
};
ThetaRule theta_rule(int n) {
  const auto& gl = detail::gauss_legendre(n);
  ThetaRule r;
  for (std::size_t i = 0; i < gl.x.size(); ++i) {
    const double th = 0.5 * pi * gl.x[i];
    r.offset.push_back(std::sin(th));
    r.c.push_back(std::cos(th));
    r.weight.push_back(0.5 * pi * gl.w[i] * std::cos(th));
    r.target += r.weight.back() * strip_force(r.c.back(), 0.0);
  }
  return r;
}

// Solves Σ W_i Φ(c_i, d + ρ_i) = target for d = Δ/δ₀ (ρ_i = r_i/δ₀); safeguarded Newton.
double solve_approach(const ThetaRule& q, const std::vector<double>& rho) {
  double lo = -*std::max_element(rho.begin(), rho.end());
  double hi = -*std::min_element(rho.begin(), rho.end());
  if (hi - lo <= 0) return lo;
  // Linear (small-roughness) solution as the start: d = −Σ W c ρ / Σ W c.
  double num = 0, den = 0;
  for (std::size_t i = 0; i < rho.size(); ++i) {
    num += q.weight[i] * q.c[i] * rho[i];
    den += q.weight[i] * q.c[i];
  }
  double d = std::clamp(-num / den, lo, hi);
  const double tol = 1e-14 * std::max(1.0, hi - lo);
  for (int it = 0; it < 200; ++it) {
    double g = -q.target, dg = 0;
    for (std::size_t i = 0; i < rho.size(); ++i) {
      g += q.weight[i] * strip_force(q.c[i], d + rho[i]);
      dg += q.weight[i] * strip_stiffness(q.c[i], d + rho[i]);
    }
    if (g == 0) return d;
    (g > 0 ? hi : lo) = d;
    double next = dg > 0 ? d - g / dg : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - d) <= tol || hi - lo <= tol) return next;
    d = next;
  }
  return d;
}

int theta_points_for(double ka) { return std::max(48, static_cast<int>(std::ceil(4 * ka)) + 16); }

// Small-roughness DPRS: Σ W c cos(k a sin θ) / Σ W c (the linearised weighting over x).
double dprs_linear(double ka) {
  const ThetaRule q = theta_rule(theta_points_for(ka));
  double num = 0, den = 0;
  for (std::size_t i = 0; i < q.c.size(); ++i) {
    num += q.weight[i] * q.c[i] * std::cos(ka * q.offset[i]);
    den += q.weight[i] * q.c[i];
  }
  return num / den;
}

double band_amplitude(double mean_square) { return std::sqrt(2 * mean_square); }
}  // namespace

double hertz_line_filter(double k, double a) {
  check_line(LineFilter{a});
  const double x = std::abs(k) * a;
  if (x < 1e-6) return 1 - x * x / 8;
  return 2 * std::cyl_bessel_j(1.0, x) / x;
}

double hertz_line_power_gain(double k1, double k2, double a) {
  check_line(LineFilter{a});
  if (!(k1 >= 0) || !(k2 > k1) || !std::isfinite(k2))
    detail::input_error("wavenumber", fmt::format("[{}, {}] rad/m", k1, k2), "a band needs 0 ≤ k₁ < k₂ < ∞");
  return integrate([a](double k) { const double h = hertz_line_filter(k, a); return h * h; }, k1, k2, 0.5 / a) /
         (k2 - k1);
}

DprsResponse dprs_sinusoid_response(const DprsFilter& f, double k, double amplitude) {
  check_dprs(f);
  if (!(k >= 0) || !std::isfinite(k)) detail::input_error("wavenumber", fmt::format("{}", k), "must be finite and ≥ 0");
  if (!(amplitude >= 0) || !std::isfinite(amplitude))
    detail::input_error("amplitude", fmt::format("{}", amplitude), "must be finite and ≥ 0");
  const double ka = k * f.a;
  if (amplitude == 0) return {dprs_linear(ka), 0.0};
  const ThetaRule q = theta_rule(theta_points_for(ka));
  constexpr int phases = 32;
  std::vector<double> rho(q.c.size());
  double h1 = 0, mean = 0;
  for (int p = 0; p < phases; ++p) {
    const double psi = 2 * pi * p / phases;
    for (std::size_t i = 0; i < rho.size(); ++i) rho[i] = amplitude / f.delta0 * std::cos(psi + ka * q.offset[i]);
    const double req = -solve_approach(q, rho) * f.delta0 / amplitude;
    h1 += 2.0 / phases * req * std::cos(psi);
    mean += req / phases;
  }
  return {h1, mean};
}

double dprs_equivalent_roughness(const DprsFilter& f, const std::function<double(double)>& r) {
  check_dprs(f);
  const ThetaRule q = theta_rule(96);
  std::vector<double> rho(q.c.size());
  for (std::size_t i = 0; i < rho.size(); ++i) rho[i] = r(f.a * q.offset[i]) / f.delta0;
  return -solve_approach(q, rho) * f.delta0;
}

double power_gain(const ContactFilter& filter, double k, double amplitude) {
  if (const auto* l = std::get_if<LineFilter>(&filter)) {
    const double h = hertz_line_filter(k, l->a);
    return h * h;
  }
  const double h = dprs_sinusoid_response(std::get<DprsFilter>(filter), k, amplitude).h1;
  return h * h;
}

double band_power_gain(const ContactFilter& filter, int band, double amplitude) {
  const double lo = band_lower_omega(band), hi = band_upper_omega(band);
  const double a = std::visit([](const auto& f) { return f.a; }, filter);
  if (std::holds_alternative<LineFilter>(filter)) return hertz_line_power_gain(lo, hi, a);
  return integrate([&](double k) { return power_gain(filter, k, amplitude); }, lo, hi, 0.5 / a) / (hi - lo);
}

BandLevels apply(const ContactFilter& filter, const BandLevels& levels) {
  BandLevels out = levels;
  out.name = levels.name + " (contact-filtered)";
  for (std::size_t i = 0; i < levels.size(); ++i) {
    const double amp = std::holds_alternative<DprsFilter>(filter) ? band_amplitude(levels.mean_square(i)) : 0.0;
    out.level_dB[i] += 10 * std::log10(band_power_gain(filter, levels.band[i], amp));
  }
  return out;
}

BandLevels filtered_band_levels(const Spectrum& spectrum, const ContactFilter& filter, int k_first, int k_last) {
  if (k_last < k_first)
    detail::input_error("bands", fmt::format("{} … {}", k_first, k_last), "the first band must not follow the last");
  const double a = std::visit([](const auto& f) { return f.a; }, filter);
  const bool dprs = std::holds_alternative<DprsFilter>(filter);
  BandLevels out;
  out.name = spectrum.name + " (contact-filtered)";
  for (int k = k_first; k <= k_last; ++k) {
    const double lo = band_lower_omega(k), hi = band_upper_omega(k);
    const double amp = dprs ? band_amplitude(spectrum.integral(lo, hi)) : 0.0;
    // Panels ≤ 1/40 of the band and ≤ 0.5/a in Ω.
    const double ms = integrate([&](double w) { return spectrum.psd(w) * power_gain(filter, w, amp); }, lo, hi,
                                std::min(0.5 / a, (hi - lo) / 40));
    out.band.push_back(k);
    out.level_dB.push_back(ms > 0 ? 10 * std::log10(ms / (reference_roughness * reference_roughness))
                                  : -std::numeric_limits<double>::infinity());
  }
  return out;
}

Profile apply(const ContactFilter& filter, const Profile& profile) {
  const std::size_t n = profile.x.size();
  if (n < 2 || profile.z.size() != n)
    detail::input_error("profile", fmt::format("{} samples", n),
                        "a profile needs at least two samples and as many heights as positions");
  const double dx = (profile.x.back() - profile.x.front()) / static_cast<double>(n - 1);
  if (!(dx > 0)) detail::input_error("profile", "", "positions must increase");
  for (std::size_t j = 1; j < n; ++j)
    if (std::abs(profile.x[j] - profile.x[j - 1] - dx) > 1e-6 * dx)
      detail::input_error("profile", fmt::format("x = {} m", profile.x[j]),
                          "positions must be uniformly spaced for the contact filter");
  const double a = std::visit([](const auto& f) { return f.a; }, filter);
  if (const auto* l = std::get_if<LineFilter>(&filter)) check_line(*l);
  else check_dprs(std::get<DprsFilter>(filter));
  const auto edge = static_cast<std::size_t>(std::ceil(a / dx - 1e-9));
  if (2 * edge >= n)
    detail::input_error("profile", fmt::format("{} m long", profile.x.back() - profile.x.front()),
                        fmt::format("is shorter than the contact length 2a = {} m", 2 * a));
  Profile out;
  if (const auto* l = std::get_if<LineFilter>(&filter)) {
    // Cell integrals of √(1 − s²/a²): F(s) = ½(s√(1 − s²/a²) + a asin(s/a)).
    auto F = [a = l->a](double s) {
      s = std::clamp(s, -a, a);
      return 0.5 * (s * std::sqrt(std::max(0.0, 1 - s * s / (a * a))) + a * std::asin(s / a));
    };
    const auto J = static_cast<std::ptrdiff_t>(std::ceil(a / dx - 0.5));
    std::vector<double> w;
    double sum = 0;
    for (std::ptrdiff_t j = -J; j <= J; ++j) {
      w.push_back(F((j + 0.5) * dx) - F((j - 0.5) * dx));
      sum += w.back();
    }
    for (auto& v : w) v /= sum;
    for (std::size_t i = edge; i + edge < n; ++i) {
      double z = 0;
      for (std::ptrdiff_t j = -J; j <= J; ++j)
        z += w[static_cast<std::size_t>(j + J)] * profile.z[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(i) + j)];
      out.x.push_back(profile.x[i]);
      out.z.push_back(z);
    }
    return out;
  }
  const auto& d = std::get<DprsFilter>(filter);
  const ThetaRule q = theta_rule(std::max(48, 2 * static_cast<int>(std::ceil(2 * a / dx))));
  std::vector<double> rho(q.c.size());
  for (std::size_t i = edge; i + edge < n; ++i) {
    for (std::size_t m = 0; m < rho.size(); ++m) {
      const double t = (static_cast<double>(i) * dx + a * q.offset[m]) / dx;
      const auto j = std::min(n - 2, static_cast<std::size_t>(std::max(0.0, std::floor(t))));
      const double u = t - static_cast<double>(j);
      rho[m] = ((1 - u) * profile.z[j] + u * profile.z[j + 1]) / d.delta0;
    }
    out.x.push_back(profile.x[i]);
    out.z.push_back(-solve_approach(q, rho) * d.delta0);
  }
  return out;
}

}  // namespace railnoise::roughness
