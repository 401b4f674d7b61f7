// SPDX-License-Identifier: GPL-3.0-or-later
// Result files from result values: every file written atomically (temporary name, then rename).
// What goes into a run's results folder, and summary.json, is put together by pipeline/write.
#pragma once

#include <string>

#include "railnoise/dynamics/frf.hpp"
#include "railnoise/dynamics/interaction.hpp"

namespace railnoise::output {

void write_file_atomic(const std::string& path, const std::string& content);

std::string time_history_csv(const dynamics::InteractionResult& r);
std::string frf_csv(const dynamics::FrfResult& r);

}  // namespace railnoise::output
