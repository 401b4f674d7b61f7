// SPDX-License-Identifier: GPL-3.0-or-later
// Atmospheric absorption to ISO 9613-1:1993 (pure-tone attenuation coefficient α, dB/m).
//
// With T in K, p_a the ambient pressure, p_r = 101.325 kPa, T₀ = 293.15 K, T₀₁ = 273.16 K:
//   p_sat/p_r = 10^C,  C = −6.8346 (T₀₁/T)^1.261 + 4.6151                       (saturation, Annex B)
//   h = h_r (p_sat/p_r)/(p_a/p_r)                 (molar concentration of water vapour, %)
//   f_rO = (p_a/p_r) [24 + 4.04·10⁴ h (0.02 + h)/(0.391 + h)]                       (eq. 3)
//   f_rN = (p_a/p_r) (T/T₀)^{−1/2} [9 + 280 h exp(−4.170 ((T/T₀)^{−1/3} − 1))]      (eq. 4)
//   α = 8.686 f² { 1.84·10⁻¹¹ (p_a/p_r)^{−1} (T/T₀)^{1/2}
//        + (T/T₀)^{−5/2} [ 0.01275 e^{−2239.1/T} / (f_rO + f²/f_rO)
//                        + 0.1068 e^{−3352.0/T} / (f_rN + f²/f_rN) ] }  dB/m                (eq. 5)
// Formulas as in ISO 9613-1 §6 (cross-checked against two public implementations); the standard
// states ±10 % accuracy for 253–323 K, 10–100 % RH, p < 200 kPa, 50 Hz–10 kHz (values outside are
// still computed). Band attenuation: the energy average of 10^{−α(f) r/10} over the band.
#pragma once

#include "railnoise/signal/bands.hpp"

namespace railnoise::acoustics {

struct Atmosphere {
  double temperature_c = 20.0;       // °C
  double relative_humidity = 70.0;   // %, 0 … 100
  double pressure_kpa = 101.325;     // kPa
};
void require_valid(const Atmosphere& atm);

struct RelaxationFrequencies {
  double oxygen = 0.0;    // f_rO, Hz
  double nitrogen = 0.0;  // f_rN, Hz
};

double molar_water_vapour_concentration(const Atmosphere& atm);  // h, %
RelaxationFrequencies relaxation_frequencies(const Atmosphere& atm);
double air_absorption_db_per_m(double frequency, const Atmosphere& atm);
// α r (dB) over a path of length r (m).
double air_absorption_db(double frequency, double distance, const Atmosphere& atm);
// −10 lg( (1/(f₂−f₁)) ∫ 10^{−α(f) r/10} df ) (dB): band attenuation for a flat spectrum.
double air_absorption_band_db(const signal::Band& band, double distance, const Atmosphere& atm);

}  // namespace railnoise::acoustics
