// SPDX-License-Identifier: GPL-3.0-or-later
// Vertical-lateral coupling at the contact (docs/frequency.md, "Vertical and lateral coupling").
#include "railnoise/frequency/lateral.hpp"

#include <algorithm>
#include <cmath>

#include "railnoise/core/error.hpp"
#include "railnoise/frequency/checks.hpp"

namespace railnoise::frequency {
namespace an = track::analytic;
using detail::require_positive;

namespace {

constexpr cplx kI{0.0, 1.0};

std::vector<double> supports_around(const LateralCoupling& c, double lo, double hi) {
  require_positive("track.sleeper_spacing", c.sleeper_spacing_m);
  const double L = c.sleeper_spacing_m;
  std::vector<double> x;
  const int n_lo = static_cast<int>(std::floor(lo / L)) - c.supports_each_side;
  const int n_hi = static_cast<int>(std::ceil(hi / L)) + c.supports_each_side;
  for (int n = n_lo; n <= n_hi; ++n) x.push_back(n * L);
  return x;
}

std::vector<an::Mat2> rail_receptances(const LateralCoupling& c, double w, double xF,
                                       const std::vector<double>& xr) {
  if (!c.discrete) {
    const an::LateralWaves waves = lateral_rail_waves(c, w);
    std::vector<an::Mat2> out;
    for (double x : xr) out.push_back(waves.receptance(x - xF));
    return out;
  }
  double lo = xF, hi = xF;
  for (double x : xr) lo = std::min(lo, x), hi = std::max(hi, x);
  return an::lateral_torsional_discrete_receptance(c.rail, supports_around(c, lo, hi), {c.support}, w, xF, xr);
}

}  // namespace

an::LateralWaves lateral_rail_waves(const LateralCoupling& c, double omega) {
  const auto s = an::lateral_continuous_foundation(c.support, c.sleeper_spacing_m, omega);
  return an::lateral_torsional_waves(c.rail, s[0], s[1], omega);
}

an::Mat2 lateral_rail_receptance(const LateralCoupling& c, double w, double xF, double xr) {
  return rail_receptances(c, w, xF, {xr})[0];
}

std::vector<an::Mat2> lateral_rail_point_receptances(const LateralCoupling& c, double w,
                                                     const std::vector<double>& xF) {
  if (!c.discrete || xF.empty()) {
    std::vector<an::Mat2> out;
    for (double x : xF) out.push_back(lateral_rail_receptance(c, w, x, x));
    return out;
  }
  const auto [lo, hi] = std::minmax_element(xF.begin(), xF.end());
  return an::lateral_torsional_discrete_point_receptances(c.rail, supports_around(c, *lo, *hi), {c.support}, w, xF);
}

std::vector<std::vector<an::Mat2>> lateral_rail_responses(const LateralCoupling& c, double w,
                                                          const std::vector<double>& xF,
                                                          const std::vector<std::vector<double>>& xr) {
  if (!c.discrete) throw_input_error("track.lateral", "continuous", "lateral_rail_responses needs discrete supports");
  double lo = *std::min_element(xF.begin(), xF.end()), hi = *std::max_element(xF.begin(), xF.end());
  for (const auto& v : xr)
    for (double x : v) lo = std::min(lo, x), hi = std::max(hi, x);
  return an::lateral_torsional_discrete_responses(c.rail, supports_around(c, lo, hi), {c.support}, w, xF, xr);
}

std::vector<cplx> lateral_head_transfer(const LateralCoupling& c, double w, double xF,
                                        const std::vector<double>& xr) {
  const double h = c.contact_height_m;
  std::vector<cplx> out;
  for (const an::Mat2& g : rail_receptances(c, w, xF, xr)) out.push_back(g.vv + h * (g.vp + g.pv) + h * h * g.pp);
  return out;
}

Mat2c rail_contact_matrix(cplx av, const an::Mat2& G, double e, double h) {
  Mat2c A;
  A[0][0] = av + e * e * G.pp;
  A[0][1] = e * (G.pv + h * G.pp);
  A[1][0] = e * (G.vp + h * G.pp);
  A[1][1] = G.vv + h * (G.vp + G.pv) + h * h * G.pp;
  return A;
}

CoupledContactResponse coupled_contact_response(cplx aW, double M, cplx av, const an::Mat2& G, cplx aC,
                                                const LateralCoupling& c, double w) {
  const Mat2c AR = rail_contact_matrix(av, G, c.contact_offset_m, c.contact_height_m);
  return coupled_contact_response(aW, M, AR, {av, 0.0}, aC, c.contact_stiffness_N_per_m, w);
}

CoupledContactResponse coupled_contact_response(cplx aW, double M, const Mat2c& AR, const std::array<cplx, 2>& rad,
                                                cplx aC, std::optional<double> ky, double w) {
  require_positive("wheel.unsprung_mass", M);
  const cplx aWy = -1.0 / (M * w * w);
  std::array<cplx, 2> F{};
  if (ky) {
    require_positive("contact.lateral_stiffness", *ky);
    // (A_W + A_R + A_C) F = (1, 0)^T by Cramer's rule.
    const cplx a = aW + AR[0][0] + aC, b = AR[0][1], cc = AR[1][0];
    const cplx d = aWy + AR[1][1] + 1.0 / *ky;
    const cplx det = a * d - b * cc;
    if (det == cplx(0.0, 0.0)) throw NumericalError("coupled contact: singular receptance sum (add damping)");
    F = {d / det, -cc / det};
  } else {
    F = {1.0 / (aW + AR[0][0] + aC), 0.0};
  }
  CoupledContactResponse r;
  r.force = F;
  r.rail_velocity = {kI * w * (AR[0][0] * F[0] + AR[0][1] * F[1]), kI * w * (AR[1][0] * F[0] + AR[1][1] * F[1])};
  r.rail_vertical_beam_velocity = kI * w * (rad[0] * F[0] + rad[1] * F[1]);
  r.wheel_axial_velocity = kI * w * aWy * F[1];
  r.wheel_vertical_velocity = kI * w * aW * F[0];
  return r;
}

}  // namespace railnoise::frequency
