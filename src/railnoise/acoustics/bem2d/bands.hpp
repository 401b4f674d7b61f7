// railnoise — wheel/rail noise prediction.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Radiation efficiency of a cross-section per third-octave band, with an in-memory cache and an
// optional on-disk CSV cache. Band n has the exact IEC 61260-1 base-10 centre 1000 * 10^(n/10) Hz
// and edges centre * 10^(+-1/20). The band value is the arithmetic mean of sigma at
// `points_per_band` frequencies, the log-centres of equal log-width slices of the band
// (3 points: centre * 10^(-1/30), centre, centre * 10^(1/30)). See docs/bem2d.md.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "railnoise/acoustics/bem2d/geometry.hpp"
#include "railnoise/acoustics/bem2d/solver.hpp"

namespace railnoise::acoustics::bem2d {

double third_octave_centre(int band);  // 1000 * 10^(band/10) [Hz]
// Indices of the bands whose nominal centre lies in [f_lo, f_hi] (e.g. 100 Hz .. 10 kHz -> -10..10).
std::vector<int> third_octave_bands(double f_lo, double f_hi);
// The frequencies at which a band is evaluated.
std::vector<double> band_frequencies(int band, int points_per_band);

struct BandOptions {
  int points_per_band = 3;  // 1: centre only; 3 to 5 recommended
  MeshOptions mesh;         // the mesh of each band is made for its highest evaluation frequency
  SolverOptions solver;     // fluid, ground, formulation, threads
  std::string cache_dir;    // folder for the CSV cache files; "" : memory cache only
  bool use_cache = true;
  std::function<void(double)> progress;  // fraction of the solving work done, after each band
};

struct BandEfficiency {
  Motion motion = Motion::vertical;
  std::vector<int> bands;
  std::vector<double> centre;                // [Hz]
  std::vector<double> sigma;                 // W' / (rho c P <v_n^2>)  (TWINS-type)
  std::vector<double> sigma_unit_amplitude;  // W' / (rho c P |U|^2 / 2), |U| = 1 m/s
  std::vector<int> elements;                 // elements of the mesh used for each band
};

// sigma per band for each requested motion (one factorisation per frequency serves all motions).
std::vector<BandEfficiency> band_radiation_efficiency(const Polygon& section, const std::vector<Motion>& motions,
                                                      const std::vector<int>& bands, const BandOptions& options = {});
BandEfficiency band_radiation_efficiency(const Polygon& section, Motion motion, const std::vector<int>& bands,
                                         const BandOptions& options = {});

struct BandCacheStats {
  int memory_hits = 0;
  int disk_hits = 0;
  int computed = 0;  // (motion, band set) entries solved
};
BandCacheStats band_cache_stats();
void clear_band_cache();  // the in-memory cache and the statistics (files are left alone)

// The cache key (also written into the CSV file) and the file name used for it.
std::string band_cache_key(const Polygon& section, Motion motion, const std::vector<int>& bands,
                           const BandOptions& options);
std::string band_cache_file(const std::string& key);

}  // namespace railnoise::acoustics::bem2d
