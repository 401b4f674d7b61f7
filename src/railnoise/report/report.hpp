// SPDX-License-Identifier: GPL-3.0-or-later
// report.html: the plots of a results folder (a run, a speed study, a hammer test, an analysis,
// a sweep, a comparison), made from the folder's own files, so that `railnoise report DIR`
// rebuilds it at any time. docs/report.md lists the plots of each kind of folder.
#pragma once

#include <string>
#include <vector>

#include "railnoise/report/page.hpp"

namespace railnoise::report {

struct ReportOptions {
  double lowpass_Hz = 2000;      // the low-passed histories (zero-phase Butterworth, as analyze --lowpass)
  std::size_t buckets = 800;     // min/max pairs per history (about one per pixel column)
  std::string label;             // the folder as the page names it (default: the folder read)
};

struct Report {
  std::string path;               // DIR/report.html
  std::string kind;               // run | speed study | hammer test | analysis | sweep | comparison
  std::size_t bytes = 0;
  std::vector<std::string> plots; // the data-plot names, in page order
  bool lowpass_used = false;      // a plot shows histories low-passed at ReportOptions::lowpass_Hz
};

// The page of the folder (IoError if it is not a railnoise results folder or a file is unreadable).
Page build_page(const std::string& dir, const ReportOptions& options = {});

// Builds the page and writes DIR/report.html (atomically).
Report write_report(const std::string& dir, const ReportOptions& options = {});

}  // namespace railnoise::report
