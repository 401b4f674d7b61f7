// SPDX-License-Identifier: GPL-3.0-or-later
// Signal-library timings (issue 3 target: each < 0.2 s on one core).
//   - third-octave band levels, 20 Hz … 20 kHz, of 10⁶ samples at 48 kHz: filter bank and FFT;
//   - Morlet wavelet power spectrum of 10⁵ samples over 60 scales.
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "railnoise/signal/bands.hpp"
#include "railnoise/signal/wavelet.hpp"

namespace {

using namespace railnoise::signal;

std::vector<double> noise(std::size_t n) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> dist(0.0, 1.0);
  std::vector<double> x(n);
  for (double& v : x) v = dist(rng);
  return x;
}

void BM_ThirdOctaveFilterBank(benchmark::State& state) {
  const double fs = 48000;
  const auto x = noise(1000000);
  const auto bands = make_band_set(BandKind::third_octave, 20, 20000);
  for (auto _ : state) benchmark::DoNotOptimize(band_mean_squares_filter_bank(x, fs, bands));
}
BENCHMARK(BM_ThirdOctaveFilterBank)->Unit(benchmark::kMillisecond);

void BM_ThirdOctaveFft(benchmark::State& state) {
  const double fs = 48000;
  const auto x = noise(1000000);
  const auto bands = make_band_set(BandKind::third_octave, 20, 20000);
  for (auto _ : state) benchmark::DoNotOptimize(band_mean_squares_fft(x, fs, bands));
}
BENCHMARK(BM_ThirdOctaveFft)->Unit(benchmark::kMillisecond);

void BM_WaveletPower60Scales(benchmark::State& state) {
  const double fs = 10000;
  const auto x = noise(100000);
  WaveletOptions o;
  o.f_lo = 10;
  o.f_hi = 4000;
  o.scales = 60;
  for (auto _ : state) benchmark::DoNotOptimize(morlet_wavelet_power(x, fs, o));
}
BENCHMARK(BM_WaveletPower60Scales)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
