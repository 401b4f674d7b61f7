// SPDX-License-Identifier: GPL-3.0-or-later
// Forced response of the waveguide rail (docs/waveguide.md §5): load and response patches on the
// section, the support (continuous spring layer under the foot, or discrete supports by the free
// waveguide's Green's function, Heckl's method), point and transfer receptances by wave (residue)
// superposition, the waves themselves with labels.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "railnoise/track/analytic.hpp"
#include "railnoise/waveguide/safe.hpp"

namespace railnoise::waveguide {

// Nodal weight vectors (3 nodes entries, on u_y or u_z only): a uniform traction of 1 N in total over
// a patch, which is also the weighting whose product with U gives the patch's mean displacement.
struct SectionPatches {
  Eigen::VectorXd head_vertical;   // u_z, on the head top within |y - y_top| <= load_width / 2
  Eigen::VectorXd head_lateral;    // u_y, on the head side (largest y) within load_width / 2 of its mid-height
  Eigen::VectorXd foot_vertical;   // u_z, uniform over the foot bottom (z = z_min)
  Eigen::VectorXd foot_rocking;    // u_z, linear in y: sum_i w_i y_i = 1 (a unit moment; the mean rotation)
  Eigen::VectorXd foot_lateral;    // u_y, uniform over the foot bottom
  Eigen::SparseMatrix<double> foot_layer;          // int_foot N_i N_j dy / b on u_z: a layer of 1 N/m per m of rail in total
  Eigen::SparseMatrix<double> foot_layer_lateral;  // the same on u_y
  Eigen::VectorXd section_vertical;  // u_z weighted by int N_i dA / A: the section's mean (a beam's) displacement
  Eigen::VectorXd section_lateral;   // the same on u_y
  double foot_width_m = 0.0;
  double foot_rocking_arm_m2 = 0.0;  // int y^2 dy / b (so that a layer s gives the rocking stiffness s * this)
  Point head_point, side_point;      // patch centres
};
SectionPatches section_patches(const SectionMesh& mesh, double load_width_m);

// The wheel/rail contact on the head top, for the frequency-domain rolling path (docs/waveguide.md
// §5.6). Loads: uniform tractions of 1 N over the head-top patch (load_width wide) centred at the
// contact point, vertical (u_z) and tangential-lateral (u_y). Responses: the head's rigid-body motion
// (least-squares translation and rotation over the head region, the top fifth of the section's height)
// evaluated at the contact point -- the motion of the rail's "distant points" in Hertz's sense, so
// the local (Boussinesq) compliance under the patch, which the Hertz spring already holds, is not
// counted again -- and the section's mean vertical displacement (what radiates; a beam's u).
struct ContactPatches {
  Eigen::VectorXd load_vertical, load_lateral;    // tractions on u_z / u_y
  Eigen::VectorXd patch_vertical;                 // the load's own patch-mean u_z (the local compliance's reference)
  Eigen::VectorXd head_vertical, head_lateral;    // head rigid-body motion at the contact point (u_z, u_y)
  Eigen::VectorXd section_vertical;               // mean u_z over the section
  Point contact_point, head_centroid;
  double head_area_m2 = 0.0;
};
// offset_m: the contact's lateral position from the head top's centre (+y). Throws InputError
// (contact.lateral_offset) when the patch leaves the head top.
ContactPatches contact_patches(const SectionMesh& mesh, double load_width_m, double offset_m);

struct SupportModel {
  std::string type = "continuous";      // continuous | discrete | free
  track::analytic::SupportProperties support;
  double sleeper_spacing_m = 0.6;
  double lateral_stiffness_ratio = 0.1;  // lateral pad stiffness / vertical (assumed, docs/waveguide.md §5.2)
  int supports_each_side = 40;           // discrete: supports beyond the farthest response point
  double load_offset_m = 0.3;            // discrete: load position from the nearest support (0: above it)
  double pad_length_m = 0.15;            // discrete: length of each support along the rail
};
void check_support(const SupportModel& s);

struct WaveResult {
  cplx kappa;             // rad/m, Im <= 0
  std::string label;
  double decay_dB_per_m;  // 8.686 |Im kappa|
  bool propagating;       // |Im kappa| < Re kappa
};

// Receptances (m/N) at one frequency: vertical force on the head patch, mean vertical displacement
// of the head patch at distance x; the same laterally on the head side.
struct FrequencyResponse {
  double f_Hz = 0.0;
  std::vector<cplx> vertical, lateral;  // at each x of the request (x = 0: point receptance)
  // Continuous support / free rail: the waves with the head-patch amplitudes a_j (vertical,
  // lateral) of u(x)/F = sum_j a_j e^{-i kappa_j |x|}.
  std::vector<cplx> kappa, vertical_amplitude, lateral_amplitude;
};

// Where the load acts and the receptance is taken: the head patches (a wheel's contact), or the
// whole section (a load proportional to the area, the mean displacement: what a beam model means).
enum class ResponsePatch { head, section_mean };

// One frequency's solution of the supported rail (the waves; for discrete supports also the factorised
// Heckl system): receptances between any load and response patterns (vectors in the model's
// coordinates, WaveguideTrack::to_model) at any positions.
class RailSolution {
 public:
  // response . U(x_r) per unit load of pattern `force` at x_force (positions along the rail, m, from
  // support 0 for discrete supports), for each x_r in x_m (within the range the solution was made for).
  std::vector<cplx> transfer(const Eigen::VectorXd& force, double x_force_m, const Eigen::VectorXd& response,
                             const std::vector<double>& x_m) const;
  // Several responses to the same load ([response][x]): the Heckl system is solved once.
  std::vector<std::vector<cplx>> transfer(const Eigen::VectorXd& force, double x_force_m,
                                          const std::vector<Eigen::VectorXd>& responses, const std::vector<double>& x_m) const;
  const WaveBasis& waves() const { return waves_; }

 private:
  friend class WaveguideTrack;
  WaveBasis waves_;
  double load_length_ = 0, pad_length_ = 0, spacing_ = 0;
  bool discrete_ = false;
  int n_lo_ = 0, ns_ = 0;  // supports n_lo .. n_lo + ns - 1 at x = n L
  std::array<Eigen::VectorXcd, 3> P_;  // the foot coordinates projected on the waves
  std::array<cplx, 3> Kc_{};           // support stiffness of each coordinate
  Eigen::PartialPivLU<Eigen::MatrixXcd> lu_;
};

class WaveguideTrack {
 public:
  // `model` may be reduced (reduce_safe); `mesh` is the full model's mesh.
  WaveguideTrack(const SectionMesh& mesh, const SafeMatrices& full, const SafeMatrices& model, double loss_factor,
                 SupportModel support, double load_width_m, ResponsePatch response = ResponsePatch::head);
  // waves_out (optional): the waves of the same eigensolution, labelled (the free rail's for discrete supports).
  FrequencyResponse response(double f_Hz, const std::vector<double>& x_m, std::vector<WaveResult>* waves_out = nullptr) const;
  // The free or continuously supported rail's waves at f (labels from the section motion).
  std::vector<WaveResult> waves(double f_Hz) const;
  const SectionPatches& patches() const { return patches_; }
  // The solution at f for loads and responses within [x_lo, x_hi] (discrete supports: positions from
  // support 0; the supports cover that range and supports_each_side more on either side).
  RailSolution solution(double f_Hz, double x_lo_m, double x_hi_m) const;
  // A nodal weight vector in the model's coordinates.
  Eigen::VectorXd to_model(const Eigen::VectorXd& nodal) const { return model_.restrict_vector(nodal); }

 private:
  Eigen::SparseMatrix<cplx> continuous_layer(double omega) const;
  WaveBasis solve(double omega) const;
  std::vector<WaveResult> labelled(const WaveBasis& w) const;
  FrequencyResponse discrete_response(double f_Hz, const std::vector<double>& x_m, std::vector<WaveResult>* waves_out) const;
  ResponsePatch response_;
  const SectionMesh& mesh_;
  const SafeMatrices& model_;
  double eta_;
  double load_length_;  // the head patch's length along x (= its width)
  SupportModel support_;
  SectionPatches patches_;
  Eigen::VectorXd nodal_mass_;
  Eigen::VectorXd hv_, hl_, fv_, fr_, fl_;  // the patches in model coordinates
  Eigen::SparseMatrix<cplx> layer_v_, layer_l_;  // the foot layers in model coordinates
};

}  // namespace railnoise::waveguide
