// SPDX-License-Identifier: GPL-3.0-or-later
// Options of the wheel-rail contact.
// Defaults are the member initialisers. config/ composes these structs into the Case and names
// their fields once, for reading, validation, the resolved echo and docs/case-format.md
// (config::visit); this folder knows nothing of the case file.
#pragma once

#include <optional>

namespace railnoise::contact {

struct ContactOptions {
  std::optional<double> hertz_constant;   // auto: exact elliptic Hertz from the radii
  double rail_crown_radius_m = 0.30;
  std::optional<double> wheel_transverse_radius_m;  // auto: conical tread (infinite)
  double wheel_youngs_modulus_Pa = 210e9;
  double wheel_poisson_ratio = 0.3;
};

}  // namespace railnoise::contact
