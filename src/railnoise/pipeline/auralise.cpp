// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/pipeline/auralise.hpp"

#include "railnoise/acoustics/sources/air.hpp"
#include "railnoise/auralisation/files.hpp"

namespace railnoise::pipeline {

std::vector<auralisation::Recording> recordings(const Model& m, const Solution& s, const acoustics::SoundResult* sound,
                                                const acoustics::TrainPassby* passby) {
  const config::Case& c = m.resolved;
  std::vector<auralisation::Recording> out;
  if (!c.output.passby_wav || !sound || sound->bands.size() == 0) return out;
  const double rail_y = c.sound.rail_y_m;
  if (s.time && passby) {
    const double sound_speed = acoustics::air_at(c.sound.air_temperature_C).sound_speed;
    for (const auto& pr : passby->receivers)
      if (pr.model == "efficiency") out.push_back(auralisation::train_recording(*passby, pr, *sound, rail_y, sound_speed));
    return out;
  }
  for (const auto& rs : sound->receivers) {
    if (rs.model != "efficiency") continue;
    out.push_back(s.time ? auralisation::run_window_recording(s.time->field, *sound, rs, rail_y)
                         : auralisation::stationary_recording(*sound, rs, c.output.passby_wav_duration_s));
  }
  return out;
}

std::vector<std::string> write_auralisation(const Model& m, const Solution& s, const acoustics::SoundResult* sound,
                                            const acoustics::TrainPassby* passby, const std::string& dir) {
  const auto recs = recordings(m, s, sound, passby);
  if (recs.empty()) return {};
  return auralisation::write_recordings(dir, recs);
}

std::vector<std::string> unused_auralisation_warnings(const config::Case& c) {
  auto given = [&](const char* key) { return !c.locate(key).text.empty(); };
  std::vector<std::string> w;
  const bool frequency = c.run.domain == "frequency";
  if (given("output.passby_wav_duration")) {
    if (!c.output.passby_wav)
      w.push_back("output.passby_wav = false: output.passby_wav_duration is not used (no WAV is written)");
    else if (!frequency)
      w.push_back("output.passby_wav_duration is used by frequency-domain runs only (their stationary noise): a "
                  "time-domain WAV spans the run window, or with [train] the pass-by time T_p");
  }
  if (given("output.passby_wav") && c.output.passby_wav) {
    if (!frequency && !c.sound.enabled)
      w.push_back("output.passby_wav is not used: sound.enabled = false, so there is no sound to auralise");
    else if (!c.sound.efficiency_model)
      w.push_back("output.passby_wav is not used: the auralisation follows the efficiency model "
                  "(sound.efficiency_model = false)");
  }
  return w;
}

}  // namespace railnoise::pipeline
