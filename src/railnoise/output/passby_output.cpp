// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/output/passby_output.hpp"

#include <fmt/format.h>

#include <cmath>

#include "railnoise/output/results.hpp"
#include "railnoise/signal/levels.hpp"
#include "railnoise/signal/weighting.hpp"

namespace railnoise::output {

namespace {
double db(double p2) { return signal::level_db(p2, signal::reference::pressure); }
double a_weight(const signal::Band& b) { return signal::weighting_db(signal::Weighting::A, b.centre); }

std::string comment_lines(const acoustics::TrainPassby& p) {
  std::string out;
  for (const auto& n : p.notes) out += "# " + n + "\n";
  return out;
}
}  // namespace

std::string passby_csv(const acoustics::TrainPassby& p) {
  std::string out = fmt::format("# railnoise train pass-by (ISO 3095 quantities), {} axles, length {:.3f} m, speed {:.4g} m/s\n",
                                p.axles.size(), p.train_length_m, p.speed_m_per_s);
  out += comment_lines(p);
  out += "receiver,x_m,y_m,z_m,model,Tp_s,LpAeq_Tp_dBA,TEL_dBA,LAE_dBA,LpAFmax_dBA,t_LpAFmax_s,tail_fraction\n";
  for (const auto& r : p.receivers)
    fmt::format_to(std::back_inserter(out), "{},{:.4g},{:.4g},{:.4g},{},{:.6f},{:.3f},{:.3f},{:.3f},{:.3f},{:.4f},{:.3e}\n",
                   r.receiver.name, r.receiver.position.x, r.receiver.position.y, r.receiver.position.z, r.model, p.Tp_s,
                   r.LpAeq_Tp_dB, r.TEL_dB, r.LAE_dB, r.LpAFmax_dB, r.t_at_LpAFmax_s, r.tail_fraction);
  return out;
}

std::string passby_spectra_csv(const acoustics::TrainPassby& p) {
  std::string out = "# train pass-by third-octave spectra: L_peq,Tp, TEL and the Fast-weighted levels at the instant of "
                    "L_pAFmax (Z: unweighted, A: + the A-weighting at the exact band centre), dB re 20 uPa\n";
  out += "receiver,model,band_nominal_Hz,band_centre_Hz,Lpeq_Tp_dB,LpAeq_Tp_dBA,TEL_dB,TEL_A_dBA,LpF_at_max_dB,"
         "LpAF_at_max_dBA\n";
  for (const auto& r : p.receivers)
    for (std::size_t b = 0; b < p.bands.size(); ++b) {
      const auto& band = p.bands.bands[b];
      const double eq = db(r.Leq_Tp_p2[b]), tel = db(r.exposure_Pa2s[b] / p.Tp_s), fmax = db(r.Fmax_p2[b]);
      const double A = a_weight(band);
      fmt::format_to(std::back_inserter(out), "{},{},{},{:.6g},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f}\n",
                     r.receiver.name, r.model, band.label, band.centre, eq, eq + A, tel, tel + A, fmax, fmax + A);
    }
  return out;
}

std::string passby_history_csv(const acoustics::TrainPassby& p) {
  std::string out = fmt::format("# train pass-by A-weighted level history, frames of {:.3f} ms; t = 0 when the front "
                                "passes the receiver, t = {:.6f} s when the rear does; t_s: the frame centre; LpA: the frame's level, LpAF: "
                                "Fast-weighted (tau = 0.125 s) at the frame's end\n",
                                1e3 * p.frame_s, p.Tp_s);
  out += "receiver,model,t_s,LpA_dBA,LpAF_dBA\n";
  for (const auto& r : p.receivers)
    for (std::size_t i = 0; i < r.history_t_s.size(); ++i)
      fmt::format_to(std::back_inserter(out), "{},{},{:.6f},{:.3f},{:.3f}\n", r.receiver.name, r.model,
                     r.history_t_s[i], r.history_LpA_dB[i], r.history_LpAF_dB[i]);
  return out;
}

nlohmann::json passby_json(const acoustics::TrainPassby& p) {
  using nlohmann::json;
  json recs = json::array();
  for (const auto& r : p.receivers)
    recs.push_back({{"receiver", r.receiver.name},
                    {"position_m", {r.receiver.position.x, r.receiver.position.y, r.receiver.position.z}},
                    {"model", r.model},
                    {"LpAeq_Tp_dBA", r.LpAeq_Tp_dB},
                    {"TEL_dBA", r.TEL_dB},
                    {"LAE_dBA", r.LAE_dB},
                    {"LpAFmax_dBA", r.LpAFmax_dB},
                    {"t_LpAFmax_s", r.t_at_LpAFmax_s},
                    {"tail_fraction", r.tail_fraction}});
  json axles = json::array();
  for (const auto& a : p.axles)
    axles.push_back({{"offset_m", a.offset_m}, {"state", p.states.at(a.state)}, {"phase_turns", a.phase}});
  json states = json::array();
  for (std::size_t s = 0; s < p.states.size(); ++s) {
    double w = 0;
    for (std::size_t b = 0; b < p.bands.size(); ++b)
      w += p.state_power_W[s][b] * std::pow(10.0, a_weight(p.bands.bands[b]) / 10.0);
    states.push_back({{"state", p.states[s]}, {"LWA_per_axle_dB", 10.0 * std::log10(w / 1e-12)}});
  }
  return {{"Tp_s", p.Tp_s}, {"train_length_m", p.train_length_m}, {"speed_m_per_s", p.speed_m_per_s},
          {"revolution_s", p.revolution_s}, {"frame_s", p.frame_s}, {"axles", axles}, {"wheel_states", states},
          {"receivers", recs}, {"notes", p.notes}, {"warnings", p.warnings}};
}

std::vector<std::string> write_passby_results(const std::string& dir, const acoustics::TrainPassby& p) {
  write_file_atomic(dir + "/passby.csv", passby_csv(p));
  write_file_atomic(dir + "/passby_spectra.csv", passby_spectra_csv(p));
  write_file_atomic(dir + "/passby_history.csv", passby_history_csv(p));
  return {"passby.csv", "passby_spectra.csv", "passby_history.csv"};
}

}  // namespace railnoise::output
