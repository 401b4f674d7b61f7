// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/analysis/options.hpp"

#include "railnoise/config/units.hpp"
#include "railnoise/core/error.hpp"

namespace railnoise::analysis {

AnalyzeOptions parse_options(const AnalyzeTextOptions& t, const std::string& prefix) {
  auto bad = [&](const char* key, const std::string& value, const std::string& rule) {
    throw InputError(Diagnostic{"", 0, 0, prefix + key, value, rule});
  };
  AnalyzeOptions o;
  o.columns = t.columns;
  if (!t.quantity.empty()) {
    o.quantity = parse_quantity(t.quantity);
    if (!o.quantity) bad("quantity", t.quantity, "must be acceleration, velocity, pressure or force");
  }
  if (t.bands == "third-octave") o.bands = signal::BandKind::third_octave;
  else if (t.bands == "octave") o.bands = signal::BandKind::octave;
  else bad("bands", t.bands, "must be third-octave or octave");
  if (t.weighting == "A" || t.weighting == "a") o.weighting = signal::Weighting::A;
  else if (t.weighting == "C" || t.weighting == "c") o.weighting = signal::Weighting::C;
  else if (t.weighting == "Z" || t.weighting == "z") o.weighting = signal::Weighting::Z;
  else bad("weighting", t.weighting, "must be A, C or Z");
  if (t.method == "fft") o.method = output::BandMethod::fft;
  else if (t.method == "filter-bank") o.method = output::BandMethod::filter_bank;
  else bad("method", t.method, "must be fft or filter-bank");
  if (!t.lowpass.empty()) {
    std::string err;
    const auto f = units::parse_as(t.lowpass, units::kFrequency, &err);
    if (!f) bad("lowpass", t.lowpass, err);
    if (!(*f > 0)) bad("lowpass", t.lowpass, "must be > 0 Hz");
    o.lowpass_Hz = *f;
  }
  o.wavelet = t.wavelet;
  o.calibration = t.calibration;
  return o;
}

}  // namespace railnoise::analysis
