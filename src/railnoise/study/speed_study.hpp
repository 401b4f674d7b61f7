// SPDX-License-Identifier: GPL-3.0-or-later
// Speed study (seed 002): the levels of the same case at several speeds, the A-weighted level at each receiver,
// and least-squares fits L = a + b V (V in km/h, as seed 002 reports) and L = a + k lg V.
#pragma once

#include <string>
#include <vector>

#include "railnoise/acoustics/sound_model.hpp"

namespace railnoise::study {

struct LinearFit {
  double intercept = 0, slope = 0;
  double rms_residual = 0;
  std::vector<double> residuals;
};
// Least squares y = a + b x (at least two distinct x; InputError otherwise).
LinearFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

struct SpeedPoint {
  double speed_m_per_s = 0;
  std::string directory;
  acoustics::SoundResult sound;
  double peak_force_N = 0;
};

struct SpeedStudy {
  std::vector<SpeedPoint> points;
  // Per receiver and model (in the order of SoundResult::receivers): LAeq per speed and the fits.
  struct Series {
    std::string receiver, model;
    std::vector<double> LAeq_dB;
    LinearFit linear_kmh;  // L = a + b V[km/h]
    LinearFit log10;       // L = a + k lg V[km/h]
  };
  std::vector<Series> series;
};

// The series per receiver and model from the points (in the order of SoundResult::receivers), with
// the fits when there are at least two speeds. pipeline::run_speed_study runs the points.
void fit_series(SpeedStudy& s);

// speed_study.csv: one row per receiver, model and speed (L_Aeq and the A-weighted band levels).
std::string speed_study_csv(const SpeedStudy& s);
// speed_study_fits.csv: one row per receiver, model and fit (L = a + b V, L = a + k lg V, V in km/h).
std::string speed_study_fits_csv(const SpeedStudy& s);
std::string speed_study_json(const SpeedStudy& s);

}  // namespace railnoise::study
