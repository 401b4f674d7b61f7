// SPDX-License-Identifier: GPL-3.0-or-later
// Contact filters: the attenuation of short-wavelength roughness by the finite wheel/rail
// contact patch, for spectra (wavenumber domain) and for profiles (space domain).
//
// Wavenumber k = Ω = 2π/λ (rad/m); a = Hertz semi-axis in the rolling direction (m).
//
// (a) Hertzian line filter: roughness fully correlated across the width, weighted along x by
//     the Hertzian (semi-elliptical) pressure w(s) ∝ √(1 − s²/a²), |s| ≤ a. Its transfer
//     function is H(k) = 2 J₁(ka)/(ka), zeros at ka = 3.8317, 7.0156, …
// (b) 2-D distributed point-reacting spring (DPRS) filter after the idea of Ford & Thompson
//     (2006): independent, tensionless springs of uniform stiffness per area over the static
//     Hertz ellipse (half-length a, half-width b); their static deflection is the Hertzian one,
//     u₀(x, y) = δ₀ √(1 − x²/a² − y²/b²). A roughness line r(x) (fully correlated across the
//     width) adds to every spring's compression; at constant load the mean approach changes by
//     Δ, and the equivalent roughness is r_eq = −Δ. Integrating over y in closed form gives a
//     non-linear weighting over x (derivation in docs/roughness.md); b scales out, so the
//     filter depends on a and on the roughness amplitude relative to δ₀ only, and for small
//     roughness it is exactly the line filter (a).
#pragma once

#include <functional>
#include <variant>

#include "railnoise/core/csv.hpp"
#include "railnoise/roughness/bands.hpp"
#include "railnoise/roughness/spectrum.hpp"

namespace railnoise::roughness {

struct LineFilter {
  double a = 0;  // Hertz semi-axis in the rolling direction (m)
};

struct DprsFilter {
  double a = 0;       // contact half-length in the rolling direction (m)
  double b = 0;       // contact half-width (m); does not change the filter (see above)
  double delta0 = 0;  // static approach δ₀ (m), e.g. 65.6 µm at 50 kN (reference §4.2)
};

using ContactFilter = std::variant<LineFilter, DprsFilter>;

// H(k) = 2 J₁(ka)/(ka), H(0) = 1.
double hertz_line_filter(double k, double a);
// Mean of |H|² over the wavenumber interval [k₁, k₂] (uniform weight in k).
double hertz_line_power_gain(double k1, double k2, double a);

// Response of the DPRS contact to r(x) = ε cos(k x) as the contact centre moves over one
// period: r_eq(x_c) = −Δ(x_c) ≈ mean + h1·ε cos(k x_c) + higher harmonics.
struct DprsResponse {
  double h1 = 0;    // first-harmonic amplitude ratio (signed, like 2J₁(ka)/ka)
  double mean = 0;  // mean of r_eq / ε (> 0 when springs lose contact in the valleys)
};
DprsResponse dprs_sinusoid_response(const DprsFilter& filter, double k, double amplitude);

// Equivalent roughness at one contact position: r(ξ) is the roughness at x_c + ξ, |ξ| ≤ a.
// Solves the constant-load condition for Δ and returns −Δ.
double dprs_equivalent_roughness(const DprsFilter& filter,
                                 const std::function<double(double)>& roughness_at_offset);

// |H|² of either filter at wavenumber k. For the DPRS, `amplitude` is the sinusoid's amplitude
// ε (m); 0 gives the small-roughness limit (= line filter).
double power_gain(const ContactFilter& filter, double k, double amplitude = 0);
// Mean of power_gain over the wavenumber band k (uniform in Ω).
double band_power_gain(const ContactFilter& filter, int band, double amplitude = 0);

// Band levels after the filter: L_k + 10 lg(band_power_gain). For the DPRS each band is treated
// as a sinusoid with the band's rms, ε = √2·r_rms,k (describing-function approximation).
BandLevels apply(const ContactFilter& filter, const BandLevels& levels);
// Filtered band levels of a PSD: 10 lg(∫_band S(Ω)|H(Ω)|² dΩ / r₀²), bands k_first … k_last;
// DPRS amplitudes as in apply().
BandLevels filtered_band_levels(const Spectrum& spectrum, const ContactFilter& filter, int k_first,
                                int k_last);

// Space domain. The profile must be uniformly spaced; the output keeps the positions x_c whose
// whole contact [x_c − a, x_c + a] lies on the profile (the first and last ≈ a/dx samples are
// dropped). Line filter: moving average with the semi-ellipse kernel, each sample weighted by
// the kernel's integral over its cell [s − dx/2, s + dx/2] ∩ [−a, a], weights summing to 1.
// DPRS: the non-linear constant-load solution at every x_c (profile linearly interpolated).
Profile apply(const ContactFilter& filter, const Profile& profile);

}  // namespace railnoise::roughness
