// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/signal/bands.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "railnoise/core/error.hpp"
#include "railnoise/signal/checks.hpp"

namespace railnoise::signal {
namespace {

// ISO 266 R10 preferred numbers ×100: 1, 1.25, 1.6, 2, 2.5, 3.15, 4, 5, 6.3, 8.
constexpr std::array<int, 10> r10_centi = {100, 125, 160, 200, 250, 315, 400, 500, 630, 800};

// Third-octave band numbers per band of the given kind (octave band n is third-octave band 3n).
int thirds_per_band(BandKind kind) { return kind == BandKind::octave ? 3 : 1; }

double nominal_third(int x) {
  const int m = ((x % 10) + 10) % 10;
  const int p = (x - m) / 10 + 1;  // 10^p × (R10 value × 100) / 100 … with x = 0 ↔ 1000 Hz
  double value = r10_centi[static_cast<std::size_t>(m)];
  for (int i = 0; i < std::abs(p); ++i) value = p > 0 ? value * 10.0 : value / 10.0;
  return value;
}

// Cumulative power C(f) of a one-sided PSD, each bin's power P_k Δf spread evenly over its
// interval [(k−½)Δf, (k+½)Δf] ∩ [0, fs/2]; C is piecewise linear (partial-bin redistribution).
class CumulativePower {
 public:
  explicit CumulativePower(const Spectrum& psd)
      : df_(psd.resolution), nyquist_(0.5 * psd.sampling_rate), prefix_(psd.value.size() + 1, 0.0),
        power_(psd.value.size()) {
    for (std::size_t k = 0; k < psd.value.size(); ++k) {
      power_[k] = psd.value[k] * df_;
      prefix_[k + 1] = prefix_[k] + power_[k];
    }
  }
  double at(double f) const {
    f = std::clamp(f, 0.0, nyquist_);
    const auto last = power_.size() - 1;
    const auto k = std::min(last, static_cast<std::size_t>(std::floor(f / df_ + 0.5)));
    const double lo = std::max(0.0, (static_cast<double>(k) - 0.5) * df_);
    const double hi = std::min(nyquist_, (static_cast<double>(k) + 0.5) * df_);
    const double part = hi > lo ? std::clamp((f - lo) / (hi - lo), 0.0, 1.0) : 1.0;
    return prefix_[k] + power_[k] * part;
  }

 private:
  double df_, nyquist_;
  std::vector<double> prefix_, power_;
};

void require_bands_below(const BandSet& bands, double nyquist, bool strict) {
  if (bands.bands.empty())
    throw_input_error("bands", "", "the band set is empty; give a frequency range with bands");
  const Band& top = bands.bands.back();
  const bool bad = strict ? !(top.upper < nyquist) : top.upper > nyquist * (1.0 + 1e-12);
  if (bad)
    throw_input_error("bands", fmt::format("{} Hz band", top.label),
                      fmt::format("the band's upper edge {:.6g} Hz lies above the Nyquist frequency "
                                  "fs/2 = {:.6g} Hz; lower the top band or raise the sampling rate",
                                  top.upper, nyquist));
}

int stage_for(double centre, double fs) {
  // Largest k with f_m ≤ (fs/2^k)/8, and 0 for bands above fs/16.
  const int k = static_cast<int>(std::floor(std::log2(fs / (8.0 * centre))));
  return std::max(0, k);
}

// Order of the Butterworth prototype: 3 (6th-order band-pass) for f_m ≤ rate/8. Above, the
// bilinear frequency warping flattens the lower skirt (a 3rd-order prototype misses the class-1
// G^3 point by up to 11 dB for the 20 kHz band at 48 kHz), so those top bands use order 4
// (8th-order band-pass), which meets the mask up to the 20 kHz band at 48 kHz.
int prototype_order(double centre, double rate) { return centre <= rate / 8.0 ? 3 : 4; }

// Anti-alias low-pass then every second sample.
std::vector<double> halve_rate(const Sos& anti_alias, const std::vector<double>& x) {
  const auto y = sos_filter(anti_alias, x);
  std::vector<double> out((y.size() + 1) / 2);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = y[2 * i];
  return out;
}

// Image of f in [0, fs/2] after sampling at fs.
double fold(double f, double fs) {
  f = std::fmod(f, fs);
  return f > 0.5 * fs ? fs - f : f;
}

}  // namespace

double nominal_frequency(BandKind kind, int index) { return nominal_third(thirds_per_band(kind) * index); }

Band make_band(BandKind kind, int index) {
  const double tenths = static_cast<double>(thirds_per_band(kind));  // band width in 1/10 decades
  Band b;
  b.index = index;
  b.centre = 1000.0 * std::pow(10.0, tenths * index / 10.0);
  b.lower = b.centre * std::pow(10.0, -tenths / 20.0);
  b.upper = b.centre * std::pow(10.0, tenths / 20.0);
  b.nominal = nominal_frequency(kind, index);
  b.label = fmt::format("{:g}", b.nominal);
  return b;
}

int band_index_containing(BandKind kind, double f) {
  require_positive(f, "band frequency");
  const double tenths = static_cast<double>(thirds_per_band(kind));
  return static_cast<int>(std::floor(10.0 / tenths * std::log10(f / 1000.0) + 0.5));
}

std::vector<double> BandSet::centres() const {
  std::vector<double> c;
  for (const auto& b : bands) c.push_back(b.centre);
  return c;
}

std::vector<double> BandSet::nominals() const {
  std::vector<double> c;
  for (const auto& b : bands) c.push_back(b.nominal);
  return c;
}

BandSet make_band_set(BandKind kind, double f_lo, double f_hi) {
  require_positive(f_lo, "lowest band frequency");
  require_positive(f_hi, "highest band frequency");
  if (f_lo > f_hi)
    throw_input_error("band range", fmt::format("{} Hz to {} Hz", f_lo, f_hi),
                      "the lowest band frequency must not exceed the highest");
  BandSet set;
  set.kind = kind;
  const int hi = band_index_containing(kind, f_hi);
  for (int x = band_index_containing(kind, f_lo); x <= hi; ++x) set.bands.push_back(make_band(kind, x));
  return set;
}

std::vector<double> band_mean_squares_from_psd(const Spectrum& psd, const BandSet& bands) {
  RAILNOISE_ASSERT(!psd.value.empty() && psd.value.size() == psd.frequency.size() &&
                       psd.resolution > 0 && psd.sampling_rate > 0,
                   "band_mean_squares_from_psd needs a complete one-sided spectrum");
  require_bands_below(bands, 0.5 * psd.sampling_rate, false);
  const CumulativePower cumulative(psd);
  std::vector<double> ms;
  for (const auto& b : bands.bands) ms.push_back(std::max(0.0, cumulative.at(b.upper) - cumulative.at(b.lower)));
  return ms;
}

std::vector<double> band_mean_squares_fft(std::span<const double> x, double fs, const BandSet& bands) {
  require_signal(x);
  require_sampling_rate(fs);
  require_bands_below(bands, 0.5 * fs, false);
  return band_mean_squares_from_psd(power_spectral_density(x, fs), bands);
}

FilterBank::FilterBank(BandSet bands, double fs) : bands_(std::move(bands)), fs_(fs) {
  require_sampling_rate(fs);
  require_bands_below(bands_, 0.5 * fs, true);
  anti_alias_ = butterworth_lowpass(6, 0.2, 1.0);  // cutoff 0.2·rate at every stage
  for (const auto& b : bands_.bands) {
    const int k = stage_for(b.centre, fs);
    const double rate = std::ldexp(fs, -k);
    stages_.push_back(k);
    band_filters_.push_back(butterworth_bandpass(prototype_order(b.centre, rate), b.lower, b.upper, rate));
  }
}

std::vector<double> FilterBank::mean_squares(std::span<const double> x, double discard_seconds) const {
  require_signal(x);
  if (!(discard_seconds >= 0 && discard_seconds * fs_ < static_cast<double>(x.size())))
    throw_input_error("discarded start", fmt::format("{} s", discard_seconds),
                      fmt::format("must be >= 0 s and shorter than the record ({} s)",
                                  static_cast<double>(x.size()) / fs_));
  std::vector<double> ms(bands_.size(), 0.0);
  const int last = *std::max_element(stages_.begin(), stages_.end());
  std::vector<double> y(x.begin(), x.end());
  for (int k = 0; k <= last; ++k) {
    for (std::size_t i = 0; i < bands_.size(); ++i)
      if (stages_[i] == k) {
        const double rate = std::ldexp(fs_, -k);
        const auto skip = static_cast<std::size_t>(std::llround(discard_seconds * rate));
        ms[i] = sos_filter_mean_square(band_filters_[i], y, skip);
      }
    if (k < last) y = halve_rate(anti_alias_, y);
  }
  return ms;
}

double FilterBank::response(std::size_t band, double f) const {
  RAILNOISE_ASSERT(band < bands_.size(), "band index out of range");
  double rate = fs_, g = 1.0;
  f = fold(f, rate);
  for (int k = 0; k < stages_[band]; ++k) {
    g *= std::abs(frequency_response(anti_alias_, f / rate, 1.0));
    rate *= 0.5;
    f = fold(f, rate);
  }
  return g * std::abs(frequency_response(band_filters_[band], f, rate));
}

std::vector<double> band_mean_squares_filter_bank(std::span<const double> x, double fs,
                                                  const BandSet& bands) {
  return FilterBank(bands, fs).mean_squares(x);
}

}  // namespace railnoise::signal
