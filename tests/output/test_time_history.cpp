// SPDX-License-Identifier: GPL-3.0-or-later
// The time history's files: time_history.csv is the text fmt's "{:.10g}" gives (the formatter is
// std::to_chars), written in pieces; the .npy files have the header the NumPy format (version 1.0)
// asks for; the time_history/ folder maps every column name to a file of its own.
#include <gtest/gtest.h>
#include <fmt/format.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "railnoise/core/error.hpp"
#include "railnoise/output/npy.hpp"
#include "railnoise/output/results.hpp"
#include "railnoise/output/time_history.hpp"

namespace fs = std::filesystem;
using namespace railnoise;

namespace {

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A fresh folder under the system's temporary folder, removed at the end of the test.
class TempDir {
 public:
  TempDir() : path_(fs::temp_directory_path() / fmt::format("railnoise_th_{}_{}", getpid(), counter_++)) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  static inline int counter_ = 0;
  fs::path path_;
};

// Doubles of every kind: random bit patterns (every exponent, subnormals, NaNs of both signs),
// random values of magnitudes 1e-30..1e30, integers, and the edges of the %g rules.
std::vector<double> every_kind_of_double(std::size_t random_count) {
  std::mt19937_64 gen(20240614);
  std::vector<double> v;
  for (std::size_t i = 0; i < random_count; ++i) v.push_back(std::bit_cast<double>(gen()));
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  for (std::size_t i = 0; i < random_count; ++i) v.push_back(normal(gen) * std::pow(10.0, exponent(gen)));
  for (int i = -20000; i <= 20000; ++i) v.push_back(i);
  const double inf = std::numeric_limits<double>::infinity();
  for (double d : {0.0, -0.0, 1e300, -1e300, 5e-324, -5e-324, 2.2250738585072014e-308, 1.7976931348623157e308, inf,
                   -inf, std::nan(""), -std::nan(""), 0.1, 1e-5, 1e-4, 123456789.0, 1234567890.0, 12345678901.0,
                   9999999999.5, 0.99999999995, 9.9999999995e-5, 1e15, 1e16, 1e-300})
    v.push_back(d);
  for (int e = -325; e <= 308; ++e)
    for (double m : {1.0, 9.9999999995, 9.99999999949, 5.0, 1.23456789012345}) v.push_back(m * std::pow(10.0, e));
  return v;
}

// A result with one wheel and one probe whose 14 histories are the given values, shifted.
dynamics::InteractionResult result_of(const std::vector<double>& values, const std::string& probe = "p1") {
  dynamics::InteractionResult r;
  const std::size_t n = values.size() / 14;
  auto column = [&](std::size_t k) { return std::vector<double>(values.begin() + k * n, values.begin() + (k + 1) * n); };
  r.t_s = column(0);
  auto& w = r.wheels.emplace_back();
  w.name = "wheel1";
  std::vector<double>* wheel_cols[] = {&w.x_wheel_m, &w.x_contact_m, &w.drop_m, &w.force_N, &w.wheel.u,
                                       &w.wheel.v,   &w.wheel.a,     &w.rail.u, &w.rail.v,  &w.rail.a};
  for (std::size_t k = 0; k < 10; ++k) *wheel_cols[k] = column(k + 1);
  r.probe_names = {probe};
  r.probes.push_back({column(11), column(12), column(13)});
  return r;
}

// The CSV as railnoise wrote it before the fast formatter: fmt "{:.10g}" into a string.
std::string reference_csv(const dynamics::InteractionResult& r) {
  std::string out =
      "# railnoise time history: displacements positive downward; rail values at each wheel's contact point; "
      "excitation_drop_m is the rigid-wheel centre drop over the defects\n"
      "t_s,x_wheel_m[wheel1],x_contact_m[wheel1],excitation_drop_m[wheel1],contact_force_N[wheel1],"
      "wheel_displacement_m[wheel1],wheel_velocity_m_per_s[wheel1],wheel_acceleration_m_per_s2[wheel1],"
      "rail_displacement_m[wheel1],rail_velocity_m_per_s[wheel1],rail_acceleration_m_per_s2[wheel1],";
  out += fmt::format("displacement_m[{0}],velocity_m_per_s[{0}],acceleration_m_per_s2[{0}]\n", r.probe_names[0]);
  const auto& w = r.wheels[0];
  const std::vector<const std::vector<double>*> cols = {
      &r.t_s,     &w.x_wheel_m, &w.x_contact_m, &w.drop_m, &w.force_N,       &w.wheel.u,      &w.wheel.v,
      &w.wheel.a, &w.rail.u,    &w.rail.v,      &w.rail.a, &r.probes[0].u, &r.probes[0].v, &r.probes[0].a};
  for (std::size_t i = 0; i < r.t_s.size(); ++i)
    for (std::size_t c = 0; c < cols.size(); ++c) {
      fmt::format_to(std::back_inserter(out), "{:.10g}", (*cols[c])[i]);
      out += c + 1 < cols.size() ? ',' : '\n';
    }
  return out;
}

TEST(TimeHistory, EveryValueIsFormattedAsFmtFormatsIt) {
  dynamics::InteractionResult r;
  r.t_s = every_kind_of_double(200000);
  std::istringstream text(output::time_history_csv(r));
  std::string line;
  std::getline(text, line);  // the note
  std::getline(text, line);
  ASSERT_EQ(line, "t_s");
  for (double d : r.t_s) {
    ASSERT_TRUE(std::getline(text, line));
    ASSERT_EQ(line, fmt::format("{:.10g}", d)) << fmt::format("{:a}", d);
  }
  EXPECT_FALSE(std::getline(text, line));
}

TEST(TimeHistory, TheFileIsTheTextFmtGaveOverManyChunks) {
  // About 9 MB of text: several of the writer's 1 MiB pieces, rows across their boundaries.
  const auto r = result_of(every_kind_of_double(300000));
  const std::string expected = reference_csv(r);
  ASSERT_GT(expected.size(), std::size_t{8} << 20);
  EXPECT_TRUE(output::time_history_csv(r) == expected);
  TempDir tmp;
  output::write_time_history_csv((tmp.path() / "time_history.csv").string(), r);
  EXPECT_TRUE(read_bytes(tmp.path() / "time_history.csv") == expected);
  EXPECT_FALSE(fs::exists(tmp.path() / "time_history.csv.partial"));
}

TEST(TimeHistory, AnUnwritableFileIsAnIoErrorNamingIt) {
  TempDir tmp;
  fs::create_directories(tmp.path() / "time_history.csv.partial");  // the temporary name is taken by a folder
  const std::string path = (tmp.path() / "time_history.csv").string();
  try {
    output::write_time_history_csv(path, result_of(std::vector<double>(14, 1.0)));
    FAIL() << "no IoError";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot write this file (check the results folder)");
  }
  EXPECT_FALSE(fs::exists(path));
}

TEST(TimeHistory, AFailedWriteRemovesThePartialFile) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  // A file that cannot take its bytes: the partial file is a link to /dev/full (ENOSPC).
  TempDir tmp;
  const fs::path path = tmp.path() / "x.npy";
  fs::create_symlink("/dev/full", tmp.path() / "x.npy.partial");
  try {
    output::write_npy(path.string(), std::vector<double>(1000, 1.0));
    FAIL() << "no IoError";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ": writing failed (disk full?)");
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::is_symlink(tmp.path() / "x.npy.partial"));
}

// The header's dict text (between the 10 preamble bytes and the padding).
std::string npy_dict(std::size_t n) {
  return fmt::format("{{'descr': '<f8', 'fortran_order': False, 'shape': ({},), }}", n);
}

TEST(Npy, TheHeaderIsVersion1WithItsLengthAndDictPaddedTo64Bytes) {
  for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{3}, std::size_t{123456},
                        std::size_t{99999999999999}}) {
    const std::string h = output::npy_header(n);
    ASSERT_GE(h.size(), 10u);
    EXPECT_EQ(h.substr(0, 6), std::string("\x93NUMPY"));
    EXPECT_EQ(h[6], '\x01');
    EXPECT_EQ(h[7], '\x00');
    const std::size_t len = static_cast<unsigned char>(h[8]) + 256u * static_cast<unsigned char>(h[9]);
    EXPECT_EQ(len + 10, h.size());
    EXPECT_EQ(h.size() % 64, 0u) << n;
    const std::string dict = npy_dict(n);
    EXPECT_EQ(h.substr(10, dict.size()), dict);
    EXPECT_EQ(h.back(), '\n');
    EXPECT_EQ(h.find_first_not_of(' ', 10 + dict.size()), h.size() - 1) << "spaces, then the newline";
  }
  // The bytes numpy.save (numpy 1.24) writes before three doubles: 128 bytes, header length 118.
  const std::string expected = std::string("\x93NUMPY\x01\x00\x76\x00", 10) + npy_dict(3) + std::string(60, ' ') + '\n';
  ASSERT_EQ(expected.size(), 128u);
  EXPECT_EQ(output::npy_header(3), expected);
}

TEST(Npy, TheDataFollowsTheHeaderAsLittleEndianDoubles) {
  TempDir tmp;
  const std::vector<double> v = {1.0, -2.5, 1e-300, std::numeric_limits<double>::infinity()};
  output::write_npy((tmp.path() / "v.npy").string(), v);
  const std::string bytes = read_bytes(tmp.path() / "v.npy");
  const std::string header = output::npy_header(v.size());
  ASSERT_EQ(bytes.size(), header.size() + 8 * v.size());
  EXPECT_EQ(bytes.substr(0, header.size()), header);
  for (std::size_t i = 0; i < v.size(); ++i) {
    std::uint64_t b = 0;
    for (int k = 0; k < 8; ++k) b |= std::uint64_t{static_cast<unsigned char>(bytes[header.size() + 8 * i + k])} << (8 * k);
    EXPECT_EQ(std::bit_cast<double>(b), v[i]);
  }
}

TEST(Npy, ColumnNamesBecomeSafeFileNames) {
  EXPECT_EQ(output::npy_file_name("t_s"), "t_s");
  EXPECT_EQ(output::npy_file_name("contact_force_N[wheel1]"), "contact_force_N-wheel1");
  EXPECT_EQ(output::npy_file_name("displacement_m[rail 1/2]"), "displacement_m-rail_1_2");
  EXPECT_EQ(output::npy_file_name("velocity_m_per_s[a]b]"), "velocity_m_per_s-a_b");
  EXPECT_EQ(output::npy_file_name("velocity_m_per_s[Schiene \xc3\xa4]"), "velocity_m_per_s-Schiene___");
  EXPECT_EQ(output::npy_file_name("x[" + std::string(400, 'a') + "]").size(), 200u);
}

TEST(Npy, TheFolderHoldsEveryColumnAndItsIndex) {
  TempDir tmp;
  // "a b" and "A_b" map to one name (compared without case): the second gets "-2".
  auto r = result_of(std::vector<double>(14 * 5, 0.25), "a b");
  r.probe_names.push_back("A_b");
  r.probes.push_back({r.t_s, r.t_s, r.t_s});
  const auto files = output::write_time_history_npy((tmp.path() / "time_history").string(), r);
  const auto index = nlohmann::json::parse(read_bytes(tmp.path() / "time_history" / "columns.json"));
  ASSERT_EQ(files.size(), 1 + 10 + 6 + 1u);
  EXPECT_EQ(files.back(), "columns.json");
  EXPECT_EQ(index["rows"], 5);
  EXPECT_EQ(index["note"], output::kTimeHistoryNote);
  ASSERT_EQ(index["columns"].size(), files.size() - 1);
  const auto columns = output::time_history_columns(r);
  for (std::size_t c = 0; c < columns.size(); ++c) {
    EXPECT_EQ(index["columns"][c]["name"], columns[c].name);
    EXPECT_EQ(index["columns"][c]["file"], files[c]);
    EXPECT_EQ(index["columns"][c]["unit"], columns[c].unit);
    EXPECT_EQ(fs::file_size(tmp.path() / "time_history" / files[c]), 128u + 5 * 8) << files[c];
  }
  EXPECT_EQ(files[1], "x_wheel_m-wheel1.npy");
  EXPECT_EQ(files[11], "displacement_m-a_b.npy");
  EXPECT_EQ(files[14], "displacement_m-A_b-2.npy");
  EXPECT_EQ(index["columns"][4]["unit"], "N");
  EXPECT_EQ(index["columns"][7]["unit"], "m/s^2");
}

}  // namespace
