// SPDX-License-Identifier: GPL-3.0-or-later
// Options of the sound stage: receivers, atmosphere, ground, source sizes, 2D BEM.
// Defaults are the member initialisers. config/ composes these structs into the Case and names
// their fields once, for reading, validation, the resolved echo and docs/case-format.md
// (config::visit); this folder knows nothing of the case file.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace railnoise::acoustics {

struct ReceiverOptions {
  std::string name;
  double x_m = 0.0;   // along the track
  double y_m = 7.5;   // lateral from the track centre line (the modelled rail is at +rail_y)
  double z_m = 1.2;   // above the rail head
};

// Sound radiation from the vibration of a run (issue 4).
struct SoundOptions {
  bool enabled = false;
  bool efficiency_model = true;  // radiation efficiencies + propagation (TWINS-type)
  bool passby_model = true;      // seed 001 eqs. 2-11
  bool iso3095_receiver = true;  // 7.5 m from the track centre, 1.2 m above the rail head, at x = 0
  bool seed000_receivers = false;  // 0.03 m from the fishplate; 1.5, 3, 6 m at axle height
  std::vector<ReceiverOptions> receivers;
  double air_temperature_C = 20.0;
  double relative_humidity_percent = 70.0;
  std::string ground = "rigid";    // rigid | porous | none
  double ground_height_m = -0.2;   // ground plane below the rail head
  double flow_resistivity_Pa_s_per_m2 = 2e5;  // porous ground (Delany-Bazley)
  bool both_rails = true;          // the other rail vibrates like the modelled one
  double rail_y_m = 0.75;          // rail centre lines at y = +-rail_y
  double sleeper_length_m = 1.25;  // exposed top of one half sleeper (per rail seat)
  double sleeper_width_m = 0.25;
  double wheel_tread_width_m = 0.135;
  std::optional<double> field_spacing_m;  // auto: sleeper_spacing / 2
  std::optional<double> frame_length_s;   // pass-by level history frames; auto: max(10 ms, T/40)
  std::string bem_cache_dir;       // folder for the 2D BEM cache files ("" : memory only)
  std::optional<double> rail_ground_distance_m;  // rigid plane this far below the rail foot (2D BEM); auto: none
  std::vector<double> rail_section_y_m, rail_section_z_m;  // user polygon of the rail section (2D BEM)
  bool compare_without_flats = false;  // run again without the wheel flats: sound_comparison.csv
};

// A train of identical cars passing the receivers (issue 13): the axles, their wheel states and
// phases. Defaults: a four-axle bogie freight wagon of the Sgns type on Y25 bogies (length over
// buffers 19.74 m, bogie centres 14.2 m, wheelbase 1.8 m: typical published values, not checked
// against a datasheet here), matching seed 001's 80 t wagon of 8 wheels.
struct TrainOptions {
  bool enabled = false;           // assemble the train pass-by (needs sound.enabled, the time domain)
  int cars = 1;
  double car_length_m = 19.74;    // over buffers: the train length is cars * car_length
  double bogie_spacing_m = 14.2;  // bogie centres of one car
  double axle_spacing_m = 1.8;    // wheelbase of a bogie
  int axles_per_bogie = 2;
  std::vector<int> flat_axles{1};       // 1-based axles (from the front) that carry vehicle.flats
  std::string flat_phases = "spread";   // spread | aligned: each wheel's revolution phase
};

}  // namespace railnoise::acoustics
