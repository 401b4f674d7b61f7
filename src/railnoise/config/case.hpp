// SPDX-License-Identifier: GPL-3.0-or-later
// The case: every input of a railnoise run, typed and in SI units. Defaults are the member
// initialisers; each struct's visit() is the single list of its fields (see schema.hpp).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "railnoise/config/schema.hpp"

namespace railnoise::config {

struct RunOptions {
  double speed_m_per_s = 100.0 / 3.6;
  double start_position_m = -1.2;   // x of the first wheel at t = 0 (joint / track centre at x = 0)
  double travel_distance_m = 2.4;   // distance the vehicle rolls during the run
  double max_frequency_Hz = 10e3;   // highest frequency the run must resolve
  std::optional<double> time_step_s;          // auto: from max_frequency (and stability)
  std::optional<double> track_extension_m;    // auto: from the track decay rate
  std::string scheme = "newmark";             // newmark | central_difference
  std::vector<double> speeds_m_per_s;         // speed study: one run per speed (empty: run.speed only)
  std::string domain = "time";                // time | frequency (rolling noise from roughness)
  void visit(FieldVisitor& v);
};

struct RailOptions {
  std::string section = "54E1";  // 54E1 | 60E1 | custom
  std::optional<double> youngs_modulus_Pa, poisson_ratio, density_kg_per_m3, area_m2,
      second_moment_m4, shear_coefficient, loss_factor, head_width_m, foot_width_m, height_m;
  void visit(FieldVisitor& v);
};

struct SupportOptions {
  double pad_stiffness_N_per_m = 1300e6;
  double pad_damping_N_s_per_m = 45000;
  double sleeper_mass_kg = 150;  // per rail seat
  double ballast_stiffness_N_per_m = 45e6;
  double ballast_damping_N_s_per_m = 32000;
  void visit(FieldVisitor& v);
};

// Different properties for chosen sleepers (e.g. timber sleepers at a joint).
struct SupportOverride {
  std::vector<int> sleepers;  // sleeper indices k, at x = sleeper_offset + k * sleeper_spacing
  std::optional<double> pad_stiffness_N_per_m, pad_damping_N_s_per_m, sleeper_mass_kg,
      ballast_stiffness_N_per_m, ballast_damping_N_s_per_m;
  void visit(FieldVisitor& v);
};

struct FishplateOptions {
  bool enabled = true;
  double length_m = 0.6;
  double area_m2 = 5.75e-3;           // both plates together (2 x 25 mm x 115 mm)
  double second_moment_m4 = 6.3e-6;   // both plates together, vertical bending (2 x 25 x 115^3 / 12 mm^4)
  double youngs_modulus_Pa = 210e9;
  double poisson_ratio = 0.3;
  double density_kg_per_m3 = 7800;
  double shear_coefficient = 0.833;   // rectangular plates
  std::vector<double> bolt_offsets_m = {-0.24, -0.08, 0.08, 0.24};  // from the joint centre
  double bolt_stiffness_N_per_m = 1e9;  // vertical stiffness of one bolted connection
  double interface_stiffness_N_per_m2 = 1e11;  // fishing-surface contact, per metre of fishplate
  void visit(FieldVisitor& v);
};

struct JointOptions {
  bool enabled = false;
  double position_m = 0.0;
  double gap_m = 6e-3;
  double step_height_m = 0.0;   // running surface of the rail after the gap higher (+) or lower (-)
  double dip_depth_m = 0.0;     // cosine dip centred on the joint
  double dip_length_m = 0.5;
  std::string profile_csv;      // measured running-surface profile (x, z), relative to position
  FishplateOptions fishplate;
  void visit(FieldVisitor& v);
};

// Slab track (per rail: half the slab).
struct SlabOptions {
  double width_m = 1.3;             // half of a 2.6 m slab
  double thickness_m = 0.2;
  double youngs_modulus_Pa = 34.5e9;  // C40 concrete
  double poisson_ratio = 0.2;
  double density_kg_per_m3 = 2500;
  double layer_stiffness_N_per_m2 = 1e8;   // resilient layer per metre of (half) slab
  double layer_damping_N_s_per_m2 = 1e5;
  void visit(FieldVisitor& v);
};

struct TrackOptions {
  std::string type = "ballasted";  // ballasted | slab
  SlabOptions slab;
  RailOptions rail;
  double sleeper_spacing_m = 0.6;
  double sleeper_offset_m = 0.3;  // x of sleeper k = 0
  std::optional<double> element_length_m;  // auto: from max_frequency
  double elements_per_wavelength = 12;
  std::string mass_matrix = "auto";  // auto | consistent | lumped
  SupportOptions support;
  std::vector<SupportOverride> support_overrides;
  JointOptions joint;
  std::string roughness_csv;  // rail running-surface profile (x, z) over the track
  // Synthesised rail irregularity and roughness (random phases; reproducible from the seed).
  std::string irregularity = "none";   // none | fra1 .. fra6 | german_low | german_high
  std::string roughness = "none";      // none | sato | iso3095 | csv
  std::string roughness_levels_csv;    // third-octave wavelength-band levels (roughness = csv)
  int roughness_seed = 1;
  double roughness_f_min_Hz = 20.0;    // longest synthesised wavelength = speed / f_min
  std::string roughness_contact_filter = "line";  // line (Hertzian 2 J1(ka)/ka) | dprs | none
  bool absorbing_ends = false;
  double absorbing_length_m = 15.0;
  double absorbing_damping_N_s_per_m2 = 1e5;
  void visit(FieldVisitor& v);
};

struct FlatOptions {
  int wheel = 1;                      // 1-based wheel index
  std::string shape = "rounded";      // new | rounded
  std::optional<double> length_m;     // give length or depth
  std::optional<double> depth_m;
  double angle_rad = 0.0;             // position on the wheel (see vehicle.flat_reference_x)
  void visit(FieldVisitor& v);
};

struct WheelModeOptions {
  double frequency_Hz = 1000;
  double modal_mass_kg = 100;  // at the contact point, radial direction
  double damping_ratio = 1e-3;
  void visit(FieldVisitor& v);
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
  void visit(FieldVisitor& v);
};

struct ContactOptions {
  std::optional<double> hertz_constant;   // auto: exact elliptic Hertz from the radii
  double rail_crown_radius_m = 0.30;
  std::optional<double> wheel_transverse_radius_m;  // auto: conical tread (infinite)
  double wheel_youngs_modulus_Pa = 210e9;
  double wheel_poisson_ratio = 0.3;
  void visit(FieldVisitor& v);
};

struct ProbeOptions {
  std::string name;
  std::string type = "rail";  // rail | sleeper | wheel | fishplate
  double x_m = 0.0;           // rail / fishplate probes
  int sleeper = 0;            // sleeper probes: index k
  int wheel = 1;              // wheel probes: 1-based
  void visit(FieldVisitor& v);
};

struct OutputOptions {
  std::string directory;  // default results/<case name>
  int sample_every = 1;   // write every n-th time step to time_history.csv
  std::vector<ProbeOptions> probes;
  void visit(FieldVisitor& v);
};

struct FrfOptions {
  double f_min_Hz = 10;
  double f_max_Hz = 5000;
  double f_step_Hz = 10;
  std::vector<double> points_m;  // auto (empty): above the sleeper after the joint/centre, and mid-span
  void visit(FieldVisitor& v);
};

struct ReceiverOptions {
  std::string name;
  double x_m = 0.0;   // along the track
  double y_m = 7.5;   // lateral from the track centre line (the modelled rail is at +rail_y)
  double z_m = 1.2;   // above the rail head
  void visit(FieldVisitor& v);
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
  std::optional<double> rail_ground_distance_m;
  std::vector<double> rail_section_y_m, rail_section_z_m;  // user polygon of the rail section (2D BEM)  // rigid plane this far below the rail foot in the 2D BEM; auto: none
  bool compare_without_flats = false;  // run again without the wheel flats: sound_comparison.csv
  void visit(FieldVisitor& v);
};

// Where each dotted key came from, for error messages after reading.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string text;  // the value as written
};

struct Case {
  std::string name = "case";
  std::string description;
  RunOptions run;
  TrackOptions track;
  VehicleOptions vehicle;
  ContactOptions contact;
  OutputOptions output;
  FrfOptions frf;
  SoundOptions sound;
  std::string source_file;  // the case file ("" for the built-in case)
  std::map<std::string, SourceLocation> sources;  // dotted key -> where it was set
  void visit(FieldVisitor& v);

  // Location of a dotted key for a message (file + line if the user set it).
  SourceLocation locate(const std::string& dotted_key) const;
};

}  // namespace railnoise::config
