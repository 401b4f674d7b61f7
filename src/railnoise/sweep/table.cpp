// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/sweep/table.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <boost/math/distributions/students_t.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "railnoise/config/keys.hpp"
#include "railnoise/study/speed_study.hpp"

namespace railnoise::sweep {

using nlohmann::json;

namespace {

void add(Figures& f, std::string name, const json& v) {
  if (v.is_number()) f.emplace_back(std::move(name), v.get<double>());
}

void wheel_figures(const json& j, Figures& f) {
  if (!j.contains("wheels")) return;
  for (const auto& w : j["wheels"]) {
    const std::string n = w.value("name", "wheel");
    add(f, fmt::format("peak_contact_force_N[{}]", n), w["peak_contact_force_N"]);
    add(f, fmt::format("min_contact_force_N[{}]", n), w["min_contact_force_N"]);
    add(f, fmt::format("contact_loss_duration_s[{}]", n), w["contact_loss_duration_s"]);
  }
}

void receiver_figures(const json& receivers, const std::string& suffix, Figures& f) {
  for (const auto& r : receivers) {
    const std::string where = fmt::format("{}/{}", r.value("receiver", ""), r.value("model", ""));
    add(f, fmt::format("LAeq_dBA[{}]{}", where, suffix), r["LAeq_dB"]);
    if (r.contains("LAFmax_dB")) add(f, fmt::format("LAFmax_dBA[{}]{}", where, suffix), r["LAFmax_dB"]);
    if (r.contains("LAeq_by_component_dB"))
      for (const auto& [component, level] : r["LAeq_by_component_dB"].items())
        if (component != "total") add(f, fmt::format("LAeq_dBA[{}/{}]{}", where, component, suffix), level);
  }
}

void sound_figures(const json& j, Figures& f) {
  if (!j.contains("sound")) return;
  const json& s = j["sound"];
  if (s.contains("receivers")) receiver_figures(s["receivers"], "", f);
  if (s.contains("without_defects")) receiver_figures(s["without_defects"], "_without_flats", f);
  if (s.contains("total_sound_power_W")) add(f, "total_sound_power_W", s["total_sound_power_W"]);
}

// The train pass-by (ISO 3095 quantities per receiver and model, e.g. efficiency_without_flats).
void passby_figures(const json& j, Figures& f) {
  if (!j.contains("passby") || !j["passby"].contains("receivers")) return;
  for (const auto& r : j["passby"]["receivers"]) {
    const std::string where = fmt::format("{}/{}", r.value("receiver", ""), r.value("model", ""));
    for (const char* q : {"LpAeq_Tp_dBA", "TEL_dBA", "LAE_dBA", "LpAFmax_dBA"})
      if (r.contains(q)) add(f, fmt::format("passby_{}[{}]", q, where), r[q]);
  }
}

void spectra_figures(const json& j, Figures& f) {
  if (!j.contains("spectra") || !j["spectra"].contains("overall_dB")) return;
  for (const auto& [signal, level] : j["spectra"]["overall_dB"].items()) add(f, signal + "_overall_dB", level);
}

// Inputs equal but for `except` (the fit's parameter) and the Monte-Carlo seed.
std::string group_of(const Point& p, const std::string& except, const std::optional<MonteCarlo>& mc) {
  std::vector<std::string> parts;
  for (const auto& a : p.inputs)
    if (a.key != except && !(mc && a.key == mc->key)) parts.push_back(a.key + " = " + a.value.label);
  return parts.empty() ? "all" : fmt::format("{}", fmt::join(parts, "; "));
}

std::optional<double> input_si(const Point& p, const std::string& key) {
  for (const auto& a : p.inputs)
    if (a.key == key) return a.value.si;
  return std::nullopt;
}

// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string number(double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); }

void fit_group(const FitRequest& req, const std::string& group, const std::vector<const Row*>& rows,
               const std::string& figure, std::vector<Fit>& out) {
  std::vector<double> x, y;
  for (const Row* r : rows) {
    const auto xv = input_si(r->point, req.parameter);
    const auto yv = figure_value(*r, figure);
    if (xv && yv) {
      x.push_back(*xv / req.unit_scale);
      y.push_back(*yv);
    }
  }
  if (std::set<double>(x.begin(), x.end()).size() < 2) return;
  const std::string unit = req.unit.empty() ? "SI" : req.unit;
  const auto lin = study::fit_line(x, y);
  out.push_back(Fit{req.parameter, unit, group, figure, "linear", lin.intercept, lin.slope, lin.rms_residual, x.size(),
                    req.unit_scale});
  if (*std::min_element(x.begin(), x.end()) <= 0) return;
  std::vector<double> lx;
  for (double v : x) lx.push_back(std::log10(v));
  const auto lg = study::fit_line(lx, y);
  out.push_back(Fit{req.parameter, unit, group, figure, "log10", lg.intercept, lg.slope, lg.rms_residual, x.size(),
                    req.unit_scale});
}

}  // namespace

Figures summary_figures(const std::string& text, const std::string& file) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw IoError(fmt::format("{}: not a railnoise summary ({})", file, e.what()));
  }
  Figures f;
  wheel_figures(j, f);
  sound_figures(j, f);
  passby_figures(j, f);
  spectra_figures(j, f);
  return f;
}

std::vector<std::string> input_columns(const Study& s) {
  std::vector<std::string> cols;
  auto column = [](const std::string& key, bool numeric) {
    const auto info = config::find_case_key(key);
    if (!numeric || !info) return key;
    const std::string unit = units::si_unit_name(info->dimension);
    return unit.empty() ? key : fmt::format("{} [{}]", key, unit);
  };
  for (const auto& v : s.varied) {
    const bool numeric = v.range || std::all_of(v.values.begin(), v.values.end(), [](const Value& x) { return x.si; });
    cols.push_back(column(v.key, numeric));
  }
  if (s.monte_carlo) cols.push_back(s.monte_carlo->key);
  return cols;
}

Table make_table(const Study& s, std::vector<Row> rows) {
  Table t;
  t.input_columns = input_columns(s);
  std::set<std::string> seen;
  for (const auto& r : rows)
    for (const auto& [name, v] : r.figures)
      if (seen.insert(name).second) t.figure_columns.push_back(name);
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.point.index < b.point.index; });
  t.rows = std::move(rows);
  return t;
}

std::optional<double> figure_value(const Row& r, const std::string& figure) {
  for (const auto& [name, v] : r.figures)
    if (name == figure) return v;
  return std::nullopt;
}

std::string sweep_csv(const Table& t) {
  std::string out = "point";
  for (const auto& c : t.input_columns) out += "," + csv_field(c);
  for (const auto& c : t.figure_columns) out += "," + csv_field(c);
  out += "\n";
  for (const auto& r : t.rows) {
    out += r.point.id;
    for (std::size_t i = 0; i < t.input_columns.size(); ++i) {
      const Value& v = r.point.inputs[i].value;
      const bool numeric = t.input_columns[i].find(" [") != std::string::npos;
      out += "," + csv_field(numeric && v.si ? number(*v.si) : v.label);
    }
    for (const auto& c : t.figure_columns) {
      const auto v = figure_value(r, c);
      out += "," + (v ? number(*v) : std::string());
    }
    out += "\n";
  }
  return out;
}

std::vector<Fit> fits(const Study& s, const Table& t) {
  std::vector<FitRequest> requests = s.fits;
  if (requests.empty())
    for (const auto& v : s.varied)
      if (v.range || std::all_of(v.values.begin(), v.values.end(), [](const Value& x) { return x.si; }))
        requests.push_back(FitRequest{v.key, "", 1.0});
  std::vector<Fit> out;
  for (const auto& req : requests) {
    std::map<std::string, std::vector<const Row*>> groups;
    std::vector<std::string> order;
    for (const auto& r : t.rows) {
      const std::string g = group_of(r.point, req.parameter, s.monte_carlo);
      if (!groups.count(g)) order.push_back(g);
      groups[g].push_back(&r);
    }
    for (const auto& g : order)
      for (const auto& figure : t.figure_columns) fit_group(req, g, groups[g], figure, out);
  }
  return out;
}

std::string fits_csv(const std::vector<Fit>& f) {
  std::string out = "parameter,parameter_unit,parameter_unit_in_si,group,figure,model,intercept,"
                    "slope_per_unit_or_per_decade,rms_residual,points\n";
  for (const auto& x : f)
    out += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", csv_field(x.parameter), csv_field(x.unit),
                       number(x.unit_in_si), csv_field(x.group), csv_field(x.figure), x.model, number(x.intercept),
                       number(x.slope), number(x.rms_residual), x.points);
  return out;
}

std::vector<Statistic> statistics(const Study& s, const Table& t) {
  std::vector<Statistic> out;
  if (!s.monte_carlo) return out;
  std::map<std::string, std::vector<const Row*>> groups;
  std::vector<std::string> order;
  for (const auto& r : t.rows) {
    const std::string g = group_of(r.point, s.monte_carlo->key, s.monte_carlo);
    if (!groups.count(g)) order.push_back(g);
    groups[g].push_back(&r);
  }
  const double c = s.monte_carlo->confidence;
  for (const auto& g : order)
    for (const auto& figure : t.figure_columns) {
      std::vector<double> y;
      for (const Row* r : groups[g])
        if (auto v = figure_value(*r, figure)) y.push_back(*v);
      if (y.size() < 2) continue;
      const double n = static_cast<double>(y.size());
      double mean = 0, ss = 0;
      for (double v : y) mean += v / n;
      for (double v : y) ss += (v - mean) * (v - mean);
      const double sd = std::sqrt(ss / (n - 1));
      const boost::math::students_t dist(n - 1);
      const double half = boost::math::quantile(dist, 0.5 + c / 2) * sd / std::sqrt(n);
      out.push_back(Statistic{g, figure, y.size(), mean, sd, mean - half, mean + half, c});
    }
  return out;
}

std::string statistics_csv(const std::vector<Statistic>& st) {
  std::string out = "group,figure,realisations,mean,standard_deviation,ci_low,ci_high,confidence\n";
  for (const auto& x : st)
    out += fmt::format("{},{},{},{},{},{},{},{}\n", csv_field(x.group), csv_field(x.figure), x.realisations,
                       number(x.mean), number(x.standard_deviation), number(x.ci_low), number(x.ci_high),
                       number(x.confidence));
  return out;
}

}  // namespace railnoise::sweep
