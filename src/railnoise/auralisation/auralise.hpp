// SPDX-License-Identifier: GPL-3.0-or-later
// Auralisation (issue 15, docs/models.md §12, docs/auralisation.md): the sound pressure at a
// receiver as a 48 kHz signal, from the velocity histories of a run and the sound model's band
// spectra. Knows neither solver nor case (the pipeline hands in the histories and the results).
//   run window   a time-domain run without a train: the run's own window at the receiver, each
//                component's velocity signal filtered by the model's band transfer |T_c(f)|
//   train pass-by  each axle a moving point source looping its wheel state's simulated revolution,
//                with the Doppler shift and 1/r spreading of the moving source (synthesis.hpp)
//   stationary   a frequency-domain run: Gaussian noise (seeded) shaped to the band spectrum
// Each signal is then equalised to the model's band spectrum at the receiver and scaled so that
// its A-weighted L_Aeq over the whole signal equals the reported one.
#pragma once

#include <string>
#include <vector>

#include "railnoise/acoustics/sound_model.hpp"
#include "railnoise/acoustics/train_passby.hpp"
#include "railnoise/field/vibration_field.hpp"
#include "railnoise/signal/bands.hpp"

namespace railnoise::auralisation {

inline constexpr double kWavRate_Hz = 48000;
inline constexpr int kWavBits = 24;
inline constexpr double kFullScale_Pa = 200;  // 0 dBFS = 200 Pa (140 dB re 20 µPa) unless raised
inline constexpr double kPeakHeadroom_dB = 1;  // the peak stays 1 dB below full scale

struct Recording {
  std::string receiver;
  std::string kind;                 // run_window | train_passby | stationary
  std::vector<double> p_Pa;         // at kWavRate_Hz
  double target_LAeq_dB = 0;        // the reported L_Aeq the signal is calibrated to
  std::string target_source;        // where that figure is reported
  signal::BandSet bands;            // the bands equalised to the model's spectrum
  double equaliser_error_dB = 0;    // largest band error left by the equaliser
  std::vector<std::string> notes;
};

// The run's own window (time domain, no train) at one receiver of the efficiency model.
// rail_y_m: the modelled rail's lateral position (the rail points and sleepers lie there).
Recording run_window_recording(const field::VelocityHistories& h, const acoustics::SoundResult& sound,
                               const acoustics::ReceiverSound& receiver, double rail_y_m);

// The train pass-by at one receiver: the axles of `passby` (wheel states p.revolutions), their
// source strengths the states' band powers, split between rail, sleepers and wheel as the run's
// band powers (run_sound); the window t = 0 … T_p (front to rear passing, ISO 3095).
Recording train_recording(const acoustics::TrainPassby& passby, const acoustics::PassbyAtReceiver& receiver,
                          const acoustics::SoundResult& run_sound, double rail_y_m, double sound_speed_m_per_s);

// Stationary noise of `duration_s` with the band spectrum of a receiver (frequency domain).
Recording stationary_recording(const acoustics::SoundResult& sound, const acoustics::ReceiverSound& receiver,
                               double duration_s);

// The full scale (Pa per full-scale unit): kFullScale_Pa, times 10 as often as needed for the
// peak to stay kPeakHeadroom_dB below it.
double full_scale_for(double peak_Pa);

// passby.wav for one receiver, else passby_<receiver>.wav (characters other than letters,
// digits, '-' and '_' become '_').
std::string wav_name(const std::string& receiver, std::size_t receivers);

}  // namespace railnoise::auralisation
