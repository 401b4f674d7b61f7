// SPDX-License-Identifier: GPL-3.0-or-later
// Interpolation at a rail point: the value of a nodal vector there through the element's shape
// functions (the four DOFs of the element under the point).
#pragma once

#include "railnoise/track/fe_track.hpp"

namespace railnoise::dynamics {

inline double dot4(const track::RailPoint& p, const double* u) {
  return p.shape(0) * u[p.dofs[0]] + p.shape(1) * u[p.dofs[1]] + p.shape(2) * u[p.dofs[2]] +
         p.shape(3) * u[p.dofs[3]];
}

}  // namespace railnoise::dynamics
