// SPDX-License-Identifier: GPL-3.0-or-later
// The points of a study: each is the base case with overrides ("key=value", as --set takes them).
//   grid             every combination of the varied keys' values (the first key slowest)
//   zip              the i-th value of every key
//   latin_hypercube  `samples` points; each key's range cut into `samples` equal strata (equal in
//                    lg x for log_uniform), one point per stratum, strata paired at random
//                    (McKay, Beckman & Conover 1979), a uniform position within each stratum
//   random           `samples` independent uniform (or log-uniform) draws
// A Monte-Carlo repeats every point for each seed (the seed varies fastest). The random numbers
// come from std::mt19937_64 seeded with sampling.seed and are turned into doubles by this code
// (not by a standard distribution, whose output the C++ standard leaves to the library), so a
// study gives the same points on every platform.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "railnoise/sweep/study.hpp"

namespace railnoise::sweep {

struct Assignment {
  std::string key;
  Value value;
};

struct Point {
  std::size_t index = 0;             // 0-based, in study order
  std::string id;                    // "point_0001"
  std::vector<Assignment> inputs;    // the varied keys (and the Monte-Carlo seed), in study order
  std::optional<std::int64_t> seed;  // Monte-Carlo realisation's seed
  // The point's overrides: the study's [set], then its inputs.
  std::vector<std::string> overrides(const Study& s) const;
  // "vehicle.flats[0].length = 20 mm, track.roughness_seed = 3"
  std::string describe() const;
};

std::vector<Point> make_points(const Study& s);

// The folder name of point i (0-based): point_0001 ... (at least 4 digits).
std::string point_id(std::size_t index);

}  // namespace railnoise::sweep
