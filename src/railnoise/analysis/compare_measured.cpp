// SPDX-License-Identifier: GPL-3.0-or-later
// The measured FRF and spectrum tables of `railnoise compare` (compare_inputs.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <set>

#include "railnoise/analysis/compare_inputs.hpp"
#include "railnoise/analysis/input_rules.hpp"
#include "railnoise/core/csv.hpp"
#include "railnoise/core/error.hpp"

namespace railnoise::analysis::compare_detail {

namespace {

using detail::fail;

using detail::lower;

// Lower-case name without a unit suffix ("H_re [m/s2/N]" → "h_re").
std::string bare(const std::string& name) {
  std::string n = lower(name);
  const auto bracket = n.find_first_of("[(");
  if (bracket != std::string::npos && bracket > 0) n = n.substr(0, bracket);
  while (!n.empty() && n.back() == ' ') n.pop_back();
  return n;
}

bool is_phase(const std::string& name) { return bare(name).find("phase") != std::string::npos; }

// "x_re" / "x_real" / "re" / "real" → the stems of its imaginary partner ("x_im", "x_imag", ...).
std::vector<std::string> imaginary_partners(const std::string& name) {
  const std::string n = bare(name);
  for (const char* suffix : {"_real", "_re", "real", "re"})
    if (n.ends_with(suffix) && (n.size() == std::strlen(suffix) || std::string(suffix).starts_with("_"))) {
      const std::string stem = n.substr(0, n.size() - std::strlen(suffix));
      const std::string sep = std::string(suffix).starts_with("_") ? "_" : "";
      return {stem + sep + "im", stem + sep + "imag"};
    }
  return {};
}

bool is_imaginary(const std::string& name) {
  const std::string n = bare(name);
  return n == "im" || n == "imag" || n.ends_with("_im") || n.ends_with("_imag");
}

int find_bare(const CsvTable& t, const std::vector<std::string>& bare_names) {
  for (std::size_t c = 0; c < t.names.size(); ++c)
    for (const auto& b : bare_names)
      if (bare(t.names[c]) == b) return static_cast<int>(c);
  return -1;
}

int frequency_column(const CsvTable& t) {
  return find_bare(t, {"f", "f_hz", "freq", "freq_hz", "frequency", "frequency_hz"});
}

void check_frequencies(const CsvTable& t, std::size_t fc) {
  const auto& f = t.columns[fc];
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (!(f[i] > 0)) fail(t.path, fmt::format("data row {}: the frequency must be > 0 Hz", i + 1), t.names[fc], fmt::format("{:g}", f[i]));
    if (i > 0 && !(f[i] > f[i - 1]))
      fail(t.path, fmt::format("data row {}: the frequencies must increase (previous {:g} Hz)", i + 1, f[i - 1]),
           t.names[fc], fmt::format("{:g}", f[i]));
  }
}

// |H| of column c (with its imaginary partner, or from dB).
std::vector<double> magnitude_of(const CsvTable& t, std::size_t c) {
  const auto partners = imaginary_partners(t.names[c]);
  std::vector<double> out(t.rows());
  if (!partners.empty()) {
    const int im = find_bare(t, partners);
    if (im < 0)
      fail(t.path, fmt::format("is a real part but its imaginary part ({}) is missing", fmt::join(partners, " or ")),
           "--column", t.names[c]);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = std::hypot(t.columns[c][i], t.columns[static_cast<std::size_t>(im)][i]);
    return out;
  }
  const bool in_db = bare(t.names[c]).find("db") != std::string::npos;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double v = t.columns[c][i];
    if (!in_db && v < 0)
      fail(t.path, fmt::format("data row {}: a magnitude must be >= 0 (give real and imaginary parts as NAME_re "
                               "and NAME_im, or a level in dB with \"dB\" in the name)", i + 1),
           t.names[c], fmt::format("{:g}", v));
    out[i] = in_db ? std::pow(10.0, v / 20.0) : v;  // 20 lg(|H| / 1 unit)
  }
  return out;
}

std::optional<FrfQuantity> parse_frf_quantity(const std::string& path, const std::string& q) {
  if (q.empty()) return std::nullopt;
  for (auto k : {FrfQuantity::inertance, FrfQuantity::mobility, FrfQuantity::receptance})
    if (lower(q) == frf_quantity_name(k)) return k;
  fail(path, "an FRF is inertance, mobility or receptance", "--quantity", q);
}

std::size_t named_column(const CsvTable& t, const std::string& name) {
  const int c = t.column_index(name);
  if (c < 0) fail(t.path, fmt::format("unknown column; the columns are: {}", fmt::join(t.names, ", ")), "--column", name);
  return static_cast<std::size_t>(c);
}

}  // namespace

MeasuredFrfs read_measured_frf(const std::string& path, const std::vector<std::string>& columns,
                               const std::string& quantity) {
  const CsvTable t = read_csv(path);
  const int fci = frequency_column(t);
  if (fci < 0)
    fail(path, fmt::format("has no frequency column (f, f_Hz, freq, frequency or frequency_Hz; its columns: {})",
                           fmt::join(t.names, ", ")));
  const auto fc = static_cast<std::size_t>(fci);
  check_frequencies(t, fc);
  const auto forced = parse_frf_quantity(path, quantity);
  MeasuredFrfs out;
  std::vector<std::size_t> chosen;
  std::set<std::size_t> used = {fc};
  if (!columns.empty()) {
    for (const auto& name : columns) {
      const std::size_t c = named_column(t, name);
      if (c == fc) fail(path, "is the frequency column, not an FRF", "--column", name);
      if (is_imaginary(name)) fail(path, "is an imaginary part: give its real part (NAME_re)", "--column", name);
      if (!forced && !frf_quantity_from_name(name))
        fail(path, "cannot tell inertance, mobility or receptance from the column's name: give --quantity", "--column", name);
      chosen.push_back(c);
    }
  } else {
    for (std::size_t c = 0; c < t.names.size(); ++c)
      if (c != fc && !is_imaginary(t.names[c]) && !is_phase(t.names[c]) &&
          (forced || frf_quantity_from_name(t.names[c])))
        chosen.push_back(c);
    if (chosen.empty())
      fail(path, fmt::format("no column is named as an inertance, mobility or receptance ({}): give --column and "
                             "--quantity", fmt::join(t.names, ", ")));
  }
  for (std::size_t c : chosen) {
    out.curves.push_back({t.names[c], forced ? *forced : *frf_quantity_from_name(t.names[c]), t.columns[fc], magnitude_of(t, c)});
    used.insert(c);
    const int im = imaginary_partners(t.names[c]).empty() ? -1 : find_bare(t, imaginary_partners(t.names[c]));
    if (im >= 0) used.insert(static_cast<std::size_t>(im));
  }
  for (std::size_t c = 0; c < t.names.size(); ++c)
    if (!used.count(c)) out.left_out.push_back(t.names[c]);
  return out;
}

namespace {

// The third-octave band of a nominal or exact centre frequency; InputError if f is neither.
int third_octave_band_of(const CsvTable& t, std::size_t col, std::size_t row) {
  const double f = t.columns[col][row];
  if (!(f > 0)) fail(t.path, fmt::format("data row {}: a band frequency must be > 0 Hz", row + 1), t.names[col], fmt::format("{:g}", f));
  const int x = signal::band_index_containing(signal::BandKind::third_octave, f);
  const signal::Band b = signal::make_band(signal::BandKind::third_octave, x);
  // ISO 266 nominal values lie within 3 % of the exact centres (e.g. 31.5 vs 31.62 Hz).
  if (std::abs(f / b.centre - 1) > 0.03)
    fail(t.path, fmt::format("data row {}: {:g} Hz is not a third-octave band centre (nearest {} Hz): give "
                             "one-third-octave band levels (IEC 61260-1)", row + 1, f, b.label),
         t.names[col], fmt::format("{:g}", f));
  return x;
}

bool name_says_a_weighted(const std::string& name) {
  const std::string n = bare(name);
  return n.find("dba") != std::string::npos || n.starts_with("lpa") || n.starts_with("laeq") ||
         n.find("_lpa") != std::string::npos || n.find("_laeq") != std::string::npos;
}

}  // namespace

MeasuredSpectra read_measured_spectrum(const std::string& path, const std::vector<std::string>& columns) {
  const CsvTable t = read_csv(path);
  const int bci = find_bare(t, {"band", "band_hz", "band_nominal_hz", "band_centre_hz", "band_center_hz"});
  if (bci < 0) fail(path, fmt::format("has no band column (band_nominal_Hz, band_centre_Hz, band_Hz or band; its "
                                      "columns: {})", fmt::join(t.names, ", ")));
  const auto bc = static_cast<std::size_t>(bci);
  std::vector<int> bands;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    bands.push_back(third_octave_band_of(t, bc, r));
    if (std::find(bands.begin(), bands.end() - 1, bands.back()) != bands.end() - 1)
      fail(path, fmt::format("data row {}: the band appears twice", r + 1), t.names[bc], fmt::format("{:g}", t.columns[bc][r]));
  }
  std::vector<std::size_t> chosen;
  for (const auto& name : columns) chosen.push_back(named_column(t, name));
  MeasuredSpectra out;
  for (std::size_t c = 0; c < t.names.size(); ++c) {
    const bool is_level = bare(t.names[c]).find("db") != std::string::npos || bare(t.names[c]).starts_with("l");
    if (columns.empty() && c != bc && is_level) chosen.push_back(c);
    else if (c != bc && std::find(chosen.begin(), chosen.end(), c) == chosen.end()) out.left_out.push_back(t.names[c]);
  }
  if (chosen.empty())
    fail(path, fmt::format("no level column (a name with dB, or starting with L: Lp_dB, LpA_dBA, ...; its columns: "
                           "{}): give --column", fmt::join(t.names, ", ")));
  for (std::size_t c : chosen) {
    if (c == bc) fail(path, "is the band column, not a level", "--column", t.names[c]);
    out.spectra.push_back({t.names[c], name_says_a_weighted(t.names[c]), bands, t.columns[c]});
  }
  return out;
}

}  // namespace railnoise::analysis::compare_detail
