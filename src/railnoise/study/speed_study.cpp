// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/study/speed_study.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "railnoise/core/error.hpp"
#include "railnoise/dynamics/setup.hpp"
#include "railnoise/frequency/case_model.hpp"
#include "railnoise/output/sound_output.hpp"
#include <optional>
#include "railnoise/output/results.hpp"
#include "railnoise/signal/weighting.hpp"

namespace railnoise::study {

LinearFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  if (n < 2 || y.size() != n)
    throw InputError(Diagnostic{"", 0, 0, "run.speeds", fmt::format("{} speeds", n), "a fit needs at least two speeds"});
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += x[i] / n;
    my += y[i] / n;
  }
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  if (sxx <= 0)
    throw InputError(Diagnostic{"", 0, 0, "run.speeds", "", "a fit needs at least two different speeds"});
  LinearFit f;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  double ss = 0;
  for (std::size_t i = 0; i < n; ++i) {
    f.residuals.push_back(y[i] - (f.intercept + f.slope * x[i]));
    ss += f.residuals.back() * f.residuals.back();
  }
  f.rms_residual = std::sqrt(ss / n);
  return f;
}

SpeedStudy run_speed_study(const config::Case& c, const std::string& dir, bool quiet) {
  if (!c.sound.enabled) {
    const auto loc = c.locate("run.speeds");
    throw InputError(Diagnostic{loc.file, loc.line, loc.column, "run.speeds", loc.text,
                                "a speed study reports sound levels: set sound.enabled = true"});
  }
  SpeedStudy st;
  std::optional<frequency::CaseSpectra> spectra;  // frequency domain: speed independent, once
  for (double v : c.run.speeds_m_per_s) {
    config::Case ci = c;
    ci.run.speed_m_per_s = v;
    ci.run.speeds_m_per_s.clear();
    const auto pr = dynamics::prepare_run(ci);
    if (!quiet) fmt::print(stderr, "railnoise: speed study: {:.1f} km/h\n", v * 3.6);
    SpeedPoint p;
    p.speed_m_per_s = v;
    p.directory = fmt::format("{}/speed_{:g}kmh", dir, std::round(v * 36) / 10);
    if (ci.run.domain == "frequency") {
      if (!spectra) spectra = frequency::case_spectra(pr);
      const auto fdv = frequency::case_vibration(pr, *spectra);
      p.sound = acoustics::compute_sound(pr, acoustics::vibration_field(fdv));
      output::write_frequency_results(p.directory, pr, fdv, p.sound);
    } else {
      const auto r = dynamics::simulate(pr.model, pr.settings);
      p.sound = acoustics::compute_sound(pr, r);
      p.peak_force_N = r.wheels.empty() ? 0.0 : r.wheels[0].peak_force_N;
      output::write_run_results(p.directory, pr, r, &p.sound);
    }
    st.points.push_back(std::move(p));
  }
  if (st.points.empty()) return st;
  const auto& first = st.points.front().sound.receivers;
  for (std::size_t k = 0; k < first.size(); ++k) {
    SpeedStudy::Series s;
    s.receiver = first[k].receiver.name;
    s.model = first[k].model;
    std::vector<double> V, lgV;
    for (const auto& p : st.points) {
      s.LAeq_dB.push_back(p.sound.receivers[k].LAeq_dB);
      V.push_back(p.speed_m_per_s * 3.6);
      lgV.push_back(std::log10(p.speed_m_per_s * 3.6));
    }
    if (st.points.size() >= 2) {
      s.linear_kmh = fit_line(V, s.LAeq_dB);
      s.log10 = fit_line(lgV, s.LAeq_dB);
    }
    st.series.push_back(std::move(s));
  }
  output::write_file_atomic(dir + "/speed_study.csv", speed_study_csv(st));
  nlohmann::json j = nlohmann::json::array();
  for (const auto& s : st.series)
    j.push_back({{"receiver", s.receiver},
                 {"model", s.model},
                 {"speeds_km_per_h", [&] {
                    std::vector<double> v;
                    for (const auto& p : st.points) v.push_back(p.speed_m_per_s * 3.6);
                    return v;
                  }()},
                 {"LAeq_dB", s.LAeq_dB},
                 {"fit_linear", {{"a_dB", s.linear_kmh.intercept}, {"b_dB_per_km_per_h", s.linear_kmh.slope},
                                 {"rms_residual_dB", s.linear_kmh.rms_residual}}},
                 {"fit_log10", {{"a_dB", s.log10.intercept}, {"k_dB_per_decade", s.log10.slope},
                                {"rms_residual_dB", s.log10.rms_residual}}}});
  output::write_file_atomic(dir + "/speed_study.json", j.dump(2) + "\n");
  return st;
}

std::string speed_study_csv(const SpeedStudy& s) {
  std::string out =
      "# railnoise speed study: L_Aeq per receiver and model, the A-weighted band levels, and the least-squares fits\n"
      "# L = a + b V (V in km/h) and L = a + k lg V, one line per fit after the data\n"
      "receiver,model,speed_km_per_h,LAeq_dBA";
  std::size_t shortest = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i)
    if (s.points[i].sound.bands.size() < s.points[shortest].sound.bands.size()) shortest = i;
  if (!s.points.empty())
    for (const auto& b : s.points[shortest].sound.bands.bands) out += fmt::format(",LpA_dBA[{}Hz]", b.label);
  out += "\n";
  // The bands common to every speed: those of the shortest run (the highest speed).
  std::size_t ref = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i)
    if (s.points[i].sound.bands.size() < s.points[ref].sound.bands.size()) ref = i;
  for (std::size_t k = 0; k < s.series.size(); ++k) {
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      const auto& rs = s.points[i].sound.receivers[k];
      fmt::format_to(std::back_inserter(out), "{},{},{:.3f},{:.3f}", rs.receiver.name, rs.model,
                     s.points[i].speed_m_per_s * 3.6, rs.LAeq_dB);
      const auto& total = rs.components.back().p2;
      const auto& bands = s.points[i].sound.bands.bands;
      for (std::size_t b = 0; b < s.points[ref].sound.bands.size(); ++b) {
        // bands differ between speeds (the run time changes): match by label
        double L = 0;
        for (std::size_t q = 0; q < bands.size(); ++q)
          if (bands[q].label == s.points[ref].sound.bands.bands[b].label)
            L = 10 * std::log10(total[q] / 4e-10) + signal::weighting_db(signal::Weighting::A, bands[q].centre);
        fmt::format_to(std::back_inserter(out), ",{:.3f}", L);
      }
      out += "\n";
    }
  }
  out += "\n# fits\nreceiver,model,fit,a_dB,slope,rms_residual_dB\n";
  for (const auto& se : s.series) {
    fmt::format_to(std::back_inserter(out), "{},{},L=a+b*V_kmh,{:.4f},{:.6f},{:.4f}\n", se.receiver, se.model,
                   se.linear_kmh.intercept, se.linear_kmh.slope, se.linear_kmh.rms_residual);
    fmt::format_to(std::back_inserter(out), "{},{},L=a+k*lg(V_kmh),{:.4f},{:.4f},{:.4f}\n", se.receiver, se.model,
                   se.log10.intercept, se.log10.slope, se.log10.rms_residual);
  }
  return out;
}

}  // namespace railnoise::study
