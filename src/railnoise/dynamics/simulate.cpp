// SPDX-License-Identifier: GPL-3.0-or-later
// The time loop of the coupled wheel-track solver. Each step reads as its physics:
//   predict (everything but the new contact forces) -> contact (Hertz forces at the new contact
//   points) -> correct (add their response) -> record.
// Newmark solves the contact inside the step with the compliances of step n+1 (no lag); the
// central difference scheme evaluates it explicitly at the new displacements.
#include <fmt/format.h>

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <optional>

#include "railnoise/core/band_matrix.hpp"
#include "railnoise/core/dispatch.hpp"
#include "railnoise/core/error.hpp"
#include "railnoise/dynamics/interaction.hpp"
#include "railnoise/dynamics/lateral_step.hpp"
#include "railnoise/dynamics/newmark.hpp"
#include "railnoise/dynamics/rail_point.hpp"
#include "railnoise/dynamics/viscoelastic.hpp"

namespace railnoise::dynamics {

using Eigen::VectorXd;

namespace {

// The coupled state: track u, v, a; vehicle z, zv, za; contact force and rail point per wheel.
struct State {
  VectorXd u, v, a, z, zv, za, F;
  std::vector<double> delta_prev;       // last penetration per wheel (Newton start)
  std::vector<track::RailPoint> pts;    // rail point under each wheel
  // Track velocity = *v_base + v_c * a (Newmark: v itself; central difference: the half-step
  // velocity plus dt/2 times the acceleration, evaluated only where it is recorded).
  const VectorXd* v_base = nullptr;
  double v_c = 0.0;
  std::optional<LateralState> lat;      // the lateral-torsional rail and the wheels' lateral motion
};

// Wheel histories, probes and vibration field at the recorded instants, and the force statistics.
class Recorder {
 public:
  Recorder(const InteractionModel& m, const SolverSettings& s, InteractionResult& r) : m_(m), s_(s), r_(r) {
    const auto& V = *m.vehicle;
    const std::size_t rows = s.steps / s.record_every + 1;
    r.t_s.reserve(rows);
    r.wheels.resize(V.wheel_dofs.size());
    for (std::size_t w = 0; w < r.wheels.size(); ++w) {
      auto& h = r.wheels[w];
      h.name = V.wheel_names[w];
      for (auto* vec : {&h.x_wheel_m, &h.x_contact_m, &h.drop_m, &h.force_N, &h.wheel.u, &h.wheel.v,
                        &h.wheel.a, &h.rail.u, &h.rail.v, &h.rail.a})
        vec->reserve(rows);
      h.min_force_N = 1e300;
      h.peak_force_N = -1e300;
    }
    init_probes();
    init_field(rows);
  }

  void record(std::size_t n, double t, const State& x) {
    if (n % s_.record_every != 0) return;
    r_.t_s.push_back(t);
    record_wheels(n, t, x);
    record_field(x);
    record_lateral(x);
    record_probes(x);
  }

  void statistics(std::size_t n, double t, const State& x) {
    for (std::size_t w = 0; w < r_.wheels.size(); ++w) {
      auto& h = r_.wheels[w];
      const double F = x.F(static_cast<int>(w));
      if (F > h.peak_force_N) {
        h.peak_force_N = F;
        h.t_at_peak_s = t;
        h.x_at_peak_m = m_.trajectories[w].contact_x_m[n];
      }
      h.min_force_N = std::min(h.min_force_N, F);
      if (F <= 0.0 && n > 0) h.contact_loss_s += s_.dt_s;
    }
  }

  // The field histories: sampling and the wheel velocities (recorded with the wheels).
  void finish() {
    auto& f = r_.field;
    f.sampling_rate_Hz = 1.0 / (s_.dt_s * s_.record_every);
    f.t_s = r_.t_s;
    for (const auto& w : r_.wheels) f.wheel_v.push_back(w.wheel.v);
    f.wheel_axial_v = std::move(wheel_axial_);
  }

 private:
  void init_probes() {
    for (const auto& p : m_.probes) {
      r_.probe_names.push_back(p.name);
      if (p.kind == Probe::Kind::Rail) probe_points_.push_back(m_.track->rail_point(p.x_m));
      else if (p.kind == Probe::Kind::Fishplate) probe_points_.push_back(m_.track->fishplate_point(p.x_m));
      else probe_points_.emplace_back();
    }
    r_.probes.resize(m_.probes.size());
  }

  void init_field(std::size_t rows) {
    const auto& T = *m_.track;
    auto& f = r_.field;
    for (double x : m_.field_rail_x_m) field_points_.push_back(T.rail_point(x));
    f.rail_x_m = m_.field_rail_x_m;
    f.rail_v.resize(field_points_.size());
    if (m_.field_sleepers) {
      for (const auto& sp : T.layout().supports) f.sleeper_x_m.push_back(sp.x_m);
      f.sleeper_v.resize(T.layout().supports.size());
    }
    for (auto& h : f.rail_v) h.reserve(rows);
    for (auto& h : f.sleeper_v) h.reserve(rows);
    if (!m_.lateral) return;
    // The railhead's lateral velocity (v + h_c phi) at the rail field points, the wheels' axial one.
    for (double x : m_.field_rail_x_m) lateral_field_.push_back(lateral_contact_point(*m_.lateral, x));
    f.rail_lateral_v.assign(lateral_field_.size(), {});
    for (auto& h : f.rail_lateral_v) h.reserve(rows);
    wheel_axial_.assign(m_.vehicle->wheel_dofs.size(), {});
    r_.lateral_force_N.assign(m_.vehicle->wheel_dofs.size(), {});
    r_.rail_lateral_v.assign(m_.vehicle->wheel_dofs.size(), {});
  }

  void record_lateral(const State& x) {
    if (!x.lat) return;
    const LateralState& l = *x.lat;
    auto& f = r_.field;
    for (std::size_t k = 0; k < lateral_field_.size(); ++k)
      f.rail_lateral_v[k].push_back(lateral_field_[k].head_dot(l.v_base->data()) + l.v_c * lateral_field_[k].head_dot(l.a.data()));
    for (std::size_t w = 0; w < wheel_axial_.size(); ++w) {
      wheel_axial_[w].push_back(l.ywv(static_cast<int>(w)));
      r_.lateral_force_N[w].push_back(l.Fy(static_cast<int>(w)));
      r_.rail_lateral_v[w].push_back(l.pts[w].head_dot(l.v_base->data()) + l.v_c * l.pts[w].head_dot(l.a.data()));
    }
  }

  void record_wheels(std::size_t n, double t, const State& x) {
    const auto& V = *m_.vehicle;
    for (std::size_t w = 0; w < r_.wheels.size(); ++w) {
      auto& h = r_.wheels[w];
      const auto& p = x.pts[w];
      const double F = x.F(static_cast<int>(w));
      h.x_wheel_m.push_back(s_.lead_start_x_m - V.wheel_offset_m[w] + s_.speed_m_per_s * t);
      h.x_contact_m.push_back(m_.trajectories[w].contact_x_m[n]);
      h.drop_m.push_back(m_.trajectories[w].drop_m[n]);
      h.force_N.push_back(F);
      const int wd = V.wheel_dofs[w];
      h.wheel.u.push_back(x.z(wd));
      h.wheel.v.push_back(x.zv(wd));
      h.wheel.a.push_back(x.za(wd));
      h.rail.u.push_back(dot4(p, x.u.data()) + p.local_compliance * F);
      h.rail.v.push_back(dot4(p, x.v_base->data()) + x.v_c * dot4(p, x.a.data()));
      h.rail.a.push_back(dot4(p, x.a.data()));
    }
  }

  void record_field(const State& x) {
    auto& f = r_.field;
    for (std::size_t k = 0; k < field_points_.size(); ++k)
      f.rail_v[k].push_back(dot4(field_points_[k], x.v_base->data()) + x.v_c * dot4(field_points_[k], x.a.data()));
    for (std::size_t k = 0; k < f.sleeper_v.size(); ++k) {
      const int d = m_.track->sleeper_dof(static_cast<int>(k));
      f.sleeper_v[k].push_back((*x.v_base)(d) + x.v_c * x.a(d));
    }
  }

  double probe_value(std::size_t k, const double* track_x, const double* veh_x) const {
    const auto& p = m_.probes[k];
    switch (p.kind) {
      case Probe::Kind::Rail:
      case Probe::Kind::Fishplate: return dot4(probe_points_[k], track_x);
      case Probe::Kind::Sleeper: return track_x[m_.track->sleeper_dof(p.support)];
      case Probe::Kind::Wheel: return veh_x[p.vehicle_dof];
    }
    return 0;
  }

  void record_probes(const State& x) {
    for (std::size_t k = 0; k < m_.probes.size(); ++k) {
      const bool wheel = m_.probes[k].kind == Probe::Kind::Wheel;
      r_.probes[k].u.push_back(probe_value(k, x.u.data(), x.z.data()));
      r_.probes[k].v.push_back(probe_value(k, x.v_base->data(), x.zv.data()) +
                               (wheel ? 0.0 : x.v_c * probe_value(k, x.a.data(), x.za.data())));
      r_.probes[k].a.push_back(probe_value(k, x.a.data(), x.za.data()));
    }
  }

  const InteractionModel& m_;
  const SolverSettings& s_;
  InteractionResult& r_;
  std::vector<track::RailPoint> probe_points_, field_points_;
  std::vector<LateralContactPoint> lateral_field_;
  std::vector<std::vector<double>> wheel_axial_;
};

// y += H c for the n x 4 column-major H of a wheel's compliance columns (dispatched).
RAILNOISE_KERNEL void add_4_columns(int n, const double* __restrict H, const Eigen::Vector4d& c, double* __restrict y) {
  const double c0 = c(0), c1 = c(1), c2 = c(2), c3 = c(3);
  for (int i = 0; i < n; ++i) y[i] += c0 * H[i] + c1 * H[n + i] + c2 * H[2 * n + i] + c3 * H[3 * n + i];
}

// Average acceleration Newmark (beta = 1/4, gamma = 1/2): unconditionally stable, no numerical
// damping; the contact forces of step n+1 are solved with the compliances of step n+1.
class NewmarkStepper {
 public:
  NewmarkStepper(const InteractionModel& m, double dt, const VectorXd& gravity_load, State& x)
      : m_(m), T_(*m.track), V_(*m.vehicle), x_(x), dt_(dt), a0_(4.0 / (dt * dt)), a1_(2.0 / dt), a2_(4.0 / dt),
        track_(T_.stiffness(), T_.mass(), T_.damping(), gravity_load, dt, viscoelastic_forces(T_, dt)),
        Gv_((V_.K + a0_ * V_.M + a1_ * V_.C).inverse()), VM_(V_.M), VC_(V_.C) {
    const int nt = T_.dof_count(), nv = V_.dof_count(), nw = static_cast<int>(V_.wheel_dofs.size());
    track_.attach(x.u, x.v, x.a);  // the integrator updates the state in place
    H_.assign(nw, Eigen::MatrixXd::Zero(nt, 4));
    H_element_.assign(nw, -1);
    A_.resize(nw, nw);
    dstar_.resize(nw);
    col_.resize(nt);
    rv_.resize(nv);
    z_old_.resize(nv);
    zr_.resize(nv);
    x.v_base = &x.v;
    x.v_c = 0.0;
    if (m.lateral) lat_.emplace(*m.lateral, dt, *x.lat);
  }

  void step(std::size_t n) {
    predict();
    contact(n + 1);
    correct();
  }

 private:
  // Response to everything but the contact forces of step n+1: u* (track) and z* (vehicle).
  void predict() {
    rhs_ = &track_.predict();
    zr_.noalias() = a0_ * x_.z + a2_ * x_.zv + x_.za;
    rv_.noalias() = VM_ * zr_;
    zr_.noalias() = a1_ * x_.z + x_.zv;
    rv_.noalias() += VC_ * zr_;
    rv_ += V_.gravity;
    z_old_ = x_.z;
    x_.z.noalias() = Gv_ * rv_;
    if (lat_) lat_->predict();
  }

  // Columns of Keff^{-1} for the 4 DOFs of the element under wheel w, refreshed only when the
  // wheel enters another element.
  void refresh_columns(std::size_t w, const track::RailPoint& p) {
    if (p.element == H_element_[w]) return;
    for (int q = 0; q < 4; ++q) {
      col_.setZero();
      col_(p.dofs[q]) = 1.0;
      track_.solve_in_place(col_);
      H_[w].col(q) = col_;
    }
    H_element_[w] = p.element;
  }

  // N_i' Keff^{-1} N_j: the track's compliance between the contact points of wheels i and j,
  // from the 4 rows of wheel j's columns at wheel i's DOFs (not the whole response vector).
  double track_compliance(int i, int j) const {
    const auto& pi = x_.pts[i];
    const auto& pj = x_.pts[j];
    double s = 0.0;
    for (int q = 0; q < 4; ++q) s += pi.shape(q) * H_[j].row(pi.dofs[q]).dot(pj.shape);
    return s;
  }

  // Compliances at the new contact points and the free gaps.
  void compliances(std::size_t n1) {
    const int nw = static_cast<int>(H_.size());
    for (int w = 0; w < nw; ++w) {
      auto& p = x_.pts[w];
      p = T_.rail_point(m_.trajectories[w].contact_x_m[n1]);
      refresh_columns(w, p);
      dstar_(w) = x_.z(V_.wheel_dofs[w]) - dot4(p, rhs_->data()) - m_.trajectories[w].drop_m[n1];
    }
    for (int i = 0; i < nw; ++i)
      for (int j = 0; j < nw; ++j)
        A_(i, j) = track_compliance(i, j) + Gv_(V_.wheel_dofs[i], V_.wheel_dofs[j]) +
                   (i == j ? x_.pts[i].local_compliance : 0.0);
  }

  // Hertz forces: nonlinear Gauss-Seidel over the wheels (exact scalar solves; cross terms small).
  void contact(std::size_t n1) {
    compliances(n1);
    if (lat_) return coupled(n1);
    const int nw = static_cast<int>(H_.size());
    const double C_H = m_.hertz_constant;
    auto& F = x_.F;
    for (int sweep = 0; sweep < 200; ++sweep) {
      double change = 0.0;
      for (int i = 0; i < nw; ++i) {
        double d0 = dstar_(i);
        for (int j = 0; j < nw; ++j)
          if (j != i) d0 -= A_(i, j) * F(j);
        const double Fi = solve_hertz_scalar(C_H, d0, A_(i, i), x_.delta_prev[i]);
        change = std::max(change, std::abs(Fi - F(i)));
        F(i) = Fi;
        x_.delta_prev[i] = Fi > 0 ? std::cbrt((Fi / C_H) * (Fi / C_H)) : 0.0;
      }
      if (nw == 1 || change <= 1e-9 * (1.0 + F.cwiseAbs().maxCoeff())) break;
      if (sweep == 199)
        throw NumericalError(fmt::format("contact forces did not converge at t = {:.6f} s", n1 * dt_));
    }
  }

  // With the lateral rail: its terms join the contact equations (dynamics/lateral_step.hpp).
  void coupled(std::size_t n1) {
    std::vector<double> cx(H_.size());
    for (std::size_t w = 0; w < cx.size(); ++w) cx[w] = m_.trajectories[w].contact_x_m[n1];
    lat_->points(cx);
    terms_.dstar = dstar_;
    terms_.A = A_;
    lat_->add_terms(terms_);
    coupled_contact(terms_, m_.hertz_constant, x_.F, x_.lat->Fy, x_.delta_prev, n1 * dt_);
  }

  // Adds the response to the contact forces, then the Newmark updates of v and a.
  void correct() {
    if (lat_) lat_->correct(x_.F);
    for (std::size_t w = 0; w < H_.size(); ++w) {
      const double F = x_.F(static_cast<int>(w));
      if (F != 0.0) add_4_columns(static_cast<int>(rhs_->size()), H_[w].data(), F * x_.pts[w].shape, rhs_->data());
      x_.z.noalias() -= F * Gv_.col(V_.wheel_dofs[w]);
    }
    track_.correct(*rhs_);
    zr_.noalias() = a0_ * (x_.z - z_old_) - a2_ * x_.zv - x_.za;
    x_.zv.noalias() += 0.5 * dt_ * (x_.za + zr_);
    x_.za = zr_;
  }

  const InteractionModel& m_;
  const track::FeTrack& T_;
  const vehicle::VehicleModel& V_;
  State& x_;
  double dt_, a0_, a1_, a2_;
  NewmarkIntegrator track_;
  const Eigen::MatrixXd Gv_, VM_, VC_;
  std::vector<Eigen::MatrixXd> H_;  // per wheel: Keff^{-1} columns of its element's 4 DOFs
  std::vector<int> H_element_;
  Eigen::MatrixXd A_;
  VectorXd* rhs_ = nullptr;  // the integrator's predicted displacement, then u_{n+1}
  VectorXd dstar_, col_, rv_, z_old_, zr_;
  std::optional<LateralNewmark> lat_;  // the lateral-torsional rail, when coupled
  CoupledContactTerms terms_;
};

// The central difference scheme's vector passes (dispatched: core/dispatch.hpp).
RAILNOISE_KERNEL void central_difference_update(int n, double dt, const double* __restrict a, double* __restrict vh,
                                                double* __restrict u) {
  for (int i = 0; i < n; ++i) {
    vh[i] += dt * a[i];
    u[i] += dt * vh[i];
  }
}
RAILNOISE_KERNEL void scale(int n, const double* __restrict s, const double* __restrict x, double* __restrict y) {
  for (int i = 0; i < n; ++i) y[i] = s[i] * x[i];
}

// Central difference with half-step velocities and lumped (diagonal) mass; damping forces use the
// velocity half a step behind (explicit), material damping the branch variables of the new
// displacements (dynamics/viscoelastic.hpp). The contact is evaluated at the new displacements.
class CentralDifferenceStepper {
 public:
  CentralDifferenceStepper(const InteractionModel& m, double dt, const VectorXd& gravity_load, State& x)
      : m_(m), T_(*m.track), V_(*m.vehicle), x_(x), dt_(dt), fg_(gravity_load), Ks_(T_.stiffness()),
        Cs_(T_.damping()), damping_(viscoelastic_forces(T_, dt)) {
    RAILNOISE_ASSERT(T_.mass().is_diagonal(), "central difference needs the lumped mass matrix");
    for (auto& d : damping_) d.start(x.u.data());
    const int nt = T_.dof_count(), nv = V_.dof_count();
    minv_ = Eigen::Map<const VectorXd>(T_.mass().diagonal().data(), nt).cwiseInverse();
    mvinv_ = V_.M.diagonal().cwiseInverse();
    vh_ = VectorXd::Zero(nt);
    zvh_ = VectorXd::Zero(nv);
    force_.resize(nt);
    fv_.resize(nv);
    if (m.lateral) lat_.emplace(*m.lateral, dt, *x.lat);
    contact_and_accelerations(0);
    x.v_base = &vh_;
    x.v_c = 0.5 * dt;
  }

  void step(std::size_t n) {
    predict();
    contact_and_accelerations(n + 1);
    x_.zv = zvh_ + 0.5 * dt_ * x_.za;
    if (!std::isfinite(x_.u(0)) || !std::isfinite(x_.z(0)))
      throw NumericalError(fmt::format("central difference diverged at t = {:.6f} s: the time "
                                       "step is above the stable limit", (n + 1) * dt_));
  }

 private:
  // v_{n+1/2} = v_{n-1/2} + dt a_n, u_{n+1} = u_n + dt v_{n+1/2}, in one pass; the same for the vehicle.
  void predict() {
    if (!damping_.empty()) u_prev_ = x_.u;
    central_difference_update(static_cast<int>(vh_.size()), dt_, x_.a.data(), vh_.data(), x_.u.data());
    for (auto& d : damping_) d.advance(u_prev_.data(), x_.u.data());
    zvh_ += dt_ * x_.za;
    x_.z += dt_ * zvh_;
    if (lat_) lat_->predict();
  }

  // Hertz forces at step n from the new displacements, then the accelerations.
  void contact_and_accelerations(std::size_t n) {
    const double C_H = m_.hertz_constant;
    auto& F = x_.F;
    const int nw = static_cast<int>(V_.wheel_dofs.size());
    if (lat_) {
      std::vector<double> cx(nw);
      for (int w = 0; w < nw; ++w) cx[w] = m_.trajectories[w].contact_x_m[n];
      lat_->points(cx);  // and the lateral contact forces of the new displacements
    }
    for (int w = 0; w < nw; ++w) {
      auto& p = x_.pts[w];
      p = T_.rail_point(m_.trajectories[w].contact_x_m[n]);
      const double d0 = x_.z(V_.wheel_dofs[w]) - dot4(p, x_.u.data()) - m_.trajectories[w].drop_m[n] -
                        (lat_ ? lat_->vertical_offset(w) : 0.0);
      F(w) = solve_hertz_scalar(C_H, d0, p.local_compliance, x_.delta_prev[w]);
      x_.delta_prev[w] = F(w) > 0 ? std::cbrt((F(w) / C_H) * (F(w) / C_H)) : 0.0;
    }
    force_ = fg_;
    Ks_.apply(x_.u, force_, -1.0, 1.0);
    Cs_.apply(vh_, force_, -1.0, 1.0);
    for (const auto& d : damping_) d.add_branch_force(force_, -1.0);
    fv_ = V_.gravity;
    fv_.noalias() -= V_.K * x_.z;
    fv_.noalias() -= V_.C * zvh_;
    for (int w = 0; w < nw; ++w) {
      const auto& p = x_.pts[w];
      for (int q = 0; q < 4; ++q) force_(p.dofs[q]) += p.shape(q) * F(w);
      fv_(V_.wheel_dofs[w]) -= F(w);
    }
    scale(static_cast<int>(force_.size()), minv_.data(), force_.data(), x_.a.data());
    x_.za = mvinv_.cwiseProduct(fv_);
    if (lat_) lat_->accelerations(F);
  }

  const InteractionModel& m_;
  const track::FeTrack& T_;
  const vehicle::VehicleModel& V_;
  State& x_;
  double dt_;
  const VectorXd& fg_;
  const DiagonalBandOperator Ks_, Cs_;
  std::vector<ViscoelasticForces> damping_;  // material damping of the rail and pads
  VectorXd minv_, mvinv_, vh_, zvh_, force_, fv_, u_prev_;
  std::optional<LateralExplicit> lat_;  // the lateral-torsional rail, when coupled
};

// Static equilibrium at t = 0: the initial state, at rest.
State initial_state(const InteractionModel& m, InteractionResult& res) {
  const auto& T = *m.track;
  const int nt = T.dof_count(), nv = m.vehicle->dof_count();
  const int nw = static_cast<int>(m.vehicle->wheel_dofs.size());
  std::vector<double> cx0(nw), e0(nw);
  for (int w = 0; w < nw; ++w) {
    cx0[w] = m.trajectories[w].contact_x_m[0];
    e0[w] = m.trajectories[w].drop_m[0];
  }
  const StaticState st = static_equilibrium(m, cx0, e0);
  res.static_track_displacement = st.u;
  for (int w = 0; w < nw; ++w) res.wheels[w].static_force_N = st.force(w);
  State x;
  x.u = st.u;
  x.v = VectorXd::Zero(nt);
  x.a = VectorXd::Zero(nt);
  x.z = st.z;
  x.zv = VectorXd::Zero(nv);
  x.za = VectorXd::Zero(nv);
  x.F = st.force;
  x.delta_prev.assign(nw, 0.0);
  for (int w = 0; w < nw; ++w) x.pts.push_back(T.rail_point(cx0[w]));
  x.v_base = &x.v;
  if (m.lateral) x.lat = lateral_initial_state(*m.lateral, st.lateral_u, cx0);
  return x;
}

template <class Stepper>
void time_loop(Stepper& stepper, const SolverSettings& s, State& x, Recorder& rec,
               const ProgressCallback& progress, std::chrono::steady_clock::time_point wall0) {
  for (std::size_t n = 0; n < s.steps; ++n) {
    stepper.step(n);
    const double t1 = (n + 1) * s.dt_s;
    rec.record(n + 1, t1, x);
    rec.statistics(n + 1, t1, x);
    if (progress && ((n + 1) % 2000 == 0 || n + 1 == s.steps)) {
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      progress(static_cast<double>(n + 1) / s.steps, (n + 1) * s.dt_s, wall);
    }
  }
}

}  // namespace

InteractionResult simulate(const InteractionModel& m, const SolverSettings& s, const ProgressCallback& progress) {
  const auto wall0 = std::chrono::steady_clock::now();
  const auto& T = *m.track;
  RAILNOISE_ASSERT(m.trajectories.size() == m.vehicle->wheel_dofs.size(), "one trajectory per wheel");
  for (const auto& tr : m.trajectories)
    RAILNOISE_ASSERT(tr.drop_m.size() >= s.steps + 1, "trajectory shorter than the run");

  InteractionResult res;
  res.dt_s = s.dt_s;
  res.steps = s.steps;
  res.record_every = s.record_every;
  Recorder rec(m, s, res);
  State x = initial_state(m, res);
  x.v_base = &x.v;  // into this State (initial_state's pointers were into its own copy)
  if (x.lat) x.lat->v_base = &x.lat->v;
  const VectorXd fg = Eigen::Map<const VectorXd>(T.gravity_load().data(), T.dof_count());
  rec.record(0, 0.0, x);
  rec.statistics(0, 0.0, x);
  if (s.scheme == Scheme::Newmark) {
    NewmarkStepper stepper(m, s.dt_s, fg, x);
    time_loop(stepper, s, x, rec, progress, wall0);
  } else {
    CentralDifferenceStepper stepper(m, s.dt_s, fg, x);
    time_loop(stepper, s, x, rec, progress, wall0);
  }
  rec.finish();
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

double track_input_power(const InteractionResult& r) {
  double total = 0;
  for (const auto& w : r.wheels) {
    double s = 0;
    for (std::size_t i = 0; i < w.force_N.size(); ++i) s += w.force_N[i] * w.rail.v[i];
    total += s / static_cast<double>(std::max<std::size_t>(1, w.force_N.size()));
  }
  return total;
}

}  // namespace railnoise::dynamics
