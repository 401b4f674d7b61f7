// SPDX-License-Identifier: GPL-3.0-or-later
// The sweep's tables: figures read from a summary, fits against exact lines, Monte-Carlo
// statistics against a Student t table, and the Dakota parameters file in both of its formats.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "railnoise/sweep/dakota.hpp"
#include "railnoise/sweep/points.hpp"
#include "railnoise/sweep/table.hpp"

using namespace railnoise;
using namespace railnoise::sweep;

namespace {

const std::string kCase = std::string(RAILNOISE_SOURCE_DIR) + "/bench/cases/reference_flat.toml";

Row row(const Study& s, std::size_t i, double y) {
  Row r{make_points(s)[i], {{"LAeq_dBA[r/efficiency]", y}}};
  return r;
}

}  // namespace

TEST(SweepTable, FiguresOfASummaryCarryTheirUnits) {
  const std::string summary = R"({"wheels":[{"name":"wheel1","peak_contact_force_N":150000.5,
    "min_contact_force_N":1.5,"contact_loss_duration_s":0.001}],
    "sound":{"receivers":[{"receiver":"iso","model":"efficiency","LAeq_dB":90.25,"LAFmax_dB":95.5,
      "LAeq_by_component_dB":{"rail":88,"wheel":80,"total":90.25}}],"total_sound_power_W":0.5},
    "spectra":{"overall_dB":{"contact_force_N[wheel1]":77.5}}})";
  const Figures f = summary_figures(summary, "summary.json");
  ASSERT_EQ(f.size(), 9u);
  EXPECT_EQ(f[0].first, "peak_contact_force_N[wheel1]");
  EXPECT_EQ(f[0].second, 150000.5);
  EXPECT_EQ(f[3].first, "LAeq_dBA[iso/efficiency]");
  EXPECT_EQ(f[4].first, "LAFmax_dBA[iso/efficiency]");
  EXPECT_EQ(f[5].first, "LAeq_dBA[iso/efficiency/rail]");
  EXPECT_EQ(f[8].first, "contact_force_N[wheel1]_overall_dB");
  EXPECT_THROW(summary_figures("{oops", "x.json"), IoError);
}

TEST(SweepTable, FitsRecoverExactLinesWithinEachGroup) {
  const Study s = read_study_text("case = \"" + kCase + "\"\n[[vary]]\nkey = \"run.speed\"\n"
                                  "values = [\"50 km/h\", \"100 km/h\", \"200 km/h\"]\n[[vary]]\nkey = \"track.roughness_seed\"\n"
                                  "values = [1, 2]\n[[fit]]\nparameter = \"run.speed\"\nunit = \"km/h\"\n", "s.toml");
  // Group seed 1: L = 60 + 30 lg V exactly; group seed 2: L = 80 + 0.1 V exactly.
  std::vector<Row> rows;
  const double V[] = {50, 100, 200};
  for (std::size_t i = 0; i < 3; ++i) {
    rows.push_back(row(s, 2 * i, 60 + 30 * std::log10(V[i])));
    rows.push_back(row(s, 2 * i + 1, 80 + 0.1 * V[i]));
  }
  const Table t = make_table(s, rows);
  EXPECT_EQ(t.input_columns[0], "run.speed [m/s]");
  const auto f = fits(s, t);
  ASSERT_EQ(f.size(), 4u);  // two groups x (linear, log10)
  EXPECT_EQ(f[0].group, "track.roughness_seed = 1");
  EXPECT_EQ(f[1].model, "log10");
  EXPECT_NEAR(f[1].intercept, 60, 1e-9);
  EXPECT_NEAR(f[1].slope, 30, 1e-9);
  EXPECT_NEAR(f[1].rms_residual, 0, 1e-9);
  EXPECT_EQ(f[2].model, "linear");
  EXPECT_NEAR(f[2].intercept, 80, 1e-9);
  EXPECT_NEAR(f[2].slope, 0.1, 1e-12);
  EXPECT_EQ(f[2].unit, "km/h");
}

TEST(SweepTable, MonteCarloIntervalUsesStudentT) {
  const Study s = read_study_text("case = \"" + kCase + "\"\n[monte_carlo]\nrealisations = 16\n", "s.toml");
  std::vector<Row> rows;
  for (std::size_t i = 0; i < 16; ++i) rows.push_back(row(s, i, 90.0 + (i % 2 ? 1.0 : -1.0)));
  const auto st = statistics(s, make_table(s, rows));
  ASSERT_EQ(st.size(), 1u);
  EXPECT_EQ(st[0].realisations, 16u);
  EXPECT_NEAR(st[0].mean, 90.0, 1e-12);
  const double sd = std::sqrt(16.0 / 15.0);  // 16 deviations of 1, n - 1 = 15
  EXPECT_NEAR(st[0].standard_deviation, sd, 1e-12);
  // t_{0.975, 15} = 2.131 (two-sided 95 %, 15 degrees of freedom; any table of Student's t).
  EXPECT_NEAR((st[0].ci_high - st[0].mean) / (sd / 4.0), 2.131, 5e-4);
  EXPECT_NEAR(st[0].mean - st[0].ci_low, st[0].ci_high - st[0].mean, 1e-12);
}

TEST(DakotaParameters, ReadsTheStandardAndTheApreproFormat) {
  // The layouts of the Dakota reference manual (interface, parameters_file).
  const std::string standard =
      "                                          2 variables\n"
      "                      4.000000000000000e+01 flat_length\n"
      "                      1.200000000000000e+02 speed\n"
      "                                          2 functions\n"
      "                                          1 ASV_1:laeq\n"
      "                                          1 ASV_2:peak\n"
      "                                          2 derivative_variables\n"
      "                                          1 DVV_1:flat_length\n"
      "                                          2 DVV_2:speed\n"
      "                                          0 analysis_components\n"
      "                                        1:7 eval_id\n";
  auto p = read_dakota_parameters(standard, "params.in");
  ASSERT_EQ(p.variables.size(), 2u);
  EXPECT_EQ(p.variables[0].first, "flat_length");
  EXPECT_EQ(p.variables[0].second, "4.000000000000000e+01");
  ASSERT_EQ(p.functions.size(), 2u);
  EXPECT_EQ(p.functions[1].first, "peak");
  EXPECT_EQ(p.functions[1].second, 1);
  EXPECT_EQ(p.eval_id, "1:7");
  const std::string aprepro =
      "{ DAKOTA_VARS     =                      1 }\n"
      "{ flat_length     =  4.000000000000000e+01 }\n"
      "{ DAKOTA_FNS      =                      1 }\n"
      "{ ASV_1:laeq      =                      3 }\n"
      "{ DAKOTA_DER_VARS =                      1 }\n"
      "{ DVV_1:flat_length = 1 }\n"
      "{ DAKOTA_AN_COMPS =                      0 }\n"
      "{ DAKOTA_EVAL_ID  =                      4 }\n";
  p = read_dakota_parameters(aprepro, "params.in");
  EXPECT_EQ(p.variables[0].first, "flat_length");
  EXPECT_EQ(p.functions[0].first, "laeq");
  EXPECT_EQ(p.functions[0].second, 3);
  EXPECT_EQ(p.eval_id, "4");
  try {
    read_dakota_parameters("2 variables\n1.0 x\n", "params.in");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(e.diagnostics().front().format().find("the file ends inside this section"), std::string::npos);
  }
}
