// SPDX-License-Identifier: GPL-3.0-or-later
// Virtual hammer test (seed 000 §2.2.1): harmonic analysis of the FE track with the wheel removed,
// (K + i eta K_rail + i w C - w^2 M) u = f, receptance H_x = u/F and inertance H_a = (2 pi f)^2 H_x.
#pragma once

#include <complex>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "railnoise/core/band_matrix.hpp"
#include "railnoise/track/analytic_lateral.hpp"
#include "railnoise/track/fe_lateral.hpp"
#include "railnoise/track/fe_track.hpp"

namespace railnoise::dynamics {

struct FrfCurve {
  std::string label;   // "above_sleeper", "mid_span", "above_sleeper->mid_span" (transfer)
  double x_force_m = 0, x_response_m = 0;
  std::vector<std::complex<double>> receptance;  // m/N
};

struct Resonance {
  std::string name;       // track on ballast, rail on pads, pinned-pinned
  double estimate_Hz = 0; // simple-model estimate
  double found_Hz = 0;    // peak of the FE receptance (0 if none found)
  std::string where;      // which curve
};

// Track decay rate of one third-octave band (EN 15461:2008+A1:2010, Formula 1).
struct DecayRateBand {
  double f_Hz = 0;              // exact band centre
  std::string label;            // nominal frequency
  std::string direction;        // "vertical" (a lateral rail adds "lateral" rows)
  double decay_rate_dB_per_m = 0, floor_dB_per_m = 0;
  bool suitable = true;         // DR >= 2 DR_min (EN 15461: otherwise the band is flagged)
};

struct FrfResult {
  std::vector<double> f_Hz;
  std::vector<FrfCurve> curves;
  std::vector<Resonance> resonances;
  std::vector<double> peaks_above_sleeper_Hz, peaks_mid_span_Hz;
  std::vector<std::string> warnings;
  std::vector<DecayRateBand> decay_rates;
  double decay_x0_m = 0;               // the EN 15461 accelerometer (mid-span)
  std::vector<std::string> choices;    // how frf chose its track: case.resolved.toml and frf_summary.json
  std::string ends;                    // non_reflecting | absorbing | free
  // The rail's material damping as the FE realises it (generalised Maxwell fit of its loss
  // factor; none for eta = 0): K_rail*(w) = K_rail modulus_factor(w).
  std::optional<track::ViscoelasticFit> rail_damping;
  int dofs = 0;
  double element_length_m = 0, track_length_m = 0;
};

// Non-reflecting ends: the FE track continued beyond each outer end by a semi-infinite periodic
// track of the end bay (its supports, slab and mesh), exact for the FE discretisation. One bay,
// from mid-span to mid-span, is condensed to its end nodes, [f_L; f_R] = [A B; C D] [q_L; q_R]
// (Guyan condensation of D(w) = K*(w) + i w C - w^2 M with the material damping of the rail and
// pads in K*, exact at each frequency); the
// chain of 2^n bays follows by cyclic reduction (doubling: joining two chains at their common
// node, A' = A - B X C, B' = -B X B, C' = -C X C, D' = D - C X B with X = (D + A)^{-1}), and as
// B_n -> 0 A_n is the dynamic stiffness of the chain extending to the right seen at its first
// node, D_n that of a chain extending to the left seen at its last node (D. J. Mead, "Wave
// propagation in continuous periodic structures", JSV 190 (1996) 495; the doubling of
// Sancho, Lopez Sancho & Rubio, J. Phys. F 15 (1985) 851, for semi-infinite leads).
class NonReflectingEnds {
 public:
  // T must end at mid-span on both sides with its outermost supports half a bay in; the end bays
  // copy those supports. Throws InputError otherwise.
  explicit NonReflectingEnds(const track::FeTrack& T);
  // The two ends' dynamic stiffness at omega as additions to the track's matrix.
  std::vector<ComplexBandSolver::Entry> at(double omega) const;
  // Cyclic-reduction steps the last call needed (at most 64); bays = 2^steps.
  int last_doublings() const { return last_doublings_; }

 private:
  struct End {
    std::vector<int> track_dofs;  // the track's DOFs at this end
    track::FeTrack bay;           // one bay, mid-span to mid-span
    bool right = false;
  };
  Eigen::MatrixXcd continuation_stiffness(const End& e, double omega) const;
  std::vector<End> ends_;
  mutable int last_doublings_ = 0;
};

// Receptances of the track (wheel removed) driven at each point in turn, with the response at
// every point (point and transfer receptances), at the frequencies f_Hz; the material damping of
// the rail and pads (TrackLayout::rail_damping, pad_damping) as the complex stiffness the time
// domain integrates. progress(fraction done) before each frequency.
std::vector<FrfCurve> harmonic_receptances(const track::FeTrack& T,
                                           const std::vector<double>& points_m, const std::vector<std::string>& names,
                                           const std::vector<double>& f_Hz,
                                           const std::function<void(double)>& progress = {},
                                           const NonReflectingEnds* ends = nullptr);

// Transfer receptances u(x_r)/F (m/N) of a unit force at x_force_m, for each frequency: [f][r].
std::vector<std::vector<std::complex<double>>> transfer_receptances(
    const track::FeTrack& T, double x_force_m, const std::vector<double>& x_response_m,
    const std::vector<double>& f_Hz, const NonReflectingEnds* ends = nullptr);

// The lateral-torsional FE rail (track/fe_lateral.hpp) under a harmonic lateral force Q (through
// the shear centre) and torque T at x_force_m: (v, phi) at each x_response_m per unit Q (vv, pv) and
// per unit T (vp, pp), the rail's material damping as its complex stiffness K*(w) (as
// harmonic_receptances). Loads and responses interpolated by the element's shape functions.
std::vector<track::analytic::Mat2> lateral_receptances(const track::FeLateralTrack& T, double x_force_m,
                                                       const std::vector<double>& x_response_m, double omega);

// Local maxima of |H| (interior points higher than both neighbours).
std::vector<double> receptance_peaks(const std::vector<double>& f, const std::vector<std::complex<double>>& H);

}  // namespace railnoise::dynamics
