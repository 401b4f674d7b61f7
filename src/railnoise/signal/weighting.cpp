// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/signal/weighting.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "railnoise/signal/checks.hpp"

namespace railnoise::signal {
namespace {

WeightingConstants derive_constants() {
  // IEC 61672-1 Annex E, E.2–E.5 (f1, f4) and E.7–E.8 (f2, f3).
  const double fr = 1000.0, fl = std::pow(10.0, 1.5), fh = std::pow(10.0, 3.9);
  const double d = std::sqrt(0.5);
  const double b = (1.0 / (1.0 - d)) *
                   (fr * fr + fl * fl * fh * fh / (fr * fr) - d * (fl * fl + fh * fh));
  const double c = fl * fl * fh * fh;
  const double root = std::sqrt(b * b - 4.0 * c);
  const double fa = std::pow(10.0, 2.45);
  WeightingConstants k{};
  k.f1 = std::sqrt((-b - root) / 2.0);
  k.f4 = std::sqrt((-b + root) / 2.0);
  k.f2 = (3.0 - std::sqrt(5.0)) / 2.0 * fa;
  k.f3 = (3.0 + std::sqrt(5.0)) / 2.0 * fa;
  return k;
}

double sq(double v) { return v * v; }

// Low-frequency part by the bilinear transform (accurate: f1, f2, f3 ≪ fs/2), zeros at s = 0.
std::vector<AnalogSection> low_sections(Weighting w) {
  const auto& k = iec61672_constants();
  auto pole = [](double f) { return std::complex<double>(-2.0 * std::numbers::pi * f, 0.0); };
  if (w == Weighting::A)
    return {{{0.0, 0.0}, {pole(k.f1), pole(k.f1)}}, {{0.0, 0.0}, {pole(k.f2), pole(k.f3)}}};
  return {{{0.0, 0.0}, {pole(k.f1), pole(k.f1)}}};
}

// The double pole at f4 by the matched z-transform, r = e^{−2πf4/fs}, with a double zero at
// z = −q: (1 + q z⁻¹)² / (1 − r z⁻¹)². The plain bilinear transform puts these zeros at z = −1
// and is 2.4 dB low at 12 kHz for fs = 48 kHz; q is fitted so that the error vanishes at fs/4.
Biquad high_section(double q, double fs) {
  const double r = std::exp(-2.0 * std::numbers::pi * iec61672_constants().f4 / fs);
  Biquad b;
  b.b1 = 2.0 * q;
  b.b2 = q * q;
  b.a1 = -2.0 * r;
  b.a2 = r * r;
  return b;
}

Sos hybrid_filter(Weighting w, double q, double fs) {
  Sos sos = bilinear_sos(low_sections(w), fs, 1000.0);
  sos.push_back(high_section(q, fs));
  const double gain = std::pow(10.0, weighting_db(w, 1000.0) / 20.0);
  const double scale = gain / std::abs(frequency_response(sos, 1000.0, fs));
  for (auto* c : {&sos.back().b0, &sos.back().b1, &sos.back().b2}) *c *= scale;
  return sos;
}

double response_error_db(const Sos& sos, Weighting w, double f, double fs) {
  return 20.0 * std::log10(std::abs(frequency_response(sos, f, fs))) - weighting_db(w, f);
}

// Bisection for q in [0, 1]: the error at fs/4 falls monotonically as q grows.
double fit_zero(Weighting w, double fs) {
  double lo = 0.0, hi = 1.0;
  for (int it = 0; it < 60; ++it) {
    const double q = 0.5 * (lo + hi);
    (response_error_db(hybrid_filter(w, q, fs), w, 0.25 * fs, fs) > 0 ? lo : hi) = q;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

const WeightingConstants& iec61672_constants() {
  static const WeightingConstants k = derive_constants();
  return k;
}

double a_weighting_bracket_db(double f) {
  const auto& k = iec61672_constants();
  const double f2 = f * f;
  const double num = sq(k.f4) * f2 * f2;
  const double den = (f2 + sq(k.f1)) * std::sqrt(f2 + sq(k.f2)) * std::sqrt(f2 + sq(k.f3)) *
                     (f2 + sq(k.f4));
  return 20.0 * std::log10(num / den);
}

double c_weighting_bracket_db(double f) {
  const auto& k = iec61672_constants();
  const double f2 = f * f;
  return 20.0 * std::log10(sq(k.f4) * f2 / ((f2 + sq(k.f1)) * (f2 + sq(k.f4))));
}

double weighting_db(Weighting w, double f) {
  if (!(std::isfinite(f) && f >= 0))
    throw_input_error("frequency", fmt::format("{}", f), "a frequency must be finite and >= 0 Hz");
  if (w == Weighting::Z) return 0.0;
  if (f == 0) return -std::numeric_limits<double>::infinity();
  const auto& k = iec61672_constants();
  return w == Weighting::A ? a_weighting_bracket_db(f) - k.a1000_db
                           : c_weighting_bracket_db(f) - k.c1000_db;
}

std::vector<double> weight_band_levels(std::span<const double> levels_db,
                                       std::span<const double> exact_centres, Weighting w) {
  if (levels_db.size() != exact_centres.size())
    throw_input_error("band levels", fmt::format("{} levels, {} bands", levels_db.size(),
                                                 exact_centres.size()),
                      "there must be one level per band");
  std::vector<double> out(levels_db.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = levels_db[i] + weighting_db(w, exact_centres[i]);
  return out;
}

Sos weighting_filter(Weighting w, double fs) {
  require_sampling_rate(fs);
  if (w == Weighting::Z) return {};
  if (!(fs > 2000.0))
    throw_input_error("sampling rate", fmt::format("{} Hz", fs),
                      "A and C weighting filters need a sampling rate above 2 kHz (the gain is "
                      "set at 1 kHz)");
  return hybrid_filter(w, fit_zero(w, fs), fs);
}

std::vector<double> apply_weighting(std::span<const double> x, double fs, Weighting w) {
  require_signal(x);
  const Sos sos = weighting_filter(w, fs);
  if (sos.empty()) return std::vector<double>(x.begin(), x.end());
  return sos_filter(sos, x);
}

}  // namespace railnoise::signal
