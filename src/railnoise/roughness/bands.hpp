// SPDX-License-Identifier: GPL-3.0-or-later
// Roughness levels in one-third-octave wavelength bands (EN 15610:2009, ISO 3095:2013,
// CNOSSOS-EU), built on the IEC 61260-1 base-10 bands of railnoise::signal.
//
// Wavelength band k (integer): centre wavenumber 1/λ = 10^(k/10) m⁻¹, edges 10^(±1/20) times
// that, i.e. exact centre wavelength λ_k = 10^(−k/10) m (k = 10 ↔ 10 cm, k = 20 ↔ 1 cm,
// k = 4 ↔ "40 cm" = 0.398 m). It is signal band x = k − 30 with Hz read as m⁻¹. In angular
// spatial frequency Ω = 2π/λ (rad/m) the band runs from 2π·10^(k/10 − 1/20) to 2π·10^(k/10 + 1/20).
// Nominal labels (40, 31.5, 25, … cm) are the ISO 266 R10 numbers; computations use exact values.
//
// Level: L_r = 10 lg(r_rms² / r_0²) dB, r_0 = 1 µm, r_rms² the roughness mean square in the band.
#pragma once

#include <string>
#include <vector>

namespace railnoise::roughness {

inline constexpr double reference_roughness = 1e-6;  // r_0 = 1 µm

// Exact centre wavelength λ_k = 10^(−k/10) m.
double band_centre_wavelength(int k);
// ISO 266 nominal wavelength of band k (m), label only: 0.4, 0.315, 0.25, …
double band_nominal_wavelength(int k);
// Exact band edges in Ω = 2π/λ (rad/m).
double band_lower_omega(int k);
double band_upper_omega(int k);
// Number k of the band whose centre is nearest λ (m). λ must be finite and > 0, and lie within
// ±2.5 % (0.1 in 10 lg) of a band centre or nominal wavelength; otherwise InputError with `key`.
int band_for_wavelength(double wavelength, const std::string& key = "wavelength");

// Levels per wavelength band, bands strictly decreasing in wavelength (k strictly increasing).
struct BandLevels {
  std::vector<int> band;         // band numbers k
  std::vector<double> level_dB;  // L_r (dB re 1 µm); may be −∞ for a band with no roughness
  std::string name;              // what it is ("ISO 3095:2013 limit", a file name, …)

  std::size_t size() const { return band.size(); }
  double wavelength(std::size_t i) const { return band_centre_wavelength(band[i]); }
  // Mean square (m²) of band i.
  double mean_square(std::size_t i) const;
  // Level of band k, or NaN when k is not in the table.
  double level_of(int k) const;
};

// ISO 3095:2013 Figure 2 rail roughness limit (= the 2007 TSI limit, EN 15610 B.9.2):
// 22 bands, 40 cm … 0.315 cm (k = 4 … 25). With `cnossos_extension` the CNOSSOS-EU Table G-1b
// column "E" version: 17.1 dB flat up to 2000 mm and −11.6 … −14.0 dB down to 0.8 mm
// (35 bands, k = −3 … 31).
BandLevels iso3095_limit(bool cnossos_extension = false);

// Reads a CNOSSOS-style table of band levels from CSV (railnoise::read_csv). Columns:
//   either `wavelength_mm` or `wavelength_m` (exactly one of them; band centre wavelengths,
//   nominal or exact), and `level_dB` (dB re 1 µm). Rows in any order; each band at most once.
// Errors (InputError naming the file, line and `key`): missing or duplicate columns, a wavelength
// ≤ 0 or not a third-octave band centre, a band given twice, an empty file.
BandLevels read_band_levels_csv(const std::string& path, const std::string& key = "roughness");

// Energetic sum per band, L = 10 lg(10^(L_a/10) + 10^(L_b/10)), over the bands both tables
// have (wheel + rail → combined roughness of two incoherent surfaces). InputError if they share
// no band.
BandLevels combine(const BandLevels& a, const BandLevels& b);

}  // namespace railnoise::roughness
