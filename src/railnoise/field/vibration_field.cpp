// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/field/vibration_field.hpp"

#include "railnoise/signal/fft.hpp"

namespace railnoise::field {

namespace {

std::vector<double> band_ms(const std::vector<double>& x, double fs, const signal::BandSet& bands,
                            signal::Window window) {
  return signal::band_mean_squares_from_psd(signal::power_spectral_density(x, fs, window), bands);
}

double mean_square(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v * v;
  return x.empty() ? 0.0 : s / static_cast<double>(x.size());
}

}  // namespace

std::vector<double> tributary_lengths(const std::vector<double>& x) {
  std::vector<double> dx(x.size(), 0.0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double left = i > 0 ? 0.5 * (x[i] - x[i - 1]) : (x.size() > 1 ? 0.5 * (x[1] - x[0]) : 1.0);
    const double right = i + 1 < x.size() ? 0.5 * (x[i + 1] - x[i]) : left;
    dx[i] = left + right;
  }
  return dx;
}

VibrationField from_histories(const VelocityHistories& h, const signal::BandSet& bands, signal::Window window) {
  VibrationField f;
  f.spectrum_window = window;
  const double fs = h.sampling_rate_Hz;
  f.sampling_rate_Hz = fs;
  f.duration_s = static_cast<double>(h.samples()) / fs;
  f.bands = bands;
  f.rail_x_m = h.rail_x_m;
  f.rail_dx_m = tributary_lengths(f.rail_x_m);
  for (std::size_t j = 0; j < h.rail_v.size(); ++j) {
    f.rail_ms.push_back(band_ms(h.rail_v[j], fs, f.bands, window));
    f.rail_mean_square_total += f.rail_dx_m[j] * mean_square(h.rail_v[j]);
    for (double v : f.rail_ms.back()) f.rail_mean_square_in_bands += f.rail_dx_m[j] * v;
  }
  f.sleeper_x_m = h.sleeper_x_m;
  for (const auto& v : h.sleeper_v) f.sleeper_ms.push_back(band_ms(v, fs, f.bands, window));
  for (const auto& v : h.wheel_v) f.wheel_ms.push_back(band_ms(v, fs, f.bands, window));
  for (const auto& v : h.rail_lateral_v) f.rail_lateral_ms.push_back(band_ms(v, fs, f.bands, window));
  for (const auto& v : h.wheel_axial_v) f.wheel_axial_ms.push_back(band_ms(v, fs, f.bands, window));
  return f;
}

std::vector<double> band_mean_squares(const std::vector<double>& v, std::size_t first, std::size_t count,
                                      double sampling_rate_Hz, const signal::BandSet& bands, signal::Window window) {
  return band_ms(std::vector<double>(v.begin() + first, v.begin() + first + count), sampling_rate_Hz, bands, window);
}

}  // namespace railnoise::field
