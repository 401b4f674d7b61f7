// SPDX-License-Identifier: GPL-3.0-or-later
// The case: every input of a railnoise run, typed and in SI units. Defaults are the member
// initialisers. The models own their options structs (track/, vehicle/, contact/, acoustics/
// options.hpp); the case composes them, and config::visit() is the single list of the fields of
// each struct (see schema.hpp). Only config/ and pipeline/ know the Case.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "railnoise/acoustics/options.hpp"
#include "railnoise/config/schema.hpp"
#include "railnoise/contact/options.hpp"
#include "railnoise/core/error.hpp"
#include "railnoise/track/options.hpp"
#include "railnoise/vehicle/options.hpp"

namespace railnoise::config {

// The models' options, composed here (and named in config:: for the code that reads cases).
using acoustics::ReceiverOptions;
using acoustics::SoundOptions;
using acoustics::TrainOptions;
using contact::ContactOptions;
using track::FishplateOptions;
using track::JointOptions;
using track::RailOptions;
using track::SlabOptions;
using track::SupportOptions;
using track::SupportOverride;
using track::TrackOptions;
using vehicle::FlatOptions;
using vehicle::VehicleOptions;
using vehicle::WheelModeOptions;

struct RunOptions {
  double speed_m_per_s = 100.0 / 3.6;
  double start_position_m = -1.2;   // x of the first wheel at t = 0 (joint / track centre at x = 0)
  double travel_distance_m = 2.4;   // distance the vehicle rolls during the run
  double max_frequency_Hz = 10e3;   // highest frequency the run must resolve
  std::optional<double> time_step_s;          // auto: from max_frequency (and stability)
  std::optional<double> track_extension_m;    // auto: from the track decay rate
  std::string scheme = "auto";                // auto | newmark | central_difference
  std::optional<double> threads;              // speed study: points at a time; auto (nullopt): the cores
  std::vector<double> speeds_m_per_s;         // speed study: one run per speed (empty: run.speed only)
  std::string domain = "time";                // time | frequency (rolling noise from roughness)
  std::string rail_model = "beam";            // frequency domain: beam | waveguide (docs/frequency.md §8)
  std::string max_memory = "auto";            // memory budget ("8 GiB"); auto: half the machine's
};

struct ProbeOptions {
  std::string name;
  std::string type = "rail";  // rail | sleeper | wheel | fishplate
  double x_m = 0.0;           // rail / fishplate probes
  int sleeper = 0;            // sleeper probes: index k
  int wheel = 1;              // wheel probes: 1-based
};

struct OutputOptions {
  std::string directory;  // default results/<case name>
  int sample_every = 1;   // write every n-th time step to time_history.csv
  std::string time_history_format = "csv";  // csv | npy (folder time_history/) | both
  // Time domain: window of the periodograms behind spectra.csv and the vibration field (sound).
  // auto: hann for rolling noise (no flats, no joint), rectangular where the record has impacts.
  std::string spectrum_window = "auto";     // auto | rectangular | hann
  std::string vtk = "animation";  // animation | bands | none: the VTK files for ParaView (docs/vtk.md)
  int vtk_frames = 50;            // frames of the animation (vibration.pvd)
  std::vector<ProbeOptions> probes;
  bool report = true;     // report.html (docs/report.md)
  bool passby_wav = true;                  // the auralisation: passby.wav per receiver (docs/auralisation.md)
  double passby_wav_duration_s = 10;       // frequency domain: length of the stationary noise
};

struct FrfOptions {
  double f_min_Hz = 10;
  double f_max_Hz = 5000;
  double f_step_Hz = 10;
  std::vector<double> points_m;  // auto (empty): above the sleeper after the joint/centre, and mid-span
  // The hammer test's own track (not the run's mesh, extension or absorbing zones).
  std::string ends = "auto";  // auto (= non_reflecting) | non_reflecting | absorbing | free
  std::optional<double> element_length_m;  // auto: bending wavelength at f_max / elements_per_wavelength
  double elements_per_wavelength = 12;
  std::optional<double> track_extension_m;  // auto: from the end treatment
  bool decay_rate = true;                   // decay_rate.csv (EN 15461)
  int decay_points_per_band = 8;
};

// railnoise waveguide: the SAFE (waveguide FE) model of the rail section (docs/waveguide.md).
struct WaveguideOptions {
  double f_min_Hz = 50;
  double f_max_Hz = 10e3;
  int frequencies_per_band = 3;             // frequencies in each third-octave band (EN 15461 band averages)
  std::string support = "continuous";       // continuous | discrete | free
  double max_element_size_m = 0.02;
  double elements_per_wavelength = 6;       // quadratic elements per shear wavelength at f_max
  double elements_through_thickness = 2;    // across the web and the foot tip
  double load_width_m = 0.02;               // head load/response patch (square)
  std::string receptance_point = "head";    // head | section_mean
  double lateral_stiffness_ratio = 0.1;     // lateral / vertical pad stiffness (assumed)
  double pad_length_m = 0.15;               // discrete supports: pad length along the rail
  std::string load_position = "mid_span";   // discrete supports: mid_span | above_sleeper
  double mode_frequency_factor = 3;         // Ritz basis: cross-section modes below this times f_max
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
  WaveguideOptions waveguide;
  SoundOptions sound;
  TrainOptions train;
  std::string source_file;  // the case file ("" for the built-in case)
  std::map<std::string, SourceLocation> sources;  // dotted key -> where it was set

  // Location of a dotted key for a message (file + line if the user set it).
  SourceLocation locate(const std::string& dotted_key) const;
};

// The models report input errors by dotted key only (they do not know the case file). This adds
// the file, line and column where the key (or, if the user did not set it, the nearest key of the
// same table) was written, and the value as written.
InputError with_locations(const Case& c, const InputError& e);

// The one list of fields of each options struct (case.cpp): reading, validation, echo and docs.
void visit(FieldVisitor& v, RunOptions& o);
void visit(FieldVisitor& v, RailOptions& o);
void visit(FieldVisitor& v, SupportOptions& o);
void visit(FieldVisitor& v, SupportOverride& o);
void visit(FieldVisitor& v, FishplateOptions& o);
void visit(FieldVisitor& v, JointOptions& o);
void visit(FieldVisitor& v, SlabOptions& o);
void visit(FieldVisitor& v, TrackOptions& o);
void visit(FieldVisitor& v, FlatOptions& o);
void visit(FieldVisitor& v, WheelModeOptions& o);
void visit(FieldVisitor& v, VehicleOptions& o);
void visit(FieldVisitor& v, ContactOptions& o);
void visit(FieldVisitor& v, ProbeOptions& o);
void visit(FieldVisitor& v, OutputOptions& o);
void visit(FieldVisitor& v, FrfOptions& o);
void visit(FieldVisitor& v, WaveguideOptions& o);
void visit(FieldVisitor& v, ReceiverOptions& o);
void visit(FieldVisitor& v, SoundOptions& o);
void visit(FieldVisitor& v, TrainOptions& o);
void visit(FieldVisitor& v, Case& o);

}  // namespace railnoise::config
