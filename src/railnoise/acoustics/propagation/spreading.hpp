// SPDX-License-Identifier: GPL-3.0-or-later
// Free-field geometric spreading of sound power into mean-square pressure.
//   point (spherical):   ⟨p²⟩ = ρ c W Q / (4π r²)             (Q: directivity intensity factor)
//   infinite incoherent line of power W′ per metre (cylindrical): ⟨p²⟩ = ρ c W′ / (4 d)
//     (= ∫ ρ c W′ dx / (4π (d² + x²)) over the whole line)
//   finite incoherent line x₁ … x₂ (receiver foot at x = 0): ⟨p²⟩ = ρ c W′ (atan(x₂/d) − atan(x₁/d)) / (4π d)
#pragma once

namespace railnoise::acoustics {

double spherical_spreading(double power, double distance, double rho_c, double directivity = 1.0);
double cylindrical_spreading(double power_per_length, double distance, double rho_c);
double finite_line_spreading(double power_per_length, double distance, double x1, double x2,
                             double rho_c);
// Level differences L_W − L_p ignoring the ρc factor (dB re 1 m² / 1 m): 10 lg(4π r²) and 10 lg(4 d).
double spherical_spreading_loss_db(double distance);
double cylindrical_spreading_loss_db(double distance);

}  // namespace railnoise::acoustics
