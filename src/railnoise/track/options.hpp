// SPDX-License-Identifier: GPL-3.0-or-later
// Options of the track model: rail, supports, joint, slab, rail roughness.
// Defaults are the member initialisers. config/ composes these structs into the Case and names
// their fields once, for reading, validation, the resolved echo and docs/case-format.md
// (config::visit); this folder knows nothing of the case file.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace railnoise::track {

struct RailOptions {
  std::string section = "54E1";  // 54E1 | 60E1 | custom
  std::optional<double> youngs_modulus_Pa, poisson_ratio, density_kg_per_m3, area_m2,
      second_moment_m4, shear_coefficient, loss_factor, head_width_m, foot_width_m, height_m;
  // Lateral bending and torsion (issue 10; built-in values and sources in rail_section.hpp).
  std::optional<double> lateral_second_moment_m4, lateral_shear_coefficient, torsion_constant_m4,
      warping_constant_m6, polar_moment_m4, shear_centre_height_m, centroid_height_m,
      contact_height_m;
};

struct SupportOptions {
  double pad_stiffness_N_per_m = 1300e6;
  double pad_damping_N_s_per_m = 45000;
  double pad_loss_factor = 0;    // hysteretic pad damping, in addition to the dashpot (0: none)
  double sleeper_mass_kg = 150;  // per rail seat
  double ballast_stiffness_N_per_m = 45e6;
  double ballast_damping_N_s_per_m = 32000;
  // Lateral and rotational (roll) support of the rail foot (issue 10; defaults in docs/models.md
  // "Lateral and torsional rail"). Rotation: pad against a sleeper rigid in roll.
  double lateral_pad_stiffness_N_per_m = 50e6;
  double lateral_pad_damping_N_s_per_m = 1730;
  std::optional<double> rotational_pad_stiffness_N_m_per_rad;     // auto: k_pad b_foot^2 / 12
  std::optional<double> rotational_pad_damping_N_m_s_per_rad;     // auto: c_pad b_foot^2 / 12
  std::string sleeper_lateral = "mass";  // mass (sleeper mass on lateral ballast) | rigid
  double lateral_ballast_stiffness_N_per_m = 45e6;
  double lateral_ballast_damping_N_s_per_m = 32000;
};

// Different properties for chosen sleepers (e.g. timber sleepers at a joint).
struct SupportOverride {
  std::vector<int> sleepers;  // sleeper indices k, at x = sleeper_offset + k * sleeper_spacing
  std::optional<double> pad_stiffness_N_per_m, pad_damping_N_s_per_m, sleeper_mass_kg,
      ballast_stiffness_N_per_m, ballast_damping_N_s_per_m;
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
  // Lateral/torsional rail motion coupled at the contact (issue 10), in both domains.
  bool lateral = true;
};

}  // namespace railnoise::track
