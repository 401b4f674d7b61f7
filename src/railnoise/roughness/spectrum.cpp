// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/roughness/spectrum.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "railnoise/roughness/detail.hpp"

namespace railnoise::roughness {

const char* to_string(Direction d) {
  switch (d) {
    case Direction::vertical: return "vertical";
    case Direction::alignment: return "alignment";
    case Direction::cross_level: return "cross-level";
    case Direction::gauge: return "gauge";
  }
  return "?";
}

double FraSpectrum::psd(double w) const {
  const double w2 = w * w, c2 = omega_c * omega_c;
  if (direction == Direction::cross_level) return 4 * k * A * c2 / ((w2 + c2) * (w2 + omega_s * omega_s));
  return k * A * c2 / (w2 * (w2 + c2));
}

double GermanSpectrum::psd(double w) const {
  const double w2 = w * w, c2 = omega_c * omega_c, r2 = omega_r * omega_r, s2 = omega_s * omega_s;
  switch (direction) {
    case Direction::vertical:
    case Direction::alignment: return A * c2 / ((w2 + r2) * (w2 + c2));
    case Direction::cross_level:
      return A / (half_gauge * half_gauge) * c2 * w2 / ((w2 + r2) * (w2 + c2) * (w2 + s2));
    case Direction::gauge: return A * c2 * w2 / ((w2 + r2) * (w2 + c2) * (w2 + s2));
  }
  return 0;
}

double SatoSpectrum::psd(double w) const { return A / (w * w * w); }

double BandSpectrum::psd(double w) const {
  for (std::size_t i = 0; i < levels.size(); ++i) {
    const double lo = band_lower_omega(levels.band[i]), hi = band_upper_omega(levels.band[i]);
    if (w >= lo && w < hi) return levels.mean_square(i) / (hi - lo);
  }
  return 0;
}

double BandSpectrum::integral(double w1, double w2) const {
  double sum = 0;
  for (std::size_t i = 0; i < levels.size(); ++i) {
    const double lo = band_lower_omega(levels.band[i]), hi = band_upper_omega(levels.band[i]);
    const double overlap = std::min(hi, w2) - std::max(lo, w1);
    if (overlap > 0) sum += levels.mean_square(i) * overlap / (hi - lo);
  }
  return sum;
}

namespace {
template <class F>
double integrate_log(const F& f, double w1, double w2) {
  const auto& gl = detail::gauss_legendre(8);
  const double u1 = std::log(w1), u2 = std::log(w2);
  const double max_panel = std::log(10.0) / 20.0;
  const int panels = std::max(1, static_cast<int>(std::ceil((u2 - u1) / max_panel)));
  const double h = (u2 - u1) / panels;
  double sum = 0;
  for (int p = 0; p < panels; ++p) {
    const double mid = u1 + (p + 0.5) * h;
    for (std::size_t i = 0; i < gl.x.size(); ++i) {
      const double w = std::exp(mid + 0.5 * h * gl.x[i]);
      sum += gl.w[i] * 0.5 * h * f(w) * w;
    }
  }
  return sum;
}

bool term_verified(const SpectrumTerm& t) {
  return std::visit(
      [](const auto& s) {
        if constexpr (requires { s.verified; }) return s.verified;
        else return true;
      },
      t);
}
}  // namespace

double Spectrum::psd(double omega) const {
  double s = 0;
  for (const auto& t : terms) s += std::visit([omega](const auto& x) { return x.psd(omega); }, t);
  return s;
}

double Spectrum::integral(double w1, double w2) const {
  if (!(w1 > 0) || !(w2 >= w1) || !std::isfinite(w2))
    detail::input_error("omega", fmt::format("[{}, {}] rad/m", w1, w2),
                        "an integration range needs 0 < Ω_1 ≤ Ω_2 < ∞");
  if (w2 == w1) return 0;
  double s = 0;
  for (const auto& t : terms) {
    if (const auto* b = std::get_if<BandSpectrum>(&t))
      s += b->integral(w1, w2);
    else
      s += std::visit([&](const auto& x) { return integrate_log([&](double w) { return x.psd(w); }, w1, w2); }, t);
  }
  return s;
}

double Spectrum::rms(double lambda_min, double lambda_max) const {
  detail::require_positive(lambda_min, "lambda_min");
  detail::require_positive(lambda_max, "lambda_max");
  if (lambda_max < lambda_min)
    detail::input_error("lambda_max", fmt::format("{} m", lambda_max),
                        fmt::format("must be ≥ lambda_min = {} m", lambda_min));
  return std::sqrt(integral(2 * std::numbers::pi / lambda_max, 2 * std::numbers::pi / lambda_min));
}

bool Spectrum::verified() const {
  return std::all_of(terms.begin(), terms.end(), term_verified);
}

Spectrum fra_spectrum(int track_class, Direction direction) {
  if (track_class < 1 || track_class > 6)
    detail::input_error("fra.class", std::to_string(track_class),
                        "the FRA track class must be 1, 2, 3, 4, 5 or 6");
  if (direction == Direction::gauge)
    detail::input_error("fra.direction", "gauge",
                        "no FRA gauge coefficients (A_g) are available; use vertical, alignment or "
                        "cross-level, or the German gauge spectrum");
  // cm²·rad/m (FRA tables) → m²·rad/m.
  static const double Av[] = {1.2107, 1.0181, 0.6816, 0.5376, 0.2095, 0.0339};
  static const double Aa[] = {3.3634, 1.2107, 0.4128, 0.3027, 0.0762, 0.0339};
  static const double Ws[] = {0.6046, 0.9308, 0.8520, 1.1312, 0.8209, 0.4380};
  const auto i = static_cast<std::size_t>(track_class - 1);
  FraSpectrum s;
  s.track_class = track_class;
  s.direction = direction;
  s.A = 1e-4 * (direction == Direction::alignment ? Aa[i] : Av[i]);
  s.omega_s = Ws[i];
  s.omega_c = 0.8245;
  s.k = 0.25;
  s.verified = direction == Direction::vertical;
  return Spectrum{{s}, fmt::format("FRA class {} {}", track_class, to_string(direction))};
}

Spectrum german_spectrum(Disturbance disturbance, Direction direction) {
  const bool low = disturbance == Disturbance::low;
  GermanSpectrum s;
  s.disturbance = disturbance;
  s.direction = direction;
  switch (direction) {
    case Direction::vertical:
    case Direction::cross_level: s.A = low ? 4.032e-7 : 10.80e-7; break;
    case Direction::alignment: s.A = low ? 2.119e-7 : 6.125e-7; break;
    case Direction::gauge: s.A = low ? 0.532e-7 : 1.032e-7; break;
  }
  return Spectrum{{s}, fmt::format("German {} disturbance {}", low ? "low" : "high", to_string(direction))};
}

Spectrum sato_spectrum() { return Spectrum{{SatoSpectrum{}}, "Sato short-wave roughness"}; }

Spectrum band_spectrum(const BandLevels& levels) {
  if (levels.band.empty()) detail::input_error("roughness", levels.name, "the band table is empty");
  if (levels.band.size() != levels.level_dB.size())
    detail::input_error("roughness", levels.name, "band and level lists differ in length");
  for (std::size_t i = 1; i < levels.size(); ++i)
    if (!(levels.band[i] > levels.band[i - 1]))
      detail::input_error("roughness", levels.name, "bands must be strictly increasing in k (decreasing wavelength)");
  return Spectrum{{BandSpectrum{levels}}, levels.name};
}

Spectrum iso3095_limit_spectrum(bool cnossos_extension) { return band_spectrum(iso3095_limit(cnossos_extension)); }

Spectrum combine(const Spectrum& a, const Spectrum& b) {
  Spectrum out = a;
  out.terms.insert(out.terms.end(), b.terms.begin(), b.terms.end());
  out.name = a.name + " + " + b.name;
  return out;
}

BandLevels band_levels(const Spectrum& spectrum, int k_first, int k_last) {
  if (k_last < k_first)
    detail::input_error("bands", fmt::format("{} … {}", k_first, k_last), "the first band must not follow the last");
  BandLevels out;
  out.name = spectrum.name;
  for (int k = k_first; k <= k_last; ++k) {
    const double ms = spectrum.integral(band_lower_omega(k), band_upper_omega(k));
    out.band.push_back(k);
    out.level_dB.push_back(ms > 0 ? 10.0 * std::log10(ms / (reference_roughness * reference_roughness))
                                  : -std::numeric_limits<double>::infinity());
  }
  return out;
}

BandLevels band_levels_over(const Spectrum& spectrum, double lambda_min, double lambda_max) {
  detail::require_positive(lambda_min, "lambda_min");
  detail::require_positive(lambda_max, "lambda_max");
  const int k_first = static_cast<int>(std::ceil(-10.0 * std::log10(lambda_max) - 1e-9));
  const int k_last = static_cast<int>(std::floor(-10.0 * std::log10(lambda_min) + 1e-9));
  if (k_last < k_first)
    detail::input_error("lambda_min", fmt::format("{} … {} m", lambda_min, lambda_max),
                        "the wavelength range contains no band centre");
  return band_levels(spectrum, k_first, k_last);
}

}  // namespace railnoise::roughness
