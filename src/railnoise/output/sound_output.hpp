// SPDX-License-Identifier: GPL-3.0-or-later
// The sound files of a run: sound.csv, sound_power.csv, radiation_efficiency.csv,
// passby_level.csv, and the "sound" section of summary.json.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "railnoise/acoustics/sound_model.hpp"

namespace railnoise::output {

std::string sound_csv(const acoustics::SoundResult& s);
std::string sound_power_csv(const acoustics::SoundResult& s);
std::string radiation_efficiency_csv(const acoustics::SoundResult& s);
std::string passby_level_csv(const acoustics::SoundResult& s);
nlohmann::json sound_json(const acoustics::SoundResult& s);
// Per receiver, model, component and band: level with and without the defects, and the difference.
// baseline_note: what the run without the defects keeps (a "# " comment line when not empty).
std::string sound_comparison_csv(const acoustics::SoundResult& with, const acoustics::SoundResult& without,
                                 const std::string& baseline_note = "");
void write_sound_results(const std::string& dir, const acoustics::SoundResult& s);

}  // namespace railnoise::output
