// SPDX-License-Identifier: GPL-3.0-or-later
// The results folder: every file written atomically (temporary name, then rename).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "railnoise/acoustics/sound_model.hpp"
#include "railnoise/dynamics/frf.hpp"
#include "railnoise/dynamics/interaction.hpp"
#include "railnoise/dynamics/setup.hpp"

namespace railnoise::output {

void write_file_atomic(const std::string& path, const std::string& content);

// The results folder of a case: --out, else output.directory, else results/<name>.
std::string results_directory(const config::Case& c, const std::string& out_option);

nlohmann::json run_summary(const dynamics::PreparedRun& pr, const dynamics::InteractionResult& r);
std::string time_history_csv(const dynamics::PreparedRun& pr, const dynamics::InteractionResult& r);
std::string frf_csv(const dynamics::FrfResult& r);

// Writes case.resolved.toml, summary.json, time_history.csv and spectra.csv into dir; with a
// sound result also sound.csv, sound_power.csv, radiation_efficiency.csv, passby_level.csv and the
// "sound" section of summary.json (and, given the run without flats, sound_comparison.csv).
void write_run_results(const std::string& dir, const dynamics::PreparedRun& pr,
                       const dynamics::InteractionResult& r, const acoustics::SoundResult* sound = nullptr,
                       const acoustics::SoundResult* sound_without_defects = nullptr);
void write_frf_results(const std::string& dir, const dynamics::FrfResult& r);

}  // namespace railnoise::output
