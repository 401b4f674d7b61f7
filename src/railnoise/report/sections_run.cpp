// SPDX-License-Identifier: GPL-3.0-or-later
// The report of a run's folder: the case, the histories (raw and low-passed), the wavelet map of
// the contact force, the band spectra, the sound per receiver with its components, the pass-by.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "railnoise/report/history.hpp"
#include "railnoise/report/sections.hpp"
#include "railnoise/report/vega.hpp"
#include "railnoise/signal/filters.hpp"
#include "railnoise/signal/wavelet.hpp"

namespace railnoise::report {
namespace {

using json = nlohmann::json;

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string row_value(const json& j, const char* key, const std::string& unit = "", double scale = 1) {
  if (!j.contains(key) || j[key].is_null()) return "";
  if (j[key].is_number()) return fmt_number(j[key].get<double>() * scale) + (unit.empty() ? "" : " " + unit);
  return escape_html(j[key].is_string() ? j[key].get<std::string>() : j[key].dump());
}

Section case_section(const std::string& dir, const json& summary) {
  Section s{"case", "Case", "", {}};
  const json run = summary.value("run", json::object());
  const json track = summary.value("track", json::object());
  std::vector<std::vector<std::string>> rows = {
      {"case", escape_html(summary.value("case", ""))},
      {"domain", row_value(run, "domain")},
      {"speed", row_value(run, "speed_m_per_s", "km/h", 3.6)},
      {"scheme", row_value(run, "scheme_choice").empty() ? row_value(run, "scheme") : row_value(run, "scheme_choice")},
      {"time step", row_value(run, "dt_s", "µs", 1e6)},
      {"steps", row_value(run, "steps")},
      {"simulated time", row_value(run, "simulated_time_s", "s")},
      {"highest frequency resolved", row_value(run, "max_frequency_Hz", "Hz")},
      {"track elements", row_value(track, "elements")},
      {"element length", row_value(track, "element_length_max_m", "m")},
      {"bending wavelength at the highest frequency", row_value(track, "bending_wavelength_at_max_frequency_m", "m")},
      {"wall time", row_value(run, "wall_time_s", "s")}};
  std::erase_if(rows, [](const auto& r) { return r[1].empty(); });
  s.html += html_table({"input or resolved choice", "value"}, rows);
  if (summary.contains("sound") && summary["sound"].contains("receivers")) {
    std::vector<std::vector<std::string>> receivers;
    for (const auto& r : summary["sound"]["receivers"]) {
      auto level = [&](const char* key) { return r.contains(key) && r[key].is_number() ? fmt_number(r[key].get<double>(), 3) : std::string(); };
      receivers.push_back({escape_html(r.value("receiver", "")), escape_html(r.value("model", "")), level("LAeq_dB"),
                           level("LAFmax_dB")});
    }
    s.html += "<p>Sound at the receivers (whole run):</p>" +
              html_table({"receiver", "model", "L<sub>Aeq</sub> (dB(A))", "L<sub>AFmax</sub> (dB(A))"}, receivers);
  }
  if (summary.contains("wheels")) {
    std::vector<std::vector<std::string>> wheels;
    for (const auto& w : summary["wheels"])
      wheels.push_back({escape_html(w.value("name", "")), row_value(w, "static_contact_force_N", "kN", 1e-3),
                        row_value(w, "peak_contact_force_N", "kN", 1e-3), row_value(w, "min_contact_force_N", "kN", 1e-3),
                        row_value(w, "t_at_peak_s", "s"), row_value(w, "contact_loss_duration_s", "s")});
    s.html += "<p>Contact forces:</p>" + html_table({"wheel", "static", "peak", "minimum", "time of the peak", "loss of contact"}, wheels);
  }
  if (summary.contains("validity") && summary["validity"].contains("note"))
    s.html += "<p class=\"caption\">Validity: " + escape_html(summary["validity"]["note"].get<std::string>()) + "</p>";
  if (exists(dir + "/case.resolved.toml"))
    s.html += "<details><summary>The resolved case (case.resolved.toml: every key, with the choices made)</summary><pre>" +
              escape_html(text_of(dir + "/case.resolved.toml")) + "</pre></details>\n";
  return s;
}

// Columns of the history whose name starts with `prefix` (one per wheel or probe).
std::vector<std::string> columns_with(const Histories& h, const std::string& prefix) {
  std::vector<std::string> out;
  for (const auto& n : h.names)
    if (n.rfind(prefix, 0) == 0) out.push_back(n);
  return out;
}

std::string bracketed(const std::string& column) {
  const auto a = column.find('['), b = column.rfind(']');
  return a == std::string::npos || b == std::string::npos ? column : column.substr(a + 1, b - a - 1);
}

void add_decimated(json& values, const std::vector<double>& t, const std::vector<double>& v, double scale,
                   const std::string& series, std::size_t buckets) {
  const Decimated d = min_max_decimate(t, v, buckets);
  for (std::size_t i = 0; i < d.t.size(); ++i)
    values.push_back({{"x", significant(d.t[i], 7)}, {"y", number_or_null(d.v[i] * scale)}, {"s", series}});
}

// One plot of the columns with `prefix`: raw (min/max per bucket) and low-passed.
std::optional<Plot> history_plot(const Histories& h, const std::string& prefix, const std::string& id,
                                 const std::string& title, const Axis& y, double scale, const ReportOptions& o) {
  const auto cols = columns_with(h, prefix);
  if (cols.empty()) return std::nullopt;
  const double fs = h.sampling_rate_Hz();
  const bool lowpass = fs > 0 && o.lowpass_Hz > 0 && o.lowpass_Hz < 0.45 * fs;
  json values = json::array();
  for (const auto& c : cols) {
    const auto& v = h.columns.at(c);
    add_decimated(values, h.t_s, v, scale, bracketed(c) + " raw", o.buckets);
    if (lowpass) {
      const auto filtered = signal::lowpass_zero_phase(v, fs, o.lowpass_Hz);
      add_decimated(values, h.t_s, filtered, scale, fmt::format("{} low-pass {:g} Hz", bracketed(c), o.lowpass_Hz),
                    o.buckets);
    }
  }
  std::string caption = fmt::format(
      "{} samples at {:.0f} Hz, drawn as the minimum and maximum of each of {} equal runs of samples (every peak "
      "kept).",
      h.t_s.size(), fs, o.buckets);
  if (lowpass)
    caption += fmt::format(" Low-passed: zero-phase Butterworth at {:g} Hz (order 4 forward and backward, −6.02 dB at "
                           "the cut-off), as railnoise analyze --lowpass.",
                           o.lowpass_Hz);
  LineOptions lo;
  lo.series_title = "signal";
  return Plot{id, title, caption, line_chart(std::move(values), {"time (s)"}, y, lo), lowpass};
}

// The Morlet wavelet power of the first wheel's contact force, in dB re 1 N², with its cone of influence.
std::optional<Plot> wavelet_plot(const Histories& h, double max_frequency_Hz) {
  const auto cols = columns_with(h, "contact_force_N[");
  const double fs = h.sampling_rate_Hz();
  if (cols.empty() || fs <= 0 || h.t_s.size() < 64) return std::nullopt;
  const double duration = static_cast<double>(h.t_s.size()) / fs;
  signal::WaveletOptions w;
  w.f_lo = std::max(20.0, 4.0 / duration);
  w.f_hi = std::min(0.45 * fs, max_frequency_Hz > 0 ? max_frequency_Hz : 5000.0);
  w.scales = 48;
  if (w.f_hi <= 2 * w.f_lo) return std::nullopt;
  // The map needs no more than 4 f_hi: the force is low-passed at 1.2 f_hi and every q-th sample
  // kept (aliases reach the map's band only from above 3 f_hi, 64 dB down), which keeps the map's
  // memory (scales × samples) small for a long run.
  const std::size_t q = std::max<std::size_t>(1, static_cast<std::size_t>(std::floor(fs / (4 * w.f_hi))));
  std::vector<double> force = h.columns.at(cols.front());
  if (q > 1) {
    const auto filtered = signal::lowpass_zero_phase(force, fs, 1.2 * w.f_hi);
    force.clear();
    for (std::size_t i = 0; i < filtered.size(); i += q) force.push_back(filtered[i]);
  }
  const double rate = fs / static_cast<double>(q);
  const signal::WaveletMap map = signal::morlet_wavelet_power(force, rate, w);
  const std::size_t n = map.time.size(), columns = std::min<std::size_t>(n, 160);
  HeatmapCells cells;
  json coi = json::array();
  const double ratio = std::sqrt(map.frequency[1] / map.frequency[0]);
  cells.cell_width = static_cast<double>(n) / static_cast<double>(columns) / rate;
  cells.cell_ratio = ratio * ratio;
  for (std::size_t c = 0; c < columns; ++c) {
    const std::size_t first = c * n / columns, last = (c + 1) * n / columns;
    const double t0 = h.t_s.front() + static_cast<double>(first) / rate;
    for (std::size_t k = 0; k < map.frequency.size(); ++k) {
      double sum = 0;
      for (std::size_t i = first; i < last; ++i) sum += map.power(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(i));
      const double mean = sum / static_cast<double>(last - first);
      cells.values.push_back({{"x", significant(t0, 6)}, {"y", significant(map.frequency[k] / ratio, 5)},
                              {"z", mean > 0 ? std::round(10 * 10 * std::log10(mean)) / 10 : -300.0}});
    }
    const double f_coi = std::clamp(map.coi_frequency[(first + last) / 2], w.f_lo / ratio, w.f_hi * ratio);
    coi.push_back({{"x", significant(t0 + 0.5 * cells.cell_width, 6)}, {"y", significant(f_coi, 5)}});
  }
  std::string caption = fmt::format(
      "Morlet wavelet (ω₀ = 6) power of {}, mean-square normalisation (a sine of amplitude a reads a²/2 on its ridge), "
      "{} log-spaced frequencies {:.0f}–{:.0f} Hz, averaged over {} time columns. Below the dashed line (the cone of "
      "influence) the ends of the record affect the map.",
      cols.front(), map.frequency.size(), w.f_lo, w.f_hi, columns);
  return Plot{"wavelet_contact_force", "Wavelet power map of the contact force", caption,
              heatmap_chart(std::move(cells), std::move(coi), {"time (s)"}, {"frequency (Hz)", true},
                            "power (dB re 1 N²)", "cone of influence")};
}

Section history_section(const std::string& dir, const json& summary, const ReportOptions& o) {
  Section s{"histories", "Time histories", "", {}};
  const auto h = read_histories(dir);
  if (!h) return s;
  s.html = fmt::format("<p>From {} (displacements and forces positive downward).</p>", escape_html(h->source));
  if (auto p = history_plot(*h, "contact_force_N[", "contact_force", "Contact force", {"contact force (kN)"}, 1e-3, o))
    s.plots.push_back(std::move(*p));
  if (auto p = history_plot(*h, "wheel_acceleration_m_per_s2[", "axle_box_acceleration",
                            "Axle-box (wheel centre) acceleration", {"acceleration (m/s²)"}, 1, o))
    s.plots.push_back(std::move(*p));
  if (auto p = history_plot(*h, "rail_acceleration_m_per_s2[", "rail_acceleration",
                            "Rail acceleration under the wheel", {"acceleration (m/s²)"}, 1, o))
    s.plots.push_back(std::move(*p));
  if (auto p = history_plot(*h, "acceleration_m_per_s2[", "probe_acceleration", "Acceleration at the probes",
                            {"acceleration (m/s²)"}, 1, o))
    s.plots.push_back(std::move(*p));
  const double f_max = summary.value("run", json::object()).value("max_frequency_Hz", 0.0);
  if (auto p = wavelet_plot(*h, f_max)) s.plots.push_back(std::move(*p));
  return s;
}

// spectra.csv: one level column per signal, "level_dB_re_<ref>[<signal>]".
Section spectra_section(const std::string& dir) {
  Section s{"spectra", "Third-octave spectra of the signals", "", {}};
  if (!exists(dir + "/spectra.csv")) return s;
  const TextTable t = read_table(dir + "/spectra.csv");
  std::vector<std::pair<std::string, std::string>> series;
  std::vector<std::string> names;
  for (int c : t.columns_starting("level_dB_re_")) {
    const std::string& name = t.names[static_cast<std::size_t>(c)];
    const std::string ref = name.substr(12, name.find('[') - 12);
    names.push_back(fmt::format("{} (dB re {})", bracketed(name), ref));
    series.emplace_back(name, names.back());
  }
  if (series.empty()) return s;
  LineOptions lo;
  lo.points = true;
  lo.series_title = "signal";
  lo.choices = {{"s", "signal", names}};
  s.plots.push_back({"signal_spectra", "Band levels", caption_of(t),
                     line_chart(band_records(t, series), {"band centre frequency (Hz)", true}, {"level (dB)"}, lo)});
  return s;
}

// sound.csv per receiver: the components and the total, A-weighted or linear, for each model.
std::vector<Plot> receiver_plots(const TextTable& t) {
  const int receiver = t.require("receiver"), model = t.require("model"), component = t.require("component");
  const int centre = t.require("band_centre_Hz"), z = t.require("Lp_dB_re_20uPa"), a = t.require("LpA_dBA_re_20uPa");
  std::vector<Plot> plots;
  const auto models = distinct(t, model);
  for (const auto& name : distinct(t, receiver)) {
    json values = json::array();
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      if (t.text(r, receiver) != name) continue;
      for (const auto& [col, w] : {std::pair{a, "A-weighted"}, std::pair{z, "linear (Z)"}})
        values.push_back({{"x", *t.number(r, centre)}, {"y", number_or_null(t.number(r, col).value_or(NAN))},
                          {"s", t.text(r, component)}, {"m", t.text(r, model)}, {"w", w}});
    }
    LineOptions lo;
    lo.points = true;
    lo.series_title = "component";
    lo.choices = {{"w", "weighting", {"A-weighted", "linear (Z)"}, true}, {"m", "model", models}};
    plots.push_back({"sound_" + name, "Sound pressure at " + name, caption_of(t),
                     line_chart(std::move(values), {"band centre frequency (Hz)", true},
                                {"sound pressure level (dB re 20 µPa)"}, lo)});
  }
  return plots;
}

Section sound_section(const std::string& dir) {
  Section s{"sound", "Sound", "", {}};
  if (!exists(dir + "/sound.csv")) return s;
  s.plots = receiver_plots(read_table(dir + "/sound.csv"));
  if (exists(dir + "/sound_power.csv")) {
    const TextTable t = read_table(dir + "/sound_power.csv");
    std::vector<std::pair<std::string, std::string>> series;
    for (int c : t.columns_starting("LW_")) {
      const std::string& n = t.names[static_cast<std::size_t>(c)];
      series.emplace_back(n, n.substr(3, n.size() - 6));
    }
    LineOptions lo;
    lo.points = true;
    lo.series_title = "component";
    s.plots.push_back({"sound_power", "Sound power", caption_of(t),
                       line_chart(band_records(t, series), {"band centre frequency (Hz)", true},
                                  {"sound power level (dB re 1 pW)"}, lo)});
  }
  if (exists(dir + "/radiation_efficiency.csv")) {
    const TextTable t = read_table(dir + "/radiation_efficiency.csv");
    std::vector<std::pair<std::string, std::string>> series;
    for (int c : t.columns_starting("sigma_")) {
      const std::string& n = t.names[static_cast<std::size_t>(c)];
      series.emplace_back(n, n.substr(6));
    }
    LineOptions lo;
    lo.points = true;
    lo.series_title = "radiator";
    s.plots.push_back({"radiation_efficiency", "Radiation efficiency", caption_of(t),
                       line_chart(band_records(t, series), {"band centre frequency (Hz)", true},
                                  {"radiation efficiency σ", true}, lo)});
  }
  if (exists(dir + "/passby_level.csv")) {
    const TextTable t = read_table(dir + "/passby_level.csv");
    const int receiver = t.require("receiver"), time = t.require("t_s"), level = t.require("LpA_dBA_re_20uPa");
    json values = json::array();
    for (std::size_t r = 0; r < t.rows.size(); ++r)
      values.push_back({{"x", *t.number(r, time)}, {"y", number_or_null(t.number(r, level).value_or(NAN))},
                        {"s", t.text(r, receiver)}});
    LineOptions lo;
    lo.series_title = "receiver";
    lo.interpolate = "step";
    if (!values.empty())  // a frequency-domain run has no level history (the file has its header only)
      s.plots.push_back({"level_history", "A-weighted level history of the run", caption_of(t),
                       line_chart(std::move(values), {"time (s)"}, {"L_pA (dB(A) re 20 µPa)"}, lo)});
  }
  return s;
}

Section passby_section(const std::string& dir) {
  Section s{"passby", "Train pass-by (ISO 3095)", "", {}};
  if (!exists(dir + "/passby.csv")) return s;
  const TextTable summary = read_table(dir + "/passby.csv");
  std::vector<std::vector<std::string>> rows;
  const std::vector<std::string> shown = {"receiver", "model", "Tp_s", "LpAeq_Tp_dBA", "TEL_dBA", "LAE_dBA", "LpAFmax_dBA"};
  for (std::size_t r = 0; r < summary.rows.size(); ++r) {
    rows.emplace_back();
    for (const auto& c : shown) rows.back().push_back(escape_html(summary.text(r, summary.require(c))));
  }
  s.html = html_table({"receiver", "model", "T<sub>p</sub> (s)", "L<sub>pAeq,Tp</sub> (dB(A))", "TEL (dB(A))",
                       "L<sub>AE</sub> (dB(A))", "L<sub>pAFmax</sub> (dB(A))"},
                      rows) +
           "<p class=\"caption\">" + escape_html(caption_of(summary)) + "</p>";
  const TextTable h = read_table(dir + "/passby_history.csv");
  const int receiver = h.require("receiver"), model = h.require("model"), time = h.require("t_s");
  json values = json::array();
  for (std::size_t r = 0; r < h.rows.size(); ++r)
    for (const auto& [col, name] : {std::pair{h.require("LpA_dBA"), "L_pA (frame)"}, std::pair{h.require("LpAF_dBA"), "L_pAF (Fast)"}})
      values.push_back({{"x", *h.number(r, time)}, {"y", number_or_null(h.number(r, col).value_or(NAN))},
                        {"s", name}, {"r", h.text(r, receiver)}, {"m", h.text(r, model)}});
  LineOptions lo;
  lo.series_title = "level";
  lo.choices = {{"r", "receiver", distinct(h, receiver)}, {"m", "model", distinct(h, model)}};
  s.plots.push_back({"passby_history", "Pass-by level history", caption_of(h),
                     line_chart(std::move(values), {"time from the front passing the receiver (s)"},
                                {"level (dB(A) re 20 µPa)"}, lo)});
  const TextTable sp = read_table(dir + "/passby_spectra.csv");
  const int sr = sp.require("receiver"), sm = sp.require("model"), sc = sp.require("band_centre_Hz");
  json bands = json::array();
  for (std::size_t r = 0; r < sp.rows.size(); ++r)
    for (const auto& [col, name] : {std::pair{sp.require("LpAeq_Tp_dBA"), "L_pAeq,Tp"}, std::pair{sp.require("TEL_A_dBA"), "TEL"},
                                    std::pair{sp.require("LpAF_at_max_dBA"), "L_pAF at L_pAFmax"}})
      bands.push_back({{"x", *sp.number(r, sc)}, {"y", number_or_null(sp.number(r, col).value_or(NAN))}, {"s", name},
                       {"r", sp.text(r, sr)}, {"m", sp.text(r, sm)}});
  LineOptions bo;
  bo.points = true;
  bo.series_title = "quantity";
  bo.choices = {{"r", "receiver", distinct(sp, sr)}, {"m", "model", distinct(sp, sm)}};
  s.plots.push_back({"passby_spectra", "Pass-by spectra (A-weighted)", caption_of(sp),
                     line_chart(std::move(bands), {"band centre frequency (Hz)", true}, {"level (dB(A) re 20 µPa)"}, bo)});
  return s;
}

Section comparison_section(const std::string& dir) {
  Section s{"flats", "With and without the wheel flats", "", {}};
  if (!exists(dir + "/sound_comparison.csv")) return s;
  const TextTable t = read_table(dir + "/sound_comparison.csv");
  const int receiver = t.require("receiver"), model = t.require("model"), component = t.require("component");
  const int centre = t.require("band_centre_Hz"), with = t.require("LpA_with_dBA"), without = t.require("LpA_without_dBA");
  json values = json::array();
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    for (const auto& [col, name] : {std::pair{with, "with the flats"}, std::pair{without, "without"}})
      values.push_back({{"x", *t.number(r, centre)}, {"y", number_or_null(t.number(r, col).value_or(NAN))},
                        {"s", name}, {"r", t.text(r, receiver)}, {"m", t.text(r, model)}, {"c", t.text(r, component)}});
  LineOptions lo;
  lo.points = true;
  lo.series_title = "wheel";
  lo.choices = {{"r", "receiver", distinct(t, receiver)}, {"m", "model", distinct(t, model)},
                {"c", "component", distinct(t, component)}};
  s.plots.push_back({"flats_comparison", "A-weighted band levels with and without the flats", caption_of(t),
                     line_chart(std::move(values), {"band centre frequency (Hz)", true},
                                {"L_pA (dB(A) re 20 µPa)"}, lo)});
  return s;
}

// summary.json's "frequency" block of a frequency-domain run: band spectra and decay rates.
Section frequency_section(const json& summary) {
  Section s{"frequency", "Frequency-domain results", "", {}};
  if (!summary.contains("frequency")) return s;
  const json& f = summary["frequency"];
  std::vector<double> centres;
  for (const auto& b : f.at("bands_Hz")) {
    const double nominal = std::stod(b.get<std::string>());
    centres.push_back(std::pow(10.0, std::round(10 * std::log10(nominal)) / 10));  // exact base-10 centre
  }
  auto records = [&](const std::vector<std::pair<std::string, std::string>>& keys) {
    json values = json::array();
    for (const auto& [key, name] : keys)
      if (f.contains(key))
        for (std::size_t i = 0; i < centres.size() && i < f[key].size(); ++i)
          values.push_back({{"x", significant(centres[i], 6)},
                            {"y", f[key][i].is_number() ? number_or_null(f[key][i].get<double>()) : json(nullptr)},
                            {"s", name}});
    return values;
  };
  LineOptions lo;
  lo.points = true;
  lo.series_title = "quantity";
  const std::vector<std::pair<std::string, std::string>> levels = {
      {"contact_force_dB_re_1N", "contact force (dB re 1 N)"},
      {"rail_velocity_at_contact_dB_re_1e-9m_per_s", "rail velocity at the contact (dB re 1e-9 m/s)"},
      {"roughness_dB_re_1um", "combined roughness (dB re 1 µm)"}};
  for (const auto& [key, name] : levels)
    if (f.contains(key)) lo.choices.empty() ? lo.choices.push_back({"s", "quantity", {name}}) : lo.choices[0].options.push_back(name);
  s.plots.push_back({"frequency_levels", "Band spectra of the frequency-domain model",
                     "Third-octave band levels from the receptances and the roughness (docs/frequency.md).",
                     line_chart(records(levels), {"band centre frequency (Hz)", true}, {"level (dB)"}, lo)});
  LineOptions dl;
  dl.points = true;
  dl.series_title = "decay rate";
  s.plots.push_back({"decay_rate", "Track decay rate",
                     "The rail's vertical decay rate from the model (EN 15461 definition and the wave attenuation).",
                     line_chart(records({{"decay_rate_dB_per_m", "attenuation of the propagating wave"},
                                         {"decay_rate_en15461_dB_per_m", "EN 15461"}}),
                                {"band centre frequency (Hz)", true}, {"decay rate (dB/m)", true}, dl)});
  return s;
}

// The auralisation (an audio player per WAV, which opens the file beside the report) and the
// VTK files for ParaView.
Section media_section(const std::string& dir) {
  Section s{"listen", "Listen, and view in ParaView", "", {}};
  std::vector<std::string> wavs, vtk;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() == ".wav") wavs.push_back(name);
    if (e.path().extension() == ".vtu" || e.path().extension() == ".pvd") vtk.push_back(name);
  }
  std::sort(wavs.begin(), wavs.end());
  std::sort(vtk.begin(), vtk.end());
  json listed = json::array();
  if (exists(dir + "/passby_wav.json")) listed = read_json(dir + "/passby_wav.json").value("files", json::array());
  for (const auto& w : wavs) {
    std::string about;
    for (const auto& f : listed)
      if (f.value("file", "") == w)
        about = fmt::format(" — {}, {}, {:.2f} s, L<sub>Aeq</sub> {:.1f} dB(A), peak {:.1f} dBFS; <code>{}</code>",
                            escape_html(f.value("receiver", "")), escape_html(f.value("kind", "")),
                            f.value("duration_s", 0.0), f.value("LAeq_dB", 0.0), f.value("peak_dBFS", 0.0),
                            escape_html(f.value("analyze", "")));
    s.html += fmt::format("<p>{0}{1}<br><audio controls preload=\"none\" src=\"{0}\"></audio></p>\n", escape_html(w), about);
  }
  if (!wavs.empty())
    s.html += "<p class=\"caption\">The WAV files (48 kHz, 24-bit) are calibrated to the reported L_Aeq "
              "(docs/auralisation.md); they play from the files beside this report.</p>";
  if (!vtk.empty()) {
    std::string list;
    for (const auto& v : vtk) list += (list.empty() ? "" : ", ") + escape_html(v);
    s.html += "<p>For ParaView: " + list +
              " (the rail, sleepers and wheels with their band RMS velocity; the .pvd is the animation; "
              "docs/vtk.md).</p>";
  }
  return s;
}

}  // namespace

std::vector<Section> run_sections(const std::string& dir, const json& summary, const ReportOptions& o) {
  std::vector<Section> out = {case_section(dir, summary),   history_section(dir, summary, o), frequency_section(summary),
                              spectra_section(dir),
                              sound_section(dir),            passby_section(dir),              comparison_section(dir),
                              media_section(dir)};
  std::erase_if(out, [](const Section& s) { return s.plots.empty() && s.html.empty(); });
  return out;
}

}  // namespace railnoise::report
