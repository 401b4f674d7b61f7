// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/report/vega.hpp"

#include <cmath>

#include <fmt/format.h>

namespace railnoise::report {
namespace {

using json = nlohmann::json;

constexpr const char* kSchema = "https://vega.github.io/schema/vega-lite/v6.json";  // an identifier, never fetched

// Inline data as columns, {"railnoise_columns": {"x": [...], "y": [...], ...}}: a third of the
// size of records, in the file and in memory; the page turns them back into records (page.cpp).
json columns_of(json records) {
  json columns = json::object();
  if (!records.empty())
    for (const auto& [key, first] : records.front().items()) {
      json column = json::array();
      column.get_ref<json::array_t&>().reserve(records.size());
      for (auto& r : records) column.push_back(std::move(r[key]));
      columns[key] = std::move(column);
    }
  return {{"railnoise_columns", std::move(columns)}};
}

json scale_of(const Axis& a) {
  if (a.log) return {{"type", "log"}, {"nice", false}};  // the data's own decades, no empty one
  return {{"zero", a.zero}};
}

json encoding_of(const std::string& field, const Axis& a) {
  return {{"field", field}, {"type", "quantitative"}, {"title", a.title}, {"scale", scale_of(a)},
          {"axis", {{"grid", true}}}};
}

// Each choice becomes a bound parameter and a filter on its field.
void add_choices(json& spec, const std::vector<Choice>& choices) {
  for (std::size_t i = 0; i < choices.size(); ++i) {
    const Choice& c = choices[i];
    const std::string param = "choice" + std::to_string(i);
    json bind = {{"input", c.radio ? "radio" : "select"}, {"options", c.options}, {"name", c.label + " "}};
    spec["params"].push_back({{"name", param}, {"value", c.options.front()}, {"bind", bind}});
    spec["transform"].push_back({{"filter", "datum." + c.field + " === " + param}});
  }
}

json base_spec(json values, int width, int height) {
  return {{"$schema", kSchema},
          {"width", width},
          {"height", height},
          {"data", columns_of(std::move(values))},
          {"params", json::array()},
          {"transform", json::array()},
          {"config", {{"font", "sans-serif"}, {"legend", {{"labelLimit", 320}}}}}};
}

}  // namespace

json number_or_null(double v) { return std::isfinite(v) ? json(significant(v, 6)) : json(nullptr); }

double significant(double v, int digits) {
  if (v == 0 || !std::isfinite(v)) return v;
  const double scale = std::pow(10.0, digits - 1 - static_cast<int>(std::floor(std::log10(std::abs(v)))));
  return std::round(v * scale) / scale;
}

json line_chart(json values, const Axis& x, const Axis& y, const LineOptions& o) {
  json spec = base_spec(std::move(values), o.width, o.height);
  add_choices(spec, o.choices);
  json mark = {{"type", "line"}, {"interpolate", o.interpolate}, {"strokeWidth", 1.2}, {"clip", true}};
  if (o.points) mark["point"] = true;
  spec["mark"] = mark;
  spec["encoding"] = {{"x", encoding_of("x", x)},
                      {"y", encoding_of("y", y)},
                      {"color", {{"field", "s"}, {"type", "nominal"}, {"title", o.series_title}}},
                      {"tooltip", json::array({{{"field", "s"}, {"title", o.series_title}},
                                               {{"field", "x"}, {"title", x.title}, {"format", ".4~g"}},
                                               {{"field", "y"}, {"title", y.title}, {"format", ".4~g"}}})}};
  if (o.zoom) spec["params"].push_back({{"name", "view"}, {"select", "interval"}, {"bind", "scales"}});
  return spec;
}

json heatmap_chart(HeatmapCells cells, json line, const Axis& x, const Axis& y, const std::string& colour_title,
                   const std::string& line_title) {
  json spec = base_spec(json::array(), 760, 320);
  spec.erase("data");
  json map_layer = {
      {"data", columns_of(std::move(cells.values))},
      {"transform", json::array({{{"calculate", fmt::format("datum.x + {:.9g}", cells.cell_width)}, {"as", "x2"}},
                                 {{"calculate", fmt::format("datum.y * {:.9g}", cells.cell_ratio)}, {"as", "y2"}}})},
      {"mark", {{"type", "rect"}}},
      {"encoding",
       {{"x", encoding_of("x", x)},
        {"x2", {{"field", "x2"}}},
        {"y", encoding_of("y", y)},
        {"y2", {{"field", "y2"}}},
        {"color", {{"field", "z"}, {"type", "quantitative"}, {"title", colour_title},
                   {"scale", {{"scheme", "viridis"}}}}},
        {"tooltip", json::array({{{"field", "x"}, {"title", x.title}, {"format", ".4~g"}},
                                 {{"field", "y"}, {"title", y.title}, {"format", ".4~g"}},
                                 {{"field", "z"}, {"title", colour_title}, {"format", ".1f"}}})}}}};
  json line_layer = {{"data", columns_of(std::move(line))},
                     {"mark", {{"type", "line"}, {"color", "white"}, {"strokeDash", {6, 3}}, {"clip", true}}},
                     {"encoding", {{"x", {{"field", "x"}, {"type", "quantitative"}}},
                                   {"y", {{"field", "y"}, {"type", "quantitative"}}},
                                   {"tooltip", {{"value", line_title}}}}}};
  spec["layer"] = json::array({map_layer, line_layer});
  spec.erase("params");
  spec.erase("transform");
  return spec;
}

json points_and_fits_chart(json points, json fits, const Axis& x, const Axis& y, const LineOptions& o) {
  json spec = base_spec(json::array(), o.width, o.height);
  spec.erase("data");
  add_choices(spec, o.choices);
  json colour = {{"field", "s"}, {"type", "nominal"}, {"title", o.series_title}};
  json point_layer = {
      {"data", columns_of(std::move(points))},
      {"mark", {{"type", "point"}, {"filled", true}, {"size", 60}}},
      {"encoding", {{"x", encoding_of("x", x)}, {"y", encoding_of("y", y)}, {"color", colour},
                    {"tooltip", json::array({{{"field", "s"}, {"title", o.series_title}},
                                             {{"field", "x"}, {"title", x.title}, {"format", ".4~g"}},
                                             {{"field", "y"}, {"title", y.title}, {"format", ".4~g"}}})}}}};
  json fit_layer = {{"data", columns_of(std::move(fits))},
                    {"mark", {{"type", "line"}, {"strokeDash", {5, 3}}}},
                    {"encoding", {{"x", {{"field", "x"}, {"type", "quantitative"}}},
                                  {"y", {{"field", "y"}, {"type", "quantitative"}}},
                                  {"color", colour}}}};
  // The choices filter both layers: move the spec-level filters into each layer.
  for (auto* layer : {&point_layer, &fit_layer}) (*layer)["transform"] = spec["transform"];
  spec.erase("transform");
  spec["layer"] = json::array({point_layer, fit_layer});
  return spec;
}

}  // namespace railnoise::report
