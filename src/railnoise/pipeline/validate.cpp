// SPDX-License-Identifier: GPL-3.0-or-later
// Cross-field checks of a case (railnoise check): every problem at once, each at its key.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "railnoise/acoustics/bem2d/geometry.hpp"
#include "railnoise/core/csv.hpp"
#include "railnoise/pipeline/auralise.hpp"
#include "railnoise/pipeline/model.hpp"

namespace railnoise::pipeline {

using config::Case;

namespace {

void check_fishplate(const Case& c, std::vector<Diagnostic>& p) {
  const auto& j = c.track.joint;
  if (j.fishplate.length_m <= j.gap_m) p.push_back(at_key(c, "track.joint.fishplate.length", "must be longer than the gap"));
  for (std::size_t i = 0; i < j.fishplate.bolt_offsets_m.size(); ++i) {
    const double b = j.fishplate.bolt_offsets_m[i];
    if (std::abs(b) > 0.5 * j.fishplate.length_m)
      p.push_back(at_key(c, "track.joint.fishplate.bolt_offsets",
                         fmt::format("bolt {} at {} m lies outside the fishplate (half-length {} m)", i + 1, b,
                                     0.5 * j.fishplate.length_m)));
    if (std::abs(b) <= 0.5 * j.gap_m)
      p.push_back(at_key(c, "track.joint.fishplate.bolt_offsets", fmt::format("bolt {} at {} m lies in the gap", i + 1, b)));
  }
  bool left = false, right = false;
  for (double b : j.fishplate.bolt_offsets_m) (b < 0 ? left : right) = true;
  if (!left || !right)
    p.push_back(at_key(c, "track.joint.fishplate.bolt_offsets", "the fishplate needs bolts on both sides of the gap"));
}

// Largest distance of a wheel behind the first one.
double wheel_offset_max(const Case& c) {
  return c.vehicle.model == "car" ? c.vehicle.bogie_centre_distance_m + c.vehicle.bogie_wheelbase_m : 0.0;
}

void check_joint(const Case& c, std::vector<Diagnostic>& p) {
  const auto& j = c.track.joint;
  if (!j.enabled) return;
  if (j.fishplate.enabled) check_fishplate(c, p);
  if (j.dip_depth_m > 0 && j.dip_length_m <= j.gap_m)
    p.push_back(at_key(c, "track.joint.dip_length", "must be longer than the gap"));
  // Sleepers inside the gap.
  const double s = c.track.sleeper_spacing_m, o = c.track.sleeper_offset_m;
  const double k = std::round((j.position_m - o) / s);
  if (std::abs(o + k * s - j.position_m) <= 0.5 * j.gap_m)
    p.push_back(at_key(c, "track.joint.position",
                       fmt::format("sleeper {} at x = {} m lies in the joint gap; move the joint or "
                                   "track.sleeper_offset", static_cast<int>(k), o + k * s)));
  // Where the wheels go.
  const double x0 = c.run.start_position_m, x1 = x0 + c.run.travel_distance_m, offset_max = wheel_offset_max(c);
  if (j.position_m < x0 - offset_max || j.position_m > x1)
    p.push_back(at_key(c, "track.joint.position",
                       fmt::format("the joint is outside the stretch the wheels travel, [{:.3f}, {:.3f}] m: "
                                   "no wheel would reach it (change run.start_position or run.travel_distance)",
                                   x0 - offset_max, x1)));
}

int wheel_count(const Case& c) { return c.vehicle.model == "car" ? 4 : 1; }

void check_flat(const Case& c, std::size_t i, std::vector<Diagnostic>& p) {
  const auto& f = c.vehicle.flats[i];
  const std::string key = fmt::format("vehicle.flats[{}]", i);
  const int n_wheels = wheel_count(c);
  if (f.wheel > n_wheels)
    p.push_back(at_key(c, key + ".wheel", fmt::format("vehicle model \"{}\" has {} wheel(s)", c.vehicle.model, n_wheels)));
  if (f.length_m.has_value() == f.depth_m.has_value()) {
    const bool both = f.length_m.has_value();
    const auto loc = c.locate(key + (both ? ".depth" : ".shape"));
    p.push_back(Diagnostic{loc.file.empty() ? c.source_file : loc.file, loc.line, loc.column, key,
                           both ? fmt::format("length = {}, depth = {}", c.locate(key + ".length").text, loc.text)
                                : std::string("neither length nor depth"),
                           "give exactly one of length or depth"});
  }
  const double R = c.vehicle.wheel_radius_m;
  if (f.length_m && *f.length_m >= 2 * R) p.push_back(at_key(c, key + ".length", "must be shorter than the wheel diameter"));
  if (f.depth_m && *f.depth_m >= 0.1 * R) p.push_back(at_key(c, key + ".depth", "must be below 10 % of the wheel radius"));
}

void check_vehicle(const Case& c, std::vector<Diagnostic>& p) {
  if (c.vehicle.model == "car" && c.vehicle.bogie_wheelbase_m >= c.vehicle.bogie_centre_distance_m)
    p.push_back(at_key(c, "vehicle.bogie_wheelbase", "must be shorter than vehicle.bogie_centre_distance"));
  for (std::size_t i = 0; i < c.vehicle.flats.size(); ++i) check_flat(c, i, p);
  for (std::size_t i = 0; i < c.track.support_overrides.size(); ++i)
    if (c.track.support_overrides[i].sleepers.empty())
      p.push_back(at_key(c, fmt::format("track.support_overrides[{}].sleepers", i), "must list at least one sleeper"));
}

void check_probes(const Case& c, std::vector<Diagnostic>& p) {
  const auto& j = c.track.joint;
  for (std::size_t i = 0; i < c.output.probes.size(); ++i) {
    const auto& pr = c.output.probes[i];
    const std::string key = fmt::format("output.probes[{}]", i);
    if (pr.type == "wheel" && pr.wheel > wheel_count(c))
      p.push_back(at_key(c, key + ".wheel", fmt::format("the vehicle has {} wheel(s)", wheel_count(c))));
    if (pr.type == "fishplate" && !(j.enabled && j.fishplate.enabled))
      p.push_back(at_key(c, key + ".type", "a fishplate probe needs track.joint with a fishplate"));
    if (pr.type == "fishplate" && std::abs(pr.x_m - j.position_m) > 0.5 * j.fishplate.length_m)
      p.push_back(at_key(c, key + ".x", "lies outside the fishplate"));
    if (pr.type == "rail" && j.enabled && std::abs(pr.x_m - j.position_m) < 0.5 * j.gap_m)
      p.push_back(at_key(c, key + ".x", "lies in the joint gap (there is no rail there)"));
  }
}

// Sizes a run can have on this kind of machine.
void check_sizes(const Case& c, std::vector<Diagnostic>& p) {
  const double dt_guess = c.run.time_step_s.value_or(1.0 / (20.0 * c.run.max_frequency_Hz));
  const double steps = c.run.travel_distance_m / (c.run.speed_m_per_s * dt_guess);
  if (steps < 1.0 && c.run.time_step_s)
    p.push_back(at_key(c, "run.time_step", fmt::format("is longer than the whole run (travel_distance / speed = "
                                                      "{:.3g} s): nothing would be simulated",
                                                      c.run.travel_distance_m / c.run.speed_m_per_s)));
  else if (steps < 1.0)
    p.push_back(at_key(c, "run.travel_distance", fmt::format("is shorter than one time step at this speed "
                                                            "({:.3g} m): nothing would be simulated",
                                                            c.run.speed_m_per_s * dt_guess)));
  if (steps > 2e7)
    p.push_back(at_key(c, "run.travel_distance",
                       fmt::format("needs {:.3g} time steps (more than 2e7): shorten the travel, raise "
                                   "the speed or lower max_frequency", steps)));
  if (c.frf.f_max_Hz <= c.frf.f_min_Hz) p.push_back(at_key(c, "frf.f_max", "must be above frf.f_min"));
  if (c.run.max_memory != "auto" && !parse_memory_size(c.run.max_memory))
    p.push_back(at_key(c, "run.max_memory", "must be \"auto\" or a size with its unit, e.g. \"8 GiB\", \"500 MB\" "
                                            "(B, kB, MB, GB, TB, KiB, MiB, GiB, TiB)"));
}

// Positions are measured from the track centre (the joint) at x = 0; a model spans a few km at
// most. Far larger values are a unit or sign slip, and would exhaust the floating-point
// resolution of the time stepping (x + dx == x).
void check_positions(const Case& c, std::vector<Diagnostic>& p) {
  constexpr double kMaxPosition = 1e4;
  auto check = [&](const std::string& key, double x, const std::string& value = "") {
    if (std::abs(x) > kMaxPosition)
      p.push_back(at_key(c, key, fmt::format("is {:.4g} m from the track centre (x = 0), more than the {:.0f} km a "
                                             "model can span: positions are measured from the joint / track centre",
                                             x, kMaxPosition / 1e3), value));
  };
  check("run.start_position", c.run.start_position_m);
  check("track.sleeper_offset", c.track.sleeper_offset_m);
  check("track.joint.position", c.track.joint.position_m);
  check("vehicle.flat_reference_x", c.vehicle.flat_reference_x_m);
  for (std::size_t i = 0; i < c.output.probes.size(); ++i) check(fmt::format("output.probes[{}].x", i), c.output.probes[i].x_m);
  for (std::size_t i = 0; i < c.frf.points_m.size(); ++i) check("frf.points", c.frf.points_m[i], fmt::format("{:.6g} m", c.frf.points_m[i]));
}

// A user rail section for the 2D BEM: same number of y and z, a valid polygon.
void check_rail_section_polygon(const Case& c, std::vector<Diagnostic>& p) {
  const auto& sy = c.sound.rail_section_y_m;
  const auto& sz = c.sound.rail_section_z_m;
  if (sy.size() != sz.size()) {
    p.push_back(at_key(c, "sound.rail_section_z", fmt::format("needs as many values as sound.rail_section_y ({})", sy.size())));
    return;
  }
  if (sy.empty()) return;
  acoustics::bem2d::Polygon poly;
  for (std::size_t i = 0; i < sy.size(); ++i) poly.push_back({sy[i], sz[i]});
  try {
    (void)acoustics::bem2d::validate_polygon(poly, "sound.rail_section_y");
  } catch (const InputError& e) {
    for (auto d : e.diagnostics()) {
      const auto loc = c.locate("sound.rail_section_y");
      d.file = loc.file;
      d.line = loc.line;
      d.column = loc.column;
      p.push_back(d);
    }
  }
}

// The sound stage needs the rail's radiating width h = 2 (head + foot width) (seed 001 eq. 8):
// the built-in sections carry it, a custom section must give it.
void check_custom_rail_widths(const Case& c, std::vector<Diagnostic>& p) {
  if (!c.sound.enabled || c.track.rail.section != "custom") return;
  for (const auto& [key, value] : {std::pair{"track.rail.head_width", c.track.rail.head_width_m},
                                   std::pair{"track.rail.foot_width", c.track.rail.foot_width_m}})
    if (!value)
      p.push_back(at_key(c, key, "a custom rail section with sound.enabled needs the rail's head and foot width "
                                 "(the radiating width of seed 001 eq. 8), e.g. head_width = \"70 mm\", "
                                 "foot_width = \"140 mm\" for a 54E1-like rail"));
}

// Files that must exist, with heights a running surface can have: above 10 % of the wheel radius
// a profile is not a surface the rolling-circle model can roll over (millimetres read as metres?).
void check_files(const Case& c, std::vector<Diagnostic>& p) {
  for (auto [key, file] : {std::pair{"track.roughness_csv", c.track.roughness_csv},
                           std::pair{"track.joint.profile_csv", c.track.joint.profile_csv},
                           std::pair{"vehicle.wheel_roughness_csv", c.vehicle.wheel_roughness_csv}}) {
    if (file.empty()) continue;
    try {
      const double z = max_height_m(read_profile_csv(resolve_path(c, file), key));
      if (z > 0.1 * c.vehicle.wheel_radius_m)
        p.push_back(at_key(c, key, fmt::format("its heights reach {:.4g} m, more than 10 % of the wheel radius: the "
                                               "profile's z column is in metres (was it written in mm?)", z)));
    } catch (const InputError& e) {
      for (auto d : e.diagnostics()) p.push_back(d);
    }
  }
}

// The train of the pass-by (train.enabled): what it is assembled from, its geometry, its flat
// axles, and the wheel revolution it needs inside the run.
void check_train_sources(const Case& c, std::vector<Diagnostic>& p) {
  if (!c.sound.enabled) p.push_back(at_key(c, "train.enabled", "the train pass-by needs sound.enabled = true"));
  if (c.sound.enabled && !c.sound.efficiency_model)
    p.push_back(at_key(c, "train.enabled", "the train pass-by radiates with the efficiency model: it needs "
                                           "sound.efficiency_model = true"));
  if (c.vehicle.model != "wheel")
    p.push_back(at_key(c, "train.enabled", "the train pass-by is assembled from the single-wheel model: it needs "
                                           "vehicle.model = \"wheel\""));
}

void check_train_geometry(const Case& c, std::vector<Diagnostic>& p) {
  const auto& t = c.train;
  const double bogie_span = t.axle_spacing_m * (t.axles_per_bogie - 1);
  if (t.axles_per_bogie > 1 && bogie_span >= t.bogie_spacing_m)
    p.push_back(at_key(c, "train.axle_spacing",
                       fmt::format("the {} axles of a bogie span {:.4g} m, not less than train.bogie_spacing = {:.4g} m: "
                                   "the bogies would overlap", t.axles_per_bogie, bogie_span, t.bogie_spacing_m)));
  if (t.bogie_spacing_m + bogie_span > t.car_length_m)
    p.push_back(at_key(c, "train.bogie_spacing",
                       fmt::format("the outer axles lie {:.4g} m apart, more than train.car_length = {:.4g} m: they "
                                   "would be outside the car", t.bogie_spacing_m + bogie_span, t.car_length_m)));
  const int axles = t.cars * 2 * t.axles_per_bogie;
  for (std::size_t i = 0; i < t.flat_axles.size(); ++i) {
    const int a = t.flat_axles[i];
    if (a < 1 || a > axles)
      p.push_back(at_key(c, "train.flat_axles",
                         fmt::format("axle {} is not on the train: it has {} axles (1 = the front axle)", a, axles)));
    if (std::find(t.flat_axles.begin(), t.flat_axles.begin() + static_cast<std::ptrdiff_t>(i), a) !=
        t.flat_axles.begin() + static_cast<std::ptrdiff_t>(i))
      p.push_back(at_key(c, "train.flat_axles", fmt::format("lists axle {} twice", a)));
  }
}

// (run.domain = "frequency" ignores the train, with a warning: unused_input_warnings.)
void check_train(const Case& c, std::vector<Diagnostic>& p) {
  if (!c.train.enabled || c.run.domain != "time") return;
  check_train_sources(c, p);
  check_train_geometry(c, p);
  const RevolutionWindow w = revolution_window(c);
  const double run_end = c.run.start_position_m + c.run.travel_distance_m;
  if (w.x_end_m > run_end + 1e-9)
    p.push_back(at_key(c, "run.travel_distance",
                       fmt::format("the train pass-by simulates one wheel revolution (2 pi R = {:.4f} m){}: the wheel "
                                   "centre from x = {:.4f} to {:.4f} m, but the run ends at x = {:.4f} m; set "
                                   "run.travel_distance >= {:.4f} m",
                                   w.x_end_m - w.x_start_m,
                                   w.impact_gap_m ? std::string(" with its ends midway between flat impacts")
                                                  : std::string(" from run.start_position"),
                                   w.x_start_m, w.x_end_m, run_end, w.x_end_m - c.run.start_position_m)));
}

// [train] keys that this run does not use.
std::vector<std::string> unused_train_warnings(const Case& c) {
  std::vector<std::string> given, flat_keys;
  for (const auto& [key, where] : c.sources) {
    if (key.rfind("train.", 0) != 0 || key == "train.enabled") continue;
    given.push_back(key);
    if (key == "train.flat_axles" || key == "train.flat_phases") flat_keys.push_back(key);
  }
  if (!c.train.enabled && !given.empty())
    return {fmt::format("train.enabled = false: these [train] settings are not used: {} (set train.enabled = true "
                        "for the train pass-by)", fmt::join(given, ", "))};
  if (c.train.enabled && c.vehicle.flats.empty() && !flat_keys.empty())
    return {fmt::format("the case has no vehicle.flats: {} not used (every axle runs the case as it is)",
                        fmt::join(flat_keys, ", "))};
  return {};
}

// [output] VTK keys that this run does not use (output.vtk needs the vibration field; the
// animation needs the time domain's velocity histories).
std::vector<std::string> unused_vtk_warnings(const Case& c) {
  auto given = [&](const char* key) { return !c.locate(key).text.empty(); };
  std::vector<std::string> keys;
  for (const char* key : {"output.vtk", "output.vtk_frames"})
    if (given(key)) keys.push_back(key);
  if (keys.empty()) return {};
  if (c.run.domain == "time" && !c.sound.enabled && c.output.vtk != "none")
    return {fmt::format("sound.enabled = false: the run records no vibration field, so no VTK files are written; "
                        "{} not used (set sound.enabled = true for vibration.vtu)", fmt::join(keys, ", "))};
  if (!given("output.vtk_frames")) return {};
  if (c.output.vtk != "animation")
    return {fmt::format("output.vtk = \"{}\" writes no animation: output.vtk_frames is not used", c.output.vtk)};
  if (c.run.domain == "frequency")
    return {"run.domain = \"frequency\" has no velocity histories, so the VTK output is vibration.vtu without "
            "an animation: output.vtk_frames is not used"};
  return {};
}

}  // namespace

double max_height_m(const Profile& profile) {
  double z = 0;
  for (double v : profile.z) z = std::max(z, std::abs(v));
  return z;
}

std::vector<std::string> plausibility_warnings(const Case& c) {
  std::vector<std::string> w;
  const double R = c.vehicle.wheel_radius_m;
  if (R < 0.2 || R > 0.8)
    w.push_back(fmt::format("vehicle.wheel_radius = {:.4g} m is outside the 0.2 .. 0.8 m of railway wheels; is "
                            "that meant (a bare number is in metres)?", R));
  for (std::size_t i = 0; i < c.vehicle.flats.size(); ++i) {
    const double a = c.vehicle.flats[i].angle_rad;
    if (std::abs(a) > 2 * std::numbers::pi)
      w.push_back(fmt::format("vehicle.flats[{}].angle = {:.4g} rad is more than a full turn; a bare number is in "
                              "radians (write \"{:.4g} deg\" for degrees)", i, a, a));
  }
  return w;
}

// Issue 10: with track.lateral = false the lateral keys the user gives are unused (both domains);
// with it, the time domain's lateral supports ignore the per-sleeper overrides and the fishplate's
// lateral bending (the rail ends are free laterally at the gap).
static std::vector<std::string> unused_lateral_warnings(const Case& c) {
  std::vector<std::string> w;
  if (c.track.lateral) {
    if (c.run.domain == "frequency") return w;
    if (!c.track.support_overrides.empty())
      w.push_back("track.support_overrides change the vertical supports only: the time-domain lateral-torsional rail "
                  "has the track.support lateral and rotational pads at every sleeper");
    if (c.track.joint.enabled && c.track.joint.fishplate.enabled)
      w.push_back("track.joint.fishplate is vertical only: the time-domain lateral-torsional rail ends are free "
                  "laterally at the gap (the fishplate's lateral bending is not modelled)");
    return w;
  }
  std::vector<std::string> given;
  for (const char* key :
       {"track.rail.lateral_second_moment", "track.rail.lateral_shear_coefficient",
        "track.rail.torsion_constant", "track.rail.warping_constant", "track.rail.polar_moment",
        "track.rail.shear_centre_height", "track.rail.centroid_height", "track.rail.contact_height",
        "track.support.lateral_pad_stiffness", "track.support.lateral_pad_damping",
        "track.support.rotational_pad_stiffness", "track.support.rotational_pad_damping",
        "track.support.sleeper_lateral", "track.support.lateral_ballast_stiffness",
        "track.support.lateral_ballast_damping", "contact.lateral_offset", "contact.lateral",
        "contact.lateral_stiffness"})
    if (!c.locate(key).text.empty()) given.push_back(key);
  if (!given.empty())
    w.push_back(fmt::format("track.lateral = false (vertical motion only{}): these settings are not used in this run: {}",
                            c.locate("track.lateral").text.empty() ? ", the time domain's default" : "",
                            fmt::join(given, ", ")));
  return w;
}

// The rail model's keys the other one does not use: with the beam, every [waveguide] key (they are
// railnoise waveguide's); with the waveguide, the beam's section properties and the waveguide keys
// the rolling path takes from elsewhere.
static std::vector<std::string> unused_rail_model_warnings(const Case& c) {
  std::vector<std::string> given;
  if (c.run.rail_model != "waveguide") {
    for (const auto& [key, where] : c.sources)
      if (key.rfind("waveguide.", 0) == 0) given.push_back(key);
    if (given.empty()) return {};
    return {fmt::format("the [waveguide] settings are used by railnoise waveguide and by run.rail_model = \"waveguide\" "
                        "only; this run's rail is the beam, so these are not used: {}", fmt::join(given, ", "))};
  }
  for (const char* key :
       {"waveguide.f_min", "waveguide.frequencies_per_band", "waveguide.receptance_point", "waveguide.load_position",
        "track.rail.area", "track.rail.second_moment", "track.rail.shear_coefficient",
        "track.rail.lateral_second_moment", "track.rail.lateral_shear_coefficient", "track.rail.torsion_constant",
        "track.rail.warping_constant", "track.rail.polar_moment", "track.rail.shear_centre_height",
        "track.rail.centroid_height", "track.rail.contact_height", "track.support.lateral_pad_stiffness",
        "track.support.lateral_pad_damping", "track.support.rotational_pad_stiffness",
        "track.support.rotational_pad_damping", "track.support.sleeper_lateral", "track.support.lateral_ballast_stiffness",
        "track.support.lateral_ballast_damping"})
    if (!c.locate(key).text.empty()) given.push_back(key);
  if (given.empty()) return {};
  return {fmt::format("run.rail_model = \"waveguide\" takes the rail from the section polygon and the SAFE model (bands "
                      "of the rolling path, its own contact patch, load positions averaged over a bay, lateral supports "
                      "as waveguide.lateral_stiffness_ratio times the vertical): these settings are not used: {}",
                      fmt::join(given, ", "))};
}

static std::vector<std::string> unused_input_warnings_of_domain(const Case& c);

std::vector<std::string> unused_input_warnings(const Case& c) {
  std::vector<std::string> w = unused_input_warnings_of_domain(c);
  for (auto& x : unused_rail_model_warnings(c)) w.push_back(std::move(x));
  return w;
}

static std::vector<std::string> unused_input_warnings_of_domain(const Case& c) {
  auto given = [&](const char* key) { return !c.locate(key).text.empty(); };
  std::vector<std::string> unused;
  if (c.run.domain == "frequency") {
    // The frequency-domain model is analytic (docs/frequency.md): no time stepping, no FE mesh
    // physics (the mesh only places the field points), roughness as spectra, not as profiles.
    for (const char* key : {"run.scheme", "run.time_step", "output.sample_every", "track.element_length",
                            "track.elements_per_wavelength", "track.mass_matrix", "track.roughness_csv",
                            "vehicle.wheel_roughness_csv", "track.roughness_seed", "track.roughness_f_min",
                            "output.time_history_format", "output.spectrum_window"})
      if (given(key)) unused.push_back(key);
    if (!c.output.probes.empty()) unused.push_back("output.probes");
    if (!c.track.support_overrides.empty()) unused.push_back("track.support_overrides");
    if (c.sound.compare_without_flats) unused.push_back("sound.compare_without_flats");
    if (c.train.enabled) unused.push_back("train (the pass-by is assembled from time-domain wheel revolutions)");
    std::vector<std::string> w = unused_train_warnings(c);
    for (auto& v : unused_vtk_warnings(c)) w.push_back(std::move(v));
    for (auto& x : unused_auralisation_warnings(c)) w.push_back(std::move(x));
    for (auto& x : unused_lateral_warnings(c)) w.push_back(std::move(x));
    if (!unused.empty())
      w.push_back(fmt::format("run.domain = \"frequency\" ignores these settings of the time-domain engine: {}",
                              fmt::join(unused, ", ")));
    return w;
  }
  std::vector<std::string> w = unused_train_warnings(c);
  for (auto& v : unused_vtk_warnings(c)) w.push_back(std::move(v));
  for (auto& x : unused_auralisation_warnings(c)) w.push_back(std::move(x));
  if (given("run.threads") && c.run.speeds_m_per_s.empty())
    w.push_back("run.threads is used by a speed study (run.speeds) only: this run is a single one, on one thread");
  if (!c.vehicle.wheel_modes.empty())
    w.push_back("vehicle.wheel_modes is used by the frequency-domain model only: the time-domain wheel is a rigid "
                "mass, so these modes are ignored in this run");
  for (auto& x : unused_lateral_warnings(c)) w.push_back(std::move(x));
  return w;
}

// run.threads: a whole number (the reader checks the range); check finds it before the study starts.
void check_threads(const Case& c, std::vector<Diagnostic>& p) {
  if (c.run.threads && std::floor(*c.run.threads) != *c.run.threads)
    p.push_back(at_key(c, "run.threads", "must be a whole number of threads (1 or more) or \"auto\""));
}

// run.rail_model = "waveguide": the frequency-domain path on ballasted track, on a supported rail.
void check_rail_model(const Case& c, std::vector<Diagnostic>& p) {
  if (c.run.rail_model != "waveguide") return;
  if (c.run.domain != "frequency")
    p.push_back(at_key(c, "run.rail_model", "the waveguide rail is a model of the frequency-domain rolling path: it needs "
                                            "run.domain = \"frequency\" (the time-domain engine's rail is its FE beam)"));
  else if (c.track.type == "slab")
    p.push_back(at_key(c, "run.rail_model", "the waveguide rail is supported by the ballasted track's pads, sleepers and "
                                            "ballast (waveguide.support continuous or discrete), not yet by a slab: use "
                                            "run.rail_model = \"beam\" for slab track"));
  else if (c.waveguide.support == "free")
    p.push_back(at_key(c, "waveguide.support", "the rolling path needs a supported rail: \"continuous\" or \"discrete\" "
                                               "(\"free\" is for railnoise waveguide's dispersion of the free rail)"));
}

std::vector<Diagnostic> validate_case(const Case& c) {
  std::vector<Diagnostic> p;
  check_rail_model(c, p);
  check_threads(c, p);
  check_joint(c, p);
  check_vehicle(c, p);
  check_probes(c, p);
  check_sizes(c, p);
  check_positions(c, p);
  check_rail_section_polygon(c, p);
  check_custom_rail_widths(c, p);
  check_files(c, p);
  check_train(c, p);
  return p;
}

}  // namespace railnoise::pipeline
