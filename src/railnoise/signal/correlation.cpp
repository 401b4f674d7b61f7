// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/signal/correlation.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <complex>

#include "railnoise/core/error.hpp"
#include "railnoise/signal/fft.hpp"

namespace railnoise::signal {

Resampled resample_fft(std::span<const double> x, double fs_in, double fs_out) {
  RAILNOISE_ASSERT(x.size() >= 2 && fs_in > 0 && fs_out > 0, "resampling needs two samples and positive rates");
  const std::size_t n = x.size();
  const auto m = static_cast<std::size_t>(std::llround(static_cast<double>(n) * fs_out / fs_in));
  RAILNOISE_ASSERT(m >= 2, "the resampled record has at least two samples");
  Resampled r;
  r.sampling_rate = fs_in * static_cast<double>(m) / static_cast<double>(n);
  if (m == n) {
    r.x.assign(x.begin(), x.end());
    return r;
  }
  const std::vector<Complex> X = real_fft(x);
  std::vector<Complex> Y(m / 2 + 1, Complex(0.0, 0.0));
  const double scale = static_cast<double>(m) / static_cast<double>(n);  // inverse_real_fft divides by m
  const std::size_t kept = std::min(X.size(), Y.size());
  for (std::size_t k = 0; k < kept; ++k) Y[k] = scale * X[k];
  if (m < n && m % 2 == 0) Y[m / 2] = 0.0;  // the new Nyquist bin: the brick wall stops below fs_out/2
  if (m > n && n % 2 == 0) Y[n / 2] *= 0.5;  // the old Nyquist bin stands for ±fs_in/2: half to each
  r.x = inverse_real_fft(Y, m);
  return r;
}

double pearson_correlation(std::span<const double> a, std::span<const double> b) {
  RAILNOISE_ASSERT(a.size() == b.size() && !a.empty(), "equal, non-empty records");
  const double n = static_cast<double>(a.size());
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ma += a[i];
    mb += b[i];
  }
  ma /= n;
  mb /= n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  if (!(saa > 0) || !(sbb > 0)) return 0.0;
  return std::clamp(sab / std::sqrt(saa * sbb), -1.0, 1.0);
}

namespace {

// x minus its mean, zero-padded to `length` samples.
std::vector<double> centred_padded(std::span<const double> x, std::size_t length) {
  double mean = 0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  std::vector<double> out(length, 0.0);
  for (std::size_t i = 0; i < x.size(); ++i) out[i] = x[i] - mean;
  return out;
}

// r[k] = Σ_n a[n + k] b[n] at lag k (index k for k ≥ 0, length + k for k < 0): A · conj(B).
std::vector<double> linear_cross_correlation(std::span<const double> a, std::span<const double> b,
                                             std::size_t length) {
  const std::vector<Complex> A = real_fft(centred_padded(a, length));
  const std::vector<Complex> B = real_fft(centred_padded(b, length));
  std::vector<Complex> R(A.size());
  for (std::size_t k = 0; k < A.size(); ++k) R[k] = A[k] * std::conj(B[k]);
  return inverse_real_fft(R, length);
}

}  // namespace

Alignment align_by_cross_correlation(std::span<const double> a, std::span<const double> b, double min_overlap) {
  RAILNOISE_ASSERT(a.size() >= 2 && b.size() >= 2, "records of two samples or more");
  RAILNOISE_ASSERT(min_overlap > 0 && min_overlap <= 1, "min_overlap in (0, 1]");
  const auto na = static_cast<long>(a.size()), nb = static_cast<long>(b.size());
  const std::size_t length = std::bit_ceil(a.size() + b.size() - 1);  // linear, not circular
  const std::vector<double> r = linear_cross_correlation(a, b, length);
  const double shortest = static_cast<double>(std::min(na, nb));
  auto overlap = [&](long k) { return std::min(nb, na - k) - std::max(0L, -k); };
  long best = 0;
  double best_value = -1;
  for (long k = -(nb - 1); k <= na - 1; ++k) {
    if (static_cast<double>(overlap(k)) < min_overlap * shortest) continue;
    const double v = std::abs(r[k >= 0 ? static_cast<std::size_t>(k) : length - static_cast<std::size_t>(-k)]);
    if (v > best_value) {
      best_value = v;
      best = k;
    }
  }
  Alignment al;
  al.lag_samples = best;
  al.b_start = static_cast<std::size_t>(std::max(0L, -best));
  al.a_start = static_cast<std::size_t>(static_cast<long>(al.b_start) + best);  // sample n + lag of a
  al.length = static_cast<std::size_t>(overlap(best));
  al.correlation = pearson_correlation(a.subspan(al.a_start, al.length), b.subspan(al.b_start, al.length));
  return al;
}

}  // namespace railnoise::signal
