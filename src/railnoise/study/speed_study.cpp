// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/study/speed_study.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "railnoise/core/error.hpp"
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

void fit_series(SpeedStudy& st) {
  st.series.clear();
  if (st.points.empty()) return;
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
}

std::string speed_study_json(const SpeedStudy& st) {
  std::vector<double> speeds;
  for (const auto& p : st.points) speeds.push_back(p.speed_m_per_s * 3.6);
  nlohmann::json j = nlohmann::json::array();
  for (const auto& s : st.series)
    j.push_back({{"receiver", s.receiver},
                 {"model", s.model},
                 {"speeds_km_per_h", speeds},
                 {"LAeq_dB", s.LAeq_dB},
                 {"fit_linear", {{"a_dB", s.linear_kmh.intercept}, {"b_dB_per_km_per_h", s.linear_kmh.slope},
                                 {"rms_residual_dB", s.linear_kmh.rms_residual}}},
                 {"fit_log10", {{"a_dB", s.log10.intercept}, {"k_dB_per_decade", s.log10.slope},
                                {"rms_residual_dB", s.log10.rms_residual}}}});
  return j.dump(2) + "\n";
}

std::string speed_study_csv(const SpeedStudy& s) {
  std::string out = "receiver,model,speed_km_per_h,LAeq_dBA";
  // The bands common to every speed: those of the shortest run (the highest speed).
  std::size_t ref = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i)
    if (s.points[i].sound.bands.size() < s.points[ref].sound.bands.size()) ref = i;
  if (!s.points.empty())
    for (const auto& b : s.points[ref].sound.bands.bands) out += fmt::format(",LpA_dBA[{}Hz]", b.label);
  out += "\n";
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
  return out;
}

std::string speed_study_fits_csv(const SpeedStudy& s) {
  std::string out = "receiver,model,fit,a_dB,slope,rms_residual_dB\n";
  for (const auto& se : s.series) {
    fmt::format_to(std::back_inserter(out), "{},{},L=a+b*V_kmh,{:.4f},{:.6f},{:.4f}\n", se.receiver, se.model,
                   se.linear_kmh.intercept, se.linear_kmh.slope, se.linear_kmh.rms_residual);
    fmt::format_to(std::back_inserter(out), "{},{},L=a+k*lg(V_kmh),{:.4f},{:.4f},{:.4f}\n", se.receiver, se.model,
                   se.log10.intercept, se.log10.slope, se.log10.rms_residual);
  }
  return out;
}

}  // namespace railnoise::study
