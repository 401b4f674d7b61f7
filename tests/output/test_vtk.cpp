// SPDX-License-Identifier: GPL-3.0-or-later
// The VTK files (output/vtk.hpp), read back by a small XML reader of this test's own (with its own
// base64 decoder, and zlib for the compressed blocks): the VTKFile/UnstructuredGrid structure of
// the VTK XML format (points, cells with connectivity,
// offsets and types; point and cell data), the counts the geometry implies, every cell's volume
// positive (split into tetrahedra here) and the rail's, sleepers' and wheel's volumes those of the
// drawn solids (section area from the shoelace formula here), the band RMS arrays the square
// roots of the field's mean squares, and the animation's displacement the integral of a
// velocity known in closed form.
#include <gtest/gtest.h>
#include <fmt/format.h>
#include <unistd.h>

#include <zlib.h>

#include <array>
#include <bit>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "railnoise/output/vtk.hpp"

namespace fs = std::filesystem;
using namespace railnoise;
using output::vtk::Scene;

namespace {

// ---- a small XML reader: elements, attributes, text; no entities, comments or CDATA ----------
struct Element {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;
  std::vector<std::unique_ptr<Element>> children;
  const Element* child(const std::string& n) const {
    for (const auto& c : children)
      if (c->name == n) return c.get();
    return nullptr;
  }
  const Element* array(const std::string& array_name) const {
    for (const auto& c : children)
      if (c->name == "DataArray" && c->attributes.count("Name") && c->attributes.at("Name") == array_name)
        return c.get();
    return nullptr;
  }
  std::vector<double> numbers() const;
};

// ---- VTK's compressed binary arrays, decoded here (base64, then zlib's uncompress) -----------
std::string base64_decode(std::string_view text) {
  std::string out;
  std::uint32_t group = 0;
  int bits = 0;
  for (char c : text) {
    const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const char* at = std::strchr(digits, c);
    if (c == '=' || c == '\0' || !at) continue;
    group = group << 6 | static_cast<std::uint32_t>(at - digits);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((group >> bits) & 0xff));
    }
  }
  return out;
}

std::uint64_t u64_at(const std::string& bytes, std::size_t i) {
  std::uint64_t v = 0;
  for (int b = 7; b >= 0; --b) v = v << 8 | static_cast<unsigned char>(bytes.at(8 * i + static_cast<std::size_t>(b)));
  return v;
}

// The bytes of a format="binary" array of a file with compressor="vtkZLibDataCompressor" and
// header_type="UInt64": the header [blocks, block size, last block size, compressed sizes...] and
// the blocks, each base64-encoded on its own.
std::string decompressed_bytes(std::string text) {
  std::erase_if(text, [](char c) { return std::isspace(static_cast<unsigned char>(c)); });
  const std::uint64_t blocks = u64_at(base64_decode(text.substr(0, 32)), 0);
  const std::size_t header_chars = 4 * ((8 * (3 + blocks) + 2) / 3);
  const std::string header = base64_decode(text.substr(0, header_chars));
  const std::string data = base64_decode(text.substr(header_chars));
  const std::uint64_t block = u64_at(header, 1), last = u64_at(header, 2);
  std::string out;
  std::size_t at = 0;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    uLongf size = b + 1 == blocks && last ? last : block;
    std::string raw(size, '\0');
    const uLong compressed = u64_at(header, 3 + b);
    EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(raw.data()), &size,
                         reinterpret_cast<const Bytef*>(data.data() + at), compressed), Z_OK);
    out += raw.substr(0, size);
    at += compressed;
  }
  EXPECT_EQ(at, data.size());
  return out;
}

template <class T>
std::vector<double> little_endian_values(const std::string& bytes) {
  EXPECT_EQ(bytes.size() % sizeof(T), 0u);
  std::vector<double> out;
  for (std::size_t i = 0; i + sizeof(T) <= bytes.size(); i += sizeof(T)) {
    std::uint64_t bits = 0;
    for (std::size_t b = sizeof(T); b-- > 0;) bits = bits << 8 | static_cast<unsigned char>(bytes[i + b]);
    T v;
    if constexpr (sizeof(T) == 8) v = std::bit_cast<T>(bits);
    else if constexpr (sizeof(T) == 4) v = std::bit_cast<T>(static_cast<std::uint32_t>(bits));
    else v = static_cast<T>(bits);
    out.push_back(static_cast<double>(v));
  }
  return out;
}

std::vector<double> Element::numbers() const {
  if (attributes.at("format") == "ascii") {
    std::istringstream in(text);
    return {std::istream_iterator<double>(in), std::istream_iterator<double>()};
  }
  EXPECT_EQ(attributes.at("format"), "binary");
  const std::string bytes = decompressed_bytes(text);
  const std::string& type = attributes.at("type");
  if (type == "Float64") return little_endian_values<double>(bytes);
  if (type == "Int64") return little_endian_values<std::int64_t>(bytes);
  if (type == "Int32") return little_endian_values<std::int32_t>(bytes);
  EXPECT_EQ(type, "UInt8");
  return little_endian_values<std::uint8_t>(bytes);
}

class XmlReader {
 public:
  explicit XmlReader(std::string text) : s_(std::move(text)) {}
  std::unique_ptr<Element> document() {
    skip_space();
    if (s_.compare(i_, 5, "<?xml") == 0) i_ = s_.find("?>", i_) + 2;
    skip_space();
    auto root = element();
    skip_space();
    if (i_ != s_.size()) throw std::runtime_error("text after the root element");
    return root;
  }

 private:
  void skip_space() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  void expect(char c) {
    if (i_ >= s_.size() || s_[i_] != c) throw std::runtime_error(fmt::format("expected '{}' at {}", c, i_));
    ++i_;
  }
  std::string name() {
    const std::size_t start = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_')) ++i_;
    if (i_ == start) throw std::runtime_error(fmt::format("expected a name at {}", i_));
    return s_.substr(start, i_ - start);
  }
  void attributes(Element& e) {
    for (skip_space(); i_ < s_.size() && s_[i_] != '>' && s_[i_] != '/'; skip_space()) {
      const std::string key = name();
      expect('=');
      expect('"');
      const std::size_t end = s_.find('"', i_);
      if (end == std::string::npos) throw std::runtime_error("unterminated attribute");
      if (!e.attributes.emplace(key, s_.substr(i_, end - i_)).second) throw std::runtime_error("repeated attribute");
      i_ = end + 1;
    }
  }
  std::unique_ptr<Element> element() {
    auto e = std::make_unique<Element>();
    expect('<');
    e->name = name();
    attributes(*e);
    if (s_.compare(i_, 2, "/>") == 0) {
      i_ += 2;
      return e;
    }
    expect('>');
    for (;;) {
      const std::size_t lt = s_.find('<', i_);
      if (lt == std::string::npos) throw std::runtime_error("unterminated element " + e->name);
      e->text += s_.substr(i_, lt - i_);
      i_ = lt;
      if (s_.compare(i_, 2, "</") == 0) break;
      e->children.push_back(element());
    }
    i_ += 2;
    if (name() != e->name) throw std::runtime_error("mismatched end tag of " + e->name);
    skip_space();
    expect('>');
    return e;
  }
  std::string s_;
  std::size_t i_ = 0;
};

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::unique_ptr<Element> parse(const std::string& text) { return XmlReader(text).document(); }

// ---- a VTK UnstructuredGrid read back --------------------------------------------------------
struct Grid {
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<int>> cells;
  std::vector<int> types;
  std::map<std::string, std::vector<double>> point_data, cell_data;
  std::map<std::string, int> components;  // of the point arrays
};

std::vector<std::vector<int>> cells_of(const Element& cells) {
  const auto conn = cells.array("connectivity")->numbers(), offsets = cells.array("offsets")->numbers();
  std::vector<std::vector<int>> out;
  std::size_t begin = 0;
  for (double end : offsets) {
    out.emplace_back();
    for (std::size_t i = begin; i < static_cast<std::size_t>(end); ++i) out.back().push_back(static_cast<int>(conn[i]));
    begin = static_cast<std::size_t>(end);
  }
  EXPECT_EQ(begin, conn.size());
  return out;
}

Grid read_grid(const std::string& text) {
  const auto doc = parse(text);
  EXPECT_EQ(doc->name, "VTKFile");
  EXPECT_EQ(doc->attributes.at("type"), "UnstructuredGrid");
  EXPECT_EQ(doc->attributes.at("compressor"), "vtkZLibDataCompressor");
  EXPECT_EQ(doc->attributes.at("header_type"), "UInt64");
  const Element* piece = doc->child("UnstructuredGrid")->child("Piece");
  Grid g;
  const auto xyz = piece->child("Points")->children.at(0)->numbers();
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) g.points.push_back({xyz[i], xyz[i + 1], xyz[i + 2]});
  g.cells = cells_of(*piece->child("Cells"));
  for (double t : piece->child("Cells")->array("types")->numbers()) g.types.push_back(static_cast<int>(t));
  EXPECT_EQ(std::stoul(piece->attributes.at("NumberOfPoints")), g.points.size());
  EXPECT_EQ(std::stoul(piece->attributes.at("NumberOfCells")), g.cells.size());
  for (const auto& a : piece->child("PointData")->children) {
    g.point_data[a->attributes.at("Name")] = a->numbers();
    g.components[a->attributes.at("Name")] = std::stoi(a->attributes.at("NumberOfComponents"));
  }
  for (const auto& a : piece->child("CellData")->children) g.cell_data[a->attributes.at("Name")] = a->numbers();
  return g;
}

// ---- volumes: tetrahedra of VTK's wedge and hexahedron orderings ------------------------------
double tet_volume(const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c,
                  const std::array<double, 3>& d) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]},
               w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
          u[2] * (v[0] * w[1] - v[1] * w[0])) / 6.0;
}

// The tetrahedra of a cell (VTK's vertex order), each of which must have a positive volume.
std::vector<double> tet_volumes(const Grid& g, std::size_t cell) {
  const auto& c = g.cells[cell];
  auto P = [&](int i) { return g.points[static_cast<std::size_t>(c[static_cast<std::size_t>(i)])]; };
  std::vector<std::array<int, 4>> tets;
  if (g.types[cell] == 13)  // wedge: the base (0, 1, 2) turns away from (3, 4, 5)
    tets = {{0, 2, 1, 5}, {0, 5, 1, 4}, {0, 5, 4, 3}};
  else if (g.types[cell] == 12)  // hexahedron: the bottom (0..3) turns towards the top (4..7)
    tets = {{0, 1, 3, 4}, {1, 2, 3, 6}, {1, 3, 4, 6}, {3, 4, 6, 7}, {1, 4, 5, 6}};
  std::vector<double> v;
  for (const auto& t : tets) v.push_back(tet_volume(P(t[0]), P(t[1]), P(t[2]), P(t[3])));
  return v;
}

double shoelace_area(const acoustics::bem2d::Polygon& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& q = p[i];
    const auto& r = p[(i + 1) % p.size()];
    a += q.y * r.z - r.y * q.z;
  }
  return 0.5 * a;
}

// ---- a scene and a field of known values ------------------------------------------------------
Scene test_scene() {
  Scene s;
  s.rail_section = acoustics::bem2d::rail_section("60E1");
  for (auto& p : s.rail_section) p.z -= 0.172;  // head top at z = 0
  s.rail_y_m = {0.75, -0.75};
  for (int i = 0; i < 9; ++i) s.rail_x_m.push_back(-1.2 + 0.3 * i);
  s.sleeper_x_m = {-0.9, -0.3, 0.3, 0.9};
  s.wheel_x_m = {0.1};
  return s;
}

field::VibrationField test_field(const Scene& s) {
  field::VibrationField f;
  f.bands = signal::make_band_set(signal::BandKind::third_octave, 100.0, 1000.0);
  f.duration_s = 0.02;
  f.rail_x_m = s.rail_x_m;
  auto rows = [&](std::size_t n, double scale) {
    std::vector<std::vector<double>> ms(n);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t b = 0; b < f.bands.size(); ++b) ms[i].push_back(scale * static_cast<double>((i + 1) * (b + 2)));
    return ms;
  };
  f.rail_ms = rows(s.rail_x_m.size(), 1e-8);
  f.sleeper_x_m = s.sleeper_x_m;
  f.sleeper_ms = rows(s.sleeper_x_m.size(), 1e-10);
  f.wheel_ms = rows(1, 1e-9);
  return f;
}

// Histories of constant velocities: rail point i at 1e-3 (i + 1) m/s, sleepers at 1e-4, the wheel
// at 2e-3 (downwards positive), 11 samples at 1 kHz from t = 0.
field::VelocityHistories test_histories(const Scene& s) {
  field::VelocityHistories h;
  h.sampling_rate_Hz = 1000;
  for (int k = 0; k <= 10; ++k) h.t_s.push_back(1e-3 * k);
  h.rail_x_m = s.rail_x_m;
  for (std::size_t i = 0; i < s.rail_x_m.size(); ++i) h.rail_v.emplace_back(11, 1e-3 * static_cast<double>(i + 1));
  h.sleeper_x_m = s.sleeper_x_m;
  h.sleeper_v.assign(s.sleeper_x_m.size(), std::vector<double>(11, 1e-4));
  h.wheel_v = {std::vector<double>(11, 2e-3)};
  return h;
}

constexpr std::size_t kSectionVertices = 18;  // the built-in 60E1 polygon
constexpr int kRailPoints = 9, kSleepers = 4, kRails = 2;

std::size_t expected_points() {
  return kRails * (kRailPoints * kSectionVertices + kSleepers * 8 + (2 + 2 * output::vtk::kWheelSegments));
}
std::size_t expected_cells() {
  return kRails * ((kRailPoints - 1) * (kSectionVertices - 2) + kSleepers + output::vtk::kWheelSegments);
}

class TempDir {
 public:
  TempDir() : path_(fs::temp_directory_path() / fmt::format("railnoise_vtk_{}", getpid())) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

}  // namespace

TEST(VtkMesh, TriangulatesTheRailSectionIntoItsArea) {
  const auto p = acoustics::bem2d::rail_section("54E1");
  const auto triangles = output::vtk::triangulate(p);
  ASSERT_EQ(triangles.size(), p.size() - 2);
  double area = 0;
  for (const auto& t : triangles) {
    const double a = shoelace_area({p[t[0]], p[t[1]], p[t[2]]});
    EXPECT_GT(a, 0);
    area += a;
  }
  EXPECT_NEAR(area, shoelace_area(p), 1e-12);
}

TEST(VtkFile, ParsesBackWithTheCountsAndVolumesOfTheGeometry) {
  const Scene s = test_scene();
  const Grid g = read_grid(output::vtk::band_rms_vtu(s, test_field(s)));
  EXPECT_EQ(g.points.size(), expected_points());
  ASSERT_EQ(g.cells.size(), expected_cells());
  std::array<double, 3> volume{};  // rail, sleepers, wheels
  for (std::size_t c = 0; c < g.cells.size(); ++c) {
    ASSERT_EQ(g.cells[c].size(), g.types[c] == 13 ? 6u : 8u);
    for (double v : tet_volumes(g, c)) EXPECT_GT(v, 0) << "cell " << c;
    for (double v : tet_volumes(g, c)) volume[static_cast<std::size_t>(g.cell_data.at("component")[c])] += v;
  }
  const double length = s.rail_x_m.back() - s.rail_x_m.front();
  auto near = [](double a, double b) { EXPECT_NEAR(a, b, 1e-12 * b); };
  near(volume[0], kRails * shoelace_area(s.rail_section) * length);
  near(volume[1], kRails * kSleepers * s.sleeper_length_m * s.sleeper_width_m * s.sleeper_depth_m);
  const double n = output::vtk::kWheelSegments, R = s.wheel_radius_m;
  near(volume[2], kRails * 0.5 * n * R * R * std::sin(2 * std::numbers::pi / n) * s.wheel_width_m);
}

TEST(VtkFile, RailMeshSpansTheFieldLineAtBothRails) {
  const Scene s = test_scene();
  const Grid g = read_grid(output::vtk::band_rms_vtu(s, test_field(s)));
  double x_min = INFINITY, x_max = -INFINITY, y_min = INFINITY, y_max = -INFINITY;
  for (std::size_t p = 0; p < g.points.size(); ++p) {
    if (g.point_data.at("component")[p] != 0) continue;
    x_min = std::min(x_min, g.points[p][0]);
    x_max = std::max(x_max, g.points[p][0]);
    y_min = std::min(y_min, g.points[p][1]);
    y_max = std::max(y_max, g.points[p][1]);
  }
  EXPECT_DOUBLE_EQ(x_max - x_min, s.rail_x_m.back() - s.rail_x_m.front());
  EXPECT_NEAR(y_max, 0.75 + 0.075, 1e-12);  // the 60E1 foot, 150 mm wide
  EXPECT_NEAR(y_min, -0.75 - 0.075, 1e-12);
}

TEST(VtkFile, BandArraysAreTheRootsOfTheFieldsMeanSquares) {
  const Scene s = test_scene();
  const field::VibrationField f = test_field(s);
  const Grid g = read_grid(output::vtk::band_rms_vtu(s, f));
  const auto& component = g.point_data.at("component");
  const auto& entity = g.point_data.at("field_point");
  const auto& overall = g.point_data.at("v_rms_m_per_s_overall");
  for (std::size_t p = 0; p < g.points.size(); ++p) {
    const auto e = static_cast<std::size_t>(entity[p]);
    const auto& ms = component[p] == 0 ? f.rail_ms[e] : component[p] == 1 ? f.sleeper_ms[e] : f.wheel_ms[e];
    double total = 0;
    for (std::size_t b = 0; b < f.bands.size(); ++b) {
      const auto& values = g.point_data.at("v_rms_m_per_s_" + f.bands.bands[b].label + "Hz");
      EXPECT_DOUBLE_EQ(values[p], std::sqrt(ms[b]));
      total += values[p] * values[p];
    }
    EXPECT_NEAR(overall[p], std::sqrt(total), 1e-8 * overall[p]);
  }
  ASSERT_TRUE(g.point_data.count("v_rms_m_per_s_1000Hz"));
  EXPECT_EQ(g.point_data.size(), f.bands.size() + 3);  // the bands, overall, component, field_point
}

TEST(VtkFile, FrameSamplesSpanTheRunEvenly) {
  EXPECT_EQ(output::vtk::frame_samples(11, 3), (std::vector<std::size_t>{0, 5, 10}));
  EXPECT_EQ(output::vtk::frame_samples(3, 50), (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(output::vtk::frame_samples(5, 1), (std::vector<std::size_t>{0}));
  EXPECT_TRUE(output::vtk::frame_samples(0, 10).empty());
}

TEST(VtkFile, AnimationFramesMoveWithTheIntegratedVelocity) {
  const TempDir dir;
  const Scene s = test_scene();
  const auto h = test_histories(s);
  const output::vtk::WheelMotion wheels{{0.0}, 40.0};
  const auto files =
      output::vtk::write_vibration_vtk(dir.path().string(), s, wheels, test_field(s), &h, 3);
  ASSERT_EQ(files.size(), 5u);  // vibration.vtu, vibration.pvd, three frames
  const auto pvd = parse(read_text(dir.path() / "vibration.pvd"));
  EXPECT_EQ(pvd->attributes.at("type"), "Collection");
  const auto& sets = pvd->child("Collection")->children;
  ASSERT_EQ(sets.size(), 3u);
  const double times[] = {0.0, 5e-3, 10e-3};
  for (std::size_t k = 0; k < 3; ++k) {
    const double t = std::stod(sets[k]->attributes.at("timestep"));
    EXPECT_NEAR(t, times[k], 1e-15);
    const Grid g = read_grid(read_text(dir.path() / sets[k]->attributes.at("file")));
    ASSERT_EQ(g.points.size(), expected_points());
    EXPECT_EQ(g.components.at("displacement_m"), 3);
    const auto& u = g.point_data.at("displacement_m");
    const auto& v = g.point_data.at("velocity_m_per_s");
    for (std::size_t p = 0; p < g.points.size(); ++p) {
      const int c = static_cast<int>(g.point_data.at("component")[p]);
      const double speed = c == 0 ? 1e-3 * (g.point_data.at("field_point")[p] + 1) : c == 1 ? 1e-4 : 2e-3;
      EXPECT_EQ(u[3 * p], 0.0);
      EXPECT_EQ(u[3 * p + 1], 0.0);
      EXPECT_NEAR(u[3 * p + 2], -speed * t, 1e-12 * speed);  // z up, the histories downwards
      EXPECT_DOUBLE_EQ(v[3 * p + 2], -speed);
    }
    double wheel_x_max = -INFINITY;
    for (std::size_t p = 0; p < g.points.size(); ++p)
      if (g.point_data.at("component")[p] == 2) wheel_x_max = std::max(wheel_x_max, g.points[p][0]);
    EXPECT_NEAR(wheel_x_max, 40.0 * t + s.wheel_radius_m, 1e-9);  // the wheel has rolled on
  }
}

TEST(VtkFile, NoAnimationWithoutHistories) {
  const TempDir dir;
  const Scene s = test_scene();
  const auto files = output::vtk::write_vibration_vtk(dir.path().string(), s, {{0.0}, 40.0}, test_field(s), nullptr, 50);
  EXPECT_EQ(files, (std::vector<std::string>{"vibration.vtu"}));
  EXPECT_FALSE(fs::exists(dir.path() / "vibration.pvd"));
}
