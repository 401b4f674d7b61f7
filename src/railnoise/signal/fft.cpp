// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/signal/fft.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <numbers>
#include <tuple>

#include <fmt/format.h>

#include "railnoise/core/error.hpp"
#include "railnoise/signal/checks.hpp"

namespace railnoise::signal {
namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

// FFTW planning is not thread-safe; plans are made once per (kind, size) under a mutex and then
// executed with the new-array interface on buffers from fftw_malloc (same alignment guarantee).
enum class PlanKind { r2c, c2r, c2c_forward_inplace, c2c_inverse_inplace };

class PlanCache {
 public:
  static PlanCache& instance() {
    static PlanCache cache;
    return cache;
  }
  fftw_plan get(PlanKind kind, std::size_t n) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto key = std::make_tuple(kind, n);
    auto it = plans_.find(key);
    if (it != plans_.end()) return it->second;
    fftw_plan plan = make(kind, static_cast<int>(n));
    RAILNOISE_ASSERT(plan != nullptr, "FFTW could not make a plan");
    plans_.emplace(key, plan);
    return plan;
  }
  ~PlanCache() {
    for (auto& [key, plan] : plans_) fftw_destroy_plan(plan);
  }

 private:
  static fftw_plan make(PlanKind kind, int n) {
    const unsigned flags = FFTW_ESTIMATE;
    double* r = fftw_alloc_real(static_cast<std::size_t>(n));
    fftw_complex* c = fftw_alloc_complex(static_cast<std::size_t>(n / 2 + 1));
    fftw_complex* cc = fftw_alloc_complex(static_cast<std::size_t>(n));
    fftw_plan plan = nullptr;
    switch (kind) {
      case PlanKind::r2c: plan = fftw_plan_dft_r2c_1d(n, r, c, flags); break;
      case PlanKind::c2r: plan = fftw_plan_dft_c2r_1d(n, c, r, flags); break;
      case PlanKind::c2c_forward_inplace:
        plan = fftw_plan_dft_1d(n, cc, cc, FFTW_FORWARD, flags);
        break;
      case PlanKind::c2c_inverse_inplace:
        plan = fftw_plan_dft_1d(n, cc, cc, FFTW_BACKWARD, flags);
        break;
    }
    fftw_free(r);
    fftw_free(c);
    fftw_free(cc);
    return plan;
  }
  std::mutex mutex_;
  std::map<std::tuple<PlanKind, std::size_t>, fftw_plan> plans_;
};

struct FftwFree {
  void operator()(void* p) const { fftw_free(p); }
};

// One-sided factor c_k: 1 at DC and (even N) at Nyquist, 2 elsewhere.
double one_sided_factor(std::size_t k, std::size_t n) {
  if (k == 0) return 1.0;
  if (n % 2 == 0 && k == n / 2) return 1.0;
  return 2.0;
}

Spectrum make_spectrum(std::size_t n, double fs) {
  Spectrum s;
  s.frequency = rfft_frequencies(n, fs);
  s.value.assign(s.frequency.size(), 0.0);
  s.resolution = fs / static_cast<double>(n);
  s.sampling_rate = fs;
  s.segment_length = n;
  return s;
}

std::vector<double> windowed(std::span<const double> x, const std::vector<double>& w) {
  std::vector<double> y(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) y[i] = x[i] * w[i];
  return y;
}

double sum_of(const std::vector<double>& w, bool squared) {
  double s = 0;
  for (double v : w) s += squared ? v * v : v;
  return s;
}

void detrend_segment(std::vector<double>& y, Detrend mode) {
  if (mode == Detrend::none || y.empty()) return;
  const double n = static_cast<double>(y.size());
  double mean = 0;
  for (double v : y) mean += v;
  mean /= n;
  double slope = 0;
  const double tc = 0.5 * (n - 1);
  if (mode == Detrend::linear && y.size() > 1) {
    // Least-squares line: slope = Σ (i − tc)(y − ȳ) / Σ (i − tc)².
    double num = 0, den = 0;
    for (std::size_t i = 0; i < y.size(); ++i) {
      const double t = static_cast<double>(i) - tc;
      num += t * (y[i] - mean);
      den += t * t;
    }
    slope = num / den;
  }
  for (std::size_t i = 0; i < y.size(); ++i) y[i] -= mean + slope * (static_cast<double>(i) - tc);
}

// Adds c_k |X_k|² / (fs Σw²) of one (already windowed) segment to `acc`.
void accumulate_periodogram(std::span<const double> segment, double fs, double sum_w2,
                            std::vector<double>& acc) {
  const auto spectrum = real_fft(segment);
  const std::size_t n = segment.size();
  for (std::size_t k = 0; k < spectrum.size(); ++k)
    acc[k] += one_sided_factor(k, n) * std::norm(spectrum[k]) / (fs * sum_w2);
}

void require_integration_options(const IntegrationOptions& o, double fs) {
  if (o.times < 1 || o.times > 4)
    throw_input_error("integration order", fmt::format("{}", o.times),
                      "the number of integrations must be between 1 and 4");
  require_below_nyquist(o.highpass_corner, fs, "high-pass corner");
  if (o.highpass_order < 1 || o.highpass_order > 16)
    throw_input_error("high-pass order", fmt::format("{}", o.highpass_order),
                      "the high-pass order must be between 1 and 16");
}

// (i ω)^p for integer p (positive or negative).
Complex i_omega_power(double omega, int p) {
  Complex v = std::pow(Complex(0.0, omega), std::abs(p));
  return p >= 0 ? v : 1.0 / v;
}

// Multiplies the spectrum of x by gain(f) and transforms back (shared by integrate/differentiate).
template <class Gain>
std::vector<double> filter_spectrum(std::span<const double> x, double fs, bool odd, Gain gain) {
  auto spectrum = real_fft(x);
  const std::size_t n = x.size();
  const double df = fs / static_cast<double>(n);
  spectrum[0] = 0.0;
  for (std::size_t k = 1; k < spectrum.size(); ++k) spectrum[k] *= gain(static_cast<double>(k) * df);
  if (odd && n % 2 == 0) spectrum[n / 2] = 0.0;
  return inverse_real_fft(spectrum, n);
}

}  // namespace

std::vector<Complex> real_fft(std::span<const double> x) {
  const std::size_t n = x.size();
  RAILNOISE_ASSERT(n > 0, "real_fft of an empty signal");
  std::unique_ptr<double, FftwFree> in(fftw_alloc_real(n));
  std::unique_ptr<fftw_complex, FftwFree> out(fftw_alloc_complex(n / 2 + 1));
  std::memcpy(in.get(), x.data(), n * sizeof(double));
  fftw_execute_dft_r2c(PlanCache::instance().get(PlanKind::r2c, n), in.get(), out.get());
  std::vector<Complex> result(n / 2 + 1);
  std::memcpy(static_cast<void*>(result.data()), out.get(), result.size() * sizeof(Complex));
  return result;
}

std::vector<double> inverse_real_fft(std::span<const Complex> spectrum, std::size_t n) {
  RAILNOISE_ASSERT(n > 0 && spectrum.size() == n / 2 + 1, "inverse_real_fft size mismatch");
  std::unique_ptr<fftw_complex, FftwFree> in(fftw_alloc_complex(n / 2 + 1));
  std::unique_ptr<double, FftwFree> out(fftw_alloc_real(n));
  std::memcpy(static_cast<void*>(in.get()), spectrum.data(), spectrum.size() * sizeof(Complex));
  fftw_execute_dft_c2r(PlanCache::instance().get(PlanKind::c2r, n), in.get(), out.get());
  std::vector<double> result(out.get(), out.get() + n);
  const double scale = 1.0 / static_cast<double>(n);
  for (double& v : result) v *= scale;
  return result;
}

ComplexFft::ComplexFft(std::size_t n, bool inverse)
    : n_(n),
      buffer_(reinterpret_cast<Complex*>(fftw_alloc_complex(n))),
      plan_(PlanCache::instance().get(
          inverse ? PlanKind::c2c_inverse_inplace : PlanKind::c2c_forward_inplace, n)) {
  RAILNOISE_ASSERT(n > 0, "ComplexFft of size 0");
}

ComplexFft::~ComplexFft() { fftw_free(buffer_); }

std::span<Complex> ComplexFft::data() { return {buffer_, n_}; }

void ComplexFft::execute() {
  auto* b = reinterpret_cast<fftw_complex*>(buffer_);
  fftw_execute_dft(static_cast<fftw_plan>(plan_), b, b);
}

std::vector<double> rfft_frequencies(std::size_t n, double fs) {
  std::vector<double> f(n / 2 + 1);
  for (std::size_t k = 0; k < f.size(); ++k) f[k] = static_cast<double>(k) * fs / static_cast<double>(n);
  return f;
}

std::vector<double> window_coefficients(Window window, std::size_t n) {
  std::vector<double> w(n, 1.0);
  const double dn = static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double phi = two_pi * static_cast<double>(i) / dn;
    switch (window) {
      case Window::rectangular: break;
      case Window::hann: w[i] = 0.5 - 0.5 * std::cos(phi); break;
      case Window::flat_top:
        w[i] = 0.21557895 - 0.41663158 * std::cos(phi) + 0.277263158 * std::cos(2 * phi) -
               0.083578947 * std::cos(3 * phi) + 0.006947368 * std::cos(4 * phi);
        break;
    }
  }
  return w;
}

Spectrum amplitude_spectrum(std::span<const double> x, double fs, Window window) {
  require_signal(x);
  require_sampling_rate(fs);
  const auto w = window_coefficients(window, x.size());
  const auto spectrum = real_fft(windowed(x, w));
  Spectrum s = make_spectrum(x.size(), fs);
  const double coherent_gain = sum_of(w, false);
  for (std::size_t k = 0; k < spectrum.size(); ++k)
    s.value[k] = one_sided_factor(k, x.size()) * std::abs(spectrum[k]) / coherent_gain;
  return s;
}

Spectrum power_spectral_density(std::span<const double> x, double fs, Window window) {
  require_signal(x);
  require_sampling_rate(fs);
  const auto w = window_coefficients(window, x.size());
  Spectrum s = make_spectrum(x.size(), fs);
  accumulate_periodogram(windowed(x, w), fs, sum_of(w, true), s.value);
  return s;
}

Spectrum welch_psd(std::span<const double> x, double fs, const WelchOptions& options) {
  require_signal(x);
  require_sampling_rate(fs);
  if (!(options.overlap >= 0.0 && options.overlap < 1.0))
    throw_input_error("Welch overlap", fmt::format("{}", options.overlap),
                      "the overlap fraction must lie in [0, 1)");
  if (options.segment_length < 2)
    throw_input_error("Welch segment length", fmt::format("{}", options.segment_length),
                      "a segment needs at least 2 samples");
  const std::size_t length = std::min(options.segment_length, x.size());
  const auto shared = static_cast<std::size_t>(std::lround(options.overlap * static_cast<double>(length)));
  const std::size_t step = std::max<std::size_t>(1, length - shared);
  const auto w = window_coefficients(options.window, length);
  const double sum_w2 = sum_of(w, true);
  Spectrum s = make_spectrum(length, fs);
  s.segments = 0;
  for (std::size_t start = 0; start + length <= x.size(); start += step) {
    std::vector<double> segment(x.begin() + static_cast<std::ptrdiff_t>(start),
                                x.begin() + static_cast<std::ptrdiff_t>(start + length));
    detrend_segment(segment, options.detrend);
    accumulate_periodogram(windowed(segment, w), fs, sum_w2, s.value);
    ++s.segments;
  }
  for (double& v : s.value) v /= static_cast<double>(s.segments);
  return s;
}

std::vector<double> integrate_spectral(std::span<const double> x, double fs,
                                       const IntegrationOptions& options) {
  require_signal(x);
  require_sampling_rate(fs);
  require_integration_options(options, fs);
  const double fc = options.highpass_corner;
  const int n = options.highpass_order;
  return filter_spectrum(x, fs, options.times % 2 == 1, [&](double f) {
    const double highpass = 1.0 / std::sqrt(1.0 + std::pow(fc / f, 2 * n));
    return highpass * i_omega_power(two_pi * f, -options.times);
  });
}

std::vector<double> differentiate_spectral(std::span<const double> x, double fs, int times) {
  require_signal(x);
  require_sampling_rate(fs);
  if (times < 1 || times > 4)
    throw_input_error("differentiation order", fmt::format("{}", times),
                      "the number of differentiations must be between 1 and 4");
  return filter_spectrum(x, fs, times % 2 == 1,
                         [&](double f) { return i_omega_power(two_pi * f, times); });
}

const char* window_name(Window window) {
  switch (window) {
    case Window::hann: return "hann";
    case Window::flat_top: return "flat_top";
    case Window::rectangular: break;
  }
  return "rectangular";
}

}  // namespace railnoise::signal
