// SPDX-License-Identifier: GPL-3.0-or-later
// report.html from a results folder: the table reader, the min/max decimation against a brute-force
// search, the wavelet map's ridge at a known sine frequency, the page's escaping, and the messages
// of bad input (tests/report/browser_test.py renders every bundled case's report in Chromium).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <fmt/format.h>

#include "railnoise/core/error.hpp"
#include "railnoise/output/npy.hpp"
#include "railnoise/report/history.hpp"
#include "railnoise/report/page.hpp"
#include "railnoise/report/report.hpp"
#include "railnoise/report/table.hpp"
#include "../support/railnoise_cli.hpp"

namespace fs = std::filesystem;
using namespace railnoise;
using namespace railnoise::report;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("railnoise_report_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

std::string read(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST(ReportTable, ReadsCommentsHeaderQuotedCellsAndNonFiniteLevels) {
  const auto d = fresh_dir("table");
  write(d / "t.csv", "# method line one\n# method line two\nreceiver,level_dB\n\"a, b\",-inf\nc,61.5\n");
  const TextTable t = read_table((d / "t.csv").string());
  ASSERT_EQ(t.comments.size(), 2u);
  EXPECT_EQ(t.comments[1], "method line two");
  EXPECT_EQ(t.text(0, 0), "a, b");
  EXPECT_FALSE(t.number(0, 1).has_value());  // -inf: no power, a gap in the plot
  EXPECT_DOUBLE_EQ(*t.number(1, 1), 61.5);
  EXPECT_EQ(distinct(t, 0), (std::vector<std::string>{"a, b", "c"}));
}

TEST(ReportTable, NamesTheFileAndLineOfARaggedRowAndAMissingColumn) {
  const auto d = fresh_dir("ragged");
  write(d / "t.csv", "a,b\n1,2\n3\n");
  try {
    read_table((d / "t.csv").string());
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("t.csv:3: 1 cells, the header has 2"), std::string::npos) << e.what();
  }
  write(d / "u.csv", "a,b\n1,2\n");
  try {
    read_table((d / "u.csv").string()).require("c");
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("no column 'c' (the columns are: a, b)"), std::string::npos) << e.what();
  }
}

// Every bucket's extremes, found by brute force, are in the decimated history, in time order.
TEST(ReportDecimation, KeepsEveryBucketsMinimumAndMaximumInTimeOrder) {
  const std::size_t n = 100003, buckets = 700;
  std::vector<double> t(n), v(n);
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = 1e-5 * static_cast<double>(i);
    v[i] = std::sin(0.0137 * static_cast<double>(i)) + 0.3 * std::sin(1.91 * static_cast<double>(i));
  }
  v[54321] = 7.5;  // a one-sample impact must survive
  const Decimated d = min_max_decimate(t, v, buckets);
  ASSERT_EQ(d.t.size(), 2 * buckets);
  EXPECT_TRUE(std::is_sorted(d.t.begin(), d.t.end()));
  EXPECT_DOUBLE_EQ(*std::max_element(d.v.begin(), d.v.end()), 7.5);
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t first = b * n / buckets, last = (b + 1) * n / buckets;
    const auto [lo, hi] = std::minmax_element(v.begin() + first, v.begin() + last);
    EXPECT_DOUBLE_EQ(std::min(d.v[2 * b], d.v[2 * b + 1]), *lo);
    EXPECT_DOUBLE_EQ(std::max(d.v[2 * b], d.v[2 * b + 1]), *hi);
  }
  const Decimated whole = min_max_decimate({0, 1, 2}, {3, 4, 5}, buckets);
  EXPECT_EQ(whole.v, (std::vector<double>{3, 4, 5}));
}

// time_history/ (.npy files and columns.json, output.time_history_format = "npy") reads as the CSV does.
TEST(ReportHistory, ReadsTheNpyFolderAsTheCsv) {
  const auto csv_dir = fresh_dir("csv"), npy_dir = fresh_dir("npy");
  const std::vector<double> t = {0, 0.5, 1.0}, f = {80000, 81234.5, -3.25e-7};
  write(csv_dir / "time_history.csv", "# note\nt_s,contact_force_N[wheel1]\n0,80000\n0.5,81234.5\n1,-3.25e-07\n");
  fs::create_directories(npy_dir / "time_history");
  output::write_npy((npy_dir / "time_history" / "t_s.npy").string(), t);
  output::write_npy((npy_dir / "time_history" / "f.npy").string(), f);
  write(npy_dir / "time_history" / "columns.json",
        R"({"columns": [{"name": "t_s", "file": "t_s.npy"}, {"name": "contact_force_N[wheel1]", "file": "f.npy"}]})");
  const auto a = read_histories(csv_dir.string()), b = read_histories(npy_dir.string());
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->t_s, t);
  EXPECT_EQ(b->t_s, t);
  EXPECT_EQ(a->columns.at("contact_force_N[wheel1]"), f);
  EXPECT_EQ(b->columns.at("contact_force_N[wheel1]"), f);
  EXPECT_DOUBLE_EQ(a->sampling_rate_Hz(), 2.0);
  EXPECT_FALSE(read_histories(fresh_dir("none").string()).has_value());
  write(csv_dir / "time_history.csv", "t_s,x\n0,1\n0.5\n");
  EXPECT_THROW(read_histories(csv_dir.string()), IoError);
}

TEST(ReportPage, EscapesTextAndKeepsDataFromClosingTheScript) {
  EXPECT_EQ(escape_html("<a href=\"x\">&</a>"), "&lt;a href=&quot;x&quot;&gt;&amp;&lt;/a&gt;");
  Page p;
  p.title = "t <b>";
  Section s{"s", "S", "", {}};
  s.plots.push_back({"p", "P", "", {{"data", {{"values", {{{"s", "</script><script>alert(1)</script>"}}}}}}}});
  p.sections.push_back(s);
  const std::string html = render_page(p);
  EXPECT_EQ(html.find("</script><script>alert(1)"), std::string::npos);
  EXPECT_NE(html.find("<\\/script><script>alert(1)<\\/script>"), std::string::npos);
  EXPECT_NE(html.find("<title>t &lt;b&gt;</title>"), std::string::npos);
  EXPECT_NE(html.find("data-plot=\"p\""), std::string::npos);
}

// A run folder made by hand: a 1 kHz sine of 1 kN on a static force. The wavelet map's loudest
// row holds 1 kHz at a²/2 (Torrence & Compo's mean-square normalisation); the history low-passed at
// the default 2 kHz keeps the sine's amplitude (Butterworth gain at half the cut-off, ≥ 0.99).
TEST(ReportRun, TheWaveletRidgeLiesAtTheSineFrequency) {
  const auto d = fresh_dir("run");
  const double fs = 51200, f0 = 1000, static_force = 80e3;
  std::string csv = "t_s,contact_force_N[wheel1],wheel_acceleration_m_per_s2[wheel1]\n";
  for (int i = 0; i < 8192; ++i) {
    const double t = i / fs;
    csv += fmt::format("{:.10g},{:.10g},{:.10g}\n", t, static_force + 1e3 * std::sin(2 * std::numbers::pi * f0 * t),
                       std::cos(2 * std::numbers::pi * f0 * t));
  }
  write(d / "time_history.csv", csv);
  write(d / "summary.json", R"({"case": "sine", "run": {"max_frequency_Hz": 5000}})");
  const Page page = build_page(d.string());
  const Plot* wavelet = nullptr;
  const Plot* force = nullptr;
  for (const auto& s : page.sections)
    for (const auto& p : s.plots) {
      if (p.id == "wavelet_contact_force") wavelet = &p;
      if (p.id == "contact_force") force = &p;
    }
  ASSERT_TRUE(wavelet && force);
  // Inline data are columns (report/vega.cpp: the page turns them into records).
  const auto& cells = wavelet->spec["layer"][0]["data"]["railnoise_columns"];
  double best = -1e300, best_f = 0;
  for (std::size_t i = 0; i < cells["z"].size(); ++i)
    if (cells["z"][i].get<double>() > best) {
      best = cells["z"][i].get<double>();
      best_f = cells["y"][i].get<double>();
    }
  // The cell's lower edge is one half-step below its centre: f0 lies within one step above it.
  EXPECT_LT(best_f, f0);
  EXPECT_GT(best_f * 1.2, f0);
  // A sine of amplitude 1 kN reads a²/2 = 5e5 N² on its ridge (mean-square normalisation): 57 dB.
  EXPECT_NEAR(best, 10 * std::log10(5e5), 1.0);
  // The low-passed force (2 kHz default) keeps the 1 kHz sine; its peak equals the raw one within 1 %.
  double raw_max = 0, low_max = 0;
  const auto& values = force->spec["data"]["railnoise_columns"];
  for (std::size_t i = 0; i < values["y"].size(); ++i) {
    const bool raw = values["s"][i].get<std::string>().find("raw") != std::string::npos;
    double& m = raw ? raw_max : low_max;
    m = std::max(m, values["y"][i].get<double>());
  }
  const double amplitude_kN = raw_max - static_force / 1e3;
  EXPECT_NEAR(amplitude_kN, 1.0, 1e-3);
  EXPECT_NEAR(low_max - static_force / 1e3, amplitude_kN, 0.01 * amplitude_kN);
}

TEST(ReportCli, RebuildsAReportAndRefusesWhatIsNotAResultsFolder) {
  const auto d = fresh_dir("cli");
  auto r = test_support::run_railnoise_cli({"report", d.string()});
  EXPECT_EQ(r.rc, 4) << r.output;
  EXPECT_NE(r.output.find("not a railnoise results folder (no summary.json, speed_study.csv, sweep.csv"),
            std::string::npos)
      << r.output;
  r = test_support::run_railnoise_cli({"report", (d / "missing").string()});
  EXPECT_EQ(r.rc, 4) << r.output;
  EXPECT_NE(r.output.find("not a folder"), std::string::npos) << r.output;
  write(d / "summary.json", R"({"case": "x"})");
  r = test_support::run_railnoise_cli({"report", d.string(), "--lowpass", "-3 Hz"});
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_NE(r.output.find("--lowpass = -3 Hz: must be > 0 Hz"), std::string::npos) << r.output;
  r = test_support::run_railnoise_cli({"report", d.string(), "--lowpass", "2 kPa"});
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_NE(r.output.find("--lowpass"), std::string::npos) << r.output;
  r = test_support::run_railnoise_cli({"report", d.string()});
  EXPECT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(read(d / "report.html").find("railnoise report: x"), std::string::npos);
  // An option the folder does not use is named in a warning.
  r = test_support::run_railnoise_cli({"report", d.string(), "--lowpass", "1 kHz"});
  EXPECT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("--lowpass 1 kHz is not used: " + d.string() + " has no time history to low-pass"),
            std::string::npos)
      << r.output;
}
