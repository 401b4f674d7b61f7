// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/analysis/wav.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>

#include "railnoise/core/error.hpp"

namespace railnoise::analysis {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& rule, const std::string& value = "") {
  throw InputError(Diagnostic{path, 0, 0, "", value, rule});
}

std::uint32_t u32(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
std::uint16_t u16(const unsigned char* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}

std::vector<unsigned char> read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open the WAV file");
  return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

constexpr std::uint16_t kPcm = 1, kFloat = 3, kExtensible = 0xFFFE;

std::string format_name(std::uint16_t tag) {
  switch (tag) {
    case 2: return "Microsoft ADPCM";
    case 6: return "A-law";
    case 7: return "mu-law";
    case 0x11: return "IMA ADPCM";
    case 0x55: return "MP3";
    default: return fmt::format("format tag 0x{:04X}", tag);
  }
}

void put16(std::string& s, std::uint16_t v) {
  s += static_cast<char>(v & 0xFF);
  s += static_cast<char>(v >> 8);
}
void put32(std::string& s, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s += static_cast<char>((v >> (8 * i)) & 0xFF);
}

// What read_wav takes from the chunks of a file: the 'fmt ' fields and where the samples are.
struct WavLayout {
  std::uint16_t tag = 0, channels = 0, block_align = 0, bits = 0;
  std::uint32_t rate = 0;
  bool have_fmt = false;
  const unsigned char* data = nullptr;
  std::size_t data_size = 0;
};

// The fields of a 'fmt ' chunk of `size` bytes at f.
void read_fmt_chunk(const std::string& path, const unsigned char* f, std::uint32_t size, WavLayout& l) {
  l.tag = u16(f);
  l.channels = u16(f + 2);
  l.rate = u32(f + 4);
  l.block_align = u16(f + 12);
  l.bits = u16(f + 14);
  if (l.tag == kExtensible) {
    if (size < 40) fail(path, "the WAVE_FORMAT_EXTENSIBLE 'fmt ' chunk is truncated");
    l.tag = u16(f + 24);  // first two bytes of the sub-format GUID
  }
  l.have_fmt = true;
}

// Walks the RIFF chunks after the 12-byte header.
WavLayout scan_chunks(const std::string& path, const std::vector<unsigned char>& bytes) {
  WavLayout l;
  std::size_t pos = 12;
  while (pos + 8 <= bytes.size()) {
    const unsigned char* chunk = bytes.data() + pos;
    const std::uint32_t size = u32(chunk + 4);
    const std::size_t body = pos + 8;
    const std::size_t available = bytes.size() - body;
    if (std::memcmp(chunk, "fmt ", 4) == 0) {
      if (size < 16 || size > available) fail(path, "the WAV 'fmt ' chunk is truncated");
      read_fmt_chunk(path, bytes.data() + body, size, l);
    } else if (std::memcmp(chunk, "data", 4) == 0) {
      l.data = bytes.data() + body;
      // A streamed file may carry a size of 0 or 0xFFFFFFFF: take what is there.
      l.data_size = (size == 0 || size == 0xFFFFFFFFu || size > available) ? available : size;
      if (size > available && size != 0xFFFFFFFFu)
        fail(path, fmt::format("the WAV 'data' chunk is truncated: it declares {} bytes, the file holds {}", size,
                               available));
    }
    if (size > available) break;
    pos = body + size + (size & 1u);  // chunks are padded to even sizes
  }
  return l;
}

// Rejects missing chunks, unsupported formats and inconsistent headers.
void check_layout(const std::string& path, const WavLayout& l) {
  const auto tag = l.tag, bits = l.bits, channels = l.channels, block_align = l.block_align;
  if (!l.have_fmt) fail(path, "the WAV file has no 'fmt ' chunk");
  if (!l.data) fail(path, "the WAV file has no 'data' chunk");
  if (tag != kPcm && tag != kFloat)
    fail(path, fmt::format("unsupported WAV format ({}): railnoise reads PCM (16, 24, 32 bit) and IEEE float "
                           "(32, 64 bit)", format_name(tag)));
  if (tag == kPcm && bits != 16 && bits != 24 && bits != 32)
    fail(path, fmt::format("unsupported WAV format: {}-bit PCM (railnoise reads 16, 24 and 32-bit PCM)", bits));
  if (tag == kFloat && bits != 32 && bits != 64)
    fail(path, fmt::format("unsupported WAV format: {}-bit float (railnoise reads 32 and 64-bit float)", bits));
  if (channels == 0) fail(path, "the WAV file declares 0 channels");
  if (l.rate == 0) fail(path, "the WAV file declares a sampling rate of 0 Hz");
  // Sound and vibration recorders sample at up to a few hundred kHz (acoustic emission systems at
  // a few MHz); a rate above 10 MHz in a header is damage, not a recording.
  if (l.rate > 10'000'000)
    fail(path, fmt::format("the WAV file declares a sampling rate of {} Hz, above the 10 MHz of any sound or "
                           "vibration recorder: the header is damaged", l.rate));
  const std::size_t bytes_per_sample = bits / 8u;
  if (block_align != channels * bytes_per_sample)
    fail(path, fmt::format("inconsistent WAV header: block align {} for {} channels of {} bits", block_align,
                           channels, bits));
}

// One sample at p: PCM times scale (2^-(bits-1)), float as stored.
double decode_sample(const unsigned char* p, std::uint16_t tag, std::uint16_t bits, double scale) {
  double v = 0;
  if (tag == kPcm) {
    if (bits == 16) v = static_cast<std::int16_t>(u16(p));
    else if (bits == 24) {
      std::int32_t s = static_cast<std::int32_t>(p[0] | (p[1] << 8) | (p[2] << 16));
      if (s & 0x800000) s -= 0x1000000;
      v = s;
    } else v = static_cast<std::int32_t>(u32(p));
    v *= scale;
  } else if (bits == 32) {
    float f;
    std::uint32_t raw = u32(p);
    std::memcpy(&f, &raw, 4);
    v = f;
  } else {
    std::uint64_t raw = static_cast<std::uint64_t>(u32(p)) | (static_cast<std::uint64_t>(u32(p + 4)) << 32);
    std::memcpy(&v, &raw, 8);
  }
  return v;
}
}  // namespace

bool looks_like_wav(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char h[12] = {};
  if (!in.read(h, 12)) return false;
  return std::memcmp(h, "RIFF", 4) == 0 && std::memcmp(h + 8, "WAVE", 4) == 0;
}

WavData read_wav(const std::string& path) {
  const auto bytes = read_all(path);
  if (bytes.empty()) fail(path, "the WAV file is empty");
  if (bytes.size() < 12 || std::memcmp(bytes.data(), "RIFF", 4) != 0 || std::memcmp(bytes.data() + 8, "WAVE", 4) != 0)
    fail(path, "is not a WAV file (no RIFF/WAVE header)");
  WavData w;
  w.path = path;
  const WavLayout l = scan_chunks(path, bytes);
  check_layout(path, l);
  const std::uint16_t tag = l.tag, channels = l.channels, block_align = l.block_align, bits = l.bits;
  const std::size_t bytes_per_sample = bits / 8u;
  const std::size_t frames = l.data_size / block_align;
  if (frames == 0) fail(path, "the WAV file has no samples (empty 'data' chunk)");
  w.sample_rate = l.rate;
  w.bits_per_sample = bits;
  w.is_float = tag == kFloat;
  w.channels.assign(channels, std::vector<double>(frames));
  const double scale = tag == kPcm ? std::ldexp(1.0, -(bits - 1)) : 1.0;
  for (std::size_t n = 0; n < frames; ++n)
    for (std::size_t c = 0; c < channels; ++c) {
      const double v = decode_sample(l.data + n * block_align + c * bytes_per_sample, tag, bits, scale);
      if (!std::isfinite(v))
        fail(path, fmt::format("sample {} of channel {} is not a finite number", n + 1, c + 1), fmt::format("{}", v));
      w.channels[c][n] = v;
    }
  return w;
}

void write_wav(const std::string& path, double sample_rate, const std::vector<std::vector<double>>& channels,
               int bits, bool is_float, const std::string& comment) {
  RAILNOISE_ASSERT(!channels.empty(), "write_wav needs a channel");
  RAILNOISE_ASSERT(is_float ? bits == 32 : (bits == 16 || bits == 24 || bits == 32), "write_wav: unsupported format");
  const std::size_t frames = channels[0].size();
  const std::uint16_t nch = static_cast<std::uint16_t>(channels.size());
  const std::uint16_t bps = static_cast<std::uint16_t>(bits / 8);
  const std::uint32_t data_size = static_cast<std::uint32_t>(frames * nch * bps);
  std::string s;
  // LIST/INFO/ICMT: the comment with its NUL terminator, padded to an even size.
  std::string info;
  if (!comment.empty()) {
    const std::string text = comment + '\0';
    info = "LIST";
    put32(info, static_cast<std::uint32_t>(4 + 8 + text.size() + (text.size() & 1u)));
    info += "INFOICMT";
    put32(info, static_cast<std::uint32_t>(text.size()));
    info += text;
    if (text.size() & 1u) info += '\0';
  }
  s += "RIFF";
  put32(s, static_cast<std::uint32_t>(36 + data_size + (data_size & 1u) + info.size()));
  s += "WAVEfmt ";
  put32(s, 16);
  put16(s, is_float ? kFloat : kPcm);
  put16(s, nch);
  put32(s, static_cast<std::uint32_t>(std::lround(sample_rate)));
  put32(s, static_cast<std::uint32_t>(std::lround(sample_rate)) * nch * bps);
  put16(s, static_cast<std::uint16_t>(nch * bps));
  put16(s, static_cast<std::uint16_t>(bits));
  s += "data";
  put32(s, data_size);
  const double full = std::ldexp(1.0, bits - 1);
  for (std::size_t n = 0; n < frames; ++n)
    for (const auto& ch : channels) {
      if (is_float) {
        const float f = static_cast<float>(ch[n]);
        std::uint32_t raw;
        std::memcpy(&raw, &f, 4);
        put32(s, raw);
        continue;
      }
      const double q = std::clamp(std::round(ch[n] * full), -full, full - 1);
      const auto v = static_cast<std::int64_t>(q);
      for (int b = 0; b < bps; ++b) s += static_cast<char>((static_cast<std::uint64_t>(v) >> (8 * b)) & 0xFF);
    }
  if (data_size & 1u) s += '\0';  // chunks are padded to even sizes
  s += info;
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(Diagnostic{path, 0, 0, "", "", "cannot write this file"});
  out.write(s.data(), static_cast<std::streamsize>(s.size()));
}

}  // namespace railnoise::analysis
