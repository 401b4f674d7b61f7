// SPDX-License-Identifier: GPL-3.0-or-later
// Source → receiver propagation for the efficiency model: spherical spreading, directivity, ground
// reflection by an image source (coherent within a frequency), ISO 9613-1 air absorption per path.
//
// Point source of sound power W at frequency f (e^{−iωt}, k = ω/c):
//   ⟨p²⟩ = (ρc W/4π) | D(θ₁) a(r₁) e^{ikr₁}/r₁ + Q D′(θ₂) a(r₂) e^{ikr₂}/r₂ |²
// with D the power-normalised amplitude directivity (1, or √3 cos θ for a dipole; directivity.hpp),
// D′ that of the image (dipole axis mirrored in the ground: (aₓ, a_y, −a_z)), a(r) = 10^{−α r/20}
// and Q the ground reflection coefficient (ground.hpp). Without ground the second term is absent.
// Band values average ⟨p²⟩/W over [f₁, f₂] (flat power spectrum in the band), so interference
// minima are smoothed the way a band measurement smooths them.
// Line source: incoherent line of uniform power per length W′ from x_start to x_end at (y, z):
// ⟨p²⟩ = ∫ W′ T_point(x) dx (each element a point source with the same directivity).
#pragma once

#include <span>
#include <vector>

#include "railnoise/acoustics/propagation/air_absorption.hpp"
#include "railnoise/acoustics/propagation/geometry.hpp"
#include "railnoise/acoustics/propagation/ground.hpp"
#include "railnoise/acoustics/sources/air.hpp"
#include "railnoise/acoustics/sources/directivity.hpp"
#include "railnoise/signal/bands.hpp"

namespace railnoise::acoustics {

struct PropagationSettings {
  Air air{};
  Atmosphere atmosphere{};
  Ground ground{};
  bool ground_reflection = true;
  bool air_absorption = true;
};
// Air (ρ, c) from the atmosphere's temperature and pressure (air_at), the given ground.
PropagationSettings propagation_settings(const Atmosphere& atm, const Ground& ground,
                                         bool ground_reflection = true, bool air_absorption = true);

struct PointSource {
  Point3 position;
  SourceKind kind = SourceKind::monopole;
  Point3 axis{0.0, 1.0, 0.0};  // dipole axis (normalised internally); default lateral (wheel axial)
};

struct LineSource {
  double x_start = 0.0, x_end = 0.0;  // m
  double y = 0.0, z = 0.0;            // m
  SourceKind kind = SourceKind::monopole;
  Point3 axis{0.0, 0.0, 1.0};
};

// ⟨p²⟩ per watt of source power (Pa²/W) at frequency f.
double point_source_transfer(const PointSource& source, const Point3& receiver, double frequency,
                             const PropagationSettings& settings);
// Band average of point_source_transfer over [f₁, f₂].
double point_source_band_transfer(const PointSource& source, const Point3& receiver,
                                  const signal::Band& band, const PropagationSettings& settings);
// ⟨p²⟩ per band for band powers W_b (sizes must match).
std::vector<double> point_source_band_pressure_squared(const PointSource& source,
                                                       const Point3& receiver,
                                                       const signal::BandSet& bands,
                                                       std::span<const double> band_power,
                                                       const PropagationSettings& settings);

// ⟨p²⟩ per (W/m) of line power (Pa²·m/W) at frequency f, and its band average.
double line_source_transfer(const LineSource& source, const Point3& receiver, double frequency,
                            const PropagationSettings& settings);
double line_source_band_transfer(const LineSource& source, const Point3& receiver,
                                 const signal::Band& band, const PropagationSettings& settings);

}  // namespace railnoise::acoustics
