// SPDX-License-Identifier: GPL-3.0-or-later
// Directivity of the elementary sources used for the wheel, rail and sleepers.
//
// Amplitude functions (far-field pressure relative to the direction of maximum):
//   monopole D(θ) = 1,   dipole D(θ) = cos θ  (θ from the dipole axis; the sign matters when an
//   image source is added coherently: the mirrored dipole's lobes have the opposite sign).
// Intensity factors normalised so that their mean over the sphere is 1 (the same sound power W
// gives ⟨p²⟩ = ρ c W Q(θ) / (4π r²)):  monopole Q = 1, dipole Q = 3 cos² θ.
#pragma once

namespace railnoise::acoustics {

enum class SourceKind { monopole, dipole };

const char* to_string(SourceKind kind);

// cos_theta = cosine of the angle between the dipole axis and the direction to the receiver.
double directivity_amplitude(SourceKind kind, double cos_theta);          // 1 or cos θ
double directivity_intensity_factor(SourceKind kind, double cos_theta);   // 1 or 3 cos² θ
// √(intensity factor) with the sign of the amplitude: 1 or √3 cos θ (used for coherent sums).
double directivity_normalised_amplitude(SourceKind kind, double cos_theta);

}  // namespace railnoise::acoustics
