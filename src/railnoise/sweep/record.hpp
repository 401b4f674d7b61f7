// SPDX-License-Identifier: GPL-3.0-or-later
// The completion record of a sweep point: <sweep>/points/<id>.json, written (atomically) only
// after the point's folder <sweep>/points/<id>/ is complete. It lists the point's overrides, the
// base case's checksum and every file of the folder with its size and CRC-32 (zlib). A resumed
// sweep reuses a point only if its record is there, names the same overrides and base case, and
// every file matches it with no file missing or added; anything else (a run killed mid-way, a
// changed study or case, a damaged file) runs the point again.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace railnoise::sweep {

struct FileChecksum {
  std::string name;
  std::uintmax_t bytes = 0;
  std::uint32_t crc32 = 0;
  friend bool operator==(const FileChecksum&, const FileChecksum&) = default;
};

struct PointRecord {
  std::string id;
  std::vector<std::string> overrides;
  std::uint32_t case_crc32 = 0;          // of the base case file's text
  std::vector<FileChecksum> files;       // sorted by name
  double wall_time_s = 0;
};

// CRC-32 of a file's bytes (IoError if it cannot be read) and of a text.
std::uint32_t file_crc32(const std::string& path);
std::uint32_t text_crc32(const std::string& text);

// The files of a folder (names sorted, with their checksums); subfolders recursively ("a/b.npy").
std::vector<FileChecksum> folder_checksums(const std::string& folder);

std::string record_json(const PointRecord& r);
void write_record(const std::string& path, const PointRecord& r);

// Whether the record at `path` describes a complete point folder `folder` with these overrides
// and base case; `why` says what does not match (for the resumed sweep's note).
bool record_matches(const std::string& path, const std::string& folder, const std::string& id,
                    const std::vector<std::string>& overrides, std::uint32_t case_crc32, std::string* why);

}  // namespace railnoise::sweep
