// SPDX-License-Identifier: GPL-3.0-or-later
// The sections of each kind of results folder (report.cpp chooses the kind from the files).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "railnoise/report/page.hpp"
#include "railnoise/report/report.hpp"
#include "railnoise/report/table.hpp"

namespace railnoise::report {

// A run's folder (time or frequency domain): case, histories, wavelet map, spectra, sound, pass-by.
std::vector<Section> run_sections(const std::string& dir, const nlohmann::json& summary, const ReportOptions& o);
std::vector<Section> speed_study_sections(const std::string& dir);
std::vector<Section> frf_sections(const std::string& dir, const nlohmann::json& summary);
std::vector<Section> analysis_sections(const std::string& dir, const nlohmann::json& summary);
std::vector<Section> sweep_sections(const std::string& dir);
std::vector<Section> compare_sections(const std::string& dir, const nlohmann::json& summary);

// Shared by the kinds.
nlohmann::json read_json(const std::string& path);
bool exists(const std::string& path);
std::string caption_of(const TextTable& t);  // the table's comment lines, joined
std::string fmt_number(double v, int digits = 4);
// Lines of band levels: one record per band of each named column (x = band centre, y = level).
nlohmann::json band_records(const TextTable& t, const std::vector<std::pair<std::string, std::string>>& series,
                            const std::string& centre_column = "band_centre_Hz");

}  // namespace railnoise::report
