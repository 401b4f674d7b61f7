// SPDX-License-Identifier: GPL-3.0-or-later
// Sound power of a vibrating component: W = ρ c σ S ⟨v²⟩ (bem.md §3.0 definition of σ), per band.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "railnoise/acoustics/sources/air.hpp"

namespace railnoise::acoustics {

// W = ρ c σ S ⟨v²⟩ (W): σ ≥ 0, S > 0 (m²), ⟨v²⟩ ≥ 0 (m²/s², the band mean square of the
// surface-averaged normal velocity).
double sound_power(double rho_c, double sigma, double area, double mean_square_velocity);

// Per band: σ_i and ⟨v²⟩_i must have the same size.
std::vector<double> sound_power_bands(double rho_c, std::span<const double> sigma, double area,
                                      std::span<const double> mean_square_velocity);

// Sound power level L_W = 10 lg(W / 1 pW) (ISO 1683 reference 10⁻¹² W); −∞ for W = 0.
double sound_power_level_db(double power);

// One radiating component per band (wheel radial, wheel axial, rail, sleepers …).
struct ComponentPower {
  std::string name;
  double area = 0.0;                 // m²
  std::vector<double> efficiency;    // σ per band
  std::vector<double> mean_square_velocity;  // ⟨v²⟩ per band, m²/s²
  std::vector<double> power;         // W per band
};

ComponentPower make_component_power(std::string name, double rho_c, double area,
                                    std::vector<double> efficiency,
                                    std::vector<double> mean_square_velocity);

}  // namespace railnoise::acoustics
