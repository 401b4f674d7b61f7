// railnoise — wheel/rail noise prediction.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/acoustics/bem2d/bands.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include <fmt/format.h>

#include "railnoise/core/error.hpp"

namespace railnoise::acoustics::bem2d {

namespace {

std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h = 1469598103934665603ULL) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ULL;
  }
  return h;
}

std::uint64_t polygon_hash(const Polygon& p) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const Point& q : p) {
    h = fnv1a(&q.y, sizeof(double), h);
    h = fnv1a(&q.z, sizeof(double), h);
  }
  return h;
}

const char* ground_name(GroundType t) {
  switch (t) {
    case GroundType::none: return "none";
    case GroundType::rigid: return "rigid";
    case GroundType::pressure_release: return "soft";
  }
  return "?";
}

const char* formulation_name(Formulation f) {
  switch (f) {
    case Formulation::chief: return "chief";
    case Formulation::burton_miller: return "bm";
    case Formulation::cbie: return "cbie";
  }
  return "?";
}

struct Entry {
  std::vector<double> centre, sigma, sigma_u;
  std::vector<int> elements;
};

std::mutex g_mutex;
std::map<std::string, Entry> g_cache;
BandCacheStats g_stats;

// Radiation efficiencies of a rail section stay of order one (about 1.2 at most near ka = 1);
// 10 leaves room for any section while catching corrupted values.
bool plausible_efficiency(double sigma) { return std::isfinite(sigma) && sigma >= 0.0 && sigma <= 10.0; }

bool read_cache_file(const std::string& path, const std::string& key, std::size_t nbands, Entry& e) {
  std::ifstream in(path);
  if (!in) return false;
  std::string line;
  if (!std::getline(in, line) || line.rfind("# railnoise bem2d", 0) != 0) return false;
  if (!std::getline(in, line) || line != "# key: " + key) return false;
  if (!std::getline(in, line)) return false;  // header
  Entry out;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream ss(line);
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (cells.size() != 5) return false;
    try {
      out.centre.push_back(std::stod(cells[1]));
      out.sigma.push_back(std::stod(cells[2]));
      out.sigma_u.push_back(std::stod(cells[3]));
      out.elements.push_back(std::stoi(cells[4]));
    } catch (const std::exception&) {
      return false;
    }
  }
  if (out.sigma.size() != nbands) return false;
  // A cache file is data from disk: values no BEM solution can give mean a damaged or edited file,
  // which is then recomputed (and rewritten) rather than used.
  for (std::size_t b = 0; b < nbands; ++b)
    if (!plausible_efficiency(out.sigma[b]) || !plausible_efficiency(out.sigma_u[b]) || out.elements[b] <= 0 ||
        !(out.centre[b] > 0) || !std::isfinite(out.centre[b]))
      return false;
  e = std::move(out);
  return true;
}

void write_cache_file(const std::string& dir, const std::string& name, const std::string& key,
                      const std::vector<int>& bands, const Entry& e) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::filesystem::path path = std::filesystem::path(dir) / name;
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) return;  // a cache that cannot be written is not an error
    out << "# railnoise bem2d radiation efficiency cache\n# key: " << key << "\n";
    out << "band,centre_hz,sigma,sigma_unit_amplitude,elements\n";
    for (std::size_t b = 0; b < bands.size(); ++b) {
      out << fmt::format("{},{:.17g},{:.17g},{:.17g},{}\n", bands[b], e.centre[b], e.sigma[b], e.sigma_u[b],
                         e.elements[b]);
    }
  }
  std::filesystem::rename(tmp, path, ec);
}

BandEfficiency to_result(Motion m, const std::vector<int>& bands, const Entry& e) {
  BandEfficiency r;
  r.motion = m;
  r.bands = bands;
  r.centre = e.centre;
  r.sigma = e.sigma;
  r.sigma_unit_amplitude = e.sigma_u;
  r.elements = e.elements;
  return r;
}

}  // namespace

double third_octave_centre(int band) { return 1000.0 * std::pow(10.0, band / 10.0); }

std::vector<int> third_octave_bands(double f_lo, double f_hi) {
  std::vector<int> out;
  for (int n = -40; n <= 30; ++n) {
    const double fc = third_octave_centre(n);
    if (fc >= f_lo * std::pow(10.0, -0.05) && fc <= f_hi * std::pow(10.0, 0.05)) out.push_back(n);
  }
  return out;
}

std::vector<double> band_frequencies(int band, int points) {
  std::vector<double> f;
  const double fc = third_octave_centre(band);
  for (int m = 0; m < points; ++m) f.push_back(fc * std::pow(10.0, ((m + 0.5) / points - 0.5) / 10.0));
  return f;
}

std::string band_cache_key(const Polygon& section, Motion motion, const std::vector<int>& bands,
                           const BandOptions& o) {
  const Polygon p = validate_polygon(section);
  std::string b;
  for (int n : bands) b += fmt::format("{}{}", b.empty() ? "" : " ", n);
  const SolverOptions& s = o.solver;
  const MeshOptions& m = o.mesh;
  return fmt::format(
      "bem2d-v1;section={:016x};ground={}@{:.17g};motion={};bands={};ppb={};epw={:.17g};maxlen={:.17g};"
      "minel={};corner={}/{:.17g};rho={:.17g};c={:.17g};form={};cpl={:.17g};chief={}",
      polygon_hash(p), ground_name(s.ground.type), s.ground.type == GroundType::none ? 0.0 : s.ground.z,
      motion_name(motion), b, o.points_per_band, m.elements_per_wavelength, m.max_element_length,
      m.min_elements, m.corner_levels, m.corner_angle_deg, s.fluid.density, s.fluid.sound_speed,
      formulation_name(s.formulation), s.coupling,
      s.chief_locations.empty() ? fmt::format("{}", s.chief_points) : "user");
}

std::string band_cache_file(const std::string& key) {
  return fmt::format("bem2d_{:016x}.csv", fnv1a(key.data(), key.size()));
}

BandCacheStats band_cache_stats() {
  std::lock_guard<std::mutex> lock(g_mutex);
  return g_stats;
}

void clear_band_cache() {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_cache.clear();
  g_stats = {};
}

namespace {

// sigma per band of the motions todo[t] (those in no cache), one factorisation per frequency.
std::vector<Entry> solve_bands(const Polygon& poly, const std::vector<Motion>& motions,
                               const std::vector<std::size_t>& todo, const std::vector<int>& bands,
                               const BandOptions& o) {
  std::vector<Entry> entries(todo.size());
  // The work of a band grows as its element count cubed (dense factorisation): progress by it.
  MeshOptions mo = o.mesh;
  mo.sound_speed = o.solver.fluid.sound_speed;
  std::vector<Mesh> meshes;
  double work_total = 0, work_done = 0;
  for (int band : bands) {
    meshes.push_back(make_mesh(poly, band_frequencies(band, o.points_per_band).back(), mo));
    work_total += std::pow(static_cast<double>(meshes.back().elements.size()), 3);
  }
  for (std::size_t bi = 0; bi < bands.size(); ++bi) {
    const int band = bands[bi];
    const std::vector<double> freqs = band_frequencies(band, o.points_per_band);
    const Mesh& mesh = meshes[bi];
    std::vector<double> s(todo.size(), 0.0), su(todo.size(), 0.0);
    for (double f : freqs) {
      const Solver solver(mesh, f, o.solver);
      for (std::size_t t = 0; t < todo.size(); ++t) {
        const Solution sol = solver.solve(motions[todo[t]]);
        s[t] += sol.sigma / freqs.size();
        su[t] += sol.sigma_unit_amplitude / freqs.size();
      }
    }
    for (std::size_t t = 0; t < todo.size(); ++t) {
      entries[t].centre.push_back(third_octave_centre(band));
      entries[t].sigma.push_back(s[t]);
      entries[t].sigma_u.push_back(su[t]);
      entries[t].elements.push_back(static_cast<int>(mesh.elements.size()));
    }
    work_done += std::pow(static_cast<double>(mesh.elements.size()), 3);
    if (o.progress) o.progress(work_done / work_total);
  }
  return entries;
}

}  // namespace

std::vector<BandEfficiency> band_radiation_efficiency(const Polygon& section, const std::vector<Motion>& motions,
                                                      const std::vector<int>& bands, const BandOptions& o) {
  const Polygon poly = validate_polygon(section);
  if (o.points_per_band < 1 || o.points_per_band > 20) {
    throw_input_error("bem2d.points_per_band", fmt::format("{}", o.points_per_band), "must be in 1..20");
  }
  if (bands.empty()) throw_input_error("bem2d.bands", "none", "give at least one band");
  std::vector<BandEfficiency> results(motions.size());
  std::vector<std::string> keys(motions.size());
  std::vector<std::size_t> todo;
  for (std::size_t m = 0; m < motions.size(); ++m) {
    keys[m] = band_cache_key(poly, motions[m], bands, o);
    bool found = false;
    if (o.use_cache) {
      std::lock_guard<std::mutex> lock(g_mutex);
      auto it = g_cache.find(keys[m]);
      if (it != g_cache.end()) {
        results[m] = to_result(motions[m], bands, it->second);
        ++g_stats.memory_hits;
        found = true;
      }
    }
    if (!found && o.use_cache && !o.cache_dir.empty()) {
      Entry e;
      const std::string path = (std::filesystem::path(o.cache_dir) / band_cache_file(keys[m])).string();
      if (read_cache_file(path, keys[m], bands.size(), e)) {
        results[m] = to_result(motions[m], bands, e);
        std::lock_guard<std::mutex> lock(g_mutex);
        g_cache[keys[m]] = e;
        ++g_stats.disk_hits;
        found = true;
      }
    }
    if (!found) todo.push_back(m);
  }
  if (todo.empty()) return results;

  const std::vector<Entry> entries = solve_bands(poly, motions, todo, bands, o);
  for (std::size_t t = 0; t < todo.size(); ++t) {
    const std::size_t m = todo[t];
    results[m] = to_result(motions[m], bands, entries[t]);
    if (o.use_cache) {
      std::lock_guard<std::mutex> lock(g_mutex);
      g_cache[keys[m]] = entries[t];
      ++g_stats.computed;
    } else {
      std::lock_guard<std::mutex> lock(g_mutex);
      ++g_stats.computed;
    }
    if (o.use_cache && !o.cache_dir.empty()) write_cache_file(o.cache_dir, band_cache_file(keys[m]), keys[m], bands, entries[t]);
  }
  return results;
}

BandEfficiency band_radiation_efficiency(const Polygon& section, Motion motion, const std::vector<int>& bands,
                                         const BandOptions& options) {
  return band_radiation_efficiency(section, std::vector<Motion>{motion}, bands, options).front();
}

}  // namespace railnoise::acoustics::bem2d
