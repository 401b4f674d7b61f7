// SPDX-License-Identifier: GPL-3.0-or-later
// Vega-Lite specifications (https://vega.github.io/vega-lite/docs/) of the report's plots. The data
// go inline as records with short fixed field names ("x", "y", "s" for the series, and one field
// per choice), so that no column name of a results table (brackets, dots) reaches a Vega field
// expression.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace railnoise::report {

struct Axis {
  std::string title;  // with the unit, e.g. "contact force (kN)"
  bool log = false;
  bool zero = false;  // include zero in the scale
};

// A drop-down (or radio buttons) that keeps only the records whose `field` equals the choice.
struct Choice {
  std::string field;  // record field, e.g. "r"
  std::string label;  // shown beside the control
  std::vector<std::string> options;
  bool radio = false;
};

struct LineOptions {
  std::string series_title = "series";
  bool points = false;   // a marker at every record (band spectra)
  bool zoom = true;      // drag to pan, wheel to zoom (both axes bound to the view)
  std::string interpolate = "linear";  // "step-after" for frame levels
  std::vector<Choice> choices;
  int width = 760, height = 300;
};

// Lines of y against x, one per value of "s".
nlohmann::json line_chart(nlohmann::json values, const Axis& x, const Axis& y, const LineOptions& options);

// A map of cells coloured by z. Each record is x, y (the cell's lower corner) and z; a cell spans
// x .. x + cell_width and y .. y·cell_ratio (log-spaced rows). An optional line (records x, y: the
// cone of influence) is drawn over it.
struct HeatmapCells {
  nlohmann::json values;
  double cell_width = 0, cell_ratio = 1;
};
nlohmann::json heatmap_chart(HeatmapCells cells, nlohmann::json line, const Axis& x, const Axis& y,
                             const std::string& colour_title, const std::string& line_title);

// Points of y against x per series "s", with fitted lines (records x, y, s = fit name) drawn over them.
nlohmann::json points_and_fits_chart(nlohmann::json points, nlohmann::json fits, const Axis& x, const Axis& y,
                                     const LineOptions& options);

// v rounded to `digits` significant digits (the plots need no more; the report stays small).
double significant(double v, int digits);

// A finite number (6 significant digits), or JSON null (Vega leaves a gap) for -inf / nan.
nlohmann::json number_or_null(double v);

}  // namespace railnoise::report
