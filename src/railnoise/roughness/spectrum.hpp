// SPDX-License-Identifier: GPL-3.0-or-later
// Roughness and track-irregularity spectra as one-sided PSDs S(Ω) in m²/(rad/m) of the spatial
// angular frequency Ω = 2π/λ (rad/m), normalised so that σ² = ∫ S(Ω) dΩ.
// Sources and provenance: docs/roughness.md and shared/reference/physics-and-standards.md §2.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "railnoise/roughness/bands.hpp"

namespace railnoise::roughness {

enum class Direction { vertical, alignment, cross_level, gauge };
const char* to_string(Direction d);

// US FRA track classes 1–6 (k = 0.25, coefficients in SI: A in m²·rad/m):
//   vertical    S = k A_v Ω_c² / [Ω² (Ω² + Ω_c²)]
//   alignment   S = k A_a Ω_c² / [Ω² (Ω² + Ω_c²)]                        [M]
//   cross-level S = 4k A_v Ω_c² / [(Ω² + Ω_c²)(Ω² + Ω_s²)]               [M]
// Gauge has no coefficient table in the reference (A_g unknown) and is rejected.
struct FraSpectrum {
  int track_class = 5;
  Direction direction = Direction::vertical;
  double A = 0;        // A_v or A_a (m²·rad/m)
  double omega_s = 0;  // Ω_s (rad/m)
  double omega_c = 0;  // Ω_c (rad/m)
  double k = 0.25;
  bool verified = false;  // true only for the vertical profile (A_v, Ω_c, k corroborated)
  double psd(double omega) const;
};

// German high-speed spectra (ORE B176 / DB "low" and "high disturbance"), A in m·rad:
//   vertical    S = A_v Ω_c² / [(Ω² + Ω_r²)(Ω² + Ω_c²)]
//   alignment   S = A_a Ω_c² / [(Ω² + Ω_r²)(Ω² + Ω_c²)]
//   cross-level S = (A_v/b²) Ω_c² Ω² / [(Ω² + Ω_r²)(Ω² + Ω_c²)(Ω² + Ω_s²)], b = 0.75 m
//                   (angle of the track plane, rad²/(rad/m))
//   gauge       S = A_g Ω_c² Ω² / [(Ω² + Ω_r²)(Ω² + Ω_c²)(Ω² + Ω_s²)]
enum class Disturbance { low, high };
struct GermanSpectrum {
  Disturbance disturbance = Disturbance::low;
  Direction direction = Direction::vertical;
  double A = 0;  // A_v, A_a or A_g (m·rad)
  double omega_c = 0.8246, omega_r = 0.0206, omega_s = 0.4380;
  double half_gauge = 0.75;  // b (m), cross-level only
  bool verified = true;
  double psd(double omega) const;
};

// Sato short-wave wheel/rail roughness S = A/Ω³, A = 4.15e-8 (m²·(rad/m)², Ω in rad/m). [M]
struct SatoSpectrum {
  double A = 4.15e-8;
  bool verified = false;
  double psd(double omega) const;
};

// Band levels as an equivalent PSD: constant density within each band,
// S = 10^(L_k/10) r_0² / (Ω_2,k − Ω_1,k), and 0 outside the table's bands.
struct BandSpectrum {
  BandLevels levels;
  double psd(double omega) const;
  double integral(double omega_1, double omega_2) const;  // exact
};

using SpectrumTerm = std::variant<FraSpectrum, GermanSpectrum, SatoSpectrum, BandSpectrum>;

// A sum of independent (incoherent) terms: S(Ω) = Σ S_i(Ω). One term for a single spectrum;
// several for an irregularity plus short-wave roughness (seed 002), or wheel + rail.
struct Spectrum {
  std::vector<SpectrumTerm> terms;
  std::string name;

  double psd(double omega) const;
  // ∫ S dΩ over [Ω_1, Ω_2] (0 < Ω_1 ≤ Ω_2): exact for band terms; 8-point Gauss–Legendre on
  // ln Ω panels of at most 1/20 decade for the analytic forms (relative error < 1e-12).
  double integral(double omega_1, double omega_2) const;
  // rms (m) over the wavelength range [λ_min, λ_max].
  double rms(double lambda_min, double lambda_max) const;
  // True when every term's formula and coefficients are corroborated ([V] in the reference).
  bool verified() const;
};

// Factories. InputError for a class outside 1–6 (key "fra.class"), or FRA gauge.
Spectrum fra_spectrum(int track_class, Direction direction = Direction::vertical);
Spectrum german_spectrum(Disturbance disturbance, Direction direction = Direction::vertical);
Spectrum sato_spectrum();
Spectrum band_spectrum(const BandLevels& levels);  // the equivalent PSD of band levels
Spectrum iso3095_limit_spectrum(bool cnossos_extension = false);

// Energetic (incoherent) sum: the terms of both (wheel + rail, irregularity + roughness).
Spectrum combine(const Spectrum& a, const Spectrum& b);

// Third-octave roughness levels of a PSD: L_k = 10 lg(∫_band S dΩ / r_0²), for the bands
// k_first … k_last (k_first ≤ k_last). A band with no roughness gets −∞.
BandLevels band_levels(const Spectrum& spectrum, int k_first, int k_last);
// The same over the bands whose centres lie in [λ_min, λ_max] (m).
BandLevels band_levels_over(const Spectrum& spectrum, double lambda_min, double lambda_max);

}  // namespace railnoise::roughness
