// SPDX-License-Identifier: GPL-3.0-or-later
// The fluid: density and speed of sound of air (value type), used by radiation and propagation.
//
// Conventions for the whole acoustics module (see docs/radiation.md): SI units; time dependence
// e^{−iωt}, k = ω/c; mean squares ⟨v²⟩, ⟨p²⟩ are time averages (½|·|² of complex amplitudes);
// the radiation efficiency σ = W / (ρ c S ⟨v_n²⟩) (bem.md §3.0).
#pragma once

namespace railnoise::acoustics {

struct Air {
  double density = 1.204;      // kg/m³ (dry air, 20 °C, 101.325 kPa)
  double sound_speed = 343.2;  // m/s (20 °C)

  double impedance() const { return density * sound_speed; }  // ρc, Pa·s/m
  double wavenumber(double frequency) const;                    // k = 2πf/c, rad/m
};

// Ideal-gas air at temperature (°C) and static pressure (kPa): ρ = p/(R_d T), R_d = 287.05 J/(kg K),
// c = 343.2 √(T/293.15) (the form used by ISO 9613-1). Humidity is neglected for ρ and c.
Air air_at(double temperature_c, double pressure_kpa = 101.325);

// ρc ≈ 420 Pa·s/m, the value used by seed 001 ("ρc ≈ 420 Ra"), as an Air with c = 343.2 m/s.
Air seed001_air();

}  // namespace railnoise::acoustics
