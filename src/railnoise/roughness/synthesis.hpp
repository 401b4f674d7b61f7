// SPDX-License-Identifier: GPL-3.0-or-later
// Random roughness/irregularity profiles from a spectrum, and band levels of profiles.
//
// Harmonic superposition: z(x) = Σ_n a_n cos(Ω_n x + φ_n), a_n = √(2 ∫_{I_n} S dΩ) over the
// component's interval I_n (= √(2 S(Ω_n) ΔΩ_n) for a smooth S, but exact in variance for band
// spectra), φ_n uniform on [0, 2π) from std::mt19937_64(seed).
//   * harmonic     — components log-spaced: `components_per_band` per one-third octave
//                    (1/10 decade) between Ω_min = 2π/λ_max and Ω_max = 2π/λ_min, Ω_n the
//                    geometric centre of I_n. Not periodic. Cost ∝ components × samples.
//   * inverse_fft  — components on the FFT grid Ω_k = 2πk/(N dx), I_k = [(k−½), (k+½)]·ΔΩ ∩
//                    [Ω_min, Ω_max]; z from one inverse real FFT (FFTW, signal/fft.hpp). The
//                    profile is periodic over N·dx. For long profiles.
// Phase draw: φ = 2π·(g() >> 11)·2⁻⁵³ with g a std::mt19937_64 seeded with `seed` (the engine is
// fully specified by the standard, so profiles are identical on every platform).
#pragma once

#include <cstddef>
#include <cstdint>

#include "railnoise/core/csv.hpp"
#include "railnoise/roughness/bands.hpp"
#include "railnoise/roughness/spectrum.hpp"

namespace railnoise::roughness {

// The wavelength range that excites [f_min, f_max] (Hz) at speed V (m/s):
// λ_min = V / f_max, λ_max = V / f_min (f = V/λ). InputError for V, f_min ≤ 0 or f_max < f_min.
struct WavelengthRange {
  double lambda_min = 0, lambda_max = 0;  // m
};
WavelengthRange wavelength_range(double speed, double f_min, double f_max);

enum class SynthesisMethod { harmonic, inverse_fft };

struct SynthesisOptions {
  WavelengthRange range;       // components only inside [λ_min, λ_max]
  double length = 0;           // profile length (m), ≥ λ_max
  double dx = 0;               // sample spacing (m); 0 → λ_min/10; must be ≤ λ_min/10
  SynthesisMethod method = SynthesisMethod::harmonic;
  int components_per_band = 32;  // harmonic only, ≥ 1
  std::uint64_t seed = 1;
  double x0 = 0;               // first position (m)
};

// Samples x_j = x0 + j·dx, j = 0 … N−1 with N = ⌈length/dx⌉ + 1 (covers [x0, x0 + length]).
// InputError names the option (range.lambda_min, length, dx, components_per_band).
Profile synthesise(const Spectrum& spectrum, const SynthesisOptions& options);

// Third-octave band levels (dB re 1 µm, bands k_first … k_last) of a uniformly sampled profile:
// Welch PSD (signal::welch_psd, Hann, 50 % overlap, linear detrend per segment, segments of
// `segment_length` samples, clipped to the profile) and brick-wall band integration
// (signal::band_mean_squares_from_psd). InputError for non-uniform spacing or bands beyond the
// Nyquist wavenumber.
BandLevels profile_band_levels(const Profile& profile, int k_first, int k_last,
                               std::size_t segment_length = 16384);

}  // namespace railnoise::roughness
