// SPDX-License-Identifier: GPL-3.0-or-later
// Levels in decibels (ISO 1683 / IEC 61672-1 definitions), time weighting and level arithmetic.
//
//   L = 10 lg( x²_ms / x_ref² )  dB re x_ref, with the mean square x²_ms of the quantity.
//   Leq,T = 10 lg( (1/T) ∫ x² dt / x_ref² );  L_Aeq: the same after A-weighting.
//   Time-weighted level (IEC 61672-1, 3.7): L_τ(t) = 10 lg( (1/τ) ∫_{−∞}^{t} x²(ξ) e^{−(t−ξ)/τ} dξ
//   / x_ref² ), τ = 0.125 s (Fast) or 1 s (Slow), discretised exactly for a sample-and-hold
//   x²: y_n = α y_{n−1} + (1 − α) x_n², α = e^{−1/(fs τ)}, starting from y = 0.
//   Sound exposure level L_E = 10 lg( ∫ x² dt / (x_ref² · 1 s) ).
// Levels of zero power are −∞.
#pragma once

#include <span>
#include <vector>

#include "railnoise/signal/weighting.hpp"

namespace railnoise::signal {

// Reference values (ISO 1683): pressure 20 µPa, velocity 1 nm/s, acceleration 1 µm/s², force 1 N.
namespace reference {
inline constexpr double pressure = 20e-6;      // Pa
inline constexpr double velocity = 1e-9;       // m/s
inline constexpr double acceleration = 1e-6;   // m/s²
inline constexpr double force = 1.0;           // N
}  // namespace reference

enum class Quantity { pressure, velocity, acceleration, force };
double reference_value(Quantity q);

double mean_square(std::span<const double> x);
// 10 lg(mean_square / reference²); reference > 0.
double level_db(double mean_square, double reference);
std::vector<double> levels_db(std::span<const double> mean_squares, double reference);
double mean_square_from_level(double level_db, double reference);

// Equivalent continuous level of the whole record.
double leq_db(std::span<const double> x, double reference);
// L_Aeq of a pressure record (A-weighting filter, then Leq).
double laeq_db(std::span<const double> p, double fs, double reference = reference::pressure);

enum class TimeWeighting { fast, slow };
double time_constant(TimeWeighting tw);  // 0.125 s or 1 s

struct LevelHistory {
  std::vector<double> time;   // s, from the first sample (t = n/fs)
  std::vector<double> level;  // dB re reference
};
// Exponentially time-weighted level; output every `output_interval` seconds (0: every sample,
// otherwise rounded to a whole number of samples).
LevelHistory time_weighted_level(std::span<const double> x, double fs, double tau,
                                 double reference, double output_interval = 0.0);
// Maximum of the time-weighted level over the record (e.g. L_AFmax after weighting).
double max_time_weighted_level(std::span<const double> x, double fs, double tau, double reference);
// L_AFmax of a pressure record: A-weighting, Fast time weighting, maximum.
double lafmax_db(std::span<const double> p, double fs, double reference = reference::pressure);
// Sound exposure level of a record after the given frequency weighting (L_AE for A).
double sound_exposure_level(std::span<const double> p, double fs, Weighting w = Weighting::A,
                            double reference = reference::pressure);

// Energetic sum 10 lg Σ 10^{L_i/10}.
double add_levels(std::span<const double> levels_db);
double add_levels(double a_db, double b_db);
// 10 lg(10^{L_total/10} − 10^{L_part/10}); InputError if L_part > L_total; −∞ if equal.
double subtract_levels(double total_db, double part_db);
// Band-by-band energetic sum of several components (e.g. wheel + rail + sleeper = total);
// all components must have the same number of bands.
std::vector<double> add_band_levels(const std::vector<std::vector<double>>& components_db);

}  // namespace railnoise::signal
