// SPDX-License-Identifier: GPL-3.0-or-later
// railnoise waveguide CASE: the SAFE model of the case's rail section (docs/waveguide.md): dispersion,
// point and transfer receptances (vertical and lateral), the EN 15461 decay rate per third-octave
// band, from 50 Hz (waveguide.f_min) to 10 kHz (waveguide.f_max).
#pragma once

#include <string>
#include <vector>

#include "railnoise/config/case.hpp"
#include "railnoise/waveguide/response.hpp"

namespace railnoise::pipeline {

struct WaveguideDispersionRow {
  double f_Hz;
  std::string wave;
  waveguide::cplx kappa;  // rad/m
  double decay_dB_per_m;
};

struct WaveguideBandDecay {
  double nominal_Hz;  // ISO 266 label
  double centre_Hz;   // exact mid-band frequency
  double vertical_dB_per_m, lateral_dB_per_m;
};

struct WaveguideRun {
  config::Case resolved;
  waveguide::SectionMesh mesh;
  int full_dofs = 0, reduced_dofs = 0;
  std::vector<double> x_m;  // response positions (EN 15461 grid, from the load)
  std::vector<waveguide::FrequencyResponse> responses;  // one per frequency
  std::vector<WaveguideDispersionRow> dispersion;
  std::vector<WaveguideBandDecay> decay;
  std::vector<std::string> warnings;
  std::string note;  // validity note
  waveguide::Point head_point, side_point;
  double wall_time_s = 0.0;
};

WaveguideRun run_waveguide(const config::Case& c);

// The pieces both the command and the rolling path's waveguide rail (waveguide_rail.hpp) build from
// the case: the section polygon (sound.rail_section_y/z, else the built-in track.rail.section), the
// support, and the mesh, material, full matrices and reduction options.
waveguide::Polygon waveguide_case_polygon(const config::Case& c);
waveguide::SupportModel waveguide_support_model(const config::Case& c);
struct WaveguideModel {
  waveguide::SectionMesh mesh;
  waveguide::Material material;
  waveguide::SafeMatrices full;
  waveguide::ReductionOptions reduction;
};
WaveguideModel waveguide_section_model(const config::Case& c);
std::string waveguide_directory(const config::Case& c, const std::string& out_option = "");
// dispersion.csv, waveguide_receptance.csv, waveguide_decay_rate.csv, waveguide.json (mesh, validity),
// case.resolved.toml. Returns the file names.
std::vector<std::string> write_waveguide(const WaveguideRun& run, const std::string& dir);

// `per_band` frequencies in the third-octave band of exact centre f_c: the midpoints of equal
// logarithmic parts of the band (the bands: those containing f_min .. f_max, signal/bands.hpp).
std::vector<double> waveguide_band_frequencies(double centre_Hz, int per_band);

}  // namespace railnoise::pipeline
