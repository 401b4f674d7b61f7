// SPDX-License-Identifier: GPL-3.0-or-later
// Baffled pistons: radiation efficiency of a rigid plane radiator in an infinite rigid baffle with
// uniform normal velocity (the sleeper model: the exposed top surface l × w of a (half-)sleeper).
//
// Rayleigh integral (bem.md §3.4), e^{−iωt}: p(x) = −(iωρ/2π) ∫_S v e^{ikR}/R dS. The radiated power
// W = ½ Re ∫ p v* dS gives, with ⟨v²⟩ = ½|v|²,
//     σ = W/(ρ c S ⟨v²⟩) = (k / (2π S)) ∫_S ∫_S sin(k|x − x'|)/|x − x'| dS dS'.            (P1)
// Low frequency: sin(kR)/R → k, so σ → k² S/(2π) for any piston shape (derived from P1).
// Rectangle a × b: the autocorrelation of the rectangle reduces P1 to
//     σ = (2k/(π a b)) ∫_0^a ∫_0^b (a − u)(b − v) sin(kρ)/ρ du dv,  ρ = √(u² + v²),           (P2)
// and in polar coordinates (u, v) = ρ(cos φ, sin φ) the ρ-integral is elementary:
//     σ = (2k/(π a b)) ∫_0^{π/2} [ab I₀(R) − (a sin φ + b cos φ) I₁(R) + sin φ cos φ I₂(R)] dφ,  (P3)
// R(φ) = min(a/cos φ, b/sin φ), I_m(R) = ∫_0^R ρ^m sin(kρ) dρ (closed forms; power series for kR < 0.5).
// P3 is integrated adaptively in φ (split at the corner angle atan(b/a)): the production function.
// P2 by a tensor Gauss–Legendre rule is kept as an independent cross-check.
// Circle of radius a (closed form, bem.md §3.4): σ = 1 − J₁(2ka)/(ka).
#pragma once

#include <vector>

#include "railnoise/acoustics/sources/air.hpp"
#include "railnoise/signal/bands.hpp"

namespace railnoise::acoustics {

struct RectangularPiston {
  double length = 0.0;  // m (a)
  double width = 0.0;   // m (b)
  double area() const { return length * width; }
};

// Exact σ(k) from P3 (k ≥ 0 rad/m; σ(0) = 0). Relative accuracy ≈ 1e-9.
double rectangular_piston_efficiency(const RectangularPiston& piston, double k);
// Independent evaluation of P2 with an n × n Gauss–Legendre tensor rule on `panels` × `panels`
// panels (for tests; cost ∝ (n·panels)²).
double rectangular_piston_efficiency_cartesian(const RectangularPiston& piston, double k,
                                               int panels, int n = 12);
// σ = 1 − J₁(2ka)/(ka) (k ≥ 0; series near 0).
double circular_piston_efficiency(double radius, double k);
// Low-frequency limit k² S / (2π) (valid for k·(largest dimension) ≪ 1).
double piston_low_frequency_efficiency(double area, double k);

// σ at frequency f (Hz) in the given air.
double rectangular_piston_efficiency_at(const RectangularPiston& piston, double frequency,
                                        const Air& air = {});

// Band average: (1/(f₂ − f₁)) ∫_{f₁}^{f₂} σ(f) df, i.e. the σ of a velocity spectrum that is flat
// (constant PSD) within the band. Adaptive Gauss–Legendre in f.
double rectangular_piston_band_efficiency(const RectangularPiston& piston,
                                          const signal::Band& band, const Air& air = {});
std::vector<double> rectangular_piston_band_efficiencies(const RectangularPiston& piston,
                                                         const signal::BandSet& bands,
                                                         const Air& air = {});

// Validates a piston (both sides finite and > 0); InputError otherwise.
void require_valid(const RectangularPiston& piston);

}  // namespace railnoise::acoustics
