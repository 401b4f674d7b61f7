// SPDX-License-Identifier: GPL-3.0-or-later
#include "railnoise/output/results.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include <unistd.h>

#include "railnoise/core/error.hpp"

namespace railnoise::output {

namespace fs = std::filesystem;

namespace {

void create_folder(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError(fmt::format("{}: cannot create the results folder: {}", dir.string(), ec.message()));
}

}  // namespace

void write_file_atomic(const std::string& path, const std::string& content) {
  const fs::path p(path);
  if (p.has_parent_path()) create_folder(p.parent_path());
  const fs::path tmp = p.string() + ".partial";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw IoError(fmt::format("{}: cannot write this file (check the results folder)", path));
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      out.close();
      fs::remove(tmp);
      throw IoError(fmt::format("{}: writing failed (disk full?)", path));
    }
  }
  std::error_code ec;
  fs::rename(tmp, p, ec);
  if (ec) throw IoError(fmt::format("{}: cannot replace the file: {}", path, ec.message()));
}

namespace {

fs::path normalised(const std::string& dir) {
  fs::path p = fs::absolute(fs::path(dir)).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p;
}

// An existing folder may be replaced if it is empty or holds railnoise results.
void check_replaceable(const fs::path& target) {
  std::error_code ec;
  if (!fs::exists(target, ec)) return;
  if (!fs::is_directory(target, ec))
    throw IoError(fmt::format("{}: exists and is not a folder: give another results folder", target.string()));
  if (fs::is_empty(target, ec)) return;
  for (const char* marker : {"summary.json", "case.resolved.toml", "frf_summary.json", "speed_study.json", "levels.csv",
                             "study_status.json"})
    if (fs::exists(target / marker, ec)) return;
  throw IoError(fmt::format("{}: exists and does not look like a railnoise results folder (no summary.json or "
                            "case.resolved.toml); railnoise replaces its results folder as a whole, so give another "
                            "folder", target.string()));
}

std::string sibling(const fs::path& target, const char* what) {
  return (target.parent_path() / fmt::format(".{}.{}-{}", target.filename().string(), what, getpid())).string();
}

}  // namespace

StagedFolder::StagedFolder(const std::string& target) : lock_(target) {
  const fs::path t = normalised(target);
  check_replaceable(t);
  target_ = t.string();
  staging_ = sibling(t, "partial");
  std::error_code ec;
  fs::remove_all(staging_, ec);
  create_folder(staging_);
}

StagedFolder::~StagedFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void StagedFolder::commit() {
  const fs::path t(target_);
  check_replaceable(t);
  std::error_code ec;
  const std::string old = sibling(t, "old");
  const bool had = fs::exists(t, ec);
  if (had) {
    fs::remove_all(old, ec);
    fs::rename(t, old, ec);
    if (ec) throw IoError(fmt::format("{}: cannot move the old results aside: {}", target_, ec.message()));
  }
  fs::rename(staging_, t, ec);
  if (ec) {
    std::error_code back;
    if (had) fs::rename(old, t, back);
    throw IoError(fmt::format("{}: cannot put the new results in place: {}", target_, ec.message()));
  }
  committed_ = true;
  if (had) fs::remove_all(old, ec);
}

void StagedFolder::keep_as(const std::string& path) {
  const fs::path k = normalised(path);
  check_replaceable(k);
  std::error_code ec;
  fs::remove_all(k, ec);
  fs::rename(staging_, k, ec);
  if (ec) throw IoError(fmt::format("{}: cannot keep the partial results there: {}", k.string(), ec.message()));
  committed_ = true;
}

void check_results_folder(const std::string& dir) {
  const fs::path t = normalised(dir);
  check_replaceable(t);
  create_folder(t.parent_path());
  const fs::path probe = sibling(t, "write-test");
  {
    std::ofstream out(probe, std::ios::binary);
    if (!out) throw IoError(fmt::format("{}: cannot write in {}", dir, t.parent_path().string()));
  }
  std::error_code ec;
  fs::remove(probe, ec);
}

namespace {
void append_row(std::string& out, const std::vector<const std::vector<double>*>& cols, std::size_t i) {
  for (std::size_t c = 0; c < cols.size(); ++c) {
    if (c) out += ',';
    fmt::format_to(std::back_inserter(out), "{:.10g}", (*cols[c])[i]);
  }
  out += '\n';
}
}  // namespace

std::string time_history_csv(const dynamics::InteractionResult& r) {
  std::vector<std::string> names = {"t_s"};
  std::vector<const std::vector<double>*> cols = {&r.t_s};
  auto add = [&](const std::string& n, const std::vector<double>& c) {
    names.push_back(n);
    cols.push_back(&c);
  };
  for (const auto& w : r.wheels) {
    add(fmt::format("x_wheel_m[{}]", w.name), w.x_wheel_m);
    add(fmt::format("x_contact_m[{}]", w.name), w.x_contact_m);
    add(fmt::format("excitation_drop_m[{}]", w.name), w.drop_m);
    add(fmt::format("contact_force_N[{}]", w.name), w.force_N);
    add(fmt::format("wheel_displacement_m[{}]", w.name), w.wheel.u);
    add(fmt::format("wheel_velocity_m_per_s[{}]", w.name), w.wheel.v);
    add(fmt::format("wheel_acceleration_m_per_s2[{}]", w.name), w.wheel.a);
    add(fmt::format("rail_displacement_m[{}]", w.name), w.rail.u);
    add(fmt::format("rail_velocity_m_per_s[{}]", w.name), w.rail.v);
    add(fmt::format("rail_acceleration_m_per_s2[{}]", w.name), w.rail.a);
  }
  for (std::size_t k = 0; k < r.probes.size(); ++k) {
    add(fmt::format("displacement_m[{}]", r.probe_names[k]), r.probes[k].u);
    add(fmt::format("velocity_m_per_s[{}]", r.probe_names[k]), r.probes[k].v);
    add(fmt::format("acceleration_m_per_s2[{}]", r.probe_names[k]), r.probes[k].a);
  }
  std::string out;
  out.reserve(r.t_s.size() * cols.size() * 14);
  out += "# railnoise time history: displacements positive downward; rail values at each wheel's "
         "contact point; excitation_drop_m is the rigid-wheel centre drop over the defects\n";
  for (std::size_t c = 0; c < names.size(); ++c) out += (c ? "," : "") + names[c];
  out += '\n';
  for (std::size_t i = 0; i < r.t_s.size(); ++i) append_row(out, cols, i);
  return out;
}

std::string frf_csv(const dynamics::FrfResult& r) {
  std::string out = "f_Hz,point,receptance_abs_m_per_N,receptance_phase_rad,inertance_abs_m_per_s2_per_N\n";
  for (const auto& c : r.curves)
    for (std::size_t i = 0; i < r.f_Hz.size(); ++i) {
      const double w = 2 * std::numbers::pi * r.f_Hz[i];
      fmt::format_to(std::back_inserter(out), "{:.10g},{},{:.8e},{:.8f},{:.8e}\n", r.f_Hz[i], c.label,
                     std::abs(c.receptance[i]), std::arg(c.receptance[i]), w * w * std::abs(c.receptance[i]));
    }
  return out;
}

}  // namespace railnoise::output
