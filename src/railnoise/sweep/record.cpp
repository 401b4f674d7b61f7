// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/sweep/record.hpp"

#include <fmt/format.h>
#include <zlib.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "railnoise/core/error.hpp"
#include "railnoise/output/results.hpp"

namespace railnoise::sweep {

namespace fs = std::filesystem;
using nlohmann::json;

std::uint32_t text_crc32(const std::string& text) {
  uLong crc = crc32(0L, Z_NULL, 0);
  const auto* p = reinterpret_cast<const Bytef*>(text.data());
  for (std::size_t done = 0; done < text.size();) {
    const auto chunk = static_cast<uInt>(std::min<std::size_t>(text.size() - done, 1u << 30));
    crc = crc32(crc, p + done, chunk);
    done += chunk;
  }
  return static_cast<std::uint32_t>(crc);
}

std::uint32_t file_crc32(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(fmt::format("{}: cannot read", path));
  uLong crc = crc32(0L, Z_NULL, 0);
  std::vector<char> buf(1 << 20);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    const auto n = in.gcount();
    if (n > 0) crc = crc32(crc, reinterpret_cast<const Bytef*>(buf.data()), static_cast<uInt>(n));
  }
  if (in.bad()) throw IoError(fmt::format("{}: read error", path));
  return static_cast<std::uint32_t>(crc);
}

std::vector<FileChecksum> folder_checksums(const std::string& folder) {
  std::vector<FileChecksum> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(folder, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (!it->is_regular_file()) continue;
    const std::string name = fs::relative(it->path(), folder).generic_string();
    out.push_back(FileChecksum{name, it->file_size(), file_crc32(it->path().string())});
  }
  if (ec) throw IoError(fmt::format("{}: cannot list ({})", folder, ec.message()));
  std::sort(out.begin(), out.end(), [](const FileChecksum& a, const FileChecksum& b) { return a.name < b.name; });
  return out;
}

std::string record_json(const PointRecord& r) {
  json j;
  j["id"] = r.id;
  j["overrides"] = r.overrides;
  j["case_crc32"] = fmt::format("{:08x}", r.case_crc32);
  j["wall_time_s"] = r.wall_time_s;
  j["files"] = json::array();
  for (const auto& f : r.files)
    j["files"].push_back({{"name", f.name}, {"bytes", f.bytes}, {"crc32", fmt::format("{:08x}", f.crc32)}});
  return j.dump(2) + "\n";
}

void write_record(const std::string& path, const PointRecord& r) { output::write_file_atomic(path, record_json(r)); }

namespace {

std::vector<FileChecksum> recorded_files(const json& j) {
  std::vector<FileChecksum> out;
  for (const auto& f : j.at("files"))
    out.push_back(FileChecksum{f.at("name").get<std::string>(), f.at("bytes").get<std::uintmax_t>(),
                               static_cast<std::uint32_t>(std::stoul(f.at("crc32").get<std::string>(), nullptr, 16))});
  return out;
}

}  // namespace

bool record_matches(const std::string& path, const std::string& folder, const std::string& id,
                    const std::vector<std::string>& overrides, std::uint32_t case_crc32, std::string* why) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    *why = "not finished";
    return false;
  }
  try {
    std::ifstream in(path, std::ios::binary);
    const json j = json::parse(in);
    if (j.at("id").get<std::string>() != id) *why = "its record names another point";
    else if (j.at("overrides").get<std::vector<std::string>>() != overrides) *why = "the study's values changed";
    else if (j.at("case_crc32").get<std::string>() != fmt::format("{:08x}", case_crc32)) *why = "the base case changed";
    else if (!fs::is_directory(folder, ec)) *why = "its folder is missing";
    else if (recorded_files(j) != folder_checksums(folder)) *why = "its files do not match their checksums";
    else return true;
  } catch (const std::exception&) {
    *why = "its record is damaged";
  }
  return false;
}

}  // namespace railnoise::sweep
