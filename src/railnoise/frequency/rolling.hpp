// SPDX-License-Identifier: GPL-3.0-or-later
// Frequency-domain rolling-noise interaction (Remington 1987; Thompson 1993; TWINS):
//   combined effective roughness r -> F = r / (alpha_W + alpha_R + alpha_C)
//   -> v_W = i w alpha_W F, v_R = i w alpha_R F -> rail field from the decay rate -> sleepers.
// Time dependence e^{i omega t}. Results are band mean squares (third-octave or octave bands).
//
// Two stages, so that a speed study evaluates the receptances once:
//   interaction_spectra(...)        speed independent, per unit roughness;
//   frequency_domain_vibration(...) one speed: roughness band mean squares and field layout.
// The roughness is an input (band mean squares per frequency band; helpers convert a spectrum in
// wavelength bands or a wavenumber PSD at a speed), so any roughness/contact-filter model can be
// plugged in.
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "railnoise/field/vibration_field.hpp"
#include "railnoise/frequency/lateral.hpp"
#include "railnoise/frequency/receptance.hpp"
#include "railnoise/signal/bands.hpp"

namespace railnoise::frequency {

// Which beta the exponential rail field uses.
enum class DecaySource {
  automatic,         // propagating_wave for continuous and slab track, en15461 for discrete
  propagating_wave,  // |Im kappa| of the wave carrying most of the rail's |u|^2 (continuous only)
  energy,            // beta_E = |u(0)|^2 / (2 int_0^inf |u|^2): exact integral (continuous only)
  en15461,           // EN 15461 Formula 1 on the model's FRFs at the grid (band value)
};

struct InteractionOptions {
  int points_per_band = 5;                 // midpoints of equal parts of [f_1, f_2] (flat PSD in f)
  DecaySource decay = DecaySource::automatic;
  std::vector<double> en15461_grid_bays;   // empty: the standard 29-point grid
  // Lateral-torsional rail coupled at the contact (issue 10; lateral.hpp). nullopt: vertical only.
  std::optional<LateralCoupling> lateral;
};

// Speed-independent response per unit roughness. [band][point] arrays hold the sub-frequencies.
struct InteractionSpectra {
  signal::BandSet bands;
  std::string rail_model;
  DecaySource decay_used = DecaySource::automatic;
  std::vector<std::vector<double>> frequency_Hz;
  std::vector<std::vector<double>> force2;         // |F/r|^2 (N/m)^2, mean over load positions
  std::vector<std::vector<double>> wheel_v2;       // |v_W/r|^2 (1/s)^2
  std::vector<std::vector<double>> rail_v2;        // |v_R(contact)/r|^2 (1/s)^2
  std::vector<std::vector<double>> beta_per_m;     // beta for the field
  std::vector<std::vector<double>> sleeper_T2;     // |v_sleeper / v_rail|^2 at the contact (0: no sleepers)
  // Slab track: the slab field's own energy-equivalent decay (the slab wave decays slower than the
  // rail's); empty otherwise (sleepers follow the rail field).
  std::vector<std::vector<double>> sleeper_beta_per_m;
  std::vector<double> decay_rate_dB_per_m;         // per band, the one used for the field
  std::vector<double> decay_rate_wave_dB_per_m;    // NaN where not available (discrete)
  std::vector<double> decay_rate_energy_dB_per_m;  // NaN where not available (discrete)
  std::vector<double> decay_rate_en15461_dB_per_m;
  double en15461_floor_dB_per_m = 0.0;             // 4.343 / x_max of the grid
  bool has_sleepers = false;
  // Lateral motion (options.lateral): [band][point] like the vertical arrays; empty without it.
  bool has_lateral = false;
  // The lateral field's amplitude^2 (per unit roughness): discrete supports, the coupled forces'
  // field A^2 of A^2 e^{-2 beta |x|} (the contact is near a node of it); continuous, the contact's.
  std::vector<std::vector<double>> rail_lateral_v2;
  std::vector<std::vector<double>> rail_lateral_contact_v2;  // |v_R,y(head at the contact)/r|^2
  std::vector<std::vector<double>> wheel_axial_v2;    // |v_W,y/r|^2
  std::vector<std::vector<double>> beta_lateral_per_m;
  std::vector<double> decay_rate_lateral_dB_per_m;    // per band, the one used for the lateral field
};

// The frequencies interaction_spectra samples: in each band the centres of points_per_band equal
// parts, band.lower + (i + 1/2)(band.upper - band.lower)/points_per_band (what a SampledTrack must hold).
double band_sample_frequency(const signal::Band& band, int i, int points_per_band);
std::vector<double> interaction_sample_frequencies(const signal::BandSet& bands, int points_per_band);

// alpha_C from contact_receptance(k_H). Throws InputError for bad inputs, NumericalError where a
// lossless model is singular.
InteractionSpectra interaction_spectra(const WheelModel& wheel, double contact_stiffness_N_per_m,
                                       const RailModel& rail, const signal::BandSet& bands,
                                       const InteractionOptions& options = {});

// Complex contact quantities per unit roughness at one frequency and load position (for checks):
// F/r = 1/(alpha_W + alpha_R + alpha_C), v_W/r = i w alpha_W F/r, v_R/r = i w alpha_R F/r.
struct ContactResponse {
  cplx alpha_wheel, alpha_rail, alpha_contact, force_per_roughness, wheel_velocity, rail_velocity;
};
ContactResponse contact_response(cplx alpha_wheel, cplx alpha_rail, cplx alpha_contact, double omega);
// Rail point receptance of any model (discrete: for a load at x_force_m from a support).
cplx rail_point_receptance(const RailModel& rail, double omega, double x_force_m = 0.0);

// --- Roughness inputs -----------------------------------------------------------------------------
// Combined effective roughness in wavelength bands: levels L = 10 lg(r^2 / (1 um)^2) at the band
// centre wavelengths (any band width, e.g. third octaves).
struct RoughnessSpectrum {
  std::vector<double> wavelength_m;
  std::vector<double> level_dB;
};
// Band mean squares (m^2) in the frequency bands at speed V: a wavelength band maps onto the
// frequency band f = V/lambda of the same relative width, so r^2 is carried over; the level is
// interpolated linearly in lg(lambda) to lambda = V/f_m. A band centre outside the spectrum's
// wavelength range (by more than 2 %) is an InputError.
std::vector<double> roughness_ms_from_wavelength_bands(const RoughnessSpectrum& r, double speed_m_per_s,
                                                       const signal::BandSet& bands);
// From a one-sided wavenumber PSD S(Omega) (m^2/(rad/m), sigma^2 = int S dOmega, Omega = 2 pi/lambda):
// r_b^2 = int S dOmega over Omega = 2 pi f / V, f in [f_1, f_2] (Simpson's rule in ln Omega).
std::vector<double> roughness_ms_from_psd(const std::function<double(double)>& psd_m2_per_rad_per_m,
                                          double speed_m_per_s, const signal::BandSet& bands);

// --- Output ---------------------------------------------------------------------------------------
// Where the field is wanted. Wheels on the modelled rail at wheel_x_m (t = 0). duration_s = 0: a
// snapshot; > 0: the mean over a pass with the wheels at x_w + V t, 0 <= t <= T (like the
// time-domain record).
struct FieldLayout {
  std::vector<double> rail_x_m;
  std::vector<double> sleeper_x_m;
  std::vector<double> wheel_x_m = {0.0};
  double speed_m_per_s = 0.0;
  double duration_s = 0.0;
};

// The field of the frequency-domain model, with the contact quantities; vibration_field() gives
// the field::VibrationField the sound stage takes (the same type as the time-domain path's).
struct FrequencyDomainVibration {
  signal::BandSet bands;
  double speed_m_per_s = 0.0, duration_s = 0.0;
  std::vector<double> rail_x_m, rail_dx_m;
  std::vector<std::vector<double>> rail_ms;     // [point][band] (m/s)^2
  std::vector<double> sleeper_x_m;
  std::vector<std::vector<double>> sleeper_ms;  // [sleeper][band]
  std::vector<std::vector<double>> wheel_ms;    // [wheel][band]
  std::vector<double> contact_force_ms;         // [band] N^2, per contact
  std::vector<double> decay_rate_dB_per_m;      // [band], the one used for the field
  std::vector<double> decay_rate_en15461_dB_per_m;  // [band], reported
  std::vector<double> roughness_ms;             // [band] m^2 (input)
  std::vector<double> rail_contact_ms;          // [band] |v_R|^2 at the contact, per contact
  std::vector<double> rail_line_integral;       // [band] int |v|^2 dx over the whole rail, per contact (m^3/s^2)
  double rail_mean_square_in_bands = 0.0;       // sum over points and bands of dx * rail_ms
  // Lateral motion (empty without it): the head's lateral velocity and the wheel's axial velocity.
  std::vector<std::vector<double>> rail_lateral_ms;  // [point][band]
  std::vector<std::vector<double>> wheel_axial_ms;   // [wheel][band]
  std::vector<double> rail_lateral_contact_ms;       // [band], per contact
  std::vector<double> decay_rate_lateral_dB_per_m;   // [band]
};

FrequencyDomainVibration frequency_domain_vibration(const InteractionSpectra& s,
                                                    std::span<const double> roughness_ms,
                                                    const FieldLayout& layout);

// The vibration field the sound stage takes (band mean squares; no histories).
field::VibrationField vibration_field(const FrequencyDomainVibration& f);

}  // namespace railnoise::frequency
