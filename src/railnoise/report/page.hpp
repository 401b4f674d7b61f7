// SPDX-License-Identifier: GPL-3.0-or-later
// The report page: sections of plots and tables, rendered as one self-contained HTML file with the
// plotting libraries inline (no network: it opens from a file).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace railnoise::report {

struct Plot {
  std::string id;       // the plot's name in the page (data-plot), e.g. "contact_force"
  std::string title;
  std::string caption;  // method, units, validity (from the file's comment lines)
  nlohmann::json spec;  // Vega-Lite
  bool lowpassed = false;  // draws a low-passed history (ReportOptions::lowpass_Hz)
};

struct Section {
  std::string id, title;
  std::string html;  // tables and text before the plots (already escaped)
  std::vector<Plot> plots;
};

struct Page {
  std::string title;     // "railnoise report: <case>"
  std::string subtitle;  // what kind of folder
  std::vector<std::string> warnings;
  std::vector<Section> sections;
  std::vector<std::string> files;  // the folder's files, listed at the end
};

std::string render_page(Page page);  // moves the plots' specifications into the page

std::string escape_html(std::string_view text);
// A table from already-escaped header and cell texts.
std::string html_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);

}  // namespace railnoise::report
