// SPDX-License-Identifier: GPL-3.0-or-later
// Finite element track: Timoshenko rail elements on discrete supports
// (pad spring+dashpot -> sleeper mass -> ballast spring+dashpot -> ground), rail joints with a
// gap and fishplates bolted to both rail ends. Vertical motion; displacement positive downward.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "railnoise/core/band_matrix.hpp"
#include "railnoise/track/material_damping.hpp"
#include "railnoise/track/rail_section.hpp"
#include "railnoise/track/timoshenko_element.hpp"

namespace railnoise::track {

struct Support {
  int sleeper_index = 0;  // k in x = offset + k spacing
  double x_m = 0;
  double pad_stiffness_N_per_m = 0, pad_damping_N_s_per_m = 0;
  double sleeper_mass_kg = 0;
  double ballast_stiffness_N_per_m = 0, ballast_damping_N_s_per_m = 0;
};

struct Fishplate {
  double x_begin_m = 0, x_end_m = 0;
  BeamElementProperties beam;
  std::vector<double> bolt_x_m;
  double bolt_stiffness_N_per_m = 0;
  // Contact of the fishing surfaces: distributed vertical stiffness between fishplate and rail
  // (N/m per m), lumped at the common nodes with their tributary lengths. 0: bolts only.
  double interface_stiffness_N_per_m2 = 0;
};

// Slab track: the fastenings (the supports' pads) join the rail to a continuous concrete slab beam
// on a resilient layer (distributed spring + dashpot to the ground). The supports' sleeper mass and
// ballast are not used; "sleeper" results are the slab's displacement under each fastening.
struct Slab {
  BeamElementProperties beam;                 // per rail (half the slab)
  double layer_stiffness_N_per_m2 = 0;        // resilient layer per metre of slab
  double layer_damping_N_s_per_m2 = 0;
};

// Plain description of the track to assemble.
struct TrackLayout {
  RailSection rail;
  std::vector<std::pair<double, double>> rail_pieces;  // [x_begin, x_end] of each rail, sorted, disjoint
  std::vector<Support> supports;
  std::optional<Fishplate> fishplate;
  std::optional<Slab> slab;
  double max_element_length_m = 0.1;
  bool lumped_mass = false;
  double gravity_m_per_s2 = 9.81;
  // Non-reflecting ends: over this length at each outer rail end, viscous dampers from the rail to
  // the ground grow as c'(s) = c'_max s^2 (s = 0 at the zone's inner edge, 1 at the rail end).
  double absorbing_length_m = 0.0;
  double absorbing_damping_N_s_per_m2 = 0.0;  // c'_max
  // Material damping (track/material_damping.hpp): the rail elements' and the pads' stiffness
  // become generalised Maxwell stiffnesses. Absent: the rail is undamped, the pads only viscous.
  std::optional<ViscoelasticFit> rail_damping, pad_damping;
};

// A part of the stiffness with material damping: K_nominal (e.g. the rail elements at E) enters
// stiffness() at its relaxed fraction; the time integrators add the branches (dynamics/viscoelastic).
struct DampedStiffness {
  std::string name;  // "rail" or "pads"
  SymmetricBandMatrix nominal;
  ViscoelasticFit fit;
};

// A point on the rail: element, local position and the interpolation to its nodes.
struct RailPoint {
  int element = -1;
  double local_m = 0;           // position inside the element
  std::array<int, 4> dofs{};    // global (w1, theta1, w2, theta2)
  Eigen::Vector4d shape;        // deflection shape functions at the point
  double local_compliance = 0;  // clamped-element deflection per unit load (m/N)
};

class FeTrack {
 public:
  explicit FeTrack(TrackLayout layout);

  const TrackLayout& layout() const { return layout_; }
  int dof_count() const { return n_dof_; }
  int half_bandwidth() const { return kd_; }
  // With material damping the rail's and pads' parts enter at their relaxed fraction (static
  // stiffness); damped_parts() holds their nominal matrices and fits.
  const SymmetricBandMatrix& stiffness() const { return K_; }
  const std::vector<DampedStiffness>& damped_parts() const { return damped_; }
  const SymmetricBandMatrix& mass() const { return M_; }
  const SymmetricBandMatrix& damping() const { return C_; }
  // Stiffness of the rail elements only, at the nominal E (not the relaxed fraction).
  const SymmetricBandMatrix& rail_stiffness() const { return K_rail_; }
  const std::vector<double>& gravity_load() const { return f_gravity_; }

  // The rail point at x; throws InputError if x is not on a rail (in a gap or off the track).
  RailPoint rail_point(double x_m) const;
  bool on_rail(double x_m) const;
  // Point on the fishplate (for probes); throws if outside it.
  RailPoint fishplate_point(double x_m) const;

  int sleeper_dof(int support) const { return sleeper_dofs_[support]; }
  int support_of_sleeper(int sleeper_index) const;  // -1 if absent
  const std::vector<double>& rail_node_x() const { return rail_node_x_; }
  std::size_t element_count() const { return rail_elements_.size(); }
  // Rail element e's nodes (indices into rail_node_x()) and the rail piece a node lies on (for
  // models that share the rail's mesh, e.g. the lateral-torsional track of fe_lateral.hpp).
  std::pair<int, int> rail_element_nodes(std::size_t e) const { return {rail_elements_[e].node1, rail_elements_[e].node2}; }
  int rail_node_piece(int node) const { return rail_node_piece_[node]; }
  // The rail node on which support s sits.
  int support_rail_node(int s) const { return rail_node_at(layout_.supports[s].x_m, "a support"); }
  double max_element_length() const;
  double min_element_length() const;
  // Degrees of freedom at an outer end of the track (right = false: x_min, true: x_max): the rail
  // node's (w, theta), then the slab node's (w, theta) on a slab track.
  std::vector<int> outer_end_dofs(bool right) const;
  double x_min() const { return layout_.rail_pieces.front().first; }
  double x_max() const { return layout_.rail_pieces.back().second; }

  // Energy of a state (u relative to the reference configuration).
  double kinetic_energy(const Eigen::VectorXd& v) const;
  double strain_energy(const Eigen::VectorXd& u) const;

 private:
  struct Element {
    int node1, node2;  // indices into rail_node_x_/rail node dofs
    double x1, x2;
    TimoshenkoElement beam;
  };
  void build_mesh();
  void mesh_rail();
  void mesh_fishplate();
  void mesh_slab();
  void number_dofs();
  bool at_gap_edge(int rail_node) const;  // a rail end at a joint gap (not an outer track end)
  void assemble();
  int rail_node_at(double x, const char* what) const;  // throws InputError naming `what` if none
  int fish_node_at(double x) const;
  void compute_half_bandwidth(const std::vector<int>& support_node, const std::vector<std::pair<int, int>>& bolts);
  void add_beam(const Element& e, const std::vector<int>& wd, const std::vector<int>& td, double rhoA, bool rail);
  void assemble_beams();
  void assemble_supports(const std::vector<int>& support_node, const std::vector<std::pair<int, int>>& bolts);
  void assemble_absorbing_ends();
  void assemble_fishing_surfaces();
  static RailPoint point_in(const Element& e, int index, const std::vector<int>& w_dofs,
                            const std::vector<int>& t_dofs, double x);

  TrackLayout layout_;
  int n_dof_ = 0, kd_ = 0;
  std::vector<double> rail_node_x_;
  std::vector<int> rail_node_piece_;
  std::vector<int> rail_w_dof_, rail_t_dof_;
  std::vector<Element> rail_elements_;
  std::vector<double> fish_node_x_;
  std::vector<int> fish_w_dof_, fish_t_dof_;
  std::vector<Element> fish_elements_;
  std::vector<int> sleeper_dofs_;
  std::vector<double> slab_node_x_;
  std::vector<int> slab_w_dof_, slab_t_dof_;
  std::vector<Element> slab_elements_;
  mutable std::size_t last_element_ = 0;  // rail_point's search hint (not thread-safe across runs)
  SymmetricBandMatrix K_, M_, C_, K_rail_, K_pads_;
  std::vector<DampedStiffness> damped_;
  std::vector<double> f_gravity_;
};

}  // namespace railnoise::track
