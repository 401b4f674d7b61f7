// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/config/case.hpp"

namespace railnoise::config {

using namespace railnoise::units;

void RunOptions::visit(FieldVisitor& v) {
  v.quantity("speed", speed_m_per_s, kSpeed, in_range(0, 150, false, true), "vehicle speed (constant)");
  v.quantity("start_position", start_position_m, kLength, any_value(),
             "x of the first wheel at t = 0; the track centre (and joint) is at x = 0");
  v.quantity("travel_distance", travel_distance_m, kLength, in_range(0, 1000, false, true),
             "distance rolled during the run; simulated time = travel_distance / speed");
  v.quantity("max_frequency", max_frequency_Hz, kFrequency, positive(),
             "highest frequency the run resolves: sets the element length and the time step");
  v.optional_quantity("time_step", time_step_s, kTime, positive(),
                      "time step; auto = 1/(20 max_frequency), and for central_difference at most "
                      "0.9 times the stable limit. A user step above the stable limit is refused");
  v.optional_quantity("track_extension", track_extension_m, kLength, positive(),
                      "track beyond the travelled stretch on each side; auto = long enough that "
                      "waves reflected at the ends come back attenuated by at least 40 dB");
  v.quantity_list("speeds", speeds_m_per_s, kSpeed, in_range(0, 150, false, true),
                  "speed study: run the case at each of these speeds (e.g. [\"120 km/h\", \"160 km/h\"]) and "
                  "write speed_study.csv with the levels and the fits L = a + b V and L = a + k lg V; each "
                  "run in its own subfolder");
  v.text("domain", domain, {"time", "frequency"},
         "time: the nonlinear time-domain engine (impacts, roughness); frequency: the linear frequency-domain "
         "rolling-noise model (receptances, roughness, contact filter; docs/frequency.md), same outputs of sound");
  v.text("scheme", scheme, {"newmark", "central_difference"},
         "time integration: newmark (average acceleration, unconditionally stable) or "
         "central_difference (explicit, lumped mass, seed 000's scheme)");
}

void RailOptions::visit(FieldVisitor& v) {
  v.text("section", section, {"54E1", "60E1", "custom"},
         "rail section; built-in 54E1 (UIC54) or 60E1 (UIC60); custom needs every property");
  const Rule pos = positive();
  v.optional_quantity("youngs_modulus", youngs_modulus_Pa, kPressure, pos, "Young's modulus E");
  v.optional_quantity("poisson_ratio", poisson_ratio, kDimensionless, in_range(-1, 0.5, false, false),
                      "Poisson's ratio; G = E / (2 (1 + nu))");
  v.optional_quantity("density", density_kg_per_m3, kDensity, pos, "density");
  v.optional_quantity("area", area_m2, kArea, pos, "cross-section area");
  v.optional_quantity("second_moment", second_moment_m4, kSecondMomentOfArea, pos,
                      "second moment of area for vertical bending");
  v.optional_quantity("shear_coefficient", shear_coefficient, kDimensionless, in_range(0, 1, false, true),
                      "Timoshenko shear coefficient kappa");
  v.optional_quantity("loss_factor", loss_factor, kDimensionless, in_range(0, 1),
                      "rail material loss factor (used by frf; the time-domain rail is undamped)");
  v.optional_quantity("head_width", head_width_m, kLength, pos, "width of the rail head");
  v.optional_quantity("foot_width", foot_width_m, kLength, pos, "width of the rail foot");
  v.optional_quantity("height", height_m, kLength, pos, "rail height");
}

void SupportOptions::visit(FieldVisitor& v) {
  v.quantity("pad_stiffness", pad_stiffness_N_per_m, kStiffness, positive(),
             "rail pad (fastening) stiffness per rail seat");
  v.quantity("pad_damping", pad_damping_N_s_per_m, kDamping, non_negative(),
             "rail pad viscous damping per rail seat");
  v.quantity("sleeper_mass", sleeper_mass_kg, kMass, positive(), "sleeper mass per rail seat");
  v.quantity("ballast_stiffness", ballast_stiffness_N_per_m, kStiffness, positive(),
             "ballast stiffness per rail seat");
  v.quantity("ballast_damping", ballast_damping_N_s_per_m, kDamping, non_negative(),
             "ballast viscous damping per rail seat");
}

void SupportOverride::visit(FieldVisitor& v) {
  v.integer_list("sleepers", sleepers, "sleeper indices k (x = sleeper_offset + k sleeper_spacing)");
  v.optional_quantity("pad_stiffness", pad_stiffness_N_per_m, kStiffness, positive(),
                      "pad stiffness for these sleepers");
  v.optional_quantity("pad_damping", pad_damping_N_s_per_m, kDamping, non_negative(),
                      "pad damping for these sleepers");
  v.optional_quantity("sleeper_mass", sleeper_mass_kg, kMass, positive(),
                      "sleeper mass per rail seat for these sleepers");
  v.optional_quantity("ballast_stiffness", ballast_stiffness_N_per_m, kStiffness, positive(),
                      "ballast stiffness for these sleepers");
  v.optional_quantity("ballast_damping", ballast_damping_N_s_per_m, kDamping, non_negative(),
                      "ballast damping for these sleepers");
}

void FishplateOptions::visit(FieldVisitor& v) {
  v.boolean("enabled", enabled, "join the rail ends with fishplates (else two free rail ends)");
  v.quantity("length", length_m, kLength, positive(), "fishplate length, centred on the joint");
  v.quantity("area", area_m2, kArea, positive(), "cross-section area of both plates");
  v.quantity("second_moment", second_moment_m4, kSecondMomentOfArea, positive(),
             "second moment of area of both plates (vertical bending)");
  v.quantity("youngs_modulus", youngs_modulus_Pa, kPressure, positive(), "Young's modulus");
  v.quantity("poisson_ratio", poisson_ratio, kDimensionless, in_range(-1, 0.5, false, false),
             "Poisson's ratio");
  v.quantity("density", density_kg_per_m3, kDensity, positive(), "density");
  v.quantity("shear_coefficient", shear_coefficient, kDimensionless, in_range(0, 1, false, true),
             "Timoshenko shear coefficient");
  v.quantity_list("bolt_offsets", bolt_offsets_m, kLength, any_value(),
                  "bolt positions relative to the joint centre (inside the fishplate, not in the gap)");
  v.quantity("bolt_stiffness", bolt_stiffness_N_per_m, kStiffness, positive(),
             "vertical stiffness of one bolted connection between fishplate and rail");
  v.quantity("interface_stiffness", interface_stiffness_N_per_m2, kPressure, non_negative(),
             "vertical contact stiffness of the fishing surfaces per metre of fishplate (N/m per m; "
             "the default ties plate and rail); 0: the plates touch the rail at the bolts only");
}

void JointOptions::visit(FieldVisitor& v) {
  v.boolean("enabled", enabled, "a rail joint: two rail ends separated by a gap");
  v.quantity("position", position_m, kLength, any_value(), "x of the gap centre");
  v.quantity("gap", gap_m, kLength, non_negative(), "gap width between the rail ends");
  v.quantity("step_height", step_height_m, kLength, any_value(),
             "running surface after the gap higher (+) or lower (-) than before it");
  v.quantity("dip_depth", dip_depth_m, kLength, non_negative(),
             "depth of a cosine-shaped dip of the running surface centred on the joint");
  v.quantity("dip_length", dip_length_m, kLength, positive(), "total length of the dip");
  v.text("profile_csv", profile_csv, {},
         "measured running-surface profile near the joint: CSV with columns x (m, relative to the "
         "joint centre) and z (m, up positive), added to step and dip");
  visit_table(v, "fishplate", fishplate, "fishplates over the joint");
}

void SlabOptions::visit(FieldVisitor& v) {
  v.quantity("width", width_m, kLength, positive(), "slab width carried by one rail (half the slab)");
  v.quantity("thickness", thickness_m, kLength, positive(), "slab thickness");
  v.quantity("youngs_modulus", youngs_modulus_Pa, kPressure, positive(), "slab Young's modulus");
  v.quantity("poisson_ratio", poisson_ratio, kDimensionless, in_range(-1, 0.5, false, false), "slab Poisson's ratio");
  v.quantity("density", density_kg_per_m3, kDensity, positive(), "slab density");
  v.quantity("layer_stiffness", layer_stiffness_N_per_m2, kPressure, positive(),
             "resilient layer under the slab: stiffness per metre of (half) slab (N/m per m)");
  v.quantity("layer_damping", layer_damping_N_s_per_m2, kDampingPerLength, non_negative(),
             "resilient layer damping per metre of (half) slab");
}

void TrackOptions::visit(FieldVisitor& v) {
  v.text("type", type, {"ballasted", "slab"},
         "ballasted: pads, sleeper masses, ballast; slab: pads on a continuous concrete slab beam on a "
         "resilient layer (support.sleeper_mass and ballast are then not used)");
  visit_table(v, "slab", slab, "slab track (type = slab), values per rail");
  visit_table(v, "rail", rail, "rail section and material");
  v.quantity("sleeper_spacing", sleeper_spacing_m, kLength, in_range(0.1, 10), "sleeper spacing");
  v.quantity("sleeper_offset", sleeper_offset_m, kLength, any_value(), "x of sleeper k = 0");
  v.optional_quantity("element_length", element_length_m, kLength, positive(),
                      "rail element length; auto = bending wavelength at max_frequency divided by "
                      "elements_per_wavelength, and at most sleeper_spacing / 2");
  v.quantity("elements_per_wavelength", elements_per_wavelength, kDimensionless, in_range(2, 100),
             "elements per rail bending wavelength at max_frequency (auto element length)");
  v.text("mass_matrix", mass_matrix, {"auto", "consistent", "lumped"},
         "rail mass matrix; auto = consistent for newmark, lumped for central_difference");
  visit_table(v, "support", support, "default rail pad, sleeper and ballast per rail seat");
  visit_array(v, "support_overrides", support_overrides,
              "per-sleeper properties (e.g. timber sleepers and baseplates at a joint)");
  visit_table(v, "joint", joint, "rail joint with gap, fishplates and running-surface geometry");
  v.text("roughness_csv", roughness_csv, {},
         "rail running-surface profile over the track: CSV with columns x (m) and z (m, up positive)");
  v.text("irregularity", irregularity, {"none", "fra1", "fra2", "fra3", "fra4", "fra5", "fra6", "german_low", "german_high"},
         "synthesised vertical track irregularity: US FRA class 1-6 (class 5 = seed 002's US V-class) or German "
         "low/high disturbance (docs/roughness.md)");
  v.text("roughness", roughness, {"none", "sato", "iso3095", "csv"},
         "synthesised short-wave rail roughness: Sato (unverified constant), the ISO 3095 limit, or band levels "
         "from roughness_levels_csv");
  v.text("roughness_levels_csv", roughness_levels_csv, {},
         "third-octave wavelength-band roughness levels: CSV with wavelength_mm (or wavelength_m) and level_dB (re 1 um)");
  v.integer("roughness_seed", roughness_seed, in_range(0, 2e9), "seed of the random phases");
  v.quantity("roughness_f_min", roughness_f_min_Hz, kFrequency, positive(),
             "lowest excitation frequency: the synthesis spans wavelengths speed/max_frequency .. speed/f_min");
  v.text("roughness_contact_filter", roughness_contact_filter, {"line", "dprs", "none"},
         "contact filter: the Hertzian line filter 2 J1(ka)/ka over the static contact patch, the 2D distributed "
         "point-reacting-spring filter (docs/roughness.md; nonlinear for large roughness), or none");
  v.boolean("absorbing_ends", absorbing_ends,
            "non-reflecting track ends: graded dashpots from the rail to the ground over "
            "absorbing_length at each end (reflection measured in docs/validation.md); the automatic "
            "track extension is then 3 spans plus absorbing_length");
  v.quantity("absorbing_length", absorbing_length_m, kLength, positive(), "length of each absorbing zone");
  v.quantity("absorbing_damping", absorbing_damping_N_s_per_m2, kDampingPerLength, positive(),
             "damping per metre of rail at the very end; it grows as the square of the depth into the zone");
}

void FlatOptions::visit(FieldVisitor& v) {
  v.integer("wheel", wheel, in_range(1, 64), "wheel carrying the flat (1 = first wheel)");
  v.text("shape", shape, {"new", "rounded"},
         "new: sharp-edged chord; rounded: (d/2)(1 - cos(2 pi s / L)) with d = L^2 / (16 R)");
  v.optional_quantity("length", length_m, kLength, positive(), "flat length (give length or depth)");
  v.optional_quantity("depth", depth_m, kLength, positive(), "flat depth (give length or depth)");
  v.quantity("angle", angle_rad, kAngle, any_value(),
             "position of the flat centre on the wheel; angle 0 is at the bottom when the wheel "
             "centre is at vehicle.flat_reference_x, and the wheel turns as it rolls forward");
}

void WheelModeOptions::visit(FieldVisitor& v) {
  v.quantity("frequency", frequency_Hz, kFrequency, positive(), "natural frequency of the wheel mode");
  v.quantity("modal_mass", modal_mass_kg, kMass, positive(), "modal mass at the contact point (radial)");
  v.quantity("damping_ratio", damping_ratio, kDimensionless, in_range(0, 1, false, true), "modal damping ratio");
}

void VehicleOptions::visit(FieldVisitor& v) {
  v.text("model", model, {"wheel", "car"},
         "wheel: one wheel under a sprung mass on the primary suspension; car: one car on two "
         "bogies and four wheelsets (half the car on this rail)");
  v.quantity("wheel_radius", wheel_radius_m, kLength, positive(), "wheel rolling radius");
  v.quantity("wheel_mass", wheel_mass_kg, kMass, positive(), "unsprung mass per wheel (per rail)");
  v.quantity("sprung_mass", sprung_mass_kg, kMass, positive(),
             "model = wheel: sprung mass carried by the wheel");
  v.quantity("primary_stiffness", primary_stiffness_N_per_m, kStiffness, positive(),
             "primary suspension stiffness per wheel");
  v.quantity("primary_damping", primary_damping_N_s_per_m, kDamping, non_negative(),
             "primary suspension damping per wheel");
  v.quantity("carbody_mass", carbody_mass_kg, kMass, positive(), "model = car: car body mass (whole car)");
  v.quantity("carbody_pitch_inertia", carbody_pitch_inertia_kg_m2, kMomentOfInertia, positive(),
             "model = car: car body pitch moment of inertia (whole car)");
  v.quantity("bogie_mass", bogie_mass_kg, kMass, positive(), "model = car: bogie frame mass (whole bogie)");
  v.quantity("bogie_pitch_inertia", bogie_pitch_inertia_kg_m2, kMomentOfInertia, positive(),
             "model = car: bogie pitch moment of inertia (whole bogie)");
  v.quantity("bogie_centre_distance", bogie_centre_distance_m, kLength, positive(),
             "model = car: distance between the bogie centres");
  v.quantity("bogie_wheelbase", bogie_wheelbase_m, kLength, positive(),
             "model = car: distance between the two wheelsets of a bogie");
  v.quantity("secondary_stiffness", secondary_stiffness_N_per_m, kStiffness, positive(),
             "model = car: secondary suspension stiffness per bogie side");
  v.quantity("secondary_damping", secondary_damping_N_s_per_m, kDamping, non_negative(),
             "model = car: secondary suspension damping per bogie side");
  v.quantity("flat_reference_x", flat_reference_x_m, kLength, any_value(),
             "wheel centre x at which angle 0 of every wheel is at the bottom");
  visit_array(v, "flats", flats, "wheel flats; each recurs every revolution");
  v.text("wheel_roughness", wheel_roughness, {"none", "iso3095", "csv"},
         "wheel roughness spectrum, added energetically to the rail's (track.irregularity / track.roughness) "
         "for the synthesised profile and the frequency-domain model");
  v.text("wheel_roughness_levels_csv", wheel_roughness_levels_csv, {},
         "wheel roughness band levels (wavelength_mm or wavelength_m, level_dB) for wheel_roughness = csv");
  visit_array(v, "wheel_modes", wheel_modes,
              "wheel modes for the frequency-domain receptance (seed 002 Table 1 gives frequencies; modal "
              "masses and damping are inputs); none: rigid wheel");
  v.text("wheel_roughness_csv", wheel_roughness_csv, {},
         "wheel running-surface profile: CSV with columns s (m, arc length from angle 0) and z (m, "
         "radius increase positive), applied to every wheel");
}

void ContactOptions::visit(FieldVisitor& v) {
  v.optional_quantity("hertz_constant", hertz_constant, kHertzConstant, positive(),
                      "C_H in F = C_H delta^1.5; auto = exact elliptic Hertz solution");
  v.quantity("rail_crown_radius", rail_crown_radius_m, kLength, positive(),
             "transverse radius of the rail head");
  v.optional_quantity("wheel_transverse_radius", wheel_transverse_radius_m, kLength, positive(),
                      "transverse radius of the wheel tread; auto = conical tread (infinite)");
  v.quantity("wheel_youngs_modulus", wheel_youngs_modulus_Pa, kPressure, positive(),
             "Young's modulus of the wheel");
  v.quantity("wheel_poisson_ratio", wheel_poisson_ratio, kDimensionless,
             in_range(-1, 0.5, false, false), "Poisson's ratio of the wheel");
}

void ProbeOptions::visit(FieldVisitor& v) {
  v.text("name", name, {}, "column label in time_history.csv");
  v.text("type", type, {"rail", "sleeper", "wheel", "fishplate"}, "what the probe measures");
  v.quantity("x", x_m, kLength, any_value(), "rail / fishplate probes: position");
  v.integer("sleeper", sleeper, any_value(), "sleeper probes: sleeper index k");
  v.integer("wheel", wheel, in_range(1, 64), "wheel probes: wheel (1 = first)");
}

void OutputOptions::visit(FieldVisitor& v) {
  v.text("directory", directory, {}, "results folder; default results/<case name>");
  v.integer("sample_every", sample_every, in_range(1, 1e6),
            "write every n-th time step to time_history.csv");
  visit_array(v, "probes", probes, "extra response points written to time_history.csv");
}

void FrfOptions::visit(FieldVisitor& v) {
  v.quantity("f_min", f_min_Hz, kFrequency, positive(), "lowest frequency of the hammer test");
  v.quantity("f_max", f_max_Hz, kFrequency, positive(), "highest frequency of the hammer test");
  v.quantity("f_step", f_step_Hz, kFrequency, positive(), "frequency step");
  v.quantity_list("points", points_m, kLength, any_value(),
                  "excitation points on the rail head; auto = above the first sleeper after the "
                  "joint (or the track centre) and the mid-span next to it");
}

void ReceiverOptions::visit(FieldVisitor& v) {
  v.text("name", name, {}, "receiver name");
  v.quantity("x", x_m, kLength, any_value(), "position along the track");
  v.quantity("y", y_m, kLength, any_value(), "lateral distance from the track centre line");
  v.quantity("z", z_m, kLength, any_value(), "height above the rail head");
}

void SoundOptions::visit(FieldVisitor& v) {
  v.boolean("enabled", enabled, "compute sound radiation and levels at receivers");
  v.boolean("efficiency_model", efficiency_model,
            "radiation efficiencies (2D BEM rail, baffled-piston sleepers, sphere-equivalent wheel) "
            "with point sources, ground reflection and air absorption");
  v.boolean("passby_model", passby_model, "seed 001 pass-by formulas, eqs. 2-11");
  v.boolean("iso3095_receiver", iso3095_receiver, "receiver at 7.5 m from the track centre, 1.2 m above the rail head, x = 0");
  v.boolean("seed000_receivers", seed000_receivers,
            "seed 000 receivers: 0.03 m from the fishplate and 1.5, 3, 6 m at axle height (0.6 m)");
  visit_array(v, "receivers", receivers, "further receivers");
  v.quantity("air_temperature_C", air_temperature_C, kDimensionless, in_range(-20, 50),
             "air temperature in degrees Celsius (ISO 9613-1 absorption, speed of sound)");
  v.quantity("relative_humidity_percent", relative_humidity_percent, kDimensionless, in_range(10, 100),
             "relative humidity in percent");
  v.text("ground", ground, {"rigid", "porous", "none"},
         "ground reflection: rigid, porous (Delany-Bazley) or none (free field)");
  v.quantity("ground_height", ground_height_m, kLength, in_range(-5, 0), "ground plane height (below the rail head)");
  v.quantity("flow_resistivity", flow_resistivity_Pa_s_per_m2, units::Dimension{2, -6, -2}, positive(),
             "flow resistivity of porous ground (Pa s/m^2)");
  v.boolean("both_rails", both_rails, "add the other rail (and its sleeper ends, wheel) vibrating like the modelled one");
  v.quantity("rail_y", rail_y_m, kLength, positive(), "half the distance between the rail centre lines");
  v.quantity("sleeper_length", sleeper_length_m, kLength, positive(),
             "radiating length of one half sleeper (l_e of seed 001)");
  v.quantity("sleeper_width", sleeper_width_m, kLength, positive(), "sleeper width (l_b of seed 001)");
  v.quantity("wheel_tread_width", wheel_tread_width_m, kLength, positive(), "radiating width of the wheel tread");
  v.optional_quantity("field_spacing", field_spacing_m, kLength, positive(),
                      "spacing of the rail points whose velocity is recorded; auto = sleeper_spacing / 2");
  v.optional_quantity("frame_length", frame_length_s, kTime, positive(),
                      "frame of the pass-by level history; auto = max(10 ms, run time / 40)");
  v.text("bem_cache_dir", bem_cache_dir, {}, "folder for cached 2D BEM radiation efficiencies (\"\": memory only)");
  v.quantity_list("rail_section_y", rail_section_y_m, kLength, any_value(),
                  "user polygon of the rail cross-section for the 2D BEM: lateral coordinates of the vertices "
                  "(counter-clockwise); empty: the built-in 54E1/60E1 polygon");
  v.quantity_list("rail_section_z", rail_section_z_m, kLength, any_value(),
                  "vertical coordinates of the same vertices (as many as rail_section_y)");
  v.optional_quantity("rail_ground_distance", rail_ground_distance_m, kLength, positive(),
                      "rigid plane this far below the rail foot in the 2D BEM of the rail (image source); "
                      "auto = none (free field)");
  v.boolean("compare_without_flats", compare_without_flats,
            "run the case a second time without its wheel flats and write sound_comparison.csv (seed 001 Figs. 10-13)");
}

void Case::visit(FieldVisitor& v) {
  v.text("name", name, {}, "case name; names the results folder");
  v.text("description", description, {}, "free text");
  visit_table(v, "run", run, "speed, travel and numerical settings");
  visit_table(v, "track", track, "rail, supports and joint");
  visit_table(v, "vehicle", vehicle, "vehicle and wheel defects");
  visit_table(v, "contact", contact, "wheel-rail contact");
  visit_table(v, "output", output, "results folder and probes");
  visit_table(v, "frf", frf, "virtual hammer test (railnoise frf)");
  visit_table(v, "sound", sound, "sound radiation and receivers");
}

SourceLocation Case::locate(const std::string& dotted_key) const {
  auto it = sources.find(dotted_key);
  if (it != sources.end()) return it->second;
  SourceLocation loc;
  loc.file = source_file;
  return loc;
}

}  // namespace railnoise::config
