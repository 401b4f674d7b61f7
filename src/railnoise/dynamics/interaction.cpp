// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/dynamics/interaction.hpp"

#include <fmt/format.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "railnoise/core/error.hpp"
#include "railnoise/dynamics/newmark.hpp"

namespace railnoise::dynamics {

using Eigen::VectorXd;

double solve_hertz_scalar(double C_H, double delta0, double a, double delta_guess) {
  if (delta0 <= 0.0) return 0.0;
  if (a <= 0.0) return C_H * delta0 * std::sqrt(delta0);
  double d = (delta_guess > 0.0 && delta_guess < delta0) ? delta_guess : delta0;
  for (int it = 0; it < 100; ++it) {
    const double sq = std::sqrt(d);
    const double psi = d + a * C_H * d * sq - delta0;
    const double dpsi = 1.0 + 1.5 * a * C_H * sq;
    double next = d - psi / dpsi;
    if (next <= 0.0) next = 0.5 * d;
    if (next > delta0) next = delta0;
    const bool done = std::abs(next - d) <= 1e-15 * delta0 + 1e-300;
    d = next;
    if (done) break;
  }
  return C_H * d * std::sqrt(d);
}

namespace {

// Series stiffness of Hertz spring and local rail compliance at force F.
double contact_tangent(double C_H, double F, double local_compliance) {
  const double kH = 1.5 * std::cbrt(C_H * C_H * std::max(F, 1e-3));
  return 1.0 / (1.0 / kH + local_compliance);
}

double dot4(const track::RailPoint& p, const double* u) {
  return p.shape(0) * u[p.dofs[0]] + p.shape(1) * u[p.dofs[1]] + p.shape(2) * u[p.dofs[2]] +
         p.shape(3) * u[p.dofs[3]];
}

}  // namespace

StaticState static_equilibrium(const InteractionModel& m, const std::vector<double>& contact_x,
                               const std::vector<double>& drops) {
  const auto& T = *m.track;
  const auto& V = *m.vehicle;
  const int nt = T.dof_count(), nv = V.dof_count(), n = nt + nv;
  const int nw = static_cast<int>(V.wheel_dofs.size());
  std::vector<Eigen::Triplet<double>> trip;
  const Eigen::SparseMatrix<double> Kt = T.stiffness().to_sparse();
  for (int k = 0; k < Kt.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(Kt, k); it; ++it) trip.emplace_back(it.row(), it.col(), it.value());
  for (int i = 0; i < nv; ++i)
    for (int j = 0; j < nv; ++j)
      if (V.K(i, j) != 0.0) trip.emplace_back(nt + i, nt + j, V.K(i, j));
  Eigen::SparseMatrix<double> K(n, n);
  K.setFromTriplets(trip.begin(), trip.end());

  VectorXd f(n);
  for (int i = 0; i < nt; ++i) f(i) = T.gravity_load()[i];
  f.tail(nv) = V.gravity;

  std::vector<track::RailPoint> pts;
  for (int w = 0; w < nw; ++w) pts.push_back(T.rail_point(contact_x[w]));

  auto gap = [&](int w, const VectorXd& yy) {
    return yy(nt + V.wheel_dofs[w]) - dot4(pts[w], yy.data()) - drops[w];
  };
  // b_w = [N on the rail DOFs; -1 on the wheel DOF]: the contact force F_w acts as +b_w F_w.
  auto contact_vector = [&](int w) {
    std::vector<std::pair<int, double>> b;
    for (int q = 0; q < 4; ++q) b.emplace_back(pts[w].dofs[q], pts[w].shape(q));
    b.emplace_back(nt + V.wheel_dofs[w], -1.0);
    return b;
  };
  auto solve = [&](const std::vector<double>& k, const VectorXd& rhs) {
    std::vector<Eigen::Triplet<double>> jt;
    for (int w = 0; w < nw; ++w)
      for (auto [i, bi] : contact_vector(w))
        for (auto [j, bj] : contact_vector(w)) jt.emplace_back(i, j, k[w] * bi * bj);
    Eigen::SparseMatrix<double> J(n, n);
    J.setFromTriplets(jt.begin(), jt.end());
    J += K;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(J);
    if (ldlt.info() != Eigen::Success)
      throw NumericalError("static equilibrium: the system matrix could not be factored");
    return VectorXd(ldlt.solve(rhs));
  };

  // Start: contacts as linear springs k0 (linearised Hertz at an equal share of the weight),
  // (K + sum k0 b b^T) y = f - sum k0 e b.
  const double share = V.total_weight_N() / nw;
  std::vector<double> k(nw, contact_tangent(m.hertz_constant, share, 0.0));
  VectorXd rhs0 = f;
  for (int w = 0; w < nw; ++w)
    for (auto [i, bi] : contact_vector(w)) rhs0(i) -= k[w] * drops[w] * bi;
  VectorXd y = solve(k, rhs0);

  // Newton with the exact law (and the local rail compliance in series).
  VectorXd F(nw);
  for (int iter = 0;; ++iter) {
    VectorXd r = K * y - f;
    for (int w = 0; w < nw; ++w) {
      F(w) = solve_hertz_scalar(m.hertz_constant, gap(w, y), pts[w].local_compliance, 0.0);
      k[w] = contact_tangent(m.hertz_constant, F(w), pts[w].local_compliance);
      for (auto [i, bi] : contact_vector(w)) r(i) -= bi * F(w);
    }
    const VectorXd dy = solve(k, -r);
    y += dy;
    if (dy.norm() <= 1e-12 * std::max(1e-9, y.norm())) break;
    if (iter == 100) throw NumericalError("static equilibrium did not converge in 100 Newton steps");
  }
  StaticState s;
  s.u = y.head(nt);
  s.z = y.tail(nv);
  s.force.resize(nw);
  for (int w = 0; w < nw; ++w)
    s.force(w) = solve_hertz_scalar(m.hertz_constant, gap(w, y), pts[w].local_compliance, 0.0);
  return s;
}

double highest_natural_frequency(const track::FeTrack& track, double contact_stiffness) {
  const DiagonalBandOperator K(track.stiffness());
  const auto mdiag = track.mass().diagonal();
  const int n = track.dof_count();
  // Power iteration on M^{-1/2} K M^{-1/2} (symmetric), Rayleigh quotient.
  VectorXd x = VectorXd::Ones(n), y(n), s(n);
  for (int i = 0; i < n; ++i) s(i) = 1.0 / std::sqrt(mdiag[i]);
  for (int i = 0; i < n; ++i) x(i) = (i % 2 ? 1.0 : -1.0) * (1.0 + 0.1 * std::sin(i));
  x.normalize();
  double lambda = 0;
  for (int it = 0; it < 3000; ++it) {
    VectorXd t = s.cwiseProduct(x);
    K.apply(t, y);
    y = s.cwiseProduct(y);
    const double l = x.dot(y);
    x = y.normalized();
    if (it > 50 && std::abs(l - lambda) <= 1e-10 * l) {
      lambda = l;
      break;
    }
    lambda = l;
  }
  // Weyl: adding k e e^T raises the largest eigenvalue of M^{-1/2} K M^{-1/2} by at most k / m_min.
  double m_min = 1e300;
  for (double x0 : track.rail_node_x()) {
    const auto p = track.rail_point(x0);
    m_min = std::min({m_min, mdiag[p.dofs[0]], mdiag[p.dofs[2]]});
  }
  return std::sqrt(lambda * 1.0001 + contact_stiffness / m_min);
}

// ---------------------------------------------------------------------------------------------
namespace {

struct Recorder {
  InteractionResult& r;
  const SolverSettings& s;
  void begin(const InteractionModel& m) {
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
    for (const auto& p : m.probes) r.probe_names.push_back(p.name);
    r.probes.resize(m.probes.size());
  }
};

struct ProbeEval {
  std::vector<track::RailPoint> rail_points;
  void init(const InteractionModel& m) {
    for (const auto& p : m.probes) {
      if (p.kind == Probe::Kind::Rail) rail_points.push_back(m.track->rail_point(p.x_m));
      else if (p.kind == Probe::Kind::Fishplate) rail_points.push_back(m.track->fishplate_point(p.x_m));
      else rail_points.emplace_back();
    }
  }
  double value(const InteractionModel& m, std::size_t k, const double* track_x, const double* veh_x) const {
    const auto& p = m.probes[k];
    switch (p.kind) {
      case Probe::Kind::Rail:
      case Probe::Kind::Fishplate: return dot4(rail_points[k], track_x);
      case Probe::Kind::Sleeper: return track_x[m.track->sleeper_dof(p.support)];
      case Probe::Kind::Wheel: return veh_x[p.vehicle_dof];
    }
    return 0;
  }
};

}  // namespace

InteractionResult simulate(const InteractionModel& m, const SolverSettings& s,
                           const ProgressCallback& progress) {
  const auto wall0 = std::chrono::steady_clock::now();
  const auto& T = *m.track;
  const auto& V = *m.vehicle;
  const int nt = T.dof_count(), nv = V.dof_count();
  const int nw = static_cast<int>(V.wheel_dofs.size());
  const double dt = s.dt_s, C_H = m.hertz_constant;
  RAILNOISE_ASSERT(static_cast<int>(m.trajectories.size()) == nw, "one trajectory per wheel");
  for (const auto& tr : m.trajectories)
    RAILNOISE_ASSERT(tr.drop_m.size() >= s.steps + 1, "trajectory shorter than the run");

  InteractionResult res;
  res.dt_s = dt;
  res.steps = s.steps;
  Recorder rec{res, s};
  rec.begin(m);
  ProbeEval probes;
  probes.init(m);

  // Static equilibrium at t = 0.
  std::vector<double> cx0(nw), e0(nw);
  for (int w = 0; w < nw; ++w) {
    cx0[w] = m.trajectories[w].contact_x_m[0];
    e0[w] = m.trajectories[w].drop_m[0];
  }
  const StaticState st = static_equilibrium(m, cx0, e0);
  res.static_track_displacement = st.u;
  for (int w = 0; w < nw; ++w) res.wheels[w].static_force_N = st.force(w);

  VectorXd u = st.u, v = VectorXd::Zero(nt), a = VectorXd::Zero(nt);
  VectorXd z = st.z, zv = VectorXd::Zero(nv), za = VectorXd::Zero(nv);
  VectorXd F = st.force;
  std::vector<double> delta_prev(nw, 0.0);
  std::vector<track::RailPoint> pts(nw);
  VectorXd rhs(nt), tmp(nt), rv(nv);
  const VectorXd fg = Eigen::Map<const VectorXd>(T.gravity_load().data(), nt);

  // Vibration field points.
  std::vector<track::RailPoint> field_points;
  for (double x : m.field_rail_x_m) field_points.push_back(T.rail_point(x));
  res.field_rail_x_m = m.field_rail_x_m;
  res.field_rail_v.resize(field_points.size());
  if (m.field_sleepers) {
    for (const auto& sp : T.layout().supports) res.field_sleeper_x_m.push_back(sp.x_m);
    res.field_sleeper_v.resize(T.layout().supports.size());
  }
  for (auto& h : res.field_rail_v) h.reserve(s.steps / s.record_every + 1);
  for (auto& h : res.field_sleeper_v) h.reserve(s.steps / s.record_every + 1);

  // Track velocity = v_base + v_c * a (Newmark: v itself; central difference: the half-step
  // velocity plus dt/2 times the acceleration, evaluated only where it is recorded).
  const VectorXd* v_base = &v;
  double v_c = 0.0;
  auto record = [&](std::size_t n, double t) {
    if (n % s.record_every != 0) return;
    res.t_s.push_back(t);
    for (int w = 0; w < nw; ++w) {
      auto& h = res.wheels[w];
      const auto& p = pts[w];
      h.x_wheel_m.push_back(s.lead_start_x_m - V.wheel_offset_m[w] + s.speed_m_per_s * t);
      h.x_contact_m.push_back(m.trajectories[w].contact_x_m[n]);
      h.drop_m.push_back(m.trajectories[w].drop_m[n]);
      h.force_N.push_back(F(w));
      const int wd = V.wheel_dofs[w];
      h.wheel.u.push_back(z(wd));
      h.wheel.v.push_back(zv(wd));
      h.wheel.a.push_back(za(wd));
      h.rail.u.push_back(dot4(p, u.data()) + p.local_compliance * F(w));
      h.rail.v.push_back(dot4(p, v_base->data()) + v_c * dot4(p, a.data()));
      h.rail.a.push_back(dot4(p, a.data()));
    }
    for (std::size_t k = 0; k < field_points.size(); ++k)
      res.field_rail_v[k].push_back(dot4(field_points[k], v_base->data()) + v_c * dot4(field_points[k], a.data()));
    for (std::size_t k = 0; k < res.field_sleeper_v.size(); ++k) {
      const int d = T.sleeper_dof(static_cast<int>(k));
      res.field_sleeper_v[k].push_back((*v_base)(d) + v_c * a(d));
    }
    for (std::size_t k = 0; k < m.probes.size(); ++k) {
      res.probes[k].u.push_back(probes.value(m, k, u.data(), z.data()));
      res.probes[k].v.push_back(probes.value(m, k, v_base->data(), zv.data()) +
                                (m.probes[k].kind == Probe::Kind::Wheel ? 0.0 : v_c * probes.value(m, k, a.data(), za.data())));
      res.probes[k].a.push_back(probes.value(m, k, a.data(), za.data()));
    }
  };
  auto statistics = [&](std::size_t n, double t) {
    for (int w = 0; w < nw; ++w) {
      auto& h = res.wheels[w];
      if (F(w) > h.peak_force_N) {
        h.peak_force_N = F(w);
        h.t_at_peak_s = t;
        h.x_at_peak_m = m.trajectories[w].contact_x_m[n];
      }
      h.min_force_N = std::min(h.min_force_N, F(w));
      if (F(w) <= 0.0 && n > 0) h.contact_loss_s += dt;
    }
  };
  auto report = [&](std::size_t n) {
    if (!progress || (n % 2000 != 0 && n != s.steps)) return;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    progress(static_cast<double>(n) / s.steps, n * dt, wall);
  };
  for (int w = 0; w < nw; ++w) pts[w] = T.rail_point(cx0[w]);
  record(0, 0.0);
  statistics(0, 0.0);

  if (s.scheme == Scheme::Newmark) {
    // Average acceleration (beta = 1/4, gamma = 1/2): unconditionally stable, no numerical damping.
    const double a0 = 4.0 / (dt * dt), a1 = 2.0 / dt, a2 = 4.0 / dt;
    NewmarkIntegrator track_step(T.stiffness(), T.mass(), T.damping(), fg, dt);
    track_step.set_state(u, v, a);
    const Eigen::MatrixXd Gv = (V.K + a0 * V.M + a1 * V.C).inverse();
    const Eigen::MatrixXd VM = V.M, VC = V.C;
    // Columns of Keff^{-1} for the 4 DOFs of the element under each wheel (refreshed on change).
    std::vector<Eigen::MatrixXd> H(nw, Eigen::MatrixXd::Zero(nt, 4));
    std::vector<int> H_element(nw, -1);
    std::vector<VectorXd> hN(nw, VectorXd::Zero(nt));
    Eigen::MatrixXd A(nw, nw);
    VectorXd dstar(nw), col(nt), z_old(nv), zr(nv);

    for (std::size_t n = 0; n < s.steps; ++n) {
      const double t1 = (n + 1) * dt;
      // Predictor: response to everything but the contact forces of step n+1.
      rhs = track_step.predict();  // u*
      zr.noalias() = a0 * z + a2 * zv + za;
      rv.noalias() = VM * zr;
      zr.noalias() = a1 * z + zv;
      rv.noalias() += VC * zr;
      rv += V.gravity;
      z_old = z;
      z.noalias() = Gv * rv;  // z*
      // Contact compliances at the new contact points.
      for (int w = 0; w < nw; ++w) {
        pts[w] = T.rail_point(m.trajectories[w].contact_x_m[n + 1]);
        if (pts[w].element != H_element[w]) {
          for (int q = 0; q < 4; ++q) {
            col.setZero();
            col(pts[w].dofs[q]) = 1.0;
            track_step.solve_in_place(col);
            H[w].col(q) = col;
          }
          H_element[w] = pts[w].element;
        }
        hN[w].noalias() = H[w] * pts[w].shape;
        dstar(w) = z(V.wheel_dofs[w]) - dot4(pts[w], rhs.data()) - m.trajectories[w].drop_m[n + 1];
      }
      for (int i = 0; i < nw; ++i)
        for (int j = 0; j < nw; ++j)
          A(i, j) = dot4(pts[i], hN[j].data()) + Gv(V.wheel_dofs[i], V.wheel_dofs[j]) +
                    (i == j ? pts[i].local_compliance : 0.0);
      // Nonlinear Gauss-Seidel over the wheels (exact scalar solves; cross terms are small).
      for (int sweep = 0; sweep < 200; ++sweep) {
        double change = 0.0;
        for (int i = 0; i < nw; ++i) {
          double d0 = dstar(i);
          for (int j = 0; j < nw; ++j)
            if (j != i) d0 -= A(i, j) * F(j);
          const double Fi = solve_hertz_scalar(C_H, d0, A(i, i), delta_prev[i]);
          change = std::max(change, std::abs(Fi - F(i)));
          F(i) = Fi;
          delta_prev[i] = Fi > 0 ? std::cbrt((Fi / C_H) * (Fi / C_H)) : 0.0;
        }
        if (nw == 1 || change <= 1e-9 * (1.0 + F.cwiseAbs().maxCoeff())) break;
        if (sweep == 199) throw NumericalError(fmt::format("contact forces did not converge at t = {:.6f} s", t1));
      }
      // Corrector: add the response to the contact forces, then Newmark updates of v and a.
      for (int w = 0; w < nw; ++w) {
        rhs.noalias() += F(w) * hN[w];
        z.noalias() -= F(w) * Gv.col(V.wheel_dofs[w]);
      }
      track_step.correct(rhs);
      u = track_step.u();
      v = track_step.v();
      a = track_step.a();
      zr.noalias() = a0 * (z - z_old) - a2 * zv - za;
      zv.noalias() += 0.5 * dt * (za + zr);
      za = zr;
      record(n + 1, t1);
      statistics(n + 1, t1);
      report(n + 1);
    }
  } else {
    // Central difference with half-step velocities and lumped (diagonal) mass; damping forces use
    // the velocity half a step behind (explicit).
    RAILNOISE_ASSERT(T.mass().is_diagonal(), "central difference needs the lumped mass matrix");
    const VectorXd minv = Eigen::Map<const VectorXd>(T.mass().diagonal().data(), nt).cwiseInverse();
    const VectorXd mvinv = V.M.diagonal().cwiseInverse();
    VectorXd vh = VectorXd::Zero(nt), zvh = VectorXd::Zero(nv), force(nt), fv(nv);
    const DiagonalBandOperator Ks(T.stiffness()), Cs(T.damping());
    auto accelerations = [&](std::size_t n) {
      for (int w = 0; w < nw; ++w) {
        pts[w] = T.rail_point(m.trajectories[w].contact_x_m[n]);
        const double d0 = z(V.wheel_dofs[w]) - dot4(pts[w], u.data()) - m.trajectories[w].drop_m[n];
        F(w) = solve_hertz_scalar(C_H, d0, pts[w].local_compliance, delta_prev[w]);
        delta_prev[w] = F(w) > 0 ? std::cbrt((F(w) / C_H) * (F(w) / C_H)) : 0.0;
      }
      force = fg;
      Ks.apply(u, force, -1.0, 1.0);
      Cs.apply(vh, force, -1.0, 1.0);
      fv = V.gravity;
      fv.noalias() -= V.K * z;
      fv.noalias() -= V.C * zvh;
      for (int w = 0; w < nw; ++w) {
        for (int q = 0; q < 4; ++q) force(pts[w].dofs[q]) += pts[w].shape(q) * F(w);
        fv(V.wheel_dofs[w]) -= F(w);
      }
      a = minv.cwiseProduct(force);
      za = mvinv.cwiseProduct(fv);
    };
    accelerations(0);
    v_base = &vh;
    v_c = 0.5 * dt;
    for (std::size_t n = 0; n < s.steps; ++n) {
      {  // v_{n+1/2} = v_{n-1/2} + dt a_n, u_{n+1} = u_n + dt v_{n+1/2}, in one pass
        double* __restrict pv = vh.data();
        double* __restrict pu = u.data();
        const double* __restrict pa = a.data();
        for (int i = 0; i < nt; ++i) {
          pv[i] += dt * pa[i];
          pu[i] += dt * pv[i];
        }
      }
      zvh += dt * za;
      z += dt * zvh;
      const double t1 = (n + 1) * dt;
      accelerations(n + 1);
      zv = zvh + 0.5 * dt * za;
      if (!std::isfinite(u(0)) || !std::isfinite(z(0)))
        throw NumericalError(fmt::format("central difference diverged at t = {:.6f} s: the time "
                                         "step is above the stable limit", t1));
      record(n + 1, t1);
      statistics(n + 1, t1);
      report(n + 1);
    }
  }
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

}  // namespace railnoise::dynamics
