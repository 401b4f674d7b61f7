// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/output/npy.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string_view>

#include "railnoise/core/error.hpp"
#include "railnoise/output/results.hpp"

namespace railnoise::output {

namespace {

constexpr std::size_t kPreamble = 10;  // magic (6), version (2), header length (2)
constexpr std::size_t kAlign = 64;     // the data starts at a multiple of this (NumPy's ARRAY_ALIGN)

// The values' bytes, little-endian: the vector's own memory on a little-endian machine, byte-swapped
// copies of `chunk` values at a time elsewhere.
void write_little_endian(AtomicFile& f, const std::vector<double>& values) {
  if constexpr (std::endian::native == std::endian::little) {
    f.write({reinterpret_cast<const char*>(values.data()), values.size() * sizeof(double)});
  } else {
    constexpr std::size_t chunk = 1 << 16;
    std::vector<char> buf(chunk * sizeof(double));
    for (std::size_t i = 0; i < values.size(); i += chunk) {
      const std::size_t n = std::min(chunk, values.size() - i);
      for (std::size_t k = 0; k < n; ++k) {
        const std::uint64_t b = std::bit_cast<std::uint64_t>(values[i + k]);
        for (int byte = 0; byte < 8; ++byte) buf[8 * k + byte] = static_cast<char>((b >> (8 * byte)) & 0xff);
      }
      f.write({buf.data(), n * sizeof(double)});
    }
  }
}

}  // namespace

std::string npy_header(std::size_t count) {
  std::string dict = fmt::format("{{'descr': '<f8', 'fortran_order': False, 'shape': ({},), }}", count);
  // Spaces, then '\n', up to the next multiple of 64 bytes of the whole preamble and header.
  const std::size_t unpadded = kPreamble + dict.size() + 1;
  dict.append((kAlign - unpadded % kAlign) % kAlign, ' ');
  dict += '\n';
  RAILNOISE_ASSERT(dict.size() <= 0xffff, "a version 1.0 .npy header is at most 65535 bytes");
  std::string out = "\x93NUMPY";
  out += '\x01';  // major version
  out += '\x00';  // minor version
  out += static_cast<char>(dict.size() & 0xff);
  out += static_cast<char>(dict.size() >> 8);
  return out + dict;
}

void write_npy(const std::string& path, const std::vector<double>& values) {
  AtomicFile f(path);
  f.write(npy_header(values.size()));
  write_little_endian(f, values);
  f.commit();
}

}  // namespace railnoise::output
