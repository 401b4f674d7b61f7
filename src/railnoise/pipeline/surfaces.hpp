// SPDX-License-Identifier: GPL-3.0-or-later
// Building the running surfaces of a Model (pipeline internal; see model.hpp for the public parts).
#pragma once

#include "railnoise/pipeline/model.hpp"

namespace railnoise::pipeline {

// The joint's geometry and the measured rail profile; warns if the profile misses [x_lo, x_hi].
void add_rail_geometry(Model& m, double x_lo, double x_hi);
// Synthesised irregularity and roughness (time domain), contact-filtered, over [x_lo, x_hi].
void add_synthesised_roughness(Model& m, double x_lo, double x_hi);
// Flats and roughness of every wheel; records each flat's length and depth in the resolved case.
void add_wheel_surfaces(Model& m);

}  // namespace railnoise::pipeline
