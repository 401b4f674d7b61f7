// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/output/vtk.hpp"

#include <fmt/format.h>

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string_view>
#include <type_traits>

#include "railnoise/core/error.hpp"
#include "railnoise/output/results.hpp"

namespace railnoise::output::vtk {

namespace {

constexpr std::size_t kBlockBytes = 1 << 15;  // uncompressed bytes per zlib block (VTK's default)
const char* const kFramesFolder = "vibration_frames";

// A point array: `components` values per point, point after point.
struct PointArray {
  std::string name;
  int components = 1;
  std::vector<double> values;
};

template <class T>
void append_little_endian(std::string& out, T value) {
  using Bits = std::conditional_t<sizeof(T) == 8, std::uint64_t,
                                  std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint8_t>>;
  const auto bits = std::bit_cast<Bits>(value);
  for (std::size_t i = 0; i < sizeof(T); ++i) out.push_back(static_cast<char>((bits >> (8 * i)) & 0xff));
}

std::string base64(std::string_view bytes) {
  static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t group = 0;
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    for (std::size_t j = 0; j < 3; ++j)
      group = group << 8 | (j < n ? static_cast<unsigned char>(bytes[i + j]) : 0u);
    for (std::size_t j = 0; j < 4; ++j) out += j <= n ? kDigits[(group >> (18 - 6 * j)) & 0x3f] : '=';
  }
  return out;
}

std::string zlib_block(std::string_view raw) {
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::string out(size, '\0');
  const int rc = compress2(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(raw.data()),
                           static_cast<uLong>(raw.size()), Z_BEST_SPEED);
  RAILNOISE_ASSERT(rc == Z_OK, "zlib compresses into compressBound bytes");
  out.resize(size);
  return out;
}

// VTK's compressed binary data (vtkZLibDataCompressor, header_type UInt64): the header (number of
// blocks, bytes per block, bytes of the last block when it is shorter or 0, each block's
// compressed size) and the compressed blocks, each in base64 of its own.
std::string compressed_base64(const std::string& raw) {
  std::vector<std::string> blocks;
  for (std::size_t i = 0; i < raw.size(); i += kBlockBytes)
    blocks.push_back(zlib_block(std::string_view(raw).substr(i, kBlockBytes)));
  std::string header, data;
  append_little_endian<std::uint64_t>(header, blocks.size());
  append_little_endian<std::uint64_t>(header, kBlockBytes);
  append_little_endian<std::uint64_t>(header, raw.size() % kBlockBytes);
  for (const auto& b : blocks) {
    append_little_endian<std::uint64_t>(header, b.size());
    data += b;
  }
  return base64(header) + base64(data);
}

template <class T>
void append_array(std::string& out, const char* type, const std::string& name, int components,
                  const std::vector<T>& values) {
  std::string raw;
  for (T v : values) append_little_endian(raw, v);
  out += fmt::format("<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"binary\">\n{}\n"
                     "</DataArray>\n", type, name, components, compressed_base64(raw));
}

std::vector<int> as_ints(const std::vector<Component>& c) {
  std::vector<int> v;
  for (Component x : c) v.push_back(static_cast<int>(x));
  return v;
}

void append_cells(std::string& out, const Mesh& m) {
  std::vector<double> xyz;
  for (const auto& p : m.points) xyz.insert(xyz.end(), p.begin(), p.end());
  out += "<Points>\n";
  append_array(out, "Float64", "Points", 3, xyz);
  out += "</Points>\n<Cells>\n";
  append_array(out, "Int64", "connectivity", 1, m.connectivity);
  append_array(out, "Int64", "offsets", 1, m.offsets);
  append_array(out, "UInt8", "types", 1, m.types);
  out += "</Cells>\n";
}

// One VTK XML UnstructuredGrid file: the mesh with its point arrays (the first vector array is
// the active vectors, the first scalar one the active scalars), "component" on points and cells,
// "field_point" on points, and the instant as the field data TimeValue when given.
std::string vtu(const Mesh& m, const std::vector<PointArray>& arrays, std::optional<double> time_s) {
  std::string out = "<?xml version=\"1.0\"?>\n"
                    "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
                    "header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\">\n<UnstructuredGrid>\n";
  if (time_s)
    out += fmt::format("<FieldData>\n<DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
                       "format=\"ascii\">\n{:.9g}\n</DataArray>\n</FieldData>\n", *time_s);
  out += fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", m.points.size(), m.types.size());
  auto first = [&](int components) {
    for (const auto& a : arrays)
      if ((a.components == 3) == (components == 3)) return a.name;
    return std::string();
  };
  out += fmt::format("<PointData Scalars=\"{}\"{}>\n", first(1),
                     first(3).empty() ? std::string() : fmt::format(" Vectors=\"{}\"", first(3)));
  for (const auto& a : arrays) append_array(out, "Float64", a.name, a.components, a.values);
  append_array(out, "Int32", "component", 1, as_ints(m.point_component));
  append_array(out, "Int32", "field_point", 1, m.point_entity);
  out += "</PointData>\n<CellData Scalars=\"component\">\n";
  append_array(out, "Int32", "component", 1, as_ints(m.cell_component));
  out += "</CellData>\n";
  append_cells(out, m);
  out += "</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  return out;
}

// The field's band mean squares of one point's entity.
const std::vector<double>& mean_squares(const field::VibrationField& f, Component c, int entity) {
  const auto e = static_cast<std::size_t>(entity);
  switch (c) {
    case Component::rail: return f.rail_ms.at(e);
    case Component::sleeper: return f.sleeper_ms.at(e);
    case Component::wheel: return f.wheel_ms.at(e);
  }
  throw InternalError("unknown component");
}

std::vector<PointArray> band_arrays(const Mesh& m, const field::VibrationField& f) {
  std::vector<PointArray> arrays(f.bands.size() + 1);
  arrays[0].name = "v_rms_m_per_s_overall";
  for (std::size_t b = 0; b < f.bands.size(); ++b)
    arrays[b + 1].name = "v_rms_m_per_s_" + f.bands.bands[b].label + "Hz";
  for (std::size_t p = 0; p < m.points.size(); ++p) {
    const auto& ms = mean_squares(f, m.point_component[p], m.point_entity[p]);
    double total = 0;
    for (std::size_t b = 0; b < f.bands.size(); ++b) {
      arrays[b + 1].values.push_back(std::sqrt(ms[b]));
      total += ms[b];
    }
    arrays[0].values.push_back(std::sqrt(total));
  }
  return arrays;
}

Scene with_wheels_at(Scene s, const WheelMotion& w, double t_s) {
  s.wheel_x_m.clear();
  for (double x0 : w.start_x_m) s.wheel_x_m.push_back(x0 + w.speed_m_per_s * t_s);
  return s;
}

// One entity's displacement (the running trapezoidal integral of v from sample 0) and velocity at
// the frame samples.
struct FrameMotion {
  std::vector<double> u, v;
};
FrameMotion frame_motion(const std::vector<double>& v, double dt, const std::vector<std::size_t>& samples) {
  FrameMotion out;
  double u = 0;
  std::size_t next = 0;
  for (std::size_t k = 0; k < v.size() && next < samples.size(); ++k) {
    if (k > 0) u += 0.5 * (v[k - 1] + v[k]) * dt;
    if (k != samples[next]) continue;
    out.u.push_back(u);
    out.v.push_back(v[k]);
    ++next;
  }
  return out;
}

std::vector<FrameMotion> frame_motions(const std::vector<std::vector<double>>& v, double dt,
                                       const std::vector<std::size_t>& samples) {
  std::vector<FrameMotion> out;
  for (const auto& signal : v) out.push_back(frame_motion(signal, dt, samples));
  return out;
}

// The motion of every field entity at the frames, by component.
struct Motions {
  std::vector<FrameMotion> rail, sleepers, wheels;
  const FrameMotion& of(Component c, int entity) const {
    const auto& list = c == Component::rail ? rail : c == Component::sleeper ? sleepers : wheels;
    return list.at(static_cast<std::size_t>(entity));
  }
};

// The frame's arrays: displacement and velocity, vertical, as vectors (z up; the histories are
// positive downwards).
std::vector<PointArray> frame_arrays(const Mesh& m, const Motions& motions, std::size_t frame) {
  PointArray u{"displacement_m", 3, {}}, v{"velocity_m_per_s", 3, {}};
  for (std::size_t p = 0; p < m.points.size(); ++p) {
    const FrameMotion& f = motions.of(m.point_component[p], m.point_entity[p]);
    u.values.insert(u.values.end(), {0.0, 0.0, -f.u[frame]});
    v.values.insert(v.values.end(), {0.0, 0.0, -f.v[frame]});
  }
  return {u, v};
}

std::vector<std::string> write_frames(const std::string& dir, const Scene& scene, const WheelMotion& wheels,
                                      const field::VelocityHistories& h, int frames) {
  const auto samples = frame_samples(h.samples(), frames);
  const double dt = 1.0 / h.sampling_rate_Hz;
  const Motions motions{frame_motions(h.rail_v, dt, samples), frame_motions(h.sleeper_v, dt, samples),
                        frame_motions(h.wheel_v, dt, samples)};
  std::string pvd = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
                    "byte_order=\"LittleEndian\">\n<Collection>\n";
  std::vector<std::string> files = {"vibration.pvd"};
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const double t = h.t_s[samples[k]];
    const Mesh m = build_mesh(with_wheels_at(scene, wheels, t));
    const std::string name = fmt::format("{}/vibration_{:04d}.vtu", kFramesFolder, k);
    write_file_atomic(dir + "/" + name, vtu(m, frame_arrays(m, motions, k), t));
    pvd += fmt::format("<DataSet timestep=\"{:.9g}\" part=\"0\" file=\"{}\"/>\n", t, name);
    files.push_back(name);
  }
  pvd += "</Collection>\n</VTKFile>\n";
  write_file_atomic(dir + "/vibration.pvd", pvd);
  return files;
}

void check_sizes(const Scene& s, const WheelMotion& w, const field::VibrationField& f,
                 const field::VelocityHistories* h) {
  RAILNOISE_ASSERT(s.rail_x_m.size() == f.rail_ms.size() && s.sleeper_x_m.size() <= f.sleeper_ms.size() &&
                       w.start_x_m.size() == f.wheel_ms.size(),
                   "the VTK scene is the field's");
  RAILNOISE_ASSERT(!h || (h->rail_v.size() == f.rail_ms.size() && h->sleeper_v.size() == f.sleeper_ms.size() &&
                          h->wheel_v.size() == f.wheel_ms.size()),
                   "the histories are the field's");
}

}  // namespace

std::string band_rms_vtu(const Scene& scene, const field::VibrationField& field) {
  const Mesh m = build_mesh(scene);
  return vtu(m, band_arrays(m, field), std::nullopt);
}

std::vector<std::size_t> frame_samples(std::size_t samples, int frames) {
  const std::size_t n = std::min(samples, static_cast<std::size_t>(std::max(frames, 0)));
  if (n == 0) return {};
  if (n == 1) return {0};
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < n; ++k)
    out.push_back(static_cast<std::size_t>(std::llround(static_cast<double>(k) * static_cast<double>(samples - 1) /
                                                        static_cast<double>(n - 1))));
  return out;
}

std::vector<std::string> write_vibration_vtk(const std::string& dir, const Scene& scene, const WheelMotion& wheels,
                                             const field::VibrationField& field,
                                             const field::VelocityHistories* histories, int frames) {
  check_sizes(scene, wheels, field, histories);
  write_file_atomic(dir + "/vibration.vtu", band_rms_vtu(with_wheels_at(scene, wheels, 0.5 * field.duration_s), field));
  std::vector<std::string> files = {"vibration.vtu"};
  if (histories && frames > 0 && histories->samples() > 0)
    for (const auto& f : write_frames(dir, scene, wheels, *histories, frames)) files.push_back(f);
  return files;
}

}  // namespace railnoise::output::vtk
