// SPDX-License-Identifier: GPL-3.0-or-later
// The radiators of the sound stage, shared by the efficiency model of a run (sound_model.cpp) and
// the train pass-by (train_passby.cpp): radiation efficiencies per band (2D BEM rail, baffled
// pistons, sphere-equivalent wheel), their areas, and the propagation settings of the case.
#pragma once

#include <functional>
#include <vector>

#include "railnoise/acoustics/propagation/propagate.hpp"
#include "railnoise/acoustics/sound_model.hpp"
#include "railnoise/acoustics/sources/piston.hpp"
#include "railnoise/acoustics/sources/wheel.hpp"

namespace railnoise::acoustics {

struct Radiators {
  PropagationSettings settings, free_settings;  // with the ground image; free field (baffled sleepers)
  double rho_c = 0;
  double perimeter = 0;                         // of the rail section (2D BEM)
  RectangularPiston piston{0, 0};               // one half sleeper, or one slab strip per fastening
  WheelGeometry wheel{0, 0};
  const char* sleeper_component = "sleepers";
  std::vector<double> rails_y;                  // the radiating rails
};

// Radiation efficiencies per band into out.sigma_* (and warnings into out.warnings).
Radiators radiators(const signal::BandSet& bands, const SourceGeometry& g, const SoundOptions& so, SoundResult& out,
                    const std::function<void(double)>& bem_progress);

PropagationSettings sound_propagation_settings(const SoundOptions& so);

// Band average of the point-source transfer (Pa^2 per W): 8-point Gauss-Legendre rule over the band.
double band_transfer(const PointSource& src, const Point3& rec, const signal::Band& band,
                     const PropagationSettings& s);

// L_pA (dB re 20 uPa) of band mean-square pressures (A-weighting at the exact band centres).
double a_weighted_level(const std::vector<double>& p2, const signal::BandSet& bands);

}  // namespace railnoise::acoustics
