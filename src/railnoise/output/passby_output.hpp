// SPDX-License-Identifier: GPL-3.0-or-later
// The train pass-by files (issue 13): passby.csv (one row per receiver and model: T_p,
// L_pAeq,Tp, TEL, L_AE, L_pAFmax), passby_spectra.csv (one row per receiver, model and band),
// passby_history.csv (one row per receiver, model and frame), and summary.json's "passby".
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "railnoise/acoustics/train_passby.hpp"

namespace railnoise::output {

std::string passby_csv(const acoustics::TrainPassby& p);
std::string passby_spectra_csv(const acoustics::TrainPassby& p);
std::string passby_history_csv(const acoustics::TrainPassby& p);
nlohmann::json passby_json(const acoustics::TrainPassby& p);
// Writes the three files into dir; returns their names.
std::vector<std::string> write_passby_results(const std::string& dir, const acoustics::TrainPassby& p);

}  // namespace railnoise::output
