// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 10 item 2 diagnosis: how much of the time domain's recorded rail field velocity is the
// convected quasi-static field of the static wheel loads. For each rail field point p one static
// solve gives its influence vector by reciprocity (Maxwell-Betti): g_p = K^-1 s_p with s_p the
// point's shape (vertical: the rail deflection shape; lateral: the railhead shape v + h_c phi), K
// the relaxed (zero-frequency) stiffness. The static response at p to the wheels' static loads F0_w
// at x_w is then u_p = sum_w F0_w b(x_w) . g_p (vertical b = deflection shape; lateral b = e phi,
// the static torque of the vertical load at the offset e), and its velocity as the wheels move is
// v_p = sum_w F0_w dx_w/dt d/dx [b(x) . g_p] at x_w(t) (a central difference over +-10 um).
// The programme runs the case (time domain), subtracts v_p from the recorded field velocities and
// prints per band the rail's vertical and lateral sound power (dB re 1e-12 W) of the recorded
// field, of the quasi-static field alone and of the remainder (the same sound model, window and
// field points). Usage: quasi_static_field CASE.toml [--set key=value ...]
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "railnoise/config/case_io.hpp"
#include "railnoise/dynamics/lateral_step.hpp"
#include "railnoise/pipeline/pipeline.hpp"

using namespace railnoise;
using Eigen::VectorXd;

namespace {

// Influence vector of a shape on DOFs: g = K^-1 s.
VectorXd influence(const BandLdlt& K, int n, const int* dofs, const double* shape, int count) {
  VectorXd g = VectorXd::Zero(n);
  for (int q = 0; q < count; ++q) g(dofs[q]) += shape[q];
  K.solve_in_place(g.data());
  return g;
}

// Contact x of wheel w at time t (linear interpolation of its recorded contact positions).
double contact_x(const dynamics::WheelHistory& w, const std::vector<double>& t_rec, double t) {
  std::size_t i = 1;
  while (i + 1 < t_rec.size() && t_rec[i] < t) ++i;
  const double a = (t - t_rec[i - 1]) / (t_rec[i] - t_rec[i - 1]);
  return w.x_contact_m[i - 1] + a * (w.x_contact_m[i] - w.x_contact_m[i - 1]);
}

struct QuasiStatic {
  std::vector<std::vector<double>> vertical, lateral;  // [point][sample] velocities
};

QuasiStatic quasi_static(const pipeline::Model& m, const dynamics::InteractionResult& r) {
  const auto& T = *m.track;
  const auto& h = r.field;
  const double dx = 1e-5;
  QuasiStatic q;
  const BandLdlt Kv(T.stiffness());
  std::vector<VectorXd> gv;
  for (double x : h.rail_x_m) {
    const auto p = T.rail_point(x);
    gv.push_back(influence(Kv, T.dof_count(), p.dofs.data(), p.shape.data(), 4));
  }
  auto vert = [&](const VectorXd& g, double x) {
    if (!T.on_rail(x)) return 0.0;
    const auto p = T.rail_point(x);
    double s = 0;
    for (int k = 0; k < 4; ++k) s += p.shape(k) * g(p.dofs[k]);
    return s;
  };
  const track::FeLateralTrack* L = m.lateral_track.get();
  std::vector<VectorXd> gl;
  std::optional<BandLdlt> Kl;
  if (L) {
    Kl.emplace(L->stiffness());
    for (double x : h.rail_x_m) {
      const auto cp = dynamics::lateral_contact_point(*m.interaction.lateral, x);
      gl.push_back(influence(*Kl, L->dof_count(), cp.p.dofs.data(), cp.head.data(), 8));
    }
  }
  auto lat = [&](const VectorXd& g, double x) {
    if (!T.on_rail(x)) return 0.0;
    return dynamics::lateral_contact_point(*m.interaction.lateral, x).torque_dot(g.data());
  };
  q.vertical.assign(h.rail_x_m.size(), std::vector<double>(h.samples(), 0.0));
  if (L) q.lateral = q.vertical;
  for (std::size_t n = 0; n < h.samples(); ++n)
    for (const auto& w : r.wheels) {
      const double xw = contact_x(w, r.t_s, h.t_s[n]), F0 = w.static_force_N;
      const double V = (w.x_contact_m.back() - w.x_contact_m.front()) / (r.t_s.back() - r.t_s.front());
      for (std::size_t j = 0; j < h.rail_x_m.size(); ++j) {
        q.vertical[j][n] += F0 * V * (vert(gv[j], xw + dx) - vert(gv[j], xw - dx)) / (2 * dx);
        if (L) q.lateral[j][n] += F0 * V * (lat(gl[j], xw + dx) - lat(gl[j], xw - dx)) / (2 * dx);
      }
    }
  return q;
}

std::vector<std::vector<double>> minus(const std::vector<std::vector<double>>& a,
                                       const std::vector<std::vector<double>>& b) {
  auto c = a;
  for (std::size_t j = 0; j < c.size(); ++j)
    for (std::size_t n = 0; n < c[j].size(); ++n) c[j][n] -= b[j][n];
  return c;
}

double dB(double W) { return W > 0 ? 10.0 * std::log10(W / 1e-12) : -999.0; }

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: quasi_static_field CASE.toml [--set key=value ...]\n");
    return 2;
  }
  std::vector<std::string> sets;
  for (int i = 2; i + 1 < argc; i += 2) sets.emplace_back(argv[i + 1]);
  const auto c = config::read_case_file(argv[1], sets);
  const pipeline::Model m = pipeline::build(c);
  const pipeline::Solution s = pipeline::solve(m);
  const auto& r = *s.time;
  const QuasiStatic q = quasi_static(m, r);
  const field::VibrationField f_all = pipeline::vibration_field(m, r);
  auto with = [&](const std::vector<std::vector<double>>& vv, const std::vector<std::vector<double>>& vl) {
    field::VelocityHistories h = r.field;
    h.rail_v = vv;
    if (!vl.empty()) h.rail_lateral_v = vl;
    field::VibrationField f = field::from_histories(h, f_all.bands, f_all.spectrum_window);
    return pipeline::sound(m, f);
  };
  const auto all = pipeline::sound(m, f_all);
  const auto qs = with(q.vertical, q.lateral);
  const auto rest = with(minus(r.field.rail_v, q.vertical), q.lateral.empty() ? q.lateral : minus(r.field.rail_lateral_v, q.lateral));
  std::printf("band_Hz,rail_vertical_dB,rail_vertical_qs_dB,rail_vertical_rest_dB,rail_lateral_dB,rail_lateral_qs_dB,rail_lateral_rest_dB\n");
  for (std::size_t b = 0; b < f_all.bands.size(); ++b) {
    const bool lat = !all.power_rail_lateral_W.empty();
    std::printf("%g,%.1f,%.1f,%.1f,%.1f,%.1f,%.1f\n", f_all.bands.bands[b].nominal, dB(all.power_rail_W[b]),
                dB(qs.power_rail_W[b]), dB(rest.power_rail_W[b]), lat ? dB(all.power_rail_lateral_W[b]) : -999.0,
                lat ? dB(qs.power_rail_lateral_W[b]) : -999.0, lat ? dB(rest.power_rail_lateral_W[b]) : -999.0);
  }
  // Second table: the lateral rail at the contact (band mean square per contact, mean over the
  // wheels) and the field's effective length (line integral over all points / contact mean square /
  // wheels), time domain vs the frequency domain of the same case.
  auto cf = c;
  cf.run.domain = "frequency";
  const pipeline::Model mf = pipeline::build(cf);
  const pipeline::Solution sf = pipeline::solve(mf);
  const auto& fv = *sf.frequency;
  const std::size_t nw = r.wheels.size();
  std::vector<double> td_contact(f_all.bands.size(), 0.0), td_force(f_all.bands.size(), 0.0);
  for (std::size_t w = 0; w < nw; ++w) {
    const auto b = field::band_mean_squares(r.rail_lateral_v[w], 0, r.rail_lateral_v[w].size(),
                                            1.0 / (r.t_s[1] - r.t_s[0]), f_all.bands, f_all.spectrum_window);
    const auto g = field::band_mean_squares(r.wheels[w].force_N, 0, r.wheels[w].force_N.size(),
                                            1.0 / (r.t_s[1] - r.t_s[0]), f_all.bands, f_all.spectrum_window);
    for (std::size_t k = 0; k < b.size(); ++k) td_contact[k] += b[k] / nw, td_force[k] += g[k] / nw;
  }
  auto length = [](const std::vector<std::vector<double>>& ms, const std::vector<double>& dx, std::size_t k,
                   double contact, double n) {
    double s = 0;
    for (std::size_t j = 0; j < ms.size(); ++j) s += dx[j] * ms[j][k];
    return s / contact / n;
  };
  std::printf("\nband_Hz,td_contact_force_dB_re_1N,fd_contact_force_dB_re_1N,td_rail_lateral_contact_dB_re_1e-9,"
              "fd_rail_lateral_contact_dB_re_1e-9,td_lateral_field_length_m,fd_lateral_field_length_m,fd_decay_lateral_dB_per_m\n");
  const signal::BandSet fb = pipeline::vibration_field(mf, sf).bands;
  for (std::size_t k = 0; k < f_all.bands.size(); ++k) {
    std::size_t i = 0;  // the frequency domain's band of the same nominal frequency
    while (i < fb.size() && fb.bands[i].nominal != f_all.bands.bands[k].nominal) ++i;
    if (i == fb.size()) continue;
    std::printf("%g,%.1f,%.1f,%.1f,%.1f,%.3g,%.3g,%.3g\n", f_all.bands.bands[k].nominal, 10 * std::log10(td_force[k]),
                10 * std::log10(fv.contact_force_ms[i]), 10 * std::log10(td_contact[k] / 1e-18),
                10 * std::log10(fv.rail_lateral_contact_ms[i] / 1e-18),
                length(f_all.rail_lateral_ms, f_all.rail_dx_m, k, td_contact[k], nw),
                length(fv.rail_lateral_ms, fv.rail_dx_m, i, fv.rail_lateral_contact_ms[i], static_cast<double>(nw)),
                fv.decay_rate_lateral_dB_per_m[i]);
  }
  // Third table: the lateral and vertical field along the rail at 400 Hz and 1 kHz (time domain).
  std::printf("\nx_m,lateral_400Hz_dB_re_1e-9,lateral_1kHz_dB_re_1e-9,vertical_400Hz_dB_re_1e-9,vertical_1kHz_dB_re_1e-9\n");
  std::size_t k4 = 0, k1 = 0;
  for (std::size_t k = 0; k < f_all.bands.size(); ++k) {
    if (f_all.bands.bands[k].nominal == 400) k4 = k;
    if (f_all.bands.bands[k].nominal == 1000) k1 = k;
  }
  for (std::size_t j = 0; j < f_all.rail_x_m.size(); j += 4)
    std::printf("%.2f,%.1f,%.1f,%.1f,%.1f\n", f_all.rail_x_m[j], 10 * std::log10(f_all.rail_lateral_ms[j][k4] / 1e-18),
                10 * std::log10(f_all.rail_lateral_ms[j][k1] / 1e-18), 10 * std::log10(f_all.rail_ms[j][k4] / 1e-18),
                10 * std::log10(f_all.rail_ms[j][k1] / 1e-18));
  return 0;
}
