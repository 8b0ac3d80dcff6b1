// The compiled part of the Python module `dustsim` (docs/python.md): the
// library's configuration loading, growth, collision job and grain-file reader and writer,
// each returning JSON text (turned into dicts by dustsim/__init__.py) and numpy
// arrays. Errors become Python exceptions carrying the CLI's message.
//
// Threads and signals: the engine runs with the GIL released; progress
// callbacks run on the calling thread with the GIL taken again. For the
// duration of grow() and collide() dustsim's own handlers record SIGINT and
// SIGTERM (DustsimSignals below), since no Python code runs to notice them
// while the GIL is released: growing clusters (also those collide() grows
// before its first step) polls them within a second, and the run at every
// poll (at least every 1000 steps), which then writes a checkpoint as the CLI
// does; either raises KeyboardInterrupt. At each poll collide() also asks
// Python whether another signal's handler raised (PyErr_CheckSignals), and
// an exception there or in the progress callback stops the run the same way
// and reaches the caller. Python's handlers are put back afterwards.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/validate.hpp"
#include "core/vec3.hpp"
#include "dustsim/version.hpp"
#include "experiments/cluster_report.hpp"
#include "experiments/collision_job.hpp"
#include "experiments/material_report.hpp"
#include "io/config.hpp"
#include "io/grain_file.hpp"
#include "sweep/outcome_table_writer.hpp"

namespace py = pybind11;

namespace dustsim {
namespace {

Config load(const std::optional<std::string>& file, const std::vector<std::string>& overrides) {
  return load_config(file, overrides);
}

// An (n, 3) array of the vectors.
py::array_t<double> vectors(const std::vector<Vec3>& v) {
  py::array_t<double> a({static_cast<py::ssize_t>(v.size()), py::ssize_t{3}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const auto k = static_cast<py::ssize_t>(i);
    m(k, 0) = v[i].x;
    m(k, 1) = v[i].y;
    m(k, 2) = v[i].z;
  }
  return a;
}

template <typename T>
py::array_t<T> values(const std::vector<T>& v) {
  py::array_t<T> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

// Every per-grain array of a state: position, velocity, spin (n, 3); radius,
// mass, id, origin (n).
py::dict grain_arrays(const Particles& p) {
  py::dict d;
  d["position"] = vectors(p.position);
  d["velocity"] = vectors(p.velocity);
  d["spin"] = vectors(p.spin);
  d["radius"] = values(p.radius);
  d["mass"] = values(p.mass);
  d["id"] = values(p.id);
  d["origin"] = values(p.origin);
  return d;
}

py::dict row_dict(const ThermoRow& row, std::uint64_t total) {
  py::dict d;
  d["step"] = row.step;
  d["total_steps"] = total;
  d["time"] = row.time;
  d["kinetic_translational"] = row.kinetic_translational;
  d["kinetic_rotational"] = row.kinetic_rotational;
  d["contact_energy"] = row.contact_energy;
  d["dissipated"] = row.dissipated;
  d["contacts"] = row.contacts;
  d["fragments"] = row.fragments;
  d["largest_fragment"] = row.largest_fragment;
  return d;
}

// A Python exception taken out of the interpreter (GIL held) to be raised
// again once the run has unwound.
struct PendingError {
  PyObject* type = nullptr;
  PyObject* value = nullptr;
  PyObject* trace = nullptr;
  bool set() const { return type != nullptr; }
  void fetch() { PyErr_Fetch(&type, &value, &trace); }
  [[noreturn]] void raise() {
    PyErr_Restore(type, value, trace);
    type = value = trace = nullptr;
    throw py::error_already_set();
  }
};

// dustsim's SIGINT and SIGTERM handlers for a scope (the module's comment
// above), Python's put back and the recorded signal forgotten at its end.
class DustsimSignals {
 public:
  DustsimSignals() : previous_(install_interrupt_handlers()) { clear_interrupt(); }
  ~DustsimSignals() {
    restore_signal_handlers(previous_);
    clear_interrupt();
  }
  DustsimSignals(const DustsimSignals&) = delete;
  DustsimSignals& operator=(const DustsimSignals&) = delete;

 private:
  SignalHandlers previous_;
};

std::string collide(const std::optional<std::string>& file, const std::vector<std::string>& overrides,
                    const std::string& out_dir, bool resume, bool overwrite,
                    const std::optional<py::function>& progress) {
  const Config c = resume ? load_run_config(out_dir, overrides) : load(file, overrides);
  PendingError pending;
  JobOptions job{out_dir, resume, nullptr, nullptr};
  job.overwrite = overwrite;
  if (progress)
    job.progress = [&](const ThermoRow& row, std::uint64_t total) {
      py::gil_scoped_acquire gil;
      if (pending.set()) return;
      try {
        (*progress)(row_dict(row, total));
      } catch (py::error_already_set& e) {
        e.restore();
        pending.fetch();
      }
    };
  job.stop_requested = [&] {
    py::gil_scoped_acquire gil;
    if (!pending.set() && PyErr_CheckSignals() != 0) pending.fetch();
    return pending.set();
  };
  nlohmann::json result;
  try {
    const DustsimSignals signals;
    py::gil_scoped_release release;
    result = run_collision_job(c, job);
  } catch (const Interrupted&) {
    if (pending.set()) pending.raise();
    throw;
  }
  if (pending.set()) pending.raise();  // raised after the run's last poll
  return result.dump();
}

py::tuple grow(const std::optional<std::string>& file, const std::vector<std::string>& overrides) {
  const Config c = load(file, overrides);
  DescribedCluster cl;
  {
    const DustsimSignals signals;
    py::gil_scoped_release release;
    cl = grow_described_cluster(c);
  }
  return py::make_tuple(cl.json.dump(), grain_arrays(cl.particles));
}

// An (n, 3) float64 array's rows as vectors; InputError naming `name` for another shape.
std::vector<Vec3> rows_of(const py::array_t<double, py::array::c_style | py::array::forcecast>& a, std::size_t n,
                          const char* name) {
  if (a.ndim() != 2 || a.shape(1) != 3 || static_cast<std::size_t>(a.shape(0)) != n)
  {
    std::string shape;
    for (py::ssize_t d = 0; d < a.ndim(); ++d) shape += fmt::format("{}{}", d ? ", " : "", a.shape(d));
    throw InputError(name, fmt::format("an array of shape ({})", shape),
                     fmt::format("must have shape ({}, 3), one row per grain", n));
  }
  const auto m = a.unchecked<2>();
  std::vector<Vec3> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<py::ssize_t>(i);
    out[i] = {m(k, 0), m(k, 1), m(k, 2)};
  }
  return out;
}

// Writes a grain file (docs/collision.md, "Grain files") of n grains from
// arrays; masses follow from the radii and metadata["density"]. The reader
// checks the result as it checks every file (finite values, unique ids).
void write_grains(const std::string& path, const std::string& metadata_json,
                  const py::array_t<double, py::array::c_style | py::array::forcecast>& position,
                  const py::array_t<double, py::array::c_style | py::array::forcecast>& velocity,
                  const py::array_t<double, py::array::c_style | py::array::forcecast>& spin,
                  const py::array_t<double, py::array::c_style | py::array::forcecast>& radius,
                  const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& id,
                  const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& origin) {
  nlohmann::json meta = nlohmann::json::parse(metadata_json);
  const auto n = static_cast<std::size_t>(radius.size());
  if (radius.ndim() != 1)
    throw InputError("radius", "an array of more than one dimension", "must be one value per grain");
  const std::vector<Vec3> x = rows_of(position, n, "position"), v = rows_of(velocity, n, "velocity"),
                          w = rows_of(spin, n, "spin");
  if (static_cast<std::size_t>(id.size()) != n || static_cast<std::size_t>(origin.size()) != n)
    throw InputError("id, origin", fmt::format("{} and {} values", id.size(), origin.size()),
                     fmt::format("must hold one value per grain, {}", n));
  const double density = meta.at("density").get<double>();
  Particles p;
  p.reserve(n);
  const auto r = radius.unchecked<1>();
  const auto ids = id.unchecked<1>();
  const auto from = origin.unchecked<1>();
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<py::ssize_t>(i);
    if (!(r(k) > 0)) throw InputError("radius", format_value(r(k)), fmt::format("must be > 0 (grain {})", i));
    if (ids(k) < 0 || ids(k) > std::numeric_limits<std::uint32_t>::max())
      throw InputError("id", std::to_string(ids(k)), "must be in [0, 2^32)");
    if (from(k) < 0 || from(k) > 255) throw InputError("origin", std::to_string(from(k)), "must be in [0, 255]");
    p.add(x[i], v[i], r(k), density, static_cast<std::uint8_t>(from(k)), w[i]);
    p.id[i] = static_cast<std::uint32_t>(ids(k));
  }
  meta["n"] = n;
  write_grain_file(path, meta, p);
}

py::tuple read_grains(const std::string& path) {
  const GrainFile f = read_grain_file(path);
  return py::make_tuple(f.metadata.dump(), grain_arrays(f.particles));
}

}  // namespace
}  // namespace dustsim

PYBIND11_MODULE(_dustsim, m) {
  using namespace dustsim;
  m.doc() = "dustsim's compiled core; use the package `dustsim` (docs/python.md)";
  m.attr("__version__") = std::string(kVersion);
  m.attr("git_version") = std::string(kGitVersion);
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<SimulationError>(m, "SimulationError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Interrupted& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    }
  });
  m.def("material_report", [](const std::optional<std::string>& file, const std::vector<std::string>& overrides) {
    const Config c = load(file, overrides);
    nlohmann::json j;
    {
      py::gil_scoped_release release;
      j = material_report(c);
    }
    return j.dump();
  }, py::arg("config_file"), py::arg("overrides"));
  m.def("resolved_config", [](const std::optional<std::string>& file, const std::vector<std::string>& overrides) {
    return to_json(load(file, overrides)).dump();
  }, py::arg("config_file"), py::arg("overrides"));
  m.def("grow", &grow, py::arg("config_file"), py::arg("overrides"));
  m.def("collide", &collide, py::arg("config_file"), py::arg("overrides"), py::arg("out_dir"), py::arg("resume"),
        py::arg("overwrite"), py::arg("progress"));
  m.def("read_grains", &read_grains, py::arg("path"));
  // The outcome table's columns (name, unit, definition) in "si" or "cgs":
  // read_table's units for a CSV table.
  m.def("table_columns", [](const std::string& units) { return outcome_table_columns(parse_table_units(units)).dump(); },
        py::arg("units"));
  m.def("write_grains", &write_grains, py::arg("path"), py::arg("metadata"), py::arg("position"),
        py::arg("velocity"), py::arg("spin"), py::arg("radius"), py::arg("id"), py::arg("origin"));
}
