// SPDX-License-Identifier: GPL-3.0-or-later
// railnoise._railnoise: the Python bindings of the run pipeline (python/railnoise/__init__.py is
// the user-facing module on top). Results are held by shared pointers; their arrays are numpy
// views of the C++ vectors (no copy, read-only), each keeping its result alive. The solvers run
// with the GIL released.
#include <fmt/format.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>

#include "railnoise/analysis/analyze.hpp"
#include "railnoise/analysis/compare.hpp"
#include "railnoise/analysis/options.hpp"
#include "railnoise/config/case_io.hpp"
#include "railnoise/core/error.hpp"
#include "railnoise/output/sound_output.hpp"
#include "railnoise/output/spectra.hpp"
#include "railnoise/pipeline/pipeline.hpp"
#include "railnoise/pipeline/waveguide.hpp"
#include "railnoise/sweep/runner.hpp"
#include "railnoise/report/report.hpp"

namespace py = pybind11;
using namespace railnoise;

namespace {

// A read-only numpy view of v; `owner` keeps the memory alive as the array's base.
template <class Owner>
py::array_t<double> view(const std::vector<double>& v, const std::shared_ptr<Owner>& owner) {
  auto* keep = new std::shared_ptr<Owner>(owner);
  py::capsule base(keep, [](void* p) { delete static_cast<std::shared_ptr<Owner>*>(p); });
  py::array_t<double> a({static_cast<py::ssize_t>(v.size())}, {static_cast<py::ssize_t>(sizeof(double))}, v.data(),
                        base);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

// [rows][columns] as a 2D array (a copy: the rows are separate vectors).
py::array_t<double> matrix(const std::vector<std::vector<double>>& rows) {
  const std::size_t n = rows.size(), m = rows.empty() ? 0 : rows[0].size();
  py::array_t<double> a({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(m)});
  auto r = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < m; ++j) r(i, j) = rows[i][j];
  return a;
}

std::vector<std::vector<double>> rows_of(const py::array_t<double, py::array::c_style | py::array::forcecast>& a,
                                         std::size_t rows, std::size_t cols, const char* name) {
  if (a.ndim() != 2 || static_cast<std::size_t>(a.shape(0)) != rows || static_cast<std::size_t>(a.shape(1)) != cols)
    throw InputError(Diagnostic{"", 0, 0, name, "array", fmt::format("must have the shape ({}, {})", rows, cols)});
  auto r = a.unchecked<2>();
  std::vector<std::vector<double>> out(rows, std::vector<double>(cols));
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = 0; j < cols; ++j) out[i][j] = r(i, j);
  return out;
}

py::object json_to_python(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

// Calls a Python progress callable from the solver thread (the GIL is released around the solve).
pipeline::Progress progress_of(const py::object& callback) {
  if (callback.is_none()) return {};
  return [callback](double fraction, double simulated_s, double wall_s) {
    py::gil_scoped_acquire gil;
    callback(fraction, simulated_s, wall_s);
  };
}

// ---- Errors ------------------------------------------------------------------------------------

py::handle g_input_error, g_resource_error, g_numerical_error, g_io_error;

void bind_errors(py::module_& m) {
  py::class_<Diagnostic>(m, "Diagnostic", "one problem with the input: where it is and which rule it breaks")
      .def_readonly("file", &Diagnostic::file)
      .def_readonly("line", &Diagnostic::line)
      .def_readonly("column", &Diagnostic::column)
      .def_readonly("key", &Diagnostic::key)
      .def_readonly("value", &Diagnostic::value)
      .def_readonly("rule", &Diagnostic::rule)
      .def("__str__", &Diagnostic::format)
      .def("__repr__", [](const Diagnostic& d) { return "<Diagnostic " + d.format() + ">"; });
  g_input_error = PyErr_NewExceptionWithDoc("railnoise.InputError",
                                            "bad input; .diagnostics lists every problem (file, line, key, value, rule)",
                                            PyExc_ValueError, nullptr);
  g_resource_error = PyErr_NewExceptionWithDoc("railnoise.ResourceError",
                                               "the run needs more memory than its budget (run.max_memory); "
                                               ".diagnostics names the keys that make it large",
                                               g_input_error.ptr(), nullptr);
  g_numerical_error = PyErr_NewExceptionWithDoc("railnoise.NumericalError",
                                                "a numerical failure that makes a result untrustworthy",
                                                PyExc_ArithmeticError, nullptr);
  g_io_error = PyErr_NewExceptionWithDoc("railnoise.IoError", "a file could not be read or written (results folder, disk)",
                                         PyExc_OSError, nullptr);
  m.attr("IoError") = g_io_error;
  m.attr("InputError") = g_input_error;
  m.attr("ResourceError") = g_resource_error;
  m.attr("NumericalError") = g_numerical_error;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      const py::handle type = dynamic_cast<const ResourceError*>(&e) ? g_resource_error : g_input_error;
      py::object error = py::reinterpret_borrow<py::object>(type)(e.what());
      error.attr("diagnostics") = py::cast(e.diagnostics());
      PyErr_SetObject(type.ptr(), error.ptr());
    } catch (const NumericalError& e) {
      PyErr_SetString(g_numerical_error.ptr(), e.what());
    } catch (const IoError& e) {
      PyErr_SetString(g_io_error.ptr(), e.what());
    }
  });
}

// ---- Case --------------------------------------------------------------------------------------

using CasePtr = std::shared_ptr<const config::Case>;

void bind_case(py::module_& m) {
  py::class_<config::Case, std::shared_ptr<config::Case>>(m, "CaseData", "a case read and validated (SI values)")
      .def_readonly("name", &config::Case::name)
      .def_readonly("description", &config::Case::description)
      .def_readonly("source_file", &config::Case::source_file)
      .def("resolved_toml", [](const config::Case& c) { return config::write_resolved_case(c); },
           "every value of the case in SI units, as case.resolved.toml")
      .def("__repr__", [](const config::Case& c) {
        return fmt::format("<railnoise.CaseData '{}' from {}: {} domain>", c.name,
                           c.source_file.empty() ? std::string("<text>") : c.source_file, c.run.domain);
      });
  m.def(
      "read_case",
      [](const std::string& text, const std::string& file, const std::vector<std::string>& overrides) {
        return std::make_shared<config::Case>(config::read_case_text(text, file, overrides));
      },
      py::arg("text"), py::arg("file"), py::arg("overrides"));
  m.def("find_case_file", [](const std::string& arg) { return config::find_case_file(arg); });
  m.def("read_case_file_text", [](const std::string& path) { return config::read_case_file_text(path); });
  m.def("case_folders", [] { return config::case_folders(); });
  m.def("check", [](const config::Case& c) {
    std::vector<std::string> warnings;
    auto problems = pipeline::check(c, &warnings);
    return py::make_tuple(problems, warnings);
  });
  m.def("case_format", [] { return config::case_format_reference(); });
}

// ---- Model -------------------------------------------------------------------------------------

using ModelPtr = std::shared_ptr<pipeline::Model>;

void bind_model(py::module_& m) {
  py::class_<pipeline::Model, ModelPtr>(m, "Model", "the models of a run, built from its case")
      .def_property_readonly("resolved", [](const pipeline::Model& x) { return std::make_shared<config::Case>(x.resolved); })
      .def_property_readonly("domain", [](const pipeline::Model& x) { return x.resolved.run.domain; })
      .def_property_readonly("dofs", [](const pipeline::Model& x) { return x.track->dof_count(); })
      .def_property_readonly("rail_elements", [](const pipeline::Model& x) { return x.track->element_count(); })
      .def_property_readonly("dt_s", [](const pipeline::Model& x) { return x.settings.dt_s; })
      .def_property_readonly("scheme", [](const pipeline::Model& x) { return x.resolved.run.scheme; })
      .def_property_readonly("scheme_choice", [](const pipeline::Model& x) { return x.scheme_choice; },
                             "run.scheme = \"auto\": the scheme it chose and why (\"\" otherwise)")
      .def_property_readonly("steps", [](const pipeline::Model& x) { return x.settings.steps; })
      .def_property_readonly("wheels", [](const pipeline::Model& x) { return x.vehicle.wheel_names; })
      .def_property(
          "hertz_constant", [](const pipeline::Model& x) { return x.interaction.hertz_constant; },
          [](pipeline::Model& x, double v) {
            if (!(v > 0) || !std::isfinite(v))
              throw InputError(Diagnostic{"", 0, 0, "hertz_constant", fmt::format("{}", v), "must be finite and > 0"});
            x.interaction.hertz_constant = v;
          },
          "C_H (N/m^1.5) used by the solver; may be changed before solve()")
      .def_readonly("warnings", &pipeline::Model::warnings)
      .def("__repr__", [](const pipeline::Model& x) {
        return fmt::format("<railnoise.Model '{}': {} domain, {} DOFs, {} steps of {:.3g} s, {} wheel(s)>",
                           x.resolved.name, x.resolved.run.domain, x.track->dof_count(), x.settings.steps,
                           x.settings.dt_s, x.vehicle.wheel_names.size());
      });
  m.def(
      "build", [](const config::Case& c) { return std::make_shared<pipeline::Model>(pipeline::build(c)); },
      py::arg("case"), py::call_guard<py::gil_scoped_release>());
}

// ---- Time-domain result ------------------------------------------------------------------------

using SolutionPtr = std::shared_ptr<pipeline::Solution>;

// One wheel of a time-domain solution (arrays are views into the solution).
struct WheelView {
  SolutionPtr s;
  std::size_t index;
  const dynamics::WheelHistory& w() const { return s->time->wheels[index]; }
};

struct ProbeView {
  SolutionPtr s;
  std::size_t index;
  const dynamics::PointHistory& p() const { return s->time->probes[index]; }
};

template <std::vector<double> dynamics::WheelHistory::*member>
py::array_t<double> wheel_array(const WheelView& v) {
  return view(v.w().*member, v.s);
}

template <std::vector<double> dynamics::PointHistory::*member>
py::array_t<double> wheel_point(const WheelView& v, bool wheel) {
  return view((wheel ? v.w().wheel : v.w().rail).*member, v.s);
}

void bind_wheel(py::module_& m) {
  py::class_<WheelView>(m, "Wheel", "one wheel's histories: contact force, positions, wheel and rail at the contact")
      .def_property_readonly("name", [](const WheelView& v) { return v.w().name; })
      .def_property_readonly("contact_force_N", &wheel_array<&dynamics::WheelHistory::force_N>)
      .def_property_readonly("x_wheel_m", &wheel_array<&dynamics::WheelHistory::x_wheel_m>)
      .def_property_readonly("x_contact_m", &wheel_array<&dynamics::WheelHistory::x_contact_m>)
      .def_property_readonly("excitation_drop_m", &wheel_array<&dynamics::WheelHistory::drop_m>)
      .def_property_readonly("wheel_displacement_m", [](const WheelView& v) { return wheel_point<&dynamics::PointHistory::u>(v, true); })
      .def_property_readonly("wheel_velocity_m_per_s", [](const WheelView& v) { return wheel_point<&dynamics::PointHistory::v>(v, true); })
      .def_property_readonly("wheel_acceleration_m_per_s2", [](const WheelView& v) { return wheel_point<&dynamics::PointHistory::a>(v, true); })
      .def_property_readonly("rail_displacement_m", [](const WheelView& v) { return wheel_point<&dynamics::PointHistory::u>(v, false); })
      .def_property_readonly("rail_velocity_m_per_s", [](const WheelView& v) { return wheel_point<&dynamics::PointHistory::v>(v, false); })
      .def_property_readonly("rail_acceleration_m_per_s2", [](const WheelView& v) { return wheel_point<&dynamics::PointHistory::a>(v, false); })
      .def_property_readonly("static_contact_force_N", [](const WheelView& v) { return v.w().static_force_N; })
      .def_property_readonly("peak_contact_force_N", [](const WheelView& v) { return v.w().peak_force_N; })
      .def_property_readonly("min_contact_force_N", [](const WheelView& v) { return v.w().min_force_N; })
      .def_property_readonly("x_at_peak_m", [](const WheelView& v) { return v.w().x_at_peak_m; })
      .def_property_readonly("t_at_peak_s", [](const WheelView& v) { return v.w().t_at_peak_s; })
      .def_property_readonly("contact_loss_duration_s", [](const WheelView& v) { return v.w().contact_loss_s; })
      .def("__repr__", [](const WheelView& v) {
        const auto& w = v.w();
        return fmt::format("<railnoise.Wheel '{}': static {:.1f} kN, peak {:.1f} kN at x = {:.4f} m, min {:.1f} kN>",
                           w.name, w.static_force_N / 1e3, w.peak_force_N / 1e3, w.x_at_peak_m, w.min_force_N / 1e3);
      });
  py::class_<ProbeView>(m, "Probe", "a probe's displacement, velocity and acceleration (downward positive)")
      .def_property_readonly("name", [](const ProbeView& v) { return v.s->time->probe_names[v.index]; })
      .def_property_readonly("displacement_m", [](const ProbeView& v) { return view(v.p().u, v.s); })
      .def_property_readonly("velocity_m_per_s", [](const ProbeView& v) { return view(v.p().v, v.s); })
      .def_property_readonly("acceleration_m_per_s2", [](const ProbeView& v) { return view(v.p().a, v.s); })
      .def("__repr__", [](const ProbeView& v) {
        return fmt::format("<railnoise.Probe '{}': {} samples>", v.s->time->probe_names[v.index], v.p().u.size());
      });
}

const dynamics::InteractionResult& time_of(const SolutionPtr& s) {
  if (!s->time)
    throw InputError(Diagnostic{"", 0, 0, "run.domain", "\"frequency\"",
                                "a frequency-domain solution has no time histories (see .frequency)"});
  return *s->time;
}

py::dict frequency_dict(const frequency::FrequencyDomainVibration& f) {
  py::dict d;
  d["band_centre_Hz"] = f.bands.centres();
  d["contact_force_ms_N2"] = f.contact_force_ms;
  d["rail_velocity_at_contact_ms_m2_per_s2"] = f.rail_contact_ms;
  d["roughness_ms_m2"] = f.roughness_ms;
  d["decay_rate_dB_per_m"] = f.decay_rate_dB_per_m;
  d["decay_rate_en15461_dB_per_m"] = f.decay_rate_en15461_dB_per_m;
  return d;
}

void bind_solution(py::module_& m) {
  py::class_<pipeline::Solution, SolutionPtr>(m, "Solution", "the solver's result (time or frequency domain)")
      .def_property_readonly("domain", [](const pipeline::Solution& s) { return s.time ? "time" : "frequency"; })
      .def_property_readonly("time_s", [](const SolutionPtr& s) { return view(time_of(s).t_s, s); })
      .def_property_readonly("wheels", [](const SolutionPtr& s) {
        std::vector<WheelView> out;
        for (std::size_t i = 0; i < time_of(s).wheels.size(); ++i) out.push_back({s, i});
        return out;
      })
      .def_property_readonly("probes", [](const SolutionPtr& s) {
        py::dict d;
        for (std::size_t i = 0; i < time_of(s).probes.size(); ++i) d[py::str(s->time->probe_names[i])] = ProbeView{s, i};
        return d;
      })
      .def_property_readonly("dt_s", [](const SolutionPtr& s) { return time_of(s).dt_s; })
      .def_property_readonly("steps", [](const SolutionPtr& s) { return time_of(s).steps; })
      .def_property_readonly("frequency", [](const pipeline::Solution& s) {
        return s.frequency ? py::object(frequency_dict(*s.frequency)) : py::object(py::none());
      })
      .def_readonly("wall_time_s", &pipeline::Solution::wall_time_s)
      .def("__repr__", [](const pipeline::Solution& s) {
        if (!s.time) return fmt::format("<railnoise.Solution: frequency domain ({})>", s.frequency_rail_model);
        return fmt::format("<railnoise.Solution: time domain, {} steps of {:.3g} s, {} wheel(s), solver {:.2f} s>",
                           s.time->steps, s.time->dt_s, s.time->wheels.size(), s.wall_time_s);
      });
  m.def(
      "solve",
      [](const ModelPtr& model, const py::object& progress) {
        auto p = progress_of(progress);
        py::gil_scoped_release release;
        return std::make_shared<pipeline::Solution>(pipeline::solve(*model, p));
      },
      py::arg("model"), py::arg("progress") = py::none());
}

// ---- Field and sound ---------------------------------------------------------------------------

using FieldPtr = std::shared_ptr<field::VibrationField>;
using SoundPtr = std::shared_ptr<acoustics::SoundResult>;

void bind_field(py::module_& m) {
  using F = field::VibrationField;
  py::class_<F, FieldPtr>(m, "VibrationField", "band mean-square surface velocities ((m/s)^2) of rail, sleepers, wheels")
      .def_property_readonly("band_centre_Hz", [](const F& f) { return f.bands.centres(); })
      .def_property_readonly("band_labels", [](const F& f) {
        std::vector<std::string> l;
        for (const auto& b : f.bands.bands) l.push_back(b.label);
        return l;
      })
      .def_readonly("duration_s", &F::duration_s)
      .def_property_readonly("rail_x_m", [](const FieldPtr& f) { return view(f->rail_x_m, f); })
      .def_property_readonly("sleeper_x_m", [](const FieldPtr& f) { return view(f->sleeper_x_m, f); })
      .def_property(
          "rail_ms", [](const F& f) { return matrix(f.rail_ms); },
          [](F& f, const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
            f.rail_ms = rows_of(a, f.rail_ms.size(), f.bands.size(), "rail_ms");
          },
          "[rail point, band]; assign an array of the same shape to change the field before sound()")
      .def_property(
          "sleeper_ms", [](const F& f) { return matrix(f.sleeper_ms); },
          [](F& f, const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
            f.sleeper_ms = rows_of(a, f.sleeper_ms.size(), f.bands.size(), "sleeper_ms");
          },
          "[sleeper, band]")
      .def_property(
          "wheel_ms", [](const F& f) { return matrix(f.wheel_ms); },
          [](F& f, const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
            f.wheel_ms = rows_of(a, f.wheel_ms.size(), f.bands.size(), "wheel_ms");
          },
          "[wheel, band]")
      .def("__repr__", [](const F& f) {
        return fmt::format("<railnoise.VibrationField: {} bands, {} rail points, {} sleepers, {} wheel(s), T = {:.4g} s>",
                           f.bands.size(), f.rail_ms.size(), f.sleeper_ms.size(), f.wheel_ms.size(), f.duration_s);
      });
  m.def(
      "vibration_field",
      [](const ModelPtr& model, const SolutionPtr& s) {
        return std::make_shared<F>(pipeline::vibration_field(*model, *s));
      },
      py::arg("model"), py::arg("solution"), py::call_guard<py::gil_scoped_release>());
}

struct ReceiverView {
  SoundPtr s;
  std::size_t index;
  const acoustics::ReceiverSound& r() const { return s->receivers[index]; }
};

void bind_receiver(py::module_& m) {
  py::class_<ReceiverView>(m, "ReceiverSound", "sound at one receiver by one model")
      .def_property_readonly("name", [](const ReceiverView& v) { return v.r().receiver.name; })
      .def_property_readonly("model", [](const ReceiverView& v) { return v.r().model; })
      .def_property_readonly("position_m", [](const ReceiverView& v) {
        const auto& p = v.r().receiver.position;
        return py::make_tuple(p.x, p.y, p.z);
      })
      .def_property_readonly("LAeq_dBA", [](const ReceiverView& v) { return v.r().LAeq_dB; })
      .def_property_readonly("LAFmax_dBA", [](const ReceiverView& v) { return v.r().LAFmax_dB; })
      .def_property_readonly("p2_Pa2", [](const ReceiverView& v) {
        py::dict d;
        for (const auto& c : v.r().components) d[py::str(c.component)] = view(c.p2, v.s);
        return d;
      }, "band mean-square pressure per component (rail, sleepers or slab, wheel, total)")
      .def_property_readonly("history_t_s", [](const ReceiverView& v) { return view(v.r().history_t_s, v.s); })
      .def_property_readonly("history_LA_dBA", [](const ReceiverView& v) { return view(v.r().history_LA_dB, v.s); })
      .def("__repr__", [](const ReceiverView& v) {
        const auto& r = v.r();
        return fmt::format("<railnoise.ReceiverSound '{}' ({}): L_Aeq {:.1f} dB(A), L_AFmax {:.1f} dB(A)>",
                           r.receiver.name, r.model, r.LAeq_dB, r.LAFmax_dB);
      });
}

void bind_sound(py::module_& m) {
  using S = acoustics::SoundResult;
  py::class_<S, SoundPtr>(m, "Sound", "sound powers, radiation efficiencies and receiver levels per band")
      .def_property_readonly("band_centre_Hz", [](const S& s) { return s.bands.centres(); })
      .def_property_readonly("all_receivers", [](const SoundPtr& s) {
        std::vector<ReceiverView> out;
        for (std::size_t i = 0; i < s->receivers.size(); ++i) out.push_back({s, i});
        return out;
      })
      .def_property_readonly("sigma_rail", [](const SoundPtr& s) { return view(s->sigma_rail, s); })
      .def_property_readonly("sigma_sleeper", [](const SoundPtr& s) { return view(s->sigma_sleeper, s); })
      .def_property_readonly("sigma_wheel", [](const SoundPtr& s) { return view(s->sigma_wheel, s); })
      .def_property_readonly("power_rail_W", [](const SoundPtr& s) { return view(s->power_rail_W, s); })
      .def_property_readonly("power_sleepers_W", [](const SoundPtr& s) { return view(s->power_sleepers_W, s); })
      .def_property_readonly("power_wheels_W", [](const SoundPtr& s) { return view(s->power_wheels_W, s); })
      .def_readonly("track_input_power_W", &S::track_input_power_W)
      .def_readonly("warnings", &S::warnings)
      .def("to_json", [](const S& s) { return output::sound_json(s).dump(); })
      .def("sound_csv", [](const S& s) { return output::sound_csv(s); })
      .def("__repr__", [](const S& s) {
        return fmt::format("<railnoise.Sound: {} bands, {} receiver results>", s.bands.size(), s.receivers.size());
      });
  m.def(
      "sound",
      [](const ModelPtr& model, const SolutionPtr& s, const FieldPtr& f) {
        return std::make_shared<S>(pipeline::sound(*model, *s, *f));
      },
      py::arg("model"), py::arg("solution"), py::arg("field"), py::call_guard<py::gil_scoped_release>());
}

// ---- The whole run -----------------------------------------------------------------------------

using PassbyPtr = std::shared_ptr<acoustics::TrainPassby>;

// The train pass-by (train.enabled): its figures, and per receiver and model a dict of the
// ISO 3095 quantities and the level history.
void bind_passby(py::module_& m) {
  using P = acoustics::TrainPassby;
  py::class_<P, PassbyPtr>(m, "TrainPassby", "ISO 3095 pass-by quantities of the case's train at each receiver")
      .def_readonly("Tp_s", &P::Tp_s)
      .def_readonly("speed_m_per_s", &P::speed_m_per_s)
      .def_readonly("train_length_m", &P::train_length_m)
      .def_readonly("revolution_s", &P::revolution_s)
      .def_readonly("states", &P::states)
      .def_readonly("notes", &P::notes)
      .def_readonly("warnings", &P::warnings)
      .def_property_readonly("band_centre_Hz", [](const P& p) { return p.bands.centres(); })
      .def_property_readonly("receivers", [](const PassbyPtr& p) {
        py::list out;
        for (const auto& r : p->receivers) {
          py::dict d;
          d["name"] = r.receiver.name;
          d["model"] = r.model;
          d["LpAeq_Tp_dBA"] = r.LpAeq_Tp_dB;
          d["TEL_dBA"] = r.TEL_dB;
          d["LAE_dBA"] = r.LAE_dB;
          d["LpAFmax_dBA"] = r.LpAFmax_dB;
          d["history_t_s"] = view(r.history_t_s, p);
          d["history_LpA_dBA"] = view(r.history_LpA_dB, p);
          d["history_LpAF_dBA"] = view(r.history_LpAF_dB, p);
          out.append(d);
        }
        return out;
      })
      .def("__repr__", [](const P& p) {
        return fmt::format("<railnoise.TrainPassby: {} axles, T_p {:.3f} s, {} receiver results>", p.axles.size(),
                           p.Tp_s, p.receivers.size());
      });
}

struct Run {
  ModelPtr model;
  SolutionPtr solution;
  FieldPtr field;
  SoundPtr sound, sound_without_defects;
  PassbyPtr passby;
  std::vector<std::string> warnings;
  double wall_time_s = 0;
};

std::shared_ptr<Run> run_case(const config::Case& c, const py::object& progress) {
  pipeline::RunOptions o;
  o.progress = progress_of(progress);
  auto run = std::make_shared<Run>();
  py::gil_scoped_release release;
  auto r = pipeline::run(c, o);
  run->model = std::make_shared<pipeline::Model>(std::move(r.model));
  run->solution = std::make_shared<pipeline::Solution>(std::move(r.solution));
  if (r.field) run->field = std::make_shared<field::VibrationField>(std::move(*r.field));
  if (r.sound) run->sound = std::make_shared<acoustics::SoundResult>(std::move(*r.sound));
  if (r.sound_without_defects)
    run->sound_without_defects = std::make_shared<acoustics::SoundResult>(std::move(*r.sound_without_defects));
  if (r.passby) run->passby = std::make_shared<acoustics::TrainPassby>(std::move(*r.passby));
  run->warnings = std::move(r.warnings);
  run->wall_time_s = r.wall_time_s;
  return run;
}

std::vector<std::string> write_run(const Run& r, const std::string& dir) {
  py::gil_scoped_release release;
  return pipeline::write(*r.model, *r.solution, r.sound.get(), r.sound_without_defects.get(), r.passby.get(), dir);
}

void bind_run(py::module_& m) {
  py::class_<Run, std::shared_ptr<Run>>(m, "RunResult", "a whole run: model, solution, field, sound")
      .def(py::init([](ModelPtr model, SolutionPtr s, FieldPtr f, SoundPtr snd, SoundPtr without) {
             pipeline::check_same_model(*model, *s);
             auto r = std::make_shared<Run>(Run{model, s, f, snd, without, nullptr, model->warnings, 0});
             if (snd) r->warnings.insert(r->warnings.end(), snd->warnings.begin(), snd->warnings.end());
             return r;
           }),
           py::arg("model"), py::arg("solution"), py::arg("field") = nullptr, py::arg("sound") = nullptr,
           py::arg("sound_without_defects") = nullptr)
      .def_readonly("model", &Run::model)
      .def_readonly("solution", &Run::solution)
      .def_readonly("field", &Run::field)
      .def_readonly("sound", &Run::sound)
      .def_readonly("sound_without_defects", &Run::sound_without_defects)
      .def_readonly("passby", &Run::passby, "the train pass-by (train.enabled), else None")
      .def_readonly("warnings", &Run::warnings)
      .def_readonly("wall_time_s", &Run::wall_time_s)
      .def("summary_json", [](const Run& r) {
        return pipeline::summary_json(*r.model, *r.solution, r.sound.get(), r.sound_without_defects.get(),
                                      r.passby.get());
      })
      .def("spectra_json", [](const Run& r) {
        return output::spectra_json(time_of(r.solution), r.model->resolved.run.max_frequency_Hz, r.model->spectrum_window()).dump();
      })
      .def("write", &write_run, py::arg("directory"));
  m.def("run", &run_case, py::arg("case"), py::arg("progress") = py::none());
  m.def("results_directory", [](const config::Case& c) { return pipeline::results_directory(c); });
}

// ---- Hammer test, speed study, analysis ---------------------------------------------------------

using FrfPtr = std::shared_ptr<pipeline::FrfRun>;

void bind_frf(py::module_& m) {
  py::class_<pipeline::FrfRun, FrfPtr>(m, "FrfResult", "virtual hammer test of the track (wheel removed)")
      .def_property_readonly("f_Hz", [](const FrfPtr& r) { return view(r->result.f_Hz, r); })
      .def_property_readonly("receptance_m_per_N", [](const pipeline::FrfRun& r) {
        py::dict d;
        for (const auto& c : r.result.curves)
          d[py::str(c.label)] = py::array_t<std::complex<double>>(c.receptance.size(), c.receptance.data());
        return d;
      })
      .def_property_readonly("resonances", [](const pipeline::FrfRun& r) {
        py::list out;
        for (const auto& x : r.result.resonances)
          out.append(py::dict(py::arg("name") = x.name, py::arg("estimate_Hz") = x.estimate_Hz,
                              py::arg("found_Hz") = x.found_Hz, py::arg("curve") = x.where));
        return out;
      })
      .def_property_readonly("peaks_above_sleeper_Hz", [](const pipeline::FrfRun& r) { return r.result.peaks_above_sleeper_Hz; })
      .def_property_readonly("peaks_mid_span_Hz", [](const pipeline::FrfRun& r) { return r.result.peaks_mid_span_Hz; })
      .def_property_readonly("dofs", [](const pipeline::FrfRun& r) { return r.result.dofs; })
      .def_property_readonly("warnings", [](const pipeline::FrfRun& r) { return r.result.warnings; })
      .def("write", [](const pipeline::FrfRun& r, const std::string& dir) { return pipeline::write_frf(r, dir); })
      .def("__repr__", [](const pipeline::FrfRun& r) {
        return fmt::format("<railnoise.FrfResult '{}': {} curves, {:.0f} .. {:.0f} Hz, {} DOFs>", r.resolved.name,
                           r.result.curves.size(), r.result.f_Hz.front(), r.result.f_Hz.back(), r.result.dofs);
      });
  m.def(
      "frf", [](const config::Case& c) { return std::make_shared<pipeline::FrfRun>(pipeline::frf(c)); },
      py::arg("case"), py::call_guard<py::gil_scoped_release>());
}

// ---- Waveguide (SAFE) model of the rail section (docs/waveguide.md) ------------------------------

py::array_t<std::complex<double>> receptance_matrix(const pipeline::WaveguideRun& r, bool vertical) {
  py::array_t<std::complex<double>> a({r.responses.size(), r.x_m.size()});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < r.responses.size(); ++i)
    for (std::size_t j = 0; j < r.x_m.size(); ++j) m(i, j) = (vertical ? r.responses[i].vertical : r.responses[i].lateral)[j];
  return a;
}

void bind_waveguide(py::module_& m) {
  using WgPtr = std::shared_ptr<pipeline::WaveguideRun>;
  py::class_<pipeline::WaveguideRun, WgPtr>(m, "WaveguideResult", "waveguide (SAFE) FE model of the rail section")
      .def_property_readonly("f_Hz", [](const pipeline::WaveguideRun& r) {
        std::vector<double> f;
        for (const auto& x : r.responses) f.push_back(x.f_Hz);
        return py::array_t<double>(f.size(), f.data());
      })
      .def_property_readonly("x_m", [](const pipeline::WaveguideRun& r) { return py::array_t<double>(r.x_m.size(), r.x_m.data()); })
      .def_property_readonly("vertical_m_per_N", [](const pipeline::WaveguideRun& r) { return receptance_matrix(r, true); })
      .def_property_readonly("lateral_m_per_N", [](const pipeline::WaveguideRun& r) { return receptance_matrix(r, false); })
      .def_property_readonly("decay_rate_dB_per_m", [](const pipeline::WaveguideRun& r) {
        std::vector<double> f, v, l;
        for (const auto& d : r.decay) f.push_back(d.nominal_Hz), v.push_back(d.vertical_dB_per_m), l.push_back(d.lateral_dB_per_m);
        return py::dict(py::arg("f_Hz") = f, py::arg("vertical") = v, py::arg("lateral") = l);
      })
      .def_property_readonly("dispersion", [](const pipeline::WaveguideRun& r) {
        py::list out;
        for (const auto& d : r.dispersion)
          out.append(py::dict(py::arg("f_Hz") = d.f_Hz, py::arg("wave") = d.wave, py::arg("wavenumber_rad_per_m") = d.kappa,
                              py::arg("decay_dB_per_m") = d.decay_dB_per_m));
        return out;
      })
      .def_property_readonly("note", [](const pipeline::WaveguideRun& r) { return r.note; })
      .def_property_readonly("warnings", [](const pipeline::WaveguideRun& r) { return r.warnings; })
      .def_property_readonly("mesh_nodes", [](const pipeline::WaveguideRun& r) { return r.mesh.nodes.size(); })
      .def("write", [](const pipeline::WaveguideRun& r, const std::string& dir) { return pipeline::write_waveguide(r, dir); })
      .def("__repr__", [](const pipeline::WaveguideRun& r) {
        return fmt::format("<railnoise.WaveguideResult '{}': {} frequencies, {} mesh nodes, {} reduced DOF>", r.resolved.name,
                           r.responses.size(), r.mesh.nodes.size(), r.reduced_dofs);
      });
  m.def(
      "waveguide", [](const config::Case& c) { return std::make_shared<pipeline::WaveguideRun>(pipeline::run_waveguide(c)); },
      py::arg("case"), py::call_guard<py::gil_scoped_release>(),
      "railnoise waveguide: dispersion, receptances and decay rates of the case's rail section (docs/waveguide.md)");
}

py::dict speed_study_dict(const study::SpeedStudy& st) {
  py::dict d;
  std::vector<double> speeds, peaks;
  for (const auto& p : st.points) {
    speeds.push_back(p.speed_m_per_s * 3.6);
    peaks.push_back(p.peak_force_N);
  }
  d["speeds_km_per_h"] = speeds;
  d["peak_contact_force_N"] = peaks;
  d["series"] = json_to_python(study::speed_study_json(st));
  d["csv"] = study::speed_study_csv(st);
  d["fits_csv"] = study::speed_study_fits_csv(st);
  return d;
}

void bind_study(py::module_& m) {
  m.def(
      "speed_study",
      [](const config::Case& c, const std::string& dir, const py::object& progress) {
        pipeline::RunOptions o;
        o.progress = progress_of(progress);
        study::SpeedStudy st;
        {
          py::gil_scoped_release release;
          st = pipeline::run_speed_study(c, dir, o);
        }
        return speed_study_dict(st);
      },
      py::arg("case"), py::arg("directory") = "", py::arg("progress") = py::none());
}

// railnoise sweep: the sweep's tables as text and its points' outcomes.
py::dict sweep_dict(const sweep::SweepResult& r, const std::string& dir) {
  py::dict d;
  d["directory"] = dir;
  d["csv"] = sweep::sweep_csv(r.table);
  py::list points;
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    py::dict p;
    p["id"] = r.points[i].id;
    p["inputs"] = r.points[i].describe();
    const auto& o = r.outcomes[i];
    p["status"] = o.status == sweep::PointOutcome::Status::failed ? "failed"
                  : o.status == sweep::PointOutcome::Status::reused ? "reused" : "ran";
    p["error"] = o.error;
    p["warnings"] = o.warnings;
    points.append(p);
  }
  d["points"] = points;
  d["files"] = r.files;
  return d;
}

// railnoise report: report.html of a results folder.
void bind_report(py::module_& m) {
  m.def(
      "report",
      [](const std::string& folder, double lowpass_Hz) {
        report::ReportOptions o;
        o.lowpass_Hz = lowpass_Hz;
        const report::Report r = report::write_report(folder, o);
        py::dict d;
        d["path"] = r.path;
        d["kind"] = r.kind;
        d["bytes"] = r.bytes;
        d["plots"] = r.plots;
        return d;
      },
      py::arg("folder"), py::arg("lowpass_Hz") = 2000.0);
}

void bind_sweep(py::module_& m) {
  m.def(
      "sweep",
      [](const std::string& study_file, const std::string& directory, std::size_t jobs) {
        const sweep::Study study = sweep::read_study_file(study_file);
        sweep::SweepOptions o;
        o.directory = sweep::sweep_directory(study, directory);
        o.jobs = jobs;
        sweep::SweepResult r;
        {
          py::gil_scoped_release release;
          r = sweep::run_sweep(study, o);
        }
        py::dict d = sweep_dict(r, o.directory);
        d["warnings"] = sweep::unused_study_tables(study, false);
        return d;
      },
      py::arg("study"), py::arg("directory") = "", py::arg("jobs") = 0);
}

// The analysis reports the command line's option names (--column, --calibration): give the
// keyword names instead.
std::vector<Diagnostic> python_keys(const InputError& e) {
  std::vector<Diagnostic> out = e.diagnostics();
  for (auto& d : out) {
    if (d.key == "--column") d.key = "columns";
    else if (d.key.rfind("--", 0) == 0) d.key = d.key.substr(2);
  }
  return out;
}

void bind_analysis(py::module_& m) {
  using A = analysis::Analysis;
  py::class_<A, std::shared_ptr<A>>(m, "Analysis", "bands, levels and Fast histories of a measured record")
      .def_property_readonly("summary", [](const A& a) { return json_to_python(analysis::analysis_summary(a, {}).dump()); })
      .def_property_readonly("bands", [](const A& a) { return json_to_python(output::band_table_json(a.bands).dump()); })
      .def_property_readonly("notes", [](const A& a) { return a.notes; })
      .def("write", [](const A& a, const std::string& dir) { return analysis::write_analysis(dir, a); })
      .def("__repr__", [](const A& a) {
        std::string levels;
        for (const auto& l : a.levels) levels += fmt::format("; {} Leq {:.1f} dB", l.name, l.leq_db);
        return fmt::format("<railnoise.Analysis {} ({}): {} samples at {:.6g} Hz{}>", a.input.path, a.input.format,
                           a.input.samples(), a.input.sampling_rate, levels);
      });
  m.def(
      "analyze",
      [](const std::string& path, const analysis::AnalyzeTextOptions& t) {
        try {
          return std::make_shared<A>(analysis::analyze_file(path, analysis::parse_options(t, "")));
        } catch (const InputError& e) {
          throw InputError(python_keys(e));
        }
      },
      py::arg("path"), py::arg("options"), py::call_guard<py::gil_scoped_release>());
  py::class_<analysis::AnalyzeTextOptions>(m, "AnalyzeOptions")
      .def(py::init<>())
      .def_readwrite("columns", &analysis::AnalyzeTextOptions::columns)
      .def_readwrite("quantity", &analysis::AnalyzeTextOptions::quantity)
      .def_readwrite("bands", &analysis::AnalyzeTextOptions::bands)
      .def_readwrite("weighting", &analysis::AnalyzeTextOptions::weighting)
      .def_readwrite("method", &analysis::AnalyzeTextOptions::method)
      .def_readwrite("lowpass", &analysis::AnalyzeTextOptions::lowpass)
      .def_readwrite("wavelet", &analysis::AnalyzeTextOptions::wavelet)
      .def_readwrite("calibration", &analysis::AnalyzeTextOptions::calibration);
}

// railnoise compare: the options as keywords (kind and lowpass as text), the comparison with its
// summary (compare.json's content) and its files.
struct CompareKeywords {
  std::string kind, model, quantity, lowpass;
  std::vector<std::string> columns, run_columns;
  double calibration = 1.0;
};

analysis::Comparison compare_with_keywords(const std::string& measured, const std::string& results, const CompareKeywords& k) {
  analysis::CompareOptions o;
  if (!k.kind.empty()) {
    o.kind = analysis::parse_compare_kind(k.kind);
    if (!o.kind) throw_input_error("kind", k.kind, "must be frf, axlebox, rail or passby");
  }
  o.columns = k.columns;
  o.run_columns = k.run_columns;
  o.model = k.model;
  o.quantity = k.quantity;
  o.calibration = k.calibration;
  try {
    if (!k.lowpass.empty()) o.lowpass_Hz = analysis::parse_lowpass(k.lowpass);
    return analysis::compare(measured, results, o);
  } catch (const InputError& e) {
    auto ds = python_keys(e);
    for (auto& d : ds)
      if (d.key == "run-column") d.key = "run_columns";
    throw InputError(ds);
  }
}

void bind_compare(py::module_& m) {
  using C = analysis::Comparison;
  py::class_<C, std::shared_ptr<C>>(m, "Comparison", "measured data against a results folder (railnoise compare)")
      .def_property_readonly("summary", [](const C& c) { return json_to_python(analysis::compare_json(c, {}).dump()); })
      .def_property_readonly("notes", [](const C& c) { return c.notes; })
      .def("write", [](const C& c, const std::string& dir) { return analysis::write_comparison(dir, c); })
      .def("__repr__", [](const C& c) {
        return fmt::format("<railnoise.Comparison {} vs {} ({}): {} pairs>", c.measured_path, c.results_path,
                           analysis::compare_kind_name(c.kind), c.pairs.size());
      });
  py::class_<CompareKeywords>(m, "CompareOptions")
      .def(py::init<>())
      .def_readwrite("kind", &CompareKeywords::kind)
      .def_readwrite("columns", &CompareKeywords::columns)
      .def_readwrite("run_columns", &CompareKeywords::run_columns)
      .def_readwrite("model", &CompareKeywords::model)
      .def_readwrite("quantity", &CompareKeywords::quantity)
      .def_readwrite("calibration", &CompareKeywords::calibration)
      .def_readwrite("lowpass", &CompareKeywords::lowpass);
  m.def(
      "compare",
      [](const std::string& measured, const std::string& results, const CompareKeywords& k) {
        return std::make_shared<C>(compare_with_keywords(measured, results, k));
      },
      py::arg("measured"), py::arg("results"), py::arg("options"), py::call_guard<py::gil_scoped_release>());
}

}  // namespace

PYBIND11_MODULE(_railnoise, m) {
  m.doc() = "railnoise C++ core (use the railnoise package)";
  m.attr("__version__") = RAILNOISE_VERSION;
  bind_errors(m);
  bind_case(m);
  bind_model(m);
  bind_wheel(m);
  bind_solution(m);
  bind_field(m);
  bind_receiver(m);
  bind_sound(m);
  bind_passby(m);
  bind_run(m);
  bind_frf(m);
  bind_waveguide(m);
  bind_study(m);
  bind_sweep(m);
  bind_report(m);
  bind_analysis(m);
  bind_compare(m);
}
