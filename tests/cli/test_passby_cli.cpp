// SPDX-License-Identifier: GPL-3.0-or-later
// `railnoise run` of a case with [train]: the headline pass-by figures on stdout and the three
// tidy tables (one header, one kind of row, units in the header) in the results folder.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

std::string run_quiet(const std::string& args, int& rc) {
  const std::string cmd = std::string("'") + RAILNOISE_BINARY + "' " + args + " 2>&1";
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  const int status = pclose(p);
  rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

// The lines of a CSV file that are not comments.
std::vector<std::string> table_lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') lines.push_back(line);
  return lines;
}

}  // namespace

TEST(PassbyCli, PrintsTheHeadlineFiguresAndWritesTheTables) {
  const fs::path out = fs::temp_directory_path() / ("railnoise_passby_cli_" + std::to_string(::getpid()));
  fs::remove_all(out);
  int rc = -1;
  const std::string text =
      run_quiet(std::string("run '") + RAILNOISE_SOURCE_DIR + "/cases/wheel_flat_passby_150kmh.toml' --set " +
                    "'run.max_frequency=\"3 kHz\"' --set 'run.travel_distance=\"2.9 m\"' --quiet --out '" +
                    out.string() + "'",
                rc);
  ASSERT_EQ(rc, 0) << text;
  EXPECT_NE(text.find("(train pass-by, efficiency, 4 axles, T_p 0.474 s): L_pAeq,Tp "), std::string::npos) << text;
  EXPECT_NE(text.find("(train pass-by, efficiency_without_flats, 4 axles"), std::string::npos) << text;
  const auto passby = table_lines(out / "passby.csv");
  ASSERT_EQ(passby.size(), 3u);  // header, with flats, without
  EXPECT_EQ(passby[0], "receiver,x_m,y_m,z_m,model,Tp_s,LpAeq_Tp_dBA,TEL_dBA,LAE_dBA,LpAFmax_dBA,t_LpAFmax_s,"
                       "tail_fraction");
  const auto spectra = table_lines(out / "passby_spectra.csv");
  EXPECT_EQ(spectra[0].rfind("receiver,model,band_nominal_Hz,band_centre_Hz,Lpeq_Tp_dB,LpAeq_Tp_dBA,", 0), 0u);
  EXPECT_GT(spectra.size(), 2u * 15u);
  const auto history = table_lines(out / "passby_history.csv");
  EXPECT_EQ(history[0], "receiver,model,t_s,LpA_dBA,LpAF_dBA");
  EXPECT_GT(history.size(), 200u);
  std::ifstream comparison(out / "sound_comparison.csv");
  std::stringstream ss;
  ss << comparison.rdbuf();
  EXPECT_NE(ss.str().find("# baseline: the same case without vehicle.flats, keeping its roughness"), std::string::npos);
  fs::remove_all(out);
}
