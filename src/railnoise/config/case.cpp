// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/config/case.hpp"

namespace railnoise::config {

using namespace railnoise::units;

void visit(FieldVisitor& v, RunOptions& o) {
  v.quantity("speed", o.speed_m_per_s, kSpeed, in_range(0, 150, false, true), "vehicle speed (constant)");
  v.quantity("start_position", o.start_position_m, kLength, any_value(),
             "x of the first wheel at t = 0; the track centre (and joint) is at x = 0");
  v.quantity("travel_distance", o.travel_distance_m, kLength, in_range(0, 1000, false, true),
             "distance rolled during the run; simulated time = travel_distance / speed");
  v.quantity("max_frequency", o.max_frequency_Hz, kFrequency, positive(),
             "highest frequency the run resolves: sets the element length and the time step");
  v.optional_quantity("time_step", o.time_step_s, kTime, positive(),
                      "time step; auto = 1/(20 max_frequency), and for central_difference at most "
                      "0.9 times the stable limit. With scheme = central_difference a user step above "
                      "the stable limit is refused; with scheme = auto it selects newmark");
  v.optional_quantity("track_extension", o.track_extension_m, kLength, positive(),
                      "track beyond the travelled stretch on each side; auto = long enough that "
                      "waves reflected at the ends come back attenuated by at least 40 dB");
  v.quantity_list("speeds", o.speeds_m_per_s, kSpeed, in_range(0, 150, false, true),
                  "speed study: run the case at each of these speeds (e.g. [\"120 km/h\", \"160 km/h\"]) and "
                  "write speed_study.csv with the levels and speed_study_fits.csv with the fits L = a + b V and L = a + k lg V; each "
                  "run in its own subfolder");
  v.text("domain", o.domain, {"time", "frequency"},
         "time: the nonlinear time-domain engine (impacts, roughness); frequency: the linear frequency-domain "
         "rolling-noise model (receptances, roughness, contact filter; docs/frequency.md), same outputs of sound");
  v.text("rail_model", o.rail_model, {"beam", "waveguide"},
         "run.domain = \"frequency\" only: the rail of the rolling-noise path. beam: the analytic Timoshenko beams "
         "(vertical, and lateral-torsional with track.lateral); waveguide: the SAFE model of the section ([waveguide] "
         "mesh keys, waveguide.support continuous or discrete; ballasted track only), which adds the section's "
         "deformation (web bending, foot flapping) and the vertical-lateral cross receptance (docs/frequency.md)");
  v.text("scheme", o.scheme, {"auto", "newmark", "central_difference"},
         "time integration: newmark (average acceleration, unconditionally stable), "
         "central_difference (explicit, lumped mass, seed 000's scheme) or auto: central_difference "
         "where its lumped mass is accurate (at least 6 elements per bending wavelength at "
         "max_frequency), a given time_step is stable and it is estimated faster, newmark otherwise; "
         "the choice and why are written to case.resolved.toml and summary.json");
  v.optional_quantity("threads", o.threads, kDimensionless, in_range(1, 1024),
                      "speed study: how many points run at once, each on its own thread (a whole number); "
                      "auto = the machine's hardware threads. Either way at most as many as the memory budget "
                      "(run.max_memory) holds of the largest point; the results are those of one point after "
                      "the other");
  v.text("max_memory", o.max_memory, {},
         "memory budget of a run, e.g. \"8 GiB\" or \"500 MB\"; auto = half of this machine's memory. "
         "check and run estimate the peak memory and refuse a run above the budget (exit code 5), "
         "naming the keys that make it large");
}

void visit(FieldVisitor& v, RailOptions& o) {
  v.text("section", o.section, {"54E1", "60E1", "custom"},
         "rail section; built-in 54E1 (UIC54) or 60E1 (UIC60); custom needs every property");
  const Rule pos = positive();
  v.optional_quantity("youngs_modulus", o.youngs_modulus_Pa, kPressure, pos, "Young's modulus E");
  v.optional_quantity("poisson_ratio", o.poisson_ratio, kDimensionless, in_range(-1, 0.5, false, false),
                      "Poisson's ratio; G = E / (2 (1 + nu))");
  v.optional_quantity("density", o.density_kg_per_m3, kDensity, pos, "density");
  v.optional_quantity("area", o.area_m2, kArea, pos, "cross-section area");
  v.optional_quantity("second_moment", o.second_moment_m4, kSecondMomentOfArea, pos,
                      "second moment of area for vertical bending");
  v.optional_quantity("shear_coefficient", o.shear_coefficient, kDimensionless, in_range(0, 1, false, true),
                      "Timoshenko shear coefficient kappa");
  v.optional_quantity("loss_factor", o.loss_factor, kDimensionless, in_range(0, 1, true, false),
                      "rail material loss factor eta (built-in sections: 0.02); the frequency domain "
                      "uses E(1 + i eta) and G(1 + i eta), the time domain and frf a generalised Maxwell "
                      "model fitted to the same eta from 20 Hz to run.max_frequency (docs/models.md §2.4)");
  v.optional_quantity("head_width", o.head_width_m, kLength, pos, "width of the rail head");
  v.optional_quantity("foot_width", o.foot_width_m, kLength, pos, "width of the rail foot");
  v.optional_quantity("height", o.height_m, kLength, pos, "rail height");
  // Lateral bending and torsion (issue 10; built-in values and their sources: docs/models.md).
  v.optional_quantity("lateral_second_moment", o.lateral_second_moment_m4, kSecondMomentOfArea, pos,
                      "second moment of area for lateral bending (about the vertical axis)");
  v.optional_quantity("lateral_shear_coefficient", o.lateral_shear_coefficient, kDimensionless,
                      in_range(0, 1, false, true), "Timoshenko shear coefficient for lateral bending");
  v.optional_quantity("torsion_constant", o.torsion_constant_m4, kSecondMomentOfArea, pos,
                      "St Venant torsion constant J (torsional stiffness G J)");
  v.optional_quantity("warping_constant", o.warping_constant_m6, kWarpingConstant, non_negative(),
                      "Vlasov warping constant I_w (warping stiffness E I_w); 0: no warping stiffness");
  v.optional_quantity("polar_moment", o.polar_moment_m4, kSecondMomentOfArea, pos,
                      "polar second moment about the shear centre (torsional inertia rho I_p); auto = "
                      "second_moment + lateral_second_moment + area (centroid_height - shear_centre_height)^2");
  v.optional_quantity("shear_centre_height", o.shear_centre_height_m, kLength, non_negative(),
                      "height of the shear centre above the rail foot (the pad)");
  v.optional_quantity("centroid_height", o.centroid_height_m, kLength, non_negative(),
                      "height of the centroid above the rail foot");
  v.optional_quantity("contact_height", o.contact_height_m, kLength, any_value(),
                      "height of the wheel contact (railhead top) above the shear centre; auto = height - "
                      "shear_centre_height");
}

void visit(FieldVisitor& v, SupportOptions& o) {
  v.quantity("pad_stiffness", o.pad_stiffness_N_per_m, kStiffness, positive(),
             "rail pad (fastening) stiffness per rail seat");
  v.quantity("pad_damping", o.pad_damping_N_s_per_m, kDamping, non_negative(),
             "rail pad viscous damping per rail seat");
  v.quantity("pad_loss_factor", o.pad_loss_factor, kDimensionless, in_range(0, 1, true, false),
             "rail pad hysteretic loss factor, in addition to pad_damping (0: none); the frequency domain "
             "uses k(1 + i eta), the time domain a generalised Maxwell fit of the same eta (for every pad, "
             "overrides included)");
  v.quantity("sleeper_mass", o.sleeper_mass_kg, kMass, positive(), "sleeper mass per rail seat");
  v.quantity("ballast_stiffness", o.ballast_stiffness_N_per_m, kStiffness, positive(),
             "ballast stiffness per rail seat");
  v.quantity("ballast_damping", o.ballast_damping_N_s_per_m, kDamping, non_negative(),
             "ballast viscous damping per rail seat");
  // Lateral and roll support of the rail foot (issue 10; defaults and sources: docs/models.md).
  v.quantity("lateral_pad_stiffness", o.lateral_pad_stiffness_N_per_m, kStiffness, positive(),
             "lateral stiffness of the rail pad / fastening per rail seat");
  v.quantity("lateral_pad_damping", o.lateral_pad_damping_N_s_per_m, kDamping, non_negative(),
             "lateral viscous damping of the rail pad / fastening per rail seat");
  v.optional_quantity("rotational_pad_stiffness", o.rotational_pad_stiffness_N_m_per_rad,
                      kRotationalStiffness, positive(),
                      "roll stiffness of the pad under the rail foot per rail seat; auto = pad_stiffness "
                      "foot_width^2 / 12 (a uniform pad under the foot)");
  v.optional_quantity("rotational_pad_damping", o.rotational_pad_damping_N_m_s_per_rad,
                      kRotationalDamping, non_negative(),
                      "roll damping of the pad per rail seat; auto = pad_damping foot_width^2 / 12");
  v.text("sleeper_lateral", o.sleeper_lateral, {"mass", "rigid"},
         "lateral support under the pad: mass = the sleeper mass on the lateral ballast stiffness; "
         "rigid = a fixed sleeper (the sleeper is rigid in roll either way)");
  v.quantity("lateral_ballast_stiffness", o.lateral_ballast_stiffness_N_per_m, kStiffness, positive(),
             "lateral ballast stiffness per rail seat (sleeper_lateral = mass)");
  v.quantity("lateral_ballast_damping", o.lateral_ballast_damping_N_s_per_m, kDamping, non_negative(),
             "lateral ballast viscous damping per rail seat (sleeper_lateral = mass)");
}

void visit(FieldVisitor& v, SupportOverride& o) {
  v.integer_list("sleepers", o.sleepers, "sleeper indices k (x = sleeper_offset + k sleeper_spacing)");
  v.optional_quantity("pad_stiffness", o.pad_stiffness_N_per_m, kStiffness, positive(),
                      "pad stiffness for these sleepers");
  v.optional_quantity("pad_damping", o.pad_damping_N_s_per_m, kDamping, non_negative(),
                      "pad damping for these sleepers");
  v.optional_quantity("sleeper_mass", o.sleeper_mass_kg, kMass, positive(),
                      "sleeper mass per rail seat for these sleepers");
  v.optional_quantity("ballast_stiffness", o.ballast_stiffness_N_per_m, kStiffness, positive(),
                      "ballast stiffness for these sleepers");
  v.optional_quantity("ballast_damping", o.ballast_damping_N_s_per_m, kDamping, non_negative(),
                      "ballast damping for these sleepers");
}

void visit(FieldVisitor& v, FishplateOptions& o) {
  v.boolean("enabled", o.enabled, "join the rail ends with fishplates (else two free rail ends)");
  v.quantity("length", o.length_m, kLength, positive(), "fishplate length, centred on the joint");
  v.quantity("area", o.area_m2, kArea, positive(), "cross-section area of both plates");
  v.quantity("second_moment", o.second_moment_m4, kSecondMomentOfArea, positive(),
             "second moment of area of both plates (vertical bending)");
  v.quantity("youngs_modulus", o.youngs_modulus_Pa, kPressure, positive(), "Young's modulus");
  v.quantity("poisson_ratio", o.poisson_ratio, kDimensionless, in_range(-1, 0.5, false, false),
             "Poisson's ratio");
  v.quantity("density", o.density_kg_per_m3, kDensity, positive(), "density");
  v.quantity("shear_coefficient", o.shear_coefficient, kDimensionless, in_range(0, 1, false, true),
             "Timoshenko shear coefficient");
  v.quantity_list("bolt_offsets", o.bolt_offsets_m, kLength, any_value(),
                  "bolt positions relative to the joint centre (inside the fishplate, not in the gap)");
  v.quantity("bolt_stiffness", o.bolt_stiffness_N_per_m, kStiffness, positive(),
             "vertical stiffness of one bolted connection between fishplate and rail");
  v.quantity("interface_stiffness", o.interface_stiffness_N_per_m2, kPressure, non_negative(),
             "vertical contact stiffness of the fishing surfaces per metre of fishplate (N/m per m; "
             "the default ties plate and rail); 0: the plates touch the rail at the bolts only");
}

void visit(FieldVisitor& v, JointOptions& o) {
  v.boolean("enabled", o.enabled, "a rail joint: two rail ends separated by a gap");
  v.quantity("position", o.position_m, kLength, any_value(), "x of the gap centre");
  v.quantity("gap", o.gap_m, kLength, non_negative(), "gap width between the rail ends");
  v.quantity("step_height", o.step_height_m, kLength, any_value(),
             "running surface after the gap higher (+) or lower (-) than before it");
  v.quantity("dip_depth", o.dip_depth_m, kLength, non_negative(),
             "depth of a cosine-shaped dip of the running surface centred on the joint");
  v.quantity("dip_length", o.dip_length_m, kLength, positive(), "total length of the dip");
  v.text("profile_csv", o.profile_csv, {},
         "measured running-surface profile near the joint: CSV with columns x (m, relative to the "
         "joint centre) and z (m, up positive), added to step and dip");
  visit_table(v, "fishplate", o.fishplate, "fishplates over the joint");
}

void visit(FieldVisitor& v, SlabOptions& o) {
  v.quantity("width", o.width_m, kLength, positive(), "slab width carried by one rail (half the slab)");
  v.quantity("thickness", o.thickness_m, kLength, positive(), "slab thickness");
  v.quantity("youngs_modulus", o.youngs_modulus_Pa, kPressure, positive(), "slab Young's modulus");
  v.quantity("poisson_ratio", o.poisson_ratio, kDimensionless, in_range(-1, 0.5, false, false), "slab Poisson's ratio");
  v.quantity("density", o.density_kg_per_m3, kDensity, positive(), "slab density");
  v.quantity("layer_stiffness", o.layer_stiffness_N_per_m2, kPressure, positive(),
             "resilient layer under the slab: stiffness per metre of (half) slab (N/m per m)");
  v.quantity("layer_damping", o.layer_damping_N_s_per_m2, kDampingPerLength, non_negative(),
             "resilient layer damping per metre of (half) slab");
}

void visit(FieldVisitor& v, TrackOptions& o) {
  v.text("type", o.type, {"ballasted", "slab"},
         "ballasted: pads, sleeper masses, ballast; slab: pads on a continuous concrete slab beam on a "
         "resilient layer (support.sleeper_mass and ballast are then not used)");
  visit_table(v, "slab", o.slab, "slab track (type = slab), values per rail");
  visit_table(v, "rail", o.rail, "rail section and material");
  v.quantity("sleeper_spacing", o.sleeper_spacing_m, kLength, in_range(0.1, 10), "sleeper spacing");
  v.quantity("sleeper_offset", o.sleeper_offset_m, kLength, any_value(), "x of sleeper k = 0");
  v.optional_quantity("element_length", o.element_length_m, kLength, positive(),
                      "rail element length; auto = bending wavelength at max_frequency divided by "
                      "elements_per_wavelength, and at most sleeper_spacing / 2");
  v.quantity("elements_per_wavelength", o.elements_per_wavelength, kDimensionless, in_range(2, 100),
             "elements per rail bending wavelength at max_frequency (auto element length)");
  v.text("mass_matrix", o.mass_matrix, {"auto", "consistent", "lumped"},
         "rail mass matrix; auto = consistent for newmark, lumped for central_difference (and scheme = auto tries the lumped one first)");
  visit_table(v, "support", o.support, "default rail pad, sleeper and ballast per rail seat");
  visit_array(v, "support_overrides", o.support_overrides,
              "per-sleeper properties (e.g. timber sleepers and baseplates at a joint)");
  visit_table(v, "joint", o.joint, "rail joint with gap, fishplates and running-surface geometry");
  v.text("roughness_csv", o.roughness_csv, {},
         "rail running-surface profile over the track: CSV with columns x (m) and z (m, up positive)");
  v.text("irregularity", o.irregularity, {"none", "fra1", "fra2", "fra3", "fra4", "fra5", "fra6", "german_low", "german_high"},
         "synthesised vertical track irregularity: US FRA class 1-6 (class 5 = seed 002's US V-class) or German "
         "low/high disturbance (docs/roughness.md)");
  v.text("roughness", o.roughness, {"none", "sato", "iso3095", "csv"},
         "synthesised short-wave rail roughness: Sato (unverified constant), the ISO 3095 limit, or band levels "
         "from roughness_levels_csv");
  v.text("roughness_levels_csv", o.roughness_levels_csv, {},
         "third-octave wavelength-band roughness levels: CSV with wavelength_mm (or wavelength_m) and level_dB (re 1 um)");
  v.integer("roughness_seed", o.roughness_seed, in_range(0, 2e9), "seed of the random phases");
  v.quantity("roughness_f_min", o.roughness_f_min_Hz, kFrequency, positive(),
             "lowest excitation frequency: the synthesis spans wavelengths speed/max_frequency .. speed/f_min");
  v.text("roughness_contact_filter", o.roughness_contact_filter, {"line", "dprs", "none"},
         "contact filter: the Hertzian line filter 2 J1(ka)/ka over the static contact patch, the 2D distributed "
         "point-reacting-spring filter (docs/roughness.md; nonlinear for large roughness), or none");
  v.boolean("absorbing_ends", o.absorbing_ends,
            "non-reflecting track ends: graded dashpots from the rail to the ground over "
            "absorbing_length at each end (reflection measured in docs/validation.md); the automatic "
            "track extension is then 3 spans plus absorbing_length");
  v.quantity("absorbing_length", o.absorbing_length_m, kLength, positive(), "length of each absorbing zone");
  v.quantity("absorbing_damping", o.absorbing_damping_N_s_per_m2, kDampingPerLength, positive(),
             "damping per metre of rail at the very end; it grows as the square of the depth into the zone");
  v.boolean("lateral", o.lateral,
            "lateral bending and torsion of the rail, coupled to the vertical motion at the contact "
            "(docs/models.md §13): the analytic rail in the frequency domain, the FE lateral-torsional "
            "rail in the time domain. Not given: true in the frequency domain, false in the time domain (its "
            "lateral rail agrees with the frequency domain's on rolling noise but costs about 3.4 times the run "
            "time, and at a joint the rail ends are free laterally, not validated: docs/validation.md; "
            "case.resolved.toml says so)");
}

void visit(FieldVisitor& v, FlatOptions& o) {
  v.integer("wheel", o.wheel, in_range(1, 64), "wheel carrying the flat (1 = first wheel)");
  v.text("shape", o.shape, {"new", "rounded"},
         "new: sharp-edged chord; rounded: (d/2)(1 - cos(2 pi s / L)) with d = L^2 / (16 R)");
  v.optional_quantity("length", o.length_m, kLength, positive(), "flat length (give length or depth)");
  v.optional_quantity("depth", o.depth_m, kLength, positive(), "flat depth (give length or depth)");
  v.quantity("angle", o.angle_rad, kAngle, any_value(),
             "position of the flat centre on the wheel; angle 0 is at the bottom when the wheel "
             "centre is at vehicle.flat_reference_x, and the wheel turns as it rolls forward");
}

void visit(FieldVisitor& v, WheelModeOptions& o) {
  v.quantity("frequency", o.frequency_Hz, kFrequency, positive(), "natural frequency of the wheel mode");
  v.quantity("modal_mass", o.modal_mass_kg, kMass, positive(), "modal mass at the contact point (radial)");
  v.quantity("damping_ratio", o.damping_ratio, kDimensionless, in_range(0, 1, false, true), "modal damping ratio");
}

void visit(FieldVisitor& v, VehicleOptions& o) {
  v.text("model", o.model, {"wheel", "car"},
         "wheel: one wheel under a sprung mass on the primary suspension; car: one car on two "
         "bogies and four wheelsets (half the car on this rail)");
  v.quantity("wheel_radius", o.wheel_radius_m, kLength, positive(), "wheel rolling radius");
  v.quantity("wheel_mass", o.wheel_mass_kg, kMass, positive(), "unsprung mass per wheel (per rail)");
  v.quantity("sprung_mass", o.sprung_mass_kg, kMass, positive(),
             "model = wheel: sprung mass carried by the wheel");
  v.quantity("primary_stiffness", o.primary_stiffness_N_per_m, kStiffness, positive(),
             "primary suspension stiffness per wheel");
  v.quantity("primary_damping", o.primary_damping_N_s_per_m, kDamping, non_negative(),
             "primary suspension damping per wheel");
  v.quantity("carbody_mass", o.carbody_mass_kg, kMass, positive(), "model = car: car body mass (whole car)");
  v.quantity("carbody_pitch_inertia", o.carbody_pitch_inertia_kg_m2, kMomentOfInertia, positive(),
             "model = car: car body pitch moment of inertia (whole car)");
  v.quantity("bogie_mass", o.bogie_mass_kg, kMass, positive(), "model = car: bogie frame mass (whole bogie)");
  v.quantity("bogie_pitch_inertia", o.bogie_pitch_inertia_kg_m2, kMomentOfInertia, positive(),
             "model = car: bogie pitch moment of inertia (whole bogie)");
  v.quantity("bogie_centre_distance", o.bogie_centre_distance_m, kLength, positive(),
             "model = car: distance between the bogie centres");
  v.quantity("bogie_wheelbase", o.bogie_wheelbase_m, kLength, positive(),
             "model = car: distance between the two wheelsets of a bogie");
  v.quantity("secondary_stiffness", o.secondary_stiffness_N_per_m, kStiffness, positive(),
             "model = car: secondary suspension stiffness per bogie side");
  v.quantity("secondary_damping", o.secondary_damping_N_s_per_m, kDamping, non_negative(),
             "model = car: secondary suspension damping per bogie side");
  v.quantity("flat_reference_x", o.flat_reference_x_m, kLength, any_value(),
             "wheel centre x at which angle 0 of every wheel is at the bottom");
  visit_array(v, "flats", o.flats, "wheel flats; each recurs every revolution");
  v.text("wheel_roughness", o.wheel_roughness, {"none", "iso3095", "csv"},
         "wheel roughness spectrum, added energetically to the rail's (track.irregularity / track.roughness) "
         "for the synthesised profile and the frequency-domain model");
  v.text("wheel_roughness_levels_csv", o.wheel_roughness_levels_csv, {},
         "wheel roughness band levels (wavelength_mm or wavelength_m, level_dB) for wheel_roughness = csv");
  visit_array(v, "wheel_modes", o.wheel_modes,
              "wheel modes for the frequency-domain receptance (seed 002 Table 1 gives frequencies; modal "
              "masses and damping are inputs); none: rigid wheel");
  v.text("wheel_roughness_csv", o.wheel_roughness_csv, {},
         "wheel running-surface profile: CSV with columns s (m, arc length from angle 0) and z (m, "
         "radius increase positive), applied to every wheel");
}

void visit(FieldVisitor& v, ContactOptions& o) {
  v.optional_quantity("hertz_constant", o.hertz_constant, kHertzConstant, positive(),
                      "C_H in F = C_H delta^1.5; auto = exact elliptic Hertz solution");
  v.quantity("rail_crown_radius", o.rail_crown_radius_m, kLength, positive(),
             "transverse radius of the rail head");
  v.optional_quantity("wheel_transverse_radius", o.wheel_transverse_radius_m, kLength, positive(),
                      "transverse radius of the wheel tread; auto = conical tread (infinite)");
  v.quantity("wheel_youngs_modulus", o.wheel_youngs_modulus_Pa, kPressure, positive(),
             "Young's modulus of the wheel");
  v.quantity("wheel_poisson_ratio", o.wheel_poisson_ratio, kDimensionless,
             in_range(-1, 0.5, false, false), "Poisson's ratio of the wheel");
  // Lateral coupling at the contact (issue 10).
  v.quantity("lateral_offset", o.lateral_offset_m, kLength, in_range(-0.05, 0.05),
             "lateral position of the contact on the railhead from the rail centreline: the vertical "
             "force twists the rail by lateral_offset * F");
  v.text("lateral", o.lateral, {"spring", "free"},
         "lateral coupling of wheel and rail at the contact: spring = the tangential stiffness of the "
         "contact patch; free = no lateral contact force");
  v.optional_quantity("lateral_stiffness", o.lateral_stiffness_N_per_m, kStiffness, positive(),
                      "lateral (tangential) contact stiffness; auto = 2 (1 - nu)/(2 - nu) times the "
                      "linearised Hertz stiffness (Mindlin 1949; Johnson 1985 sec. 7.2)");
}

void visit(FieldVisitor& v, ProbeOptions& o) {
  v.text("name", o.name, {}, "column label in time_history.csv");
  v.text("type", o.type, {"rail", "sleeper", "wheel", "fishplate"}, "what the probe measures");
  v.quantity("x", o.x_m, kLength, any_value(), "rail / fishplate probes: position");
  v.integer("sleeper", o.sleeper, any_value(), "sleeper probes: sleeper index k");
  v.integer("wheel", o.wheel, in_range(1, 64), "wheel probes: wheel (1 = first)");
}

void visit(FieldVisitor& v, OutputOptions& o) {
  v.text("directory", o.directory, {}, "results folder; default results/<case name>");
  v.integer("sample_every", o.sample_every, in_range(1, 1e6),
            "write every n-th time step to the time history (time_history.csv, time_history/)");
  v.text("time_history_format", o.time_history_format, {"csv", "npy", "both"},
         "csv: time_history.csv (10 significant digits); npy: the folder time_history/ with one NumPy .npy "
         "file per column (float64, exact; numpy.load reads it) and columns.json (column name -> file, unit); "
         "both: time_history.csv and time_history/");
  v.text("spectrum_window", o.spectrum_window, {"auto", "rectangular", "hann"},
         "time domain: window of the periodograms behind spectra.csv and the vibration field the sound comes from. "
         "rectangular: Parseval-exact, right for records with impacts (a Hann window would weight an impact by its "
         "place in the record); hann: power-corrected, right for stationary rolling noise, where the rectangular "
         "window's leakage of the large low-frequency motion (irregularity, start-up) fills the high bands; auto: "
         "hann when the case has no wheel flats and no joint, rectangular otherwise (docs/signal.md)");
  v.text("vtk", o.vtk, {"animation", "bands", "none"},
         "VTK files for ParaView (docs/vtk.md): bands: vibration.vtu, the rail, sleepers and wheels as a mesh with "
         "their band RMS velocities; animation: also vibration.pvd, the mesh moving through the run "
         "(output.vtk_frames frames; time domain only); none: no VTK files. Needs the vibration field "
         "(sound.enabled or run.domain = \"frequency\")");
  v.integer("vtk_frames", o.vtk_frames, in_range(2, 1000),
            "frames of the VTK animation (output.vtk = \"animation\"), spread evenly over the run");
  visit_array(v, "probes", o.probes, "extra response points written to the time history");
  v.boolean("report", o.report,
            "write report.html: the folder's plots in one self-contained page that opens offline "
            "(docs/report.md); railnoise report DIR rebuilds it");
  v.boolean("passby_wav", o.passby_wav,
            "write the auralisation: passby.wav (one receiver) or passby_<receiver>.wav, 48 kHz 24-bit PCM, "
            "calibrated to the reported L_Aeq, and passby_wav.json (docs/auralisation.md)");
  v.quantity("passby_wav_duration", o.passby_wav_duration_s, kTime, in_range(0.5, 600),
             "frequency-domain runs: length of the WAV's stationary noise (a time-domain WAV spans the run, or "
             "with [train] the pass-by time T_p)");
}

void visit(FieldVisitor& v, FrfOptions& o) {
  v.quantity("f_min", o.f_min_Hz, kFrequency, positive(), "lowest frequency of the hammer test");
  v.quantity("f_max", o.f_max_Hz, kFrequency, positive(), "highest frequency of the hammer test");
  v.quantity("f_step", o.f_step_Hz, kFrequency, positive(), "frequency step");
  v.quantity_list("points", o.points_m, kLength, any_value(),
                  "excitation points on the rail head; auto = above the first sleeper after the "
                  "joint (or the track centre) and the mid-span next to it");
  v.text("ends", o.ends, {"auto", "non_reflecting", "absorbing", "free"},
         "end treatment of the hammer test's track (not the run's track.absorbing_ends): non_reflecting = the "
         "track continued by the exact dynamic stiffness of a semi-infinite periodic track at each end (no "
         "reflection at any frequency; docs/validation.md); absorbing = the run's graded dashpot zones "
         "(track.absorbing_length, track.absorbing_damping); free = free rail ends (reflections); auto = non_reflecting");
  v.optional_quantity("element_length", o.element_length_m, kLength, positive(),
                      "rail element length of the hammer test's track (not the run's track.element_length); auto = "
                      "the bending wavelength at frf.f_max / frf.elements_per_wavelength, at most half a bay");
  v.quantity("elements_per_wavelength", o.elements_per_wavelength, kDimensionless, in_range(4, 100),
             "elements per bending wavelength at frf.f_max for the automatic frf.element_length");
  v.optional_quantity("track_extension", o.track_extension_m, kLength, positive(),
                      "track beyond the outermost excitation point or EN 15461 grid point (not the run's "
                      "run.track_extension); auto = 2 bays with non_reflecting ends, 3 bays + track.absorbing_length "
                      "with absorbing ends, a 40 dB round trip of the slowest decay with free ends");
  v.boolean("decay_rate", o.decay_rate,
            "write decay_rate.csv: the EN 15461 track decay rate per third-octave band (29-point grid from "
            "the mid-span point; needs the track to reach 66 bays beyond it)");
  v.integer("decay_points_per_band", o.decay_points_per_band, in_range(2, 200),
            "frequencies per third-octave band for the band-averaged EN 15461 transfer mobilities");
}

void visit(FieldVisitor& v, WaveguideOptions& o) {
  v.quantity("f_min", o.f_min_Hz, kFrequency, positive(), "lowest frequency of railnoise waveguide (third-octave bands from here)");
  v.quantity("f_max", o.f_max_Hz, kFrequency, in_range(100, 40e3), "highest frequency; sets the mesh and the Ritz basis");
  v.integer("frequencies_per_band", o.frequencies_per_band, in_range(1, 20),
            "frequencies in each third-octave band (the EN 15461 band averages of the decay rate)");
  v.text("support", o.support, {"continuous", "discrete", "free"},
         "continuous: a spring layer under the foot (track.support smeared over track.sleeper_spacing); discrete: "
         "supports every sleeper spacing (Heckl's method); free: the unsupported rail");
  v.quantity("max_element_size", o.max_element_size_m, kLength, positive(), "largest element of the section mesh");
  v.quantity("elements_per_wavelength", o.elements_per_wavelength, kDimensionless, in_range(1, 50),
             "quadratic elements per shear wavelength at f_max (a warning below 4)");
  v.quantity("elements_through_thickness", o.elements_through_thickness, kDimensionless, in_range(1, 20),
             "elements across the thinnest parts (web, foot tip)");
  v.quantity("load_width", o.load_width_m, kLength, positive(),
             "size of the square head patch where the load acts and the receptance is taken (a contact patch)");
  v.text("receptance_point", o.receptance_point, {"head", "section_mean"},
         "head: the head patch (vertical on the top, lateral on the side); section_mean: a load spread over the "
         "section and its mean displacement (what a beam model means)");
  v.quantity("lateral_stiffness_ratio", o.lateral_stiffness_ratio, kDimensionless, in_range(0, 10),
             "lateral pad stiffness as a fraction of the vertical one (an assumption: the case gives only vertical)");
  v.quantity("pad_length", o.pad_length_m, kLength, positive(), "discrete supports: length of a pad along the rail");
  v.text("load_position", o.load_position, {"mid_span", "above_sleeper"}, "discrete supports: where the load acts");
  v.quantity("mode_frequency_factor", o.mode_frequency_factor, kDimensionless, in_range(1, 10),
             "Ritz basis of the fast solver: cross-section modes below this times f_max (docs/waveguide.md)");
}

void visit(FieldVisitor& v, ReceiverOptions& o) {
  v.text("name", o.name, {}, "receiver name");
  v.quantity("x", o.x_m, kLength, any_value(), "position along the track");
  v.quantity("y", o.y_m, kLength, any_value(), "lateral distance from the track centre line");
  v.quantity("z", o.z_m, kLength, any_value(), "height above the rail head");
}

void visit(FieldVisitor& v, SoundOptions& o) {
  v.boolean("enabled", o.enabled, "compute sound radiation and levels at receivers");
  v.boolean("efficiency_model", o.efficiency_model,
            "radiation efficiencies (2D BEM rail, baffled-piston sleepers, sphere-equivalent wheel) "
            "with point sources, ground reflection and air absorption");
  v.boolean("passby_model", o.passby_model, "seed 001 pass-by formulas, eqs. 2-11");
  v.boolean("iso3095_receiver", o.iso3095_receiver, "receiver at 7.5 m from the track centre, 1.2 m above the rail head, x = 0");
  v.boolean("seed000_receivers", o.seed000_receivers,
            "seed 000 receivers: 0.03 m from the fishplate and 1.5, 3, 6 m at axle height (0.6 m)");
  visit_array(v, "receivers", o.receivers, "further receivers");
  v.quantity("air_temperature_C", o.air_temperature_C, kDimensionless, in_range(-20, 50),
             "air temperature in degrees Celsius (ISO 9613-1 absorption, speed of sound)");
  v.quantity("relative_humidity_percent", o.relative_humidity_percent, kDimensionless, in_range(10, 100),
             "relative humidity in percent");
  v.text("ground", o.ground, {"rigid", "porous", "none"},
         "ground reflection: rigid, porous (Delany-Bazley) or none (free field)");
  v.quantity("ground_height", o.ground_height_m, kLength, in_range(-5, 0), "ground plane height (below the rail head)");
  v.quantity("flow_resistivity", o.flow_resistivity_Pa_s_per_m2, units::Dimension{2, -6, -2}, positive(),
             "flow resistivity of porous ground (Pa s/m^2)");
  v.boolean("both_rails", o.both_rails, "add the other rail (and its sleeper ends, wheel) vibrating like the modelled one");
  v.quantity("rail_y", o.rail_y_m, kLength, positive(), "half the distance between the rail centre lines");
  v.quantity("sleeper_length", o.sleeper_length_m, kLength, positive(),
             "radiating length of one half sleeper (l_e of seed 001)");
  v.quantity("sleeper_width", o.sleeper_width_m, kLength, positive(), "sleeper width (l_b of seed 001)");
  v.quantity("wheel_tread_width", o.wheel_tread_width_m, kLength, positive(), "radiating width of the wheel tread");
  v.optional_quantity("field_spacing", o.field_spacing_m, kLength, positive(),
                      "spacing of the rail points whose velocity is recorded; auto = sleeper_spacing / 2");
  v.optional_quantity("frame_length", o.frame_length_s, kTime, positive(),
                      "frame of the pass-by level history; auto = max(10 ms, run time / 40)");
  v.text("bem_cache_dir", o.bem_cache_dir, {}, "folder for cached 2D BEM radiation efficiencies (\"\": memory only)");
  v.quantity_list("rail_section_y", o.rail_section_y_m, kLength, any_value(),
                  "user polygon of the rail cross-section for the 2D BEM: lateral coordinates of the vertices "
                  "(counter-clockwise); empty: the built-in 54E1/60E1 polygon");
  v.quantity_list("rail_section_z", o.rail_section_z_m, kLength, any_value(),
                  "vertical coordinates of the same vertices (as many as rail_section_y)");
  v.optional_quantity("rail_ground_distance", o.rail_ground_distance_m, kLength, positive(),
                      "rigid plane this far below the rail foot in the 2D BEM of the rail (image source); "
                      "auto = none (free field)");
  v.boolean("compare_without_flats", o.compare_without_flats,
            "run the case a second time without its wheel flats and write sound_comparison.csv (seed 001 Figs. 10-13)");
}

void visit(FieldVisitor& v, TrainOptions& o) {
  v.boolean("enabled", o.enabled,
            "assemble the pass-by of this train from one simulated wheel revolution per wheel state (with the "
            "flats, without them): L_pAeq,Tp, TEL, L_AE, L_pAFmax, their spectra and the level history at every "
            "receiver (passby.csv, passby_spectra.csv, passby_history.csv; docs/models.md). Needs sound.enabled, "
            "run.domain = \"time\" and vehicle.model = \"wheel\"");
  v.integer("cars", o.cars, in_range(1, 100), "number of identical cars");
  v.quantity("car_length", o.car_length_m, kLength, positive(),
             "car length over buffers; the train length cars * car_length gives T_p = length / speed (ISO 3095)");
  v.quantity("bogie_spacing", o.bogie_spacing_m, kLength, positive(),
             "distance between the bogie centres of a car (default: Sgns-type wagon, 14.2 m)");
  v.quantity("axle_spacing", o.axle_spacing_m, kLength, positive(),
             "wheelbase: distance between the axles of a bogie (default: Y25 bogie, 1.8 m)");
  v.integer("axles_per_bogie", o.axles_per_bogie, in_range(1, 4), "axles of each of the two bogies of a car");
  v.integer_list("flat_axles", o.flat_axles,
                 "axles (1 = the front axle of the train, counted to the rear) whose wheels carry vehicle.flats; "
                 "the others roll with the case's roughness but without flats");
  v.text("flat_phases", o.flat_phases, {"spread", "aligned"},
         "each wheel's revolution phase: spread (axle i turned by i times the golden fraction 0.618 of a turn "
         "from the simulated wheel) or aligned (every wheel strikes at the track positions of the simulated one)");
}

void visit(FieldVisitor& v, Case& o) {
  v.text("name", o.name, {}, "case name; names the results folder");
  v.text("description", o.description, {}, "free text");
  visit_table(v, "run", o.run, "speed, travel and numerical settings");
  visit_table(v, "track", o.track, "rail, supports and joint");
  visit_table(v, "vehicle", o.vehicle, "vehicle and wheel defects");
  visit_table(v, "contact", o.contact, "wheel-rail contact");
  visit_table(v, "output", o.output, "results folder and probes");
  visit_table(v, "frf", o.frf, "virtual hammer test (railnoise frf)");
  visit_table(v, "waveguide", o.waveguide, "waveguide (SAFE) FE model of the rail section (railnoise waveguide)");
  visit_table(v, "sound", o.sound, "sound radiation and receivers");
  visit_table(v, "train", o.train, "a train passing the receivers: ISO 3095 pass-by quantities");
}

SourceLocation Case::locate(const std::string& dotted_key) const {
  auto it = sources.find(dotted_key);
  if (it != sources.end()) return it->second;
  SourceLocation loc;
  loc.file = source_file;
  return loc;
}

InputError with_locations(const Case& c, const InputError& e) {
  std::vector<Diagnostic> out = e.diagnostics();
  for (auto& d : out) {
    if (!d.file.empty() || d.key.empty()) continue;
    SourceLocation loc = c.locate(d.key);
    if (loc.line == 0) {
      // Not set by the user: point at the longest dotted prefix that was (e.g. track.rail.section
      // for a missing track.rail.area).
      std::size_t best = 0;
      for (const auto& [key, where] : c.sources) {
        std::size_t common = 0;
        for (std::size_t i = 0; i < std::min(key.size(), d.key.size()) && key[i] == d.key[i]; ++i)
          if (key[i] == '.') common = i;
        if (common > best) {
          best = common;
          loc = where;
          loc.text.clear();
        }
      }
    } else if (d.value.empty()) {
      d.value = loc.text;
    }
    d.file = loc.file.empty() ? c.source_file : loc.file;
    d.line = loc.line;
    d.column = loc.column;
  }
  return InputError(out);
}

}  // namespace railnoise::config
