// SPDX-License-Identifier: GPL-3.0-or-later
// Contact-point receptances for the frequency-domain rolling-noise model. Derivations in
// docs/frequency.md §2; the EB and discrete-support rails come from track/analytic.
#include "railnoise/frequency/receptance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Dense>

#include "railnoise/core/error.hpp"
#include "railnoise/frequency/checks.hpp"

namespace railnoise::frequency {
namespace an = track::analytic;
using detail::input_error;
using detail::require_non_negative;
using detail::require_omega;
using detail::require_positive;

namespace {

constexpr cplx kI{0.0, 1.0};

// k with k^4 = k4 and arg k in (-pi/2, 0]: Re k > 0, Im k <= 0 (outgoing / decaying for x > 0).
cplx outgoing_quartic_root(cplx k4) {
  const double theta = std::arg(k4);  // (-pi, pi]
  const double phi = theta > 0.0 ? 0.25 * theta - 0.5 * std::numbers::pi : 0.25 * theta;
  return std::polar(std::pow(std::abs(k4), 0.25), phi);
}

// Square root with Im k <= 0 (a real positive argument gives k > 0).
cplx outgoing_sqrt(cplx k2) {
  cplx k = std::sqrt(k2);
  if (k.imag() > 0.0) k = -k;
  return k;
}

// Adds the EB-type pair of waves that inverts C / (xi^4 - q): the residues at xi = -k and xi = -ik
// give -(C/(4k^3)) [ i e^{-ik|x|} + e^{-k|x|} ] (track/analytic.cpp, eb_receptance).
void add_quartic_pair(WaveSum& w, cplx C, cplx q) {
  const cplx k = outgoing_quartic_root(q);
  if (k == cplx(0.0, 0.0))
    throw NumericalError(
        "rail receptance is unbounded: zero wavenumber (a lossless track exactly at a cut-on "
        "frequency; add damping)");
  const cplx k3 = k * k * k;
  w.wavenumbers.push_back(k);
  w.amplitudes.push_back(-kI * C / (4.0 * k3));
  w.wavenumbers.push_back(-kI * k);
  w.amplitudes.push_back(-C / (4.0 * k3));
}

void check_beam(const BeamProperties& b, bool timoshenko) {
  require_positive("rail.youngs_modulus", b.youngs_modulus_Pa);
  require_positive("rail.density", b.density_kg_per_m3);
  require_positive("rail.area", b.area_m2);
  require_positive("rail.second_moment", b.second_moment_m4);
  require_non_negative("rail.loss_factor", b.loss_factor);
  if (timoshenko) {
    require_positive("rail.shear_modulus", b.shear_modulus_Pa);
    require_positive("rail.shear_coefficient", b.shear_coefficient);
  }
}

void check_support(const SupportProperties& s) {
  require_positive("track.pad.stiffness", s.pad_stiffness_N_per_m);
  require_non_negative("track.pad.damping", s.pad_damping_N_s_per_m);
  require_non_negative("track.pad.loss_factor", s.pad_loss_factor);
  if (!s.single_layer) {
    require_non_negative("track.sleeper.mass", s.sleeper_mass_kg);
    require_non_negative("track.ballast.stiffness", s.ballast_stiffness_N_per_m);
    require_non_negative("track.ballast.damping", s.ballast_damping_N_s_per_m);
    require_non_negative("track.ballast.loss_factor", s.ballast_loss_factor);
  }
}

void check_slab(const SlabTrack& t) {
  check_beam(t.rail, false);
  require_positive("track.slab.pad_stiffness_per_m", t.pad_stiffness_N_per_m2);
  require_non_negative("track.slab.pad_loss_factor", t.pad_loss_factor);
  require_non_negative("track.slab.bending_stiffness", t.slab_bending_stiffness_N_m2);
  require_non_negative("track.slab.loss_factor", t.slab_loss_factor);
  require_positive("track.slab.mass_per_m", t.slab_mass_per_m_kg);
  require_positive("track.slab.layer_stiffness_per_m", t.layer_stiffness_N_per_m2);
  require_non_negative("track.slab.layer_loss_factor", t.layer_loss_factor);
  require_non_negative("track.support.pad_damping", t.pad_damping_N_s_per_m2);
  require_non_negative("track.slab.layer_damping", t.layer_damping_N_s_per_m2);
  require_positive("track.slab.fastener_spacing", t.fastener_spacing_m);
}

struct SlabCoefficients {
  cplx EIr, EIs, sp, A0, B0;  // A0 = s_p - m_r w^2, B0 = s_p + s_l - m_s w^2
};

SlabCoefficients slab_coefficients(const SlabTrack& t, double omega) {
  check_slab(t);
  require_omega(omega);
  const double w2 = omega * omega;
  SlabCoefficients c;
  c.EIr = t.rail.youngs_modulus_Pa * t.rail.second_moment_m4 * cplx(1.0, t.rail.loss_factor);
  c.EIs = t.slab_bending_stiffness_N_m2 * cplx(1.0, t.slab_loss_factor);
  c.sp = t.pad_stiffness_N_per_m2 * cplx(1.0, t.pad_loss_factor) + cplx(0.0, omega * t.pad_damping_N_s_per_m2);
  const cplx sl = t.layer_stiffness_N_per_m2 * cplx(1.0, t.layer_loss_factor) +
                  cplx(0.0, omega * t.layer_damping_N_s_per_m2);
  c.A0 = c.sp - t.rail.mass_per_length() * w2;
  c.B0 = c.sp + sl - t.slab_mass_per_m_kg * w2;
  return c;
}

// (E_s I_s q + B0) at a root q of the slab determinant, from whichever of the two equivalent forms
// (direct, or s_p^2/(E_r I_r q + A0) since the determinant vanishes) has less cancellation.
cplx slab_numerator(const SlabCoefficients& c, cplx q) {
  const cplx direct = c.EIs * q + c.B0;
  const cplx other = c.EIr * q + c.A0;
  const double r_direct = std::abs(direct) / std::max(std::abs(c.EIs * q), std::abs(c.B0));
  const double r_other = std::abs(other) / std::max(std::abs(c.EIr * q), std::abs(c.A0));
  if (r_direct >= r_other || other == cplx(0.0, 0.0)) return direct;
  return c.sp * c.sp / other;
}

}  // namespace

// --- Wheel ----------------------------------------------------------------------------------------

cplx wheel_receptance(const WheelModel& wheel, double omega) {
  require_positive("wheel.unsprung_mass", wheel.unsprung_mass_kg);
  require_omega(omega);
  const double w2 = omega * omega;
  cplx a = -1.0 / (wheel.unsprung_mass_kg * w2);
  for (std::size_t n = 0; n < wheel.modes.size(); ++n) {
    const WheelMode& m = wheel.modes[n];
    const std::string key = fmt::format("wheel.modes[{}]", n);
    require_positive(key + ".frequency", m.frequency_Hz);
    require_positive(key + ".modal_mass", m.modal_mass_kg);
    require_non_negative(key + ".damping_ratio", m.damping_ratio);
    const double wn = 2.0 * std::numbers::pi * m.frequency_Hz;
    a += 1.0 / (m.modal_mass_kg * cplx(wn * wn - w2, 2.0 * m.damping_ratio * wn * omega));
  }
  return a;
}

std::span<const TabulatedWheelsetMode> seed002_wheelset_modes() {
  // Seed 002 Table 1 (mode order: frequency, shape).
  static constexpr std::array<TabulatedWheelsetMode, 8> table{{
      {87.59, 2, "first-order bending of wheelset"},
      {147.26, 2, "second-order bending of wheelset"},
      {250.29, 1, "reverse umbrella type"},
      {296.63, 2, "third-order bending of wheelset"},
      {366.79, 4, "wheel bending deformation"},
      {370.54, 1, "umbrella-shaped in the same direction"},
      {585.51, 2, "fourth-order bending of wheelset"},
      {843.10, 2, "wheelset fifth-order bending"},
  }};
  return table;
}

// --- Contact ---------------------------------------------------------------------------------------

double linearised_contact_stiffness(const contact::HertzConstants& hertz, double static_load_N) {
  require_positive("contact.static_load", static_load_N);
  if (!(hertz.C_H > 0.0))
    input_error("contact.hertz_constant", hertz.C_H,
                "Hertz constants must come from contact::hertz_constants (C_H > 0)");
  return contact::hertz_patch(hertz, static_load_N).linear_stiffness_N_per_m;
}

cplx contact_receptance(double contact_stiffness_N_per_m) {
  require_positive("contact.stiffness", contact_stiffness_N_per_m);
  return 1.0 / contact_stiffness_N_per_m;
}

// --- Wave sums -------------------------------------------------------------------------------------

cplx WaveSum::receptance(double x_m) const {
  const double ax = std::abs(x_m);
  cplx u = 0.0;
  for (std::size_t j = 0; j < wavenumbers.size(); ++j)
    u += amplitudes[j] * std::exp(-kI * wavenumbers[j] * ax);
  return u;
}

double WaveSum::squared_integral_one_side() const {
  // int_0^inf e^{-i (kappa_i - conj kappa_j) x} dx = 1 / (i (kappa_i - conj kappa_j)) when
  // Im kappa_i + Im kappa_j < 0.
  cplx sum = 0.0;
  for (std::size_t i = 0; i < wavenumbers.size(); ++i) {
    for (std::size_t j = 0; j < wavenumbers.size(); ++j) {
      const cplx d = wavenumbers[i] - std::conj(wavenumbers[j]);
      if (!(d.imag() < 0.0)) return std::numeric_limits<double>::infinity();
      sum += amplitudes[i] * std::conj(amplitudes[j]) / (kI * d);
    }
  }
  return sum.real();
}

std::size_t WaveSum::propagating_index() const {
  RAILNOISE_ASSERT(!wavenumbers.empty(), "empty wave sum");
  std::size_t best = 0;
  double best_share = -1.0;
  for (std::size_t j = 0; j < wavenumbers.size(); ++j) {
    const double im = std::abs(wavenumbers[j].imag());
    const double share = im > 0.0 ? std::norm(amplitudes[j]) / (2.0 * im)
                                  : std::numeric_limits<double>::infinity();
    if (share > best_share) {
      best_share = share;
      best = j;
    }
  }
  return best;
}

double WaveSum::propagating_decay_per_m() const {
  return std::abs(wavenumbers[propagating_index()].imag());
}

double WaveSum::energy_decay_per_m() const {
  const double I = squared_integral_one_side();
  if (!std::isfinite(I)) return 0.0;
  return std::norm(receptance(0.0)) / (2.0 * I);
}

WaveSum euler_bernoulli_on_foundation_waves(const BeamProperties& rail,
                                            cplx foundation_stiffness_per_m, double omega) {
  check_beam(rail, false);
  require_omega(omega);
  const cplx EI = rail.youngs_modulus_Pa * rail.second_moment_m4 * cplx(1.0, rail.loss_factor);
  // E*I (xi^4 - k^4) U = F with k^4 = (m w^2 - s)/(E*I) (Thompson 2024 eq. 3.6).
  const cplx k4 = (rail.mass_per_length() * omega * omega - foundation_stiffness_per_m) / EI;
  WaveSum w;
  add_quartic_pair(w, 1.0 / EI, k4);
  return w;
}

WaveSum timoshenko_on_foundation_waves(const BeamProperties& rail, cplx foundation_stiffness_per_m,
                                       double omega) {
  check_beam(rail, true);
  require_omega(omega);
  const cplx loss(1.0, rail.loss_factor);
  const cplx Es = rail.youngs_modulus_Pa * loss;
  const cplx EI = Es * rail.second_moment_m4;
  const cplx kGA = rail.shear_coefficient * rail.shear_modulus_Pa * loss * rail.area_m2;
  const double rho = rail.density_kg_per_m3;
  const double w2 = omega * omega;
  // The foundation reacts on the displacement only, so in the transformed equations
  //   kGA(-xi^2 W + i xi Psi) + (m w^2 - s) W = -F,  -EI xi^2 Psi + kGA(-i xi W - Psi) + rho I w^2 Psi = 0
  // m w^2 is replaced by (m w^2 - s) wherever the translational inertia appears:
  //   W = F (xi^2 + c1) / (kGA (xi^4 + c2 xi^2 + c3)).
  const cplx mw2 = rail.mass_per_length() * w2 - foundation_stiffness_per_m;
  const cplx c1 = kGA / EI - rho * w2 / Es;
  const cplx c2 = -mw2 / kGA - rho * w2 / Es;
  const cplx c3 = (mw2 / EI) * (rho * w2 * rail.second_moment_m4 / kGA - 1.0);
  cplx disc = std::sqrt(c2 * c2 - 4.0 * c3);
  if ((std::conj(-c2) * disc).real() < 0.0) disc = -disc;  // |-c2 + disc| >= |-c2 - disc|
  const cplx mu1 = 0.5 * (-c2 + disc);
  if (mu1 == cplx(0.0, 0.0) || disc == cplx(0.0, 0.0))
    throw NumericalError("Timoshenko rail on a foundation: degenerate dispersion relation");
  const cplx mu2 = c3 / mu1;
  WaveSum w;
  // Residues at xi = -kappa: a = (-i/kGA)(mu + c1)/(4 kappa^3 + 2 c2 kappa), 4k^3 + 2c2k = 2k(2mu + c2),
  // 2 mu1 + c2 = disc, 2 mu2 + c2 = -disc.
  const std::array<cplx, 2> mu{mu1, mu2};
  const std::array<cplx, 2> twomu_c2{disc, -disc};
  for (int j = 0; j < 2; ++j) {
    const cplx k = outgoing_sqrt(mu[j]);
    if (k == cplx(0.0, 0.0))
      throw NumericalError("Timoshenko rail on a foundation: zero wavenumber (add damping)");
    w.wavenumbers.push_back(k);
    w.amplitudes.push_back((-kI / kGA) * (mu[j] + c1) / (2.0 * k * twomu_c2[j]));
  }
  return w;
}

WaveSum continuous_track_waves(const ContinuousTrack& t, double omega) {
  check_support(t.support);
  require_positive("track.sleeper_spacing", t.sleeper_spacing_m);
  const cplx s = an::continuous_foundation_stiffness(t.support, t.sleeper_spacing_m, omega);
  return t.beam == RailBeam::euler_bernoulli ? euler_bernoulli_on_foundation_waves(t.rail, s, omega)
                                             : timoshenko_on_foundation_waves(t.rail, s, omega);
}

std::vector<cplx> slab_track_k4_roots(const SlabTrack& t, double omega) {
  const SlabCoefficients c = slab_coefficients(t, omega);
  // Determinant of the transformed system, a quadratic in q = xi^4:
  //   (EIr q + A0)(EIs q + B0) - sp^2 = EIr EIs q^2 + (EIr B0 + EIs A0) q + A0 B0 - sp^2.
  const cplx a = c.EIr * c.EIs;
  const cplx b = c.EIr * c.B0 + c.EIs * c.A0;
  const cplx cc = c.A0 * c.B0 - c.sp * c.sp;
  if (a == cplx(0.0, 0.0)) {
    if (b == cplx(0.0, 0.0))
      throw NumericalError("slab track: lossless slab resonance with no bending stiffness (add damping)");
    return {-cc / b};
  }
  cplx s = std::sqrt(b * b - 4.0 * a * cc);
  if ((std::conj(b) * s).real() < 0.0) s = -s;
  const cplx tq = -0.5 * (b + s);
  if (tq == cplx(0.0, 0.0)) throw NumericalError("slab track: degenerate dispersion relation");
  return {tq / a, cc / tq};
}

WaveSum slab_track_waves(const SlabTrack& t, double omega) {
  const SlabCoefficients c = slab_coefficients(t, omega);
  const std::vector<cplx> q = slab_track_k4_roots(t, omega);
  WaveSum w;
  if (q.size() == 1) {
    // No slab bending: U_r = F / (EIr (q - q1)) -- the two-layer foundation
    // s = sp (s_l - m_s w^2)/(sp + s_l - m_s w^2) exactly.
    add_quartic_pair(w, 1.0 / c.EIr, q[0]);
    return w;
  }
  // U_r = F (EIs q + B0) / (EIr EIs (q - q1)(q - q2)) = F [C1/(q - q1) + C2/(q - q2)].
  const cplx a = c.EIr * c.EIs;
  const cplx dq = q[0] - q[1];
  if (std::abs(dq) <= 1e-12 * std::max(std::abs(q[0]), std::abs(q[1])))
    throw NumericalError("slab track: coincident wavenumbers (add damping or change a parameter)");
  add_quartic_pair(w, slab_numerator(c, q[0]) / (a * dq), q[0]);
  add_quartic_pair(w, slab_numerator(c, q[1]) / (-a * dq), q[1]);
  return w;
}

cplx slab_track_slab_receptance(const SlabTrack& t, double omega, double x_m) {
  return slab_track_slab_waves(t, omega).receptance(x_m);
}

WaveSum slab_track_slab_waves(const SlabTrack& t, double omega) {
  const SlabCoefficients c = slab_coefficients(t, omega);
  const std::vector<cplx> q = slab_track_k4_roots(t, omega);
  WaveSum w;
  if (q.size() == 1) {
    // u_s = sp/B0 u_r pointwise when the slab has no bending stiffness.
    add_quartic_pair(w, c.sp / (c.B0 * c.EIr), q[0]);
  } else {
    // U_s = F sp / (EIr EIs (q - q1)(q - q2)).
    const cplx a = c.EIr * c.EIs;
    const cplx dq = q[0] - q[1];
    add_quartic_pair(w, c.sp / (a * dq), q[0]);
    add_quartic_pair(w, -c.sp / (a * dq), q[1]);
  }
  return w;
}

// --- Discrete supports ---------------------------------------------------------------------------

namespace {

void check_discrete(const DiscreteTrack& t) {
  check_beam(t.rail, true);
  check_support(t.support);
  if (t.slab) {
    check_beam(t.slab->slab, true);
    require_positive("track.slab.layer_stiffness", t.slab->layer_stiffness_N_per_m2);
    require_non_negative("track.slab.layer_damping", t.slab->layer_damping_N_s_per_m2);
    require_non_negative("track.slab.layer_loss_factor", t.slab->layer_loss_factor);
  }
  require_positive("track.sleeper_spacing", t.sleeper_spacing_m);
  if (t.supports_each_side < 1)
    input_error("track.discrete.supports_each_side", t.supports_each_side, "must be >= 1");
  if (t.position == LoadPosition::span_averaged && t.span_points < 1)
    input_error("track.discrete.span_points", t.span_points, "must be >= 1");
}

std::vector<double> support_positions(const DiscreteTrack& t, double x_lo, double x_hi) {
  const double L = t.sleeper_spacing_m;
  const int n_lo = static_cast<int>(std::floor(x_lo / L)) - t.supports_each_side;
  const int n_hi = static_cast<int>(std::ceil(x_hi / L)) + t.supports_each_side;
  std::vector<double> x;
  for (int n = n_lo; n <= n_hi; ++n) x.push_back(n * L);
  return x;
}

// Rail on discrete pads on a slab beam on a resilient layer. Unknowns: the pad forces P_n (up on the
// rail, down on the slab). Rail u_r(x) = g_r(x - x_F) - sum_n g_r(x - x_n) P_n (free Timoshenko rail,
// Heckl 1995), slab u_s(x) = sum_n g_s(x - x_n) P_n (Timoshenko slab on the layer, a wave sum), pad
// P_n = k_p* (u_r(x_n) - u_s(x_n)), k_p* = k_p (1 + i eta_p) + i w c_p:
//   [diag(1/k_p*) + G_r + G_s] P = g_r(x_n - x_F),  G_r,nm = g_r(x_n - x_m), G_s,nm = g_s(x_n - x_m).
struct SlabSolve {
  std::vector<double> xs, x_force;
  Eigen::MatrixXcd P;  // [fastening][load]
  an::TimoshenkoFreeWaves rail;
  WaveSum slab;
  cplx rail_at(double x, std::size_t load) const {
    cplx u = an::timoshenko_free_receptance(rail, x - x_force[load]);
    for (std::size_t n = 0; n < xs.size(); ++n)
      u -= an::timoshenko_free_receptance(rail, x - xs[n]) * P(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(load));
    return u;
  }
  cplx slab_at(double x, std::size_t load) const {
    cplx u = 0.0;
    for (std::size_t n = 0; n < xs.size(); ++n)
      u += slab.receptance(x - xs[n]) * P(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(load));
    return u;
  }
};

// One factorisation for all the load positions (each a column of the right-hand side).
SlabSolve solve_discrete_slab(const DiscreteTrack& t, double omega, const std::vector<double>& x_force, double lo,
                              double hi) {
  const SlabFoundation& f = *t.slab;
  SlabSolve s;
  s.xs = support_positions(t, lo, hi);
  s.x_force = x_force;
  s.rail = an::timoshenko_free_waves(t.rail, omega);
  const cplx layer = f.layer_stiffness_N_per_m2 * cplx(1.0, f.layer_loss_factor) + cplx(0.0, omega * f.layer_damping_N_s_per_m2);
  s.slab = timoshenko_on_foundation_waves(f.slab, layer, omega);
  const SupportProperties& p = t.support;
  const cplx kp = p.pad_stiffness_N_per_m * cplx(1.0, p.pad_loss_factor) + cplx(0.0, omega * p.pad_damping_N_s_per_m);
  const auto n = static_cast<Eigen::Index>(s.xs.size());
  // The matrix is Toeplitz: g(x_i - x_j) depends on i - j only.
  std::vector<cplx> g(s.xs.size());
  for (std::size_t d = 0; d < s.xs.size(); ++d) {
    const double x = static_cast<double>(d) * t.sleeper_spacing_m;
    g[d] = an::timoshenko_free_receptance(s.rail, x) + s.slab.receptance(x);
  }
  Eigen::MatrixXcd M(n, n);
  Eigen::MatrixXcd rhs(n, static_cast<Eigen::Index>(x_force.size()));
  for (Eigen::Index i = 0; i < n; ++i) {
    for (std::size_t l = 0; l < x_force.size(); ++l)
      rhs(i, static_cast<Eigen::Index>(l)) = an::timoshenko_free_receptance(s.rail, s.xs[static_cast<std::size_t>(i)] - x_force[l]);
    for (Eigen::Index j = 0; j < n; ++j) M(i, j) = g[static_cast<std::size_t>(std::abs(i - j))] + (i == j ? 1.0 / kp : 0.0);
  }
  s.P = Eigen::PartialPivLU<Eigen::MatrixXcd>(M).solve(rhs);
  if (!s.P.allFinite()) throw NumericalError("discrete slab track: the fastening forces are not finite");
  return s;
}

}  // namespace

std::vector<DiscreteSlabField> discrete_slab_fields(const DiscreteTrack& t, double omega,
                                                    const std::vector<double>& x_force_m) {
  check_discrete(t);
  require_omega(omega);
  if (!t.slab) input_error("track.type", "ballasted", "the slab field needs a slab track (DiscreteTrack::slab)");
  if (x_force_m.empty()) return {};
  const auto [lo, hi] = std::minmax_element(x_force_m.begin(), x_force_m.end());
  const SlabSolve s = solve_discrete_slab(t, omega, x_force_m, *lo, *hi);
  std::vector<DiscreteSlabField> out;
  for (std::size_t l = 0; l < x_force_m.size(); ++l) {
    DiscreteSlabField f;
    f.rail_under_load = s.rail_at(x_force_m[l], l);
    f.slab_under_load = s.slab_at(x_force_m[l], l);
    f.fastening_x_m = s.xs;
    for (double x : s.xs) f.slab_at_fastenings.push_back(s.slab_at(x, l));
    out.push_back(std::move(f));
  }
  return out;
}

std::vector<double> discrete_load_positions(const DiscreteTrack& t) {
  check_discrete(t);
  const double L = t.sleeper_spacing_m;
  switch (t.position) {
    case LoadPosition::above_sleeper: return {0.0};
    case LoadPosition::mid_span: return {0.5 * L};
    case LoadPosition::span_averaged: {
      std::vector<double> x;
      for (int j = 0; j < t.span_points; ++j) x.push_back((j + 0.5) * L / t.span_points);
      return x;
    }
  }
  return {0.0};
}

cplx discrete_point_receptance(const DiscreteTrack& t, double omega, double x_force_m) {
  check_discrete(t);
  require_omega(omega);
  if (t.slab) return solve_discrete_slab(t, omega, {x_force_m}, x_force_m, x_force_m).rail_at(x_force_m, 0);
  const std::vector<double> xs = support_positions(t, x_force_m, x_force_m);
  return an::timoshenko_discrete_receptance(t.rail, xs, {t.support}, omega, x_force_m, {x_force_m})[0];
}

std::vector<cplx> discrete_transfer_receptances(const DiscreteTrack& t, double omega,
                                                double x_force_m, const std::vector<double>& x_r) {
  check_discrete(t);
  require_omega(omega);
  double lo = x_force_m, hi = x_force_m;
  for (double x : x_r) {
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  if (t.slab) {
    const SlabSolve s = solve_discrete_slab(t, omega, {x_force_m}, lo, hi);
    std::vector<cplx> out;
    for (double x : x_r) out.push_back(s.rail_at(x, 0));
    return out;
  }
  const std::vector<double> xs = support_positions(t, lo, hi);
  return an::timoshenko_discrete_receptance(t.rail, xs, {t.support}, omega, x_force_m, x_r);
}

// --- Sleepers and helpers -------------------------------------------------------------------------

cplx sleeper_transmissibility(const SupportProperties& s, double omega) {
  check_support(s);
  require_omega(omega);
  const bool rigid_base = s.single_layer || (s.sleeper_mass_kg == 0.0 &&
                                             s.ballast_stiffness_N_per_m == 0.0 &&
                                             s.ballast_damping_N_s_per_m == 0.0);
  if (rigid_base) return 0.0;
  const cplx kp = s.pad_stiffness_N_per_m * cplx(1.0, s.pad_loss_factor) +
                  kI * omega * s.pad_damping_N_s_per_m;
  const cplx kb = s.ballast_stiffness_N_per_m * cplx(1.0, s.ballast_loss_factor) +
                  kI * omega * s.ballast_damping_N_s_per_m;
  // Sleeper equation: (kp + kb - Ms w^2) u_s = kp u_r.
  return kp / (kp + kb - s.sleeper_mass_kg * omega * omega);
}

std::string rail_model_name(const RailModel& m) {
  struct V {
    std::string operator()(const ContinuousTrack& t) const {
      return std::string(t.beam == RailBeam::euler_bernoulli ? "euler_bernoulli" : "timoshenko") +
             (t.support.single_layer ? "_continuous_one_layer" : "_continuous_two_layer");
    }
    std::string operator()(const DiscreteTrack& t) const {
      if (t.slab) return t.position == LoadPosition::span_averaged ? "timoshenko_discrete_slab_span_averaged"
                                                                   : "timoshenko_discrete_slab";
      switch (t.position) {
        case LoadPosition::above_sleeper: return "timoshenko_discrete_above_sleeper";
        case LoadPosition::mid_span: return "timoshenko_discrete_mid_span";
        case LoadPosition::span_averaged: return "timoshenko_discrete_span_averaged";
      }
      return "timoshenko_discrete";
    }
    std::string operator()(const SlabTrack&) const { return "slab_track"; }
    std::string operator()(const SampledTrack& t) const { return t.name; }
  };
  return std::visit(V{}, m);
}

const RailSample& SampledTrack::at(double f_Hz) const {
  const auto it = std::lower_bound(samples.begin(), samples.end(), f_Hz * (1 - 1e-9),
                                   [](const RailSample& s, double f) { return s.f_Hz < f; });
  if (it == samples.end() || std::abs(it->f_Hz - f_Hz) > 1e-9 * f_Hz)
    throw NumericalError(fmt::format("the sampled rail ({}) has no receptances at {:.6g} Hz", name, f_Hz));
  return *it;
}

double bay_length_m(const RailModel& m) {
  struct V {
    double operator()(const ContinuousTrack& t) const { return t.sleeper_spacing_m; }
    double operator()(const DiscreteTrack& t) const { return t.sleeper_spacing_m; }
    double operator()(const SlabTrack& t) const { return t.fastener_spacing_m; }
    double operator()(const SampledTrack& t) const { return t.sleeper_spacing_m; }
  };
  return std::visit(V{}, m);
}

}  // namespace railnoise::frequency
