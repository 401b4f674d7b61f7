// SPDX-License-Identifier: GPL-3.0-or-later
// NumPy .npy files (format version 1.0) of one-dimensional float64 arrays, written without NumPy:
// the magic "\x93NUMPY", the version bytes 1 0, the header length (uint16, little-endian), the
// header (a Python dict literal, padded with spaces and ended by '\n' so that the data starts at a
// multiple of 64 bytes), then the values as little-endian IEEE doubles ('<f8'), in order.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace railnoise::output {

// The bytes before the data of a .npy file holding `count` doubles ('<f8', C order, shape (count,)).
std::string npy_header(std::size_t count);

// Writes values as a .npy file at path (atomically, see AtomicFile); IoError naming path on failure.
void write_npy(const std::string& path, const std::vector<double>& values);

}  // namespace railnoise::output
