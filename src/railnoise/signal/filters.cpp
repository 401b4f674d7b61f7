// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/signal/filters.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "railnoise/core/error.hpp"
#include "railnoise/signal/checks.hpp"

namespace railnoise::signal {
namespace {

using cplx = std::complex<double>;

// Bilinear map z = (2fs + s)/(2fs − s).
cplx bilinear_point(cplx s, double fs) { return (2.0 * fs + s) / (2.0 * fs - s); }

// Monic polynomial coefficients (c1, c2) of (z − r1)(z − r2) = z² + c1 z + c2 (real parts:
// the roots are real or a conjugate pair).
void quadratic_from_roots(const std::vector<cplx>& r, double& c1, double& c2) {
  if (r.size() == 2) {
    c1 = -(r[0] + r[1]).real();
    c2 = (r[0] * r[1]).real();
  } else {
    c1 = -r[0].real();
    c2 = 0.0;
  }
}

Biquad digital_section(const AnalogSection& a, double fs) {
  RAILNOISE_ASSERT(!a.poles.empty() && a.poles.size() <= 2 && a.zeros.size() <= a.poles.size(),
                   "an analog section needs 1–2 poles and no more zeros than poles");
  std::vector<cplx> poles, zeros;
  for (auto p : a.poles) poles.push_back(bilinear_point(p, fs));
  for (auto q : a.zeros) zeros.push_back(bilinear_point(q, fs));
  while (zeros.size() < poles.size()) zeros.push_back(-1.0);  // zeros at s = ∞
  Biquad b;
  quadratic_from_roots(poles, b.a1, b.a2);
  b.b0 = 1.0;
  quadratic_from_roots(zeros, b.b1, b.b2);
  return b;
}

// Butterworth prototype poles e^{iπ(2k+n+1)/(2n)}, grouped: conjugate pairs, then the real pole.
std::vector<std::vector<cplx>> prototype_pole_groups(int n) {
  std::vector<std::vector<cplx>> groups;
  for (int k = 0; k < n / 2; ++k) {
    const cplx p = std::polar(1.0, std::numbers::pi * (2.0 * k + n + 1) / (2.0 * n));
    groups.push_back({p, std::conj(p)});
  }
  if (n % 2 == 1) groups.push_back({cplx(-1.0, 0.0)});
  return groups;
}

void require_order(int order) {
  if (order < 1 || order > 32)
    throw_input_error("filter order", fmt::format("{}", order),
                      "the filter order must be between 1 and 32");
}

// Largest pole radius of a section (roots of z² + a1 z + a2).
double pole_radius(const Biquad& b) {
  const double disc = b.a1 * b.a1 - 4.0 * b.a2;
  if (disc < 0) return std::sqrt(b.a2);
  const double s = std::sqrt(disc);
  return std::max(std::abs(-b.a1 + s), std::abs(-b.a1 - s)) / 2.0;
}

struct State {
  double s1 = 0, s2 = 0;
};

// One transposed-direct-form-II step.
inline double step(const Biquad& b, State& st, double x) {
  const double y = b.b0 * x + st.s1;
  st.s1 = b.b1 * x - b.a1 * y + st.s2;
  st.s2 = b.b2 * x - b.a2 * y;
  return y;
}

// Runs the cascade sample by sample (all sections per sample) and hands each output to `sink`.
template <class Sink>
void run_cascade(const Sos& sos, std::vector<State>& state, std::span<const double> x, Sink sink) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    double v = x[i];
    for (std::size_t j = 0; j < sos.size(); ++j) v = step(sos[j], state[j], v);
    sink(i, v);
  }
}

// Σ y² over samples skip … N−1 of an N-section cascade with local copies of coefficients and
// states (no aliasing with the input, so the compiler keeps them in registers).
template <std::size_t N>
double fixed_cascade_sum_of_squares(const Sos& sos, std::span<const double> x, std::size_t skip) {
  std::array<Biquad, N> b;
  std::array<State, N> st{};
  std::copy_n(sos.begin(), N, b.begin());
  double acc = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    double v = x[i];
    for (std::size_t j = 0; j < N; ++j) v = step(b[j], st[j], v);
    if (i >= skip) acc += v * v;
  }
  return acc;
}

// Steady-state section states for a constant input u (DF2T): y = G u with the section DC gain G,
// s2 = (b2 − a2 G) u, s1 = (b1 − a1 G) u + s2.
std::vector<State> steady_state(const Sos& sos, double u) {
  std::vector<State> st(sos.size());
  for (std::size_t j = 0; j < sos.size(); ++j) {
    const Biquad& b = sos[j];
    const double g = (b.b0 + b.b1 + b.b2) / (1.0 + b.a1 + b.a2);
    st[j].s2 = (b.b2 - b.a2 * g) * u;
    st[j].s1 = (b.b1 - b.a1 * g) * u + st[j].s2;
    u *= g;
  }
  return st;
}

std::vector<double> filter_from(const Sos& sos, std::vector<State> state, std::span<const double> x) {
  std::vector<double> y(x.size());
  run_cascade(sos, state, x, [&](std::size_t i, double v) { y[i] = v; });
  return y;
}

std::size_t reflection_length(const Sos& sos, std::size_t n) {
  double r = 0;
  for (const auto& b : sos) r = std::max(r, pole_radius(b));
  const double tau = r > 0 && r < 1 ? -1.0 / std::log(r) : 0.0;
  const auto pad = static_cast<std::size_t>(std::ceil(3.0 * tau)) + 3 * (2 * sos.size() + 1);
  return std::min(pad, n - 1);
}

// x extended by odd reflection about its end samples: 2x₀ − x_{pad…1}, x, 2x_{N−1} − x_{N−2…}.
std::vector<double> odd_extension(std::span<const double> x, std::size_t pad) {
  const std::size_t n = x.size();
  std::vector<double> e(n + 2 * pad);
  for (std::size_t i = 0; i < pad; ++i) e[i] = 2.0 * x[0] - x[pad - i];
  std::copy(x.begin(), x.end(), e.begin() + static_cast<std::ptrdiff_t>(pad));
  for (std::size_t i = 0; i < pad; ++i) e[pad + n + i] = 2.0 * x[n - 1] - x[n - 2 - i];
  return e;
}

}  // namespace

double prewarp(double f, double fs) { return 2.0 * fs * std::tan(std::numbers::pi * f / fs); }

Sos bilinear_sos(const std::vector<AnalogSection>& sections, double fs, double f_ref,
                 double gain_at_ref) {
  RAILNOISE_ASSERT(!sections.empty(), "bilinear_sos needs at least one section");
  Sos sos;
  for (const auto& a : sections) sos.push_back(digital_section(a, fs));
  const double g = std::abs(frequency_response(sos, f_ref, fs));
  RAILNOISE_ASSERT(g > 0 && std::isfinite(g), "filter gain at the reference frequency is 0");
  const double per_section = std::pow(gain_at_ref / g, 1.0 / static_cast<double>(sos.size()));
  for (auto& b : sos) {
    b.b0 *= per_section;
    b.b1 *= per_section;
    b.b2 *= per_section;
  }
  return sos;
}

Sos butterworth_lowpass(int order, double cutoff, double fs) {
  require_order(order);
  require_sampling_rate(fs);
  require_below_nyquist(cutoff, fs, "low-pass cutoff");
  const double wc = prewarp(cutoff, fs);
  std::vector<AnalogSection> sections;
  for (const auto& group : prototype_pole_groups(order)) {
    AnalogSection a;
    for (auto p : group) a.poles.push_back(wc * p);
    sections.push_back(a);
  }
  return bilinear_sos(sections, fs, 0.0);
}

Sos butterworth_highpass(int order, double cutoff, double fs) {
  require_order(order);
  require_sampling_rate(fs);
  require_below_nyquist(cutoff, fs, "high-pass cutoff");
  const double wc = prewarp(cutoff, fs);
  std::vector<AnalogSection> sections;
  for (const auto& group : prototype_pole_groups(order)) {
    AnalogSection a;  // s → Ωc/s: poles Ωc/p, one zero at s = 0 per pole
    for (auto p : group) {
      a.poles.push_back(wc / p);
      a.zeros.push_back(0.0);
    }
    sections.push_back(a);
  }
  return bilinear_sos(sections, fs, 0.5 * fs);
}

Sos butterworth_bandpass(int order, double f_lower, double f_upper, double fs) {
  require_order(order);
  require_sampling_rate(fs);
  require_below_nyquist(f_lower, fs, "band-pass lower edge");
  require_below_nyquist(f_upper, fs, "band-pass upper edge");
  if (!(f_lower < f_upper))
    throw_input_error("band-pass edges", fmt::format("{} Hz, {} Hz", f_lower, f_upper),
                      "the lower edge must be below the upper edge");
  const double w1 = prewarp(f_lower, fs), w2 = prewarp(f_upper, fs);
  const double w0sq = w1 * w2, bw = w2 - w1;
  // s → (s² + Ω0²)/(s B): each prototype pole p gives the roots of s² − pB s + Ω0² = 0.
  std::vector<AnalogSection> sections;
  for (const auto& group : prototype_pole_groups(order)) {
    const cplx p = group[0];
    const cplx half = 0.5 * p * bw;
    const cplx root = std::sqrt(half * half - w0sq);
    const cplx r1 = half + root, r2 = half - root;
    if (group.size() == 2) {
      sections.push_back({{0.0}, {r1, std::conj(r1)}});
      sections.push_back({{0.0}, {r2, std::conj(r2)}});
    } else {
      sections.push_back({{0.0}, {r1, r2}});
    }
  }
  const double f_centre = fs / std::numbers::pi * std::atan(std::sqrt(w0sq) / (2.0 * fs));
  return bilinear_sos(sections, fs, f_centre);
}

std::complex<double> frequency_response(const Sos& sos, double f, double fs) {
  const cplx z1 = std::polar(1.0, -2.0 * std::numbers::pi * f / fs);  // z⁻¹
  const cplx z2 = z1 * z1;
  cplx h = 1.0;
  for (const auto& b : sos) h *= (b.b0 + b.b1 * z1 + b.b2 * z2) / (1.0 + b.a1 * z1 + b.a2 * z2);
  return h;
}

std::vector<double> sos_filter(const Sos& sos, std::span<const double> x) {
  return filter_from(sos, std::vector<State>(sos.size()), x);
}

double sos_filter_mean_square(const Sos& sos, std::span<const double> x, std::size_t skip) {
  if (skip >= x.size()) return 0.0;
  double acc = 0;
  switch (sos.size()) {  // fixed-size cascades keep coefficients and states in registers
    case 1: acc = fixed_cascade_sum_of_squares<1>(sos, x, skip); break;
    case 2: acc = fixed_cascade_sum_of_squares<2>(sos, x, skip); break;
    case 3: acc = fixed_cascade_sum_of_squares<3>(sos, x, skip); break;
    case 4: acc = fixed_cascade_sum_of_squares<4>(sos, x, skip); break;
    default: {
      std::vector<State> state(sos.size());
      run_cascade(sos, state, x, [&](std::size_t i, double v) {
        if (i >= skip) acc += v * v;
      });
    }
  }
  return acc / static_cast<double>(x.size() - skip);
}

std::vector<double> zero_phase_filter(const Sos& sos, std::span<const double> x) {
  RAILNOISE_ASSERT(!x.empty(), "zero_phase_filter of an empty signal");
  if (x.size() == 1) {
    const double g = std::abs(frequency_response(sos, 0.0, 1.0));
    return {x[0] * g * g};
  }
  const std::size_t pad = reflection_length(sos, x.size());
  auto e = odd_extension(x, pad);
  auto y = filter_from(sos, steady_state(sos, e.front()), e);
  std::reverse(y.begin(), y.end());
  y = filter_from(sos, steady_state(sos, y.front()), y);
  std::reverse(y.begin(), y.end());
  return std::vector<double>(y.begin() + static_cast<std::ptrdiff_t>(pad),
                             y.end() - static_cast<std::ptrdiff_t>(pad));
}

std::vector<double> lowpass_zero_phase(std::span<const double> x, double fs, double cutoff,
                                       int order) {
  require_signal(x);
  return zero_phase_filter(butterworth_lowpass(order, cutoff, fs), x);
}

std::vector<double> highpass_zero_phase(std::span<const double> x, double fs, double cutoff,
                                        int order) {
  require_signal(x);
  return zero_phase_filter(butterworth_highpass(order, cutoff, fs), x);
}

std::vector<double> bandpass_zero_phase(std::span<const double> x, double fs, double f_lower,
                                        double f_upper, int order) {
  require_signal(x);
  return zero_phase_filter(butterworth_bandpass(order, f_lower, f_upper, fs), x);
}

}  // namespace railnoise::signal
