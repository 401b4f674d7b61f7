// SPDX-License-Identifier: GPL-3.0-or-later
// Options of the vehicle model: masses, suspension, wheel defects and wheel modes.
// Defaults are the member initialisers. config/ composes these structs into the Case and names
// their fields once, for reading, validation, the resolved echo and docs/case-format.md
// (config::visit); this folder knows nothing of the case file.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace railnoise::vehicle {

struct FlatOptions {
  int wheel = 1;                      // 1-based wheel index
  std::string shape = "rounded";      // new | rounded
  std::optional<double> length_m;     // give length or depth
  std::optional<double> depth_m;
  double angle_rad = 0.0;             // position on the wheel (see vehicle.flat_reference_x)
};

struct WheelModeOptions {
  double frequency_Hz = 1000;
  double modal_mass_kg = 100;  // at the contact point, radial direction
  double damping_ratio = 1e-3;
};

struct VehicleOptions {
  std::string model = "wheel";  // wheel | car
  double wheel_radius_m = 0.46;
  double wheel_mass_kg = 600;   // unsprung mass per rail (one wheel)
  double sprung_mass_kg = 8000;  // model = wheel: sprung mass carried by this wheel
  double primary_stiffness_N_per_m = 1.15e6;  // per wheel (axle box)
  double primary_damping_N_s_per_m = 2500;
  // model = car (one rail carries half of the car; values are for the whole car or bogie):
  double carbody_mass_kg = 32000;
  double carbody_pitch_inertia_kg_m2 = 1.6e6;
  double bogie_mass_kg = 3500;
  double bogie_pitch_inertia_kg_m2 = 2.5e3;
  double bogie_centre_distance_m = 12.6;
  double bogie_wheelbase_m = 2.5;
  double secondary_stiffness_N_per_m = 195e3;  // per bogie side
  double secondary_damping_N_s_per_m = 20e3;
  double flat_reference_x_m = 0.0;  // wheel centre x at which angle 0 of each wheel is at the bottom
  std::vector<FlatOptions> flats;
  std::string wheel_roughness_csv;  // (s, z) around the circumference, applied to every wheel
  std::string wheel_roughness = "none";  // none | iso3095 | csv: a spectrum, combined with the rail's
  std::string wheel_roughness_levels_csv;
  std::vector<WheelModeOptions> wheel_modes;  // frequency-domain wheel receptance
};

}  // namespace railnoise::vehicle
