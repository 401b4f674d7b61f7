// SPDX-License-Identifier: GPL-3.0-or-later
// Seed 001 pass-by model (shared/seeds/001_bbf94b9511fb85a1.txt, eqs. 2–11), implemented as written.
//
// Geometry (seed Fig. 1): the receiver S is at perpendicular distance d from the source line; the
// line source of length L moves along x at speed V; ξ is the position on the source measured from its
// centre o′; at time t the element dξ is at x = V t + ξ (eq. 3) and r² = d² + x² (eq. 2).
//   eq. 4   W(ξ) = σ_r ρc h ⟨v²(ξ)⟩                  (sound power per unit length, W/m)
//   eq. 5   ⟨v²(ξ)⟩ = ∫_{f_l}^{f_u} G_v(ξ, f) df     (band mean square: the caller's band values)
//   eq. 6   p_R²(t) = (ρc/4π) ∫_{−L/2}^{L/2} W(ξ)/r² dξ
//   eq. 7   ⟨p_R²⟩ = (1/T) ∫_{−T/2}^{T/2} p_R²(t) dt
//   eq. 8   ⟨p_R²⟩ = σ_r (ρc)² A_r ⟨v̄_r²⟩/(4 d V T),  A_r = L h,  h = 2(ω_h + ω_f)
//   eq. 9   ⟨p_S²⟩ = σ_s (ρc)² A_s ⟨v̄_s²⟩/(4 d V T),  A_s = 2 n l_b l_e
//   eq. 10  ⟨p_W²⟩ = σ_w (ρc)² Σ_i (A_WRi + A_WAi) ⟨v_WRi²⟩/(4 d V T)
//   eq. 11  ⟨p²⟩ = ⟨p_R²⟩ + ⟨p_S²⟩ + ⟨p_W²⟩
// Eq. 8 follows from eq. 7 when the t-integral is taken over the whole passage:
// ∫_{−∞}^{∞} dt/(d² + (Vt + ξ)²) = π/(dV) for every ξ, so ⟨p²⟩ = ρc ∫W dξ /(4 d V T) for ANY L and d;
// T stays only as the averaging time. With the finite window of eq. 7 the exact ratio eq.7/eq.8
// (uniform W) is passby_time_window_factor(); it is ≥ 0.977 (−0.1 dB) when
// V T/2 − L/2 ≳ 28 d (the deficit is ≈ 2d/(π(V T/2 − L/2)) for L ≪ V T).
// Eq. 10 is the same integral for point sources (p² = ρc W/(4π r²), W = σ ρc A ⟨v²⟩).
// The seed writes ⟨v̄_r²⟩ in eq. 9 for the sleepers; it is the sleepers' space–time mean (text below
// eq. 9). Eq. 10 uses one σ_w for the wheel and the radial velocity for both areas, as printed.
#pragma once

#include <span>
#include <vector>

namespace railnoise::acoustics {

struct PassbyGeometry {
  double distance = 7.5;  // d, m: receiver to the source line (seed: to the rail centre line)
  double speed = 0.0;     // V, m/s
  double duration = 0.0;  // T, s: the averaging time of eq. 7
};
void require_valid(const PassbyGeometry& g);

// h = 2(ω_h + ω_f) (m): radiating surface per unit length of rail, vertical vibration only.
double rail_radiating_width(double head_width, double foot_width);
// A_r = L h (m²).
double rail_radiating_area(double length, double head_width, double foot_width);
// A_s = 2 n l_b l_e (m²): n sleepers, bottom width l_b, effective supporting length l_e.
double sleeper_radiating_area(int count, double bottom_width, double effective_length);

// Eqs. 8 and 9: ⟨p²⟩ = σ (ρc)² A ⟨v̄²⟩ / (4 d V T) (Pa²).
double line_source_passby_mean_square(double sigma, double rho_c, double area,
                                      double mean_square_velocity, const PassbyGeometry& g);

struct WheelPassbyTerm {
  double radial_area = 0.0;  // A_WRi, m² (tread)
  double axial_area = 0.0;   // A_WAi, m²
  double radial_mean_square_velocity = 0.0;  // ⟨v_WRi²⟩, m²/s²
};
// Eq. 10.
double wheel_passby_mean_square(double sigma_w, double rho_c, std::span<const WheelPassbyTerm> wheels,
                                const PassbyGeometry& g);

// Eq. 11 for one band.
struct PassbyPressures {
  double rail = 0.0, sleepers = 0.0, wheels = 0.0;  // Pa²
  double total() const { return rail + sleepers + wheels; }
};

// The whole seed 001 composition per band (all per-band vectors must have the bands' size).
struct Seed001Rail {
  double length = 0.0, head_width = 0.0, foot_width = 0.0;  // L, ω_h, ω_f (m)
  std::vector<double> efficiency;            // σ_r per band
  std::vector<double> mean_square_velocity;  // ⟨v̄_r²⟩ per band
};
struct Seed001Sleepers {
  int count = 0;
  double bottom_width = 0.0, effective_length = 0.0;  // l_b, l_e (m)
  std::vector<double> efficiency;
  std::vector<double> mean_square_velocity;
};
struct Seed001Wheel {
  double radial_area = 0.0, axial_area = 0.0;
  std::vector<double> radial_mean_square_velocity;  // per band
};
struct Seed001Wheels {
  std::vector<double> efficiency;  // σ_w per band
  std::vector<Seed001Wheel> wheels;
};
std::vector<PassbyPressures> seed001_passby(const Seed001Rail& rail, const Seed001Sleepers& sleepers,
                                            const Seed001Wheels& wheels, double rho_c,
                                            const PassbyGeometry& g);

// ---- Direct evaluation of eqs. 6–7 ------------------------------------------------------------

// W(ξ) on [−L/2, L/2]: N ≥ 1 samples at ξ_j = −L/2 + j L/(N − 1), linear in between (N = 1: uniform).
struct LineSourceProfile {
  double length = 0.0;
  std::vector<double> power_per_length;  // W/m
  double at(double xi) const;            // 0 outside [−L/2, L/2]
  double total_power() const;            // ∫ W dξ (trapezoidal = exact for the linear profile)
};
void require_valid(const LineSourceProfile& p);

// Eq. 4: W = σ ρc h ⟨v²⟩.
double line_power_per_length(double sigma, double rho_c, double h, double mean_square_velocity);

// Eq. 6 at time t (Pa²), by adaptive quadrature over ξ.
double line_source_pressure_squared(const LineSourceProfile& source, double rho_c, double distance,
                                    double speed, double t);
// Eq. 7 by direct numerical double integration over ξ and t (adaptive Gauss–Legendre in both).
double line_source_passby_mean_square_direct(const LineSourceProfile& source, double rho_c,
                                             const PassbyGeometry& g, double rel_tol = 1e-9);
// Exact eq.7/eq.8 ratio for a uniform W (closed form of the t-integral, then of the ξ-integral):
// (2d/(πL)) [G(u₂) − G(u₁)], G(u) = u atan u − ½ ln(1 + u²), u₁,₂ = (VT/2 ∓ L/2)/d;
// → (2/π) atan(VT/(2d)) as L → 0.
double passby_time_window_factor(double length, double distance, double speed, double duration);

// Moving point source of power W (free field): p²(t) = ρc W/(4π r²), r² = d² + (V t + x₀)².
double point_source_pressure_squared(double power, double rho_c, double distance, double speed,
                                     double t, double x0 = 0.0);
// Eq. 10's integrand averaged over T by direct quadrature (for the point-source check).
double point_source_passby_mean_square_direct(double power, double rho_c, const PassbyGeometry& g,
                                              double rel_tol = 1e-10);

// Pass-by history p²(t) of eq. 6 (line) at the given times.
std::vector<double> line_source_passby_history(const LineSourceProfile& source, double rho_c,
                                               double distance, double speed,
                                               std::span<const double> times);
// Pass-by history of a set of point sources at offsets x₀ᵢ along the train (wheels): Σ p²ᵢ(t).
std::vector<double> point_sources_passby_history(std::span<const double> powers,
                                                 std::span<const double> offsets, double rho_c,
                                                 double distance, double speed,
                                                 std::span<const double> times);

}  // namespace railnoise::acoustics
