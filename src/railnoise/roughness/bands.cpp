// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/roughness/bands.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "railnoise/core/csv.hpp"
#include "railnoise/core/error.hpp"
#include "railnoise/roughness/detail.hpp"
#include "railnoise/signal/bands.hpp"

namespace railnoise::roughness {

namespace {
// Wavelength band k is signal third-octave band x = k − 30 with Hz read as m⁻¹ (1/λ).
signal::Band wavenumber_band(int k) { return signal::make_band(signal::BandKind::third_octave, k - 30); }
}  // namespace

double band_centre_wavelength(int k) { return 1.0 / wavenumber_band(k).centre; }

double band_nominal_wavelength(int k) {
  // λ_k = 10^(−k/10) m is itself on the R10 grid: the centre of signal band −k − 30, read in m.
  return signal::nominal_frequency(signal::BandKind::third_octave, -k - 30);
}

double band_lower_omega(int k) { return 2 * std::numbers::pi * wavenumber_band(k).lower; }
double band_upper_omega(int k) { return 2 * std::numbers::pi * wavenumber_band(k).upper; }

int band_for_wavelength(double wavelength, const std::string& key) {
  if (!std::isfinite(wavelength) || !(wavelength > 0))
    detail::input_error(key, fmt::format("{} m", wavelength),
                        "a wavelength must be a finite number > 0 (m)");
  const double tenths = -10.0 * std::log10(wavelength);
  const int k = static_cast<int>(std::lround(tenths));
  const double to_exact = std::abs(tenths - k);
  const double to_nominal = std::abs(std::log10(wavelength / band_nominal_wavelength(k))) * 10.0;
  if (std::min(to_exact, to_nominal) > 0.1)
    detail::input_error(key, fmt::format("{} m", wavelength),
                        fmt::format("is not a one-third-octave band centre wavelength (nearest: {:g} m,"
                                    " exact 10^(-{}/10) m)",
                                    band_nominal_wavelength(k), k));
  return k;
}

double BandLevels::mean_square(std::size_t i) const {
  return std::pow(10.0, level_dB[i] / 10.0) * reference_roughness * reference_roughness;
}

double BandLevels::level_of(int k) const {
  for (std::size_t i = 0; i < band.size(); ++i)
    if (band[i] == k) return level_dB[i];
  return std::numeric_limits<double>::quiet_NaN();
}

BandLevels iso3095_limit(bool cnossos_extension) {
  // ISO 3095:2013 Fig. 2, 40 cm (k = 4) … 0.315 cm (k = 25), dB re 1 µm.
  static const double iso[] = {17.1, 15.0, 13.0, 11.0, 9.0,  7.0,  4.9,  2.9,  0.9,   -1.1,  -3.2,
                               -5.0, -5.6, -6.2, -6.8, -7.4, -8.0, -8.6, -9.2, -9.8, -10.4, -11.0};
  // CNOSSOS-EU Table G-1b column E below 3.15 mm: 2.5, 2, 1.6, 1.25, 1, 0.8 mm (k = 26 … 31).
  static const double cnossos_short[] = {-11.6, -12.2, -12.8, -13.4, -14.0, -14.0};
  BandLevels out;
  if (cnossos_extension) {
    out.name = "CNOSSOS-EU G-1b E (ISO 3095:2013 limit, extended)";
    for (int k = -3; k < 4; ++k) {  // 2000 mm … 500 mm: 17.1 dB flat
      out.band.push_back(k);
      out.level_dB.push_back(17.1);
    }
  } else {
    out.name = "ISO 3095:2013 rail roughness limit";
  }
  for (int i = 0; i < 22; ++i) {
    out.band.push_back(4 + i);
    out.level_dB.push_back(iso[i]);
  }
  if (cnossos_extension)
    for (int i = 0; i < 6; ++i) {
      out.band.push_back(26 + i);
      out.level_dB.push_back(cnossos_short[i]);
    }
  return out;
}

BandLevels read_band_levels_csv(const std::string& path, const std::string& key) {
  CsvTable t;
  try {
    t = read_csv(path);
  } catch (const InputError& e) {
    auto ds = e.diagnostics();
    for (auto& d : ds) {
      if (d.key.empty()) d.key = key;
      d.rule += " (a roughness table needs a header `wavelength_mm,level_dB` or "
                "`wavelength_m,level_dB` and one row per band)";
    }
    throw InputError(ds);
  }
  const int c_mm = t.column_index("wavelength_mm");
  const int c_m = t.column_index("wavelength_m");
  const int c_l = t.column_index("level_dB");
  if ((c_mm < 0) == (c_m < 0))
    detail::input_error(key, "", c_mm < 0 ? "the table has neither a `wavelength_mm` nor a `wavelength_m` column"
                                          : "the table has both `wavelength_mm` and `wavelength_m`; keep one",
                        path, 1);
  if (c_l < 0) detail::input_error(key, "", "the table has no `level_dB` column", path, 1);
  const auto& wl = t.columns[static_cast<std::size_t>(c_mm >= 0 ? c_mm : c_m)];
  const double scale = c_mm >= 0 ? 1e-3 : 1.0;
  const char* unit = c_mm >= 0 ? "mm" : "m";
  std::vector<std::pair<int, double>> rows;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const double lambda = wl[r] * scale;
    int k = 0;
    try {
      k = band_for_wavelength(lambda, key);
    } catch (const InputError&) {
      detail::input_error(key, fmt::format("{} {} (data row {})", wl[r], unit, r + 1),
                          lambda > 0 ? "is not a one-third-octave band centre wavelength (e.g. 31.5, 25, 20 mm)"
                                     : "a wavelength must be > 0",
                          path);
    }
    for (const auto& [kk, v] : rows)
      if (kk == k)
        detail::input_error(key, fmt::format("{} {} (data row {})", wl[r], unit, r + 1),
                            "this band is given twice", path);
    rows.emplace_back(k, t.columns[static_cast<std::size_t>(c_l)][r]);
  }
  std::sort(rows.begin(), rows.end());
  BandLevels out;
  out.name = path;
  for (const auto& [k, v] : rows) {
    out.band.push_back(k);
    out.level_dB.push_back(v);
  }
  return out;
}

BandLevels combine(const BandLevels& a, const BandLevels& b) {
  BandLevels out;
  out.name = a.name + " + " + b.name;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double lb = b.level_of(a.band[i]);
    if (std::isnan(lb)) continue;
    out.band.push_back(a.band[i]);
    out.level_dB.push_back(10.0 * std::log10(std::pow(10.0, a.level_dB[i] / 10.0) + std::pow(10.0, lb / 10.0)));
  }
  if (out.band.empty())
    detail::input_error("roughness", out.name, "the two band tables share no wavelength band");
  return out;
}

}  // namespace railnoise::roughness
