// SPDX-License-Identifier: GPL-3.0-or-later
// Result files from result values: every file written atomically (temporary name, then rename).
// What goes into a run's results folder, and summary.json, is put together by pipeline/write.
#pragma once

#include <string>

#include "railnoise/dynamics/frf.hpp"
#include "railnoise/dynamics/interaction.hpp"

namespace railnoise::output {

// Throws IoError (naming the path and the system's reason) when the file cannot be written.
void write_file_atomic(const std::string& path, const std::string& content);
// Creates the folder if needed and checks that a file can be written in it (IoError otherwise):
// done before a run, so that an unwritable --out is found before the computation.
void check_writable_directory(const std::string& dir);

std::string time_history_csv(const dynamics::InteractionResult& r);
std::string frf_csv(const dynamics::FrfResult& r);

}  // namespace railnoise::output
