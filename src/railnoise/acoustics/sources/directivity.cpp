// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/acoustics/sources/directivity.hpp"

#include <cmath>

namespace railnoise::acoustics {

const char* to_string(SourceKind kind) { return kind == SourceKind::monopole ? "monopole" : "dipole"; }

double directivity_amplitude(SourceKind kind, double cos_theta) {
  return kind == SourceKind::monopole ? 1.0 : cos_theta;
}

double directivity_intensity_factor(SourceKind kind, double cos_theta) {
  return kind == SourceKind::monopole ? 1.0 : 3.0 * cos_theta * cos_theta;
}

double directivity_normalised_amplitude(SourceKind kind, double cos_theta) {
  return kind == SourceKind::monopole ? 1.0 : std::sqrt(3.0) * cos_theta;
}

}  // namespace railnoise::acoustics
