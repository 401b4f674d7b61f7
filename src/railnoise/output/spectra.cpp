// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/output/spectra.hpp"

#include <fmt/format.h>

#include <algorithm>

#include <cmath>

#include "railnoise/core/error.hpp"
#include "railnoise/signal/fft.hpp"

namespace railnoise::output {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

double db(double ms, double ref) { return ms > 0 ? 10.0 * std::log10(ms / (ref * ref)) : -kInf; }

std::string num(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{:.10g}", v);
}
nlohmann::json json_num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
}  // namespace

double LevelReferences::of(signal::Quantity q) const {
  switch (q) {
    case signal::Quantity::pressure: return pressure;
    case signal::Quantity::velocity: return velocity;
    case signal::Quantity::acceleration: return acceleration;
    case signal::Quantity::force: return force;
  }
  return 1.0;
}

std::string quantity_unit(signal::Quantity q) {
  switch (q) {
    case signal::Quantity::pressure: return "Pa";
    case signal::Quantity::velocity: return "m_per_s";
    case signal::Quantity::acceleration: return "m_per_s2";
    case signal::Quantity::force: return "N";
  }
  return "";
}

std::string quantity_unit_squared(signal::Quantity q) {
  switch (q) {
    case signal::Quantity::pressure: return "Pa2";
    case signal::Quantity::velocity: return "m2_per_s2";
    case signal::Quantity::acceleration: return "m2_per_s4";
    case signal::Quantity::force: return "N2";
  }
  return "";
}

std::string quantity_name(signal::Quantity q) {
  switch (q) {
    case signal::Quantity::pressure: return "pressure";
    case signal::Quantity::velocity: return "velocity";
    case signal::Quantity::acceleration: return "acceleration";
    case signal::Quantity::force: return "force";
  }
  return "";
}

std::string reference_label(signal::Quantity q, double reference) {
  const LevelReferences defaults;
  std::string value = fmt::format("{:g}", reference);
  if (reference == defaults.of(q)) {
    switch (q) {
      case signal::Quantity::pressure: value = "20e-6"; break;
      case signal::Quantity::velocity: value = "1e-9"; break;
      case signal::Quantity::acceleration: value = "1e-6"; break;
      case signal::Quantity::force: value = "1"; break;
    }
  }
  return value + "_" + quantity_unit(q);
}

std::string weighting_letter(signal::Weighting w) {
  switch (w) {
    case signal::Weighting::A: return "A";
    case signal::Weighting::C: return "C";
    case signal::Weighting::Z: return "";
  }
  return "";
}

std::string SignalBands::column_name(signal::Weighting w) const {
  return fmt::format("level_dB{}_re_{}[{}]", weighting_letter(w), reference_label(quantity, reference), name);
}

signal::BandSet valid_bands(signal::BandKind kind, double f_lo, double f_hi, double fs, bool strict_nyquist) {
  signal::BandSet out;
  out.kind = kind;
  const double nyquist = 0.5 * fs;
  if (!(f_lo > 0) || !(f_hi >= f_lo)) return out;
  for (const auto& b : signal::make_band_set(kind, f_lo, f_hi).bands) {
    if (b.centre < f_lo || b.centre > f_hi) continue;
    if (strict_nyquist ? !(b.upper < nyquist) : !(b.upper <= nyquist)) continue;
    out.bands.push_back(b);
  }
  return out;
}

BandTable compute_band_table(const std::vector<BandSignal>& signals, double fs, const BandTableOptions& o) {
  BandTable t;
  t.method = o.method;
  t.window = o.window;
  t.weighting = o.weighting;
  t.references = o.references;
  t.sampling_rate = fs;
  t.f_hi_source = o.f_hi_source;
  t.time_span = o.time_span;
  RAILNOISE_ASSERT(fs > 0, "band table needs a positive sampling rate");
  t.samples = signals.empty() ? 0 : signals.front().x.size();
  for (const auto& s : signals)
    RAILNOISE_ASSERT(s.x.size() == t.samples, "band table signals must have the same length");
  t.duration_s = static_cast<double>(t.samples) / fs;
  t.f_lo = o.f_lo > 0 ? o.f_lo : (t.duration_s > 0 ? 2.0 / t.duration_s : 0.0);
  t.f_hi = o.f_hi > 0 ? std::min(o.f_hi, 0.5 * fs) : 0.5 * fs;
  if (o.f_hi > 0.5 * fs) t.f_hi_source = "fs/2";
  if (t.samples >= 2) t.bands = valid_bands(o.kind, t.f_lo, t.f_hi, fs, o.method == BandMethod::filter_bank);
  else t.bands.kind = o.kind;

  const std::vector<double> centres = t.bands.centres();
  std::vector<double> weights_db(t.bands.size(), 0.0);
  for (std::size_t i = 0; i < t.bands.size(); ++i) weights_db[i] = signal::weighting_db(o.weighting, centres[i]);

  std::unique_ptr<signal::FilterBank> bank;
  if (o.method == BandMethod::filter_bank && !t.bands.bands.empty())
    bank = std::make_unique<signal::FilterBank>(t.bands, fs);

  for (const auto& s : signals) {
    SignalBands sb;
    sb.name = s.name;
    sb.quantity = s.quantity;
    sb.reference = o.references.of(s.quantity);
    if (t.samples == 0) {
      t.signals.push_back(sb);
      continue;
    }
    sb.mean_square = signal::mean_square(s.x);
    if (!t.bands.bands.empty()) {
      if (bank) {
        sb.mean_squares = bank->mean_squares(s.x);
      } else {
        const signal::Spectrum psd = signal::power_spectral_density(s.x, fs, o.window);
        sb.mean_squares = signal::band_mean_squares_from_psd(psd, t.bands);
        // Parseval accounting: the parts of the periodogram outside the written bands.
        signal::BandSet outside;
        signal::Band below, above;
        below.lower = 0;
        below.upper = t.bands.bands.front().lower;
        above.lower = t.bands.bands.back().upper;
        above.upper = 0.5 * fs;
        outside.bands = {below, above};
        const auto rest = signal::band_mean_squares_from_psd(psd, outside);
        sb.mean_square_below = rest[0];
        sb.mean_square_above = rest[1];
      }
    }
    double sum = 0;
    for (std::size_t i = 0; i < sb.mean_squares.size(); ++i) {
      const double weighted = sb.mean_squares[i] * std::pow(10.0, weights_db[i] / 10.0);
      sb.levels_db.push_back(db(weighted, sb.reference));
      sum += weighted;
    }
    sb.band_sum_db = db(sum, sb.reference);
    t.signals.push_back(std::move(sb));
  }
  return t;
}

std::string method_description(const BandTable& t) {
  const std::string kind = t.bands.kind == signal::BandKind::octave ? "octave" : "third-octave";
  std::string m;
  if (t.method == BandMethod::fft)
    m = fmt::format("{} band levels (IEC 61260-1, base 10, exact band edges, nominal labels) by the FFT/PSD "
                    "method: one {} of {} ({} samples, T = {:.6g} s, "
                    "resolution 1/T = {:.6g} Hz) integrated between the exact band edges with partial-bin "
                    "redistribution",
                    kind,
                    t.window == signal::Window::hann
                        ? "Hann-window periodogram (power-corrected: a stationary signal's mean square is kept; no "
                          "leakage of the low-frequency motion into the high bands)"
                        : "rectangular-window periodogram (Parseval-exact)",
                    t.time_span, t.samples, t.duration_s, t.duration_s > 0 ? 1.0 / t.duration_s : 0.0);
  else
    m = fmt::format("{} band levels (IEC 61260-1, base 10, nominal labels) by the multirate 6th/8th-order "
                    "Butterworth filter bank (class-1 mask), mean square over {} ({} samples, T = {:.6g} s), "
                    "filters starting at rest",
                    kind, t.time_span, t.samples, t.duration_s);
  if (t.weighting != signal::Weighting::Z)
    m += fmt::format("; {}-weighting (IEC 61672-1) added at each band's exact mid-frequency", weighting_letter(t.weighting));
  return m;
}

std::string band_table_csv(const BandTable& t, const std::string& title) {
  std::string out;
  fmt::format_to(std::back_inserter(out), "# {}\n", title);
  fmt::format_to(std::back_inserter(out), "# {}\n", method_description(t));
  fmt::format_to(std::back_inserter(out),
                 "# sampling rate {:.10g} Hz; valid range {:.6g} Hz (2/T) to {:.6g} Hz ({}): bands whose exact "
                 "mid-frequency lies in it and whose upper edge is below fs/2 are written, the others dropped\n",
                 t.sampling_rate, t.f_lo, t.f_hi, t.f_hi_source);
  fmt::format_to(std::back_inserter(out),
                 "# levels in dB{}: force re {:g} N, velocity re {:g} m/s, acceleration re {:g} m/s^2, pressure re "
                 "{:g} Pa; -inf: zero power\n",
                 t.weighting == signal::Weighting::Z ? "" : " (" + weighting_letter(t.weighting) + "-weighted)",
                 t.references.force, t.references.velocity, t.references.acceleration, t.references.pressure);
  if (t.bands.bands.empty()) out += "# no band lies in the valid range: the record is too short\n";
  out += "band_nominal_Hz,band_centre_Hz,lower_Hz,upper_Hz";
  for (const auto& s : t.signals) {
    out += ',';
    out += s.column_name(t.weighting);
  }
  out += '\n';
  for (std::size_t i = 0; i < t.bands.size(); ++i) {
    const auto& b = t.bands.bands[i];
    fmt::format_to(std::back_inserter(out), "{},{:.10g},{:.10g},{:.10g}", b.label, b.centre, b.lower, b.upper);
    for (const auto& s : t.signals) {
      const double l = s.levels_db[i];
      out += ',';
      out += std::isfinite(l) ? fmt::format("{:.4f}", l) : num(l);
    }
    out += '\n';
  }
  return out;
}

nlohmann::json band_table_json(const BandTable& t) {
  using nlohmann::json;
  json j;
  j["kind"] = t.bands.kind == signal::BandKind::octave ? "octave" : "third-octave";
  j["method"] = method_description(t);
  j["window"] = t.method == BandMethod::fft ? json(signal::window_name(t.window)) : json(nullptr);
  j["time_span"] = t.time_span;
  j["weighting"] = t.weighting == signal::Weighting::Z ? "Z" : weighting_letter(t.weighting);
  j["sampling_rate_Hz"] = t.sampling_rate;
  j["samples"] = t.samples;
  j["duration_s"] = t.duration_s;
  j["valid_range_Hz"] = {t.f_lo, t.f_hi};
  j["valid_range_limits"] = {"2/T", t.f_hi_source};
  json nominal = json::array(), centre = json::array(), lower = json::array(), upper = json::array();
  for (const auto& b : t.bands.bands) {
    nominal.push_back(b.nominal);
    centre.push_back(b.centre);
    lower.push_back(b.lower);
    upper.push_back(b.upper);
  }
  j["bands_Hz"] = nominal;
  j["band_centre_Hz"] = centre;
  j["lower_Hz"] = lower;
  j["upper_Hz"] = upper;
  j["reference"] = {{"force_N", t.references.force},
                    {"velocity_m_per_s", t.references.velocity},
                    {"acceleration_m_per_s2", t.references.acceleration},
                    {"pressure_Pa", t.references.pressure}};
  json signals = json::object(), overall = json::object(), quantity = json::object(), parseval = json::object();
  for (const auto& s : t.signals) {
    json levels = json::array();
    for (double l : s.levels_db) levels.push_back(json_num(l));
    signals[s.name] = levels;
    overall[s.name] = json_num(s.band_sum_db);
    quantity[s.name] = quantity_name(s.quantity);
    parseval[s.name] = {{"mean_square", s.mean_square},
                        {"below_bands", json_num(s.mean_square_below)},
                        {"above_bands", json_num(s.mean_square_above)},
                        {"unit", quantity_unit_squared(s.quantity)}};
  }
  j["signals"] = signals;
  j["overall_dB"] = overall;
  j["overall_note"] = "energetic sum of the written bands (the dynamic part in the valid range)";
  j["quantity"] = quantity;
  j["parseval"] = parseval;
  return j;
}

std::vector<BandSignal> run_band_signals(const dynamics::InteractionResult& r) {
  using signal::Quantity;
  std::vector<BandSignal> s;
  for (const auto& w : r.wheels) {
    s.push_back({fmt::format("contact_force_N[{}]", w.name), Quantity::force, w.force_N});
    s.push_back({fmt::format("wheel_velocity_m_per_s[{}]", w.name), Quantity::velocity, w.wheel.v});
    s.push_back({fmt::format("wheel_acceleration_m_per_s2[{}]", w.name), Quantity::acceleration, w.wheel.a});
    s.push_back({fmt::format("rail_velocity_m_per_s[{}]", w.name), Quantity::velocity, w.rail.v});
    s.push_back({fmt::format("rail_acceleration_m_per_s2[{}]", w.name), Quantity::acceleration, w.rail.a});
  }
  // The lateral-torsional rail (issue 10), when coupled; a free lateral contact (no lateral force,
  // the wheel still laterally) has no lateral force or wheel axial signal to write.
  const auto nonzero = [](const std::vector<double>& v) {
    return std::any_of(v.begin(), v.end(), [](double x) { return x != 0.0; });
  };
  for (std::size_t w = 0; w < r.lateral_force_N.size(); ++w) {
    const auto& name = r.wheels[w].name;
    if (nonzero(r.lateral_force_N[w]))
      s.push_back({fmt::format("lateral_contact_force_N[{}]", name), Quantity::force, r.lateral_force_N[w]});
    s.push_back({fmt::format("rail_lateral_velocity_m_per_s[{}]", name), Quantity::velocity, r.rail_lateral_v[w]});
    if (w < r.field.wheel_axial_v.size() && nonzero(r.field.wheel_axial_v[w]))
      s.push_back({fmt::format("wheel_axial_velocity_m_per_s[{}]", name), Quantity::velocity, r.field.wheel_axial_v[w]});
  }
  for (std::size_t k = 0; k < r.probes.size(); ++k) {
    s.push_back({fmt::format("velocity_m_per_s[{}]", r.probe_names[k]), Quantity::velocity, r.probes[k].v});
    s.push_back({fmt::format("acceleration_m_per_s2[{}]", r.probe_names[k]), Quantity::acceleration, r.probes[k].a});
  }
  return s;
}

BandTable run_band_table(const dynamics::InteractionResult& r, double max_frequency_Hz, signal::Window window) {
  BandTableOptions o;
  o.window = window;
  o.f_hi = max_frequency_Hz;
  o.f_hi_source = "run.max_frequency";
  o.time_span = "the whole run";
  const double fs = 1.0 / (r.dt_s * static_cast<double>(std::max(1, r.record_every)));
  return compute_band_table(run_band_signals(r), fs, o);
}

std::string spectra_csv(const dynamics::InteractionResult& r, double max_frequency_Hz, const std::string& case_name) {
  return spectra_csv(run_band_table(r, max_frequency_Hz), case_name);
}

std::string spectra_csv(const BandTable& run_table, const std::string& case_name) {
  return band_table_csv(run_table,
                        fmt::format("railnoise spectra of case {}: contact force, wheel and rail at each contact, "
                                    "probes (signal names as in time_history.csv)",
                                    case_name));
}

nlohmann::json spectra_json(const dynamics::InteractionResult& r, double max_frequency_Hz, signal::Window window) {
  return band_table_json(run_band_table(r, max_frequency_Hz, window));
}

}  // namespace railnoise::output
