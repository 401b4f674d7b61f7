// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/vehicle/vehicle_model.hpp"

namespace railnoise::vehicle {

namespace {

// A point of a rigid body: vertical displacement = z + s * pitch (s forward from its centre).
struct BodyPoint {
  int bounce = -1;
  int pitch = -1;  // -1: no pitch DOF
  double s = 0.0;
};

// Spring (or dashpot) of value k between two body points: adds k b b^T, b the point map.
void connect(Eigen::MatrixXd& A, const BodyPoint& p, const BodyPoint& q, double k) {
  Eigen::VectorXd b = Eigen::VectorXd::Zero(A.rows());
  b(p.bounce) += 1.0;
  if (p.pitch >= 0) b(p.pitch) += p.s;
  b(q.bounce) -= 1.0;
  if (q.pitch >= 0) b(q.pitch) -= q.s;
  A += k * b * b.transpose();
}

}  // namespace

VehicleModel build_vehicle(const VehicleOptions& o, double g) {
  VehicleModel v;
  v.wheel_radius_m = o.wheel_radius_m;
  if (o.model == "wheel") {
    const int n = 2;
    v.M = Eigen::MatrixXd::Zero(n, n);
    v.C = v.K = v.M;
    v.M(0, 0) = o.sprung_mass_kg;
    v.M(1, 1) = o.wheel_mass_kg;
    connect(v.K, {0}, {1}, o.primary_stiffness_N_per_m);
    connect(v.C, {0}, {1}, o.primary_damping_N_s_per_m);
    v.dof_names = {"sprung_mass", "wheel1"};
    v.wheel_dofs = {1};
    v.wheel_offset_m = {0.0};
  } else {
    // Half of the car on this rail: masses and inertias halved; one primary spring per wheel,
    // one secondary spring per bogie side.
    const int n = 10;
    v.M = Eigen::MatrixXd::Zero(n, n);
    v.C = v.K = v.M;
    v.M(0, 0) = 0.5 * o.carbody_mass_kg;
    v.M(1, 1) = 0.5 * o.carbody_pitch_inertia_kg_m2;
    const double lc = 0.5 * o.bogie_centre_distance_m, lb = 0.5 * o.bogie_wheelbase_m;
    v.dof_names = {"carbody", "carbody_pitch", "bogie1", "bogie1_pitch", "bogie2", "bogie2_pitch"};
    for (int b = 0; b < 2; ++b) {
      const int zb = 2 + 2 * b, pb = 3 + 2 * b;
      v.M(zb, zb) = 0.5 * o.bogie_mass_kg;
      v.M(pb, pb) = 0.5 * o.bogie_pitch_inertia_kg_m2;
      const double s_bogie = (b == 0) ? lc : -lc;  // bogie 1 leads
      connect(v.K, {0, 1, s_bogie}, {zb, pb, 0.0}, o.secondary_stiffness_N_per_m);
      connect(v.C, {0, 1, s_bogie}, {zb, pb, 0.0}, o.secondary_damping_N_s_per_m);
      for (int w = 0; w < 2; ++w) {
        const int zw = 6 + 2 * b + w;
        const double s_wheel = (w == 0) ? lb : -lb;
        v.M(zw, zw) = o.wheel_mass_kg;
        connect(v.K, {zb, pb, s_wheel}, {zw}, o.primary_stiffness_N_per_m);
        connect(v.C, {zb, pb, s_wheel}, {zw}, o.primary_damping_N_s_per_m);
        v.wheel_dofs.push_back(zw);
        v.wheel_offset_m.push_back((lc + lb) - (s_bogie + s_wheel));
      }
    }
    for (int w = 1; w <= 4; ++w) v.dof_names.push_back("wheel" + std::to_string(w));
  }
  for (std::size_t w = 0; w < v.wheel_dofs.size(); ++w) v.wheel_names.push_back("wheel" + std::to_string(w + 1));
  v.gravity = Eigen::VectorXd::Zero(v.M.rows());
  for (int i = 0; i < v.M.rows(); ++i)
    if (v.dof_names[i].find("pitch") == std::string::npos) v.gravity(i) = v.M(i, i) * g;
  return v;
}

}  // namespace railnoise::vehicle
