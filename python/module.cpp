// swarmbox._swarmbox: the Python module (pybind11 + numpy), wrapped by swarmbox/__init__.py.
// docs/python.md describes it. Errors are the CLI's: InputError (exit code 2 on the command line)
// becomes swarmbox.InputError (a ValueError), RuntimeFailure (exit 1) swarmbox.RuntimeFailure.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "app/scenario_lookup.hpp"
#include "sim/base/errors.hpp"
#include "sim/recording/recording.hpp"
#include "sim/run/metrics.hpp"
#include "sim/run/simulation.hpp"
#include "sim/scenario/scenario_yaml.hpp"

namespace py = pybind11;
using namespace swarmbox;

namespace {

/// A scenario file path or shipped name, with `--physics` and `--set` as on the command line.
Scenario load(const std::string& name_or_path, const std::optional<std::string>& physics,
              const std::optional<py::dict>& set) {
  std::vector<std::string> sets;
  if (set)
    for (const auto& [key, value] : *set) {
      std::string text;
      if (py::isinstance<py::bool_>(value))
        text = value.cast<bool>() ? "true" : "false";
      else if (py::isinstance<py::float_>(value))
        text = py::repr(value).cast<std::string>();  // shortest round-trip form
      else
        text = py::str(value).cast<std::string>();
      sets.push_back(py::str(key).cast<std::string>() + "=" + text);
    }
  const std::vector<Override> overrides = app::scenario_overrides(sets, physics.value_or(""));
  return load_scenario_file(app::resolve_scenario(name_or_path), overrides);
}

py::dict metrics_dict(const Metrics& metrics) {
  py::dict out;
  for (const MetricField& field : metric_fields(metrics)) {
    if (!field.value)
      out[field.name.c_str()] = py::none();
    else if (field.is_boolean)
      out[field.name.c_str()] = *field.value != 0.0;
    else if (field.is_integer)
      out[field.name.c_str()] = static_cast<long long>(*field.value);
    else
      out[field.name.c_str()] = *field.value;
  }
  return out;
}

/// One numpy array per trajectory.csv column (docs/formats.md), rows sample-major as in the file;
/// `mode` as 0 (formation) / 1 (avoid).
py::dict trajectory_dict(const Recording& r) {
  const auto rows = static_cast<py::ssize_t>(r.samples.size());
  py::array_t<double> t(rows), x(rows), y(rows), theta(rows), u(rows), omega(rows), u_cmd(rows),
      omega_cmd(rows), slip(rows);
  py::array_t<std::int32_t> robot(rows);
  py::array_t<std::uint8_t> mode(rows);
  auto T = t.mutable_unchecked<1>(), X = x.mutable_unchecked<1>(), Y = y.mutable_unchecked<1>(),
       TH = theta.mutable_unchecked<1>(), U = u.mutable_unchecked<1>(),
       W = omega.mutable_unchecked<1>(), UC = u_cmd.mutable_unchecked<1>(),
       WC = omega_cmd.mutable_unchecked<1>(), S = slip.mutable_unchecked<1>();
  auto R = robot.mutable_unchecked<1>();
  auto M = mode.mutable_unchecked<1>();
  py::ssize_t row = 0;
  for (int k = 0; k < r.sample_count(); ++k)
    for (int i = 0; i < r.robot_count; ++i, ++row) {
      const RobotSample& s = r.at(k, i);
      T(row) = r.time[static_cast<std::size_t>(k)];
      R(row) = i;
      X(row) = s.x;
      Y(row) = s.y;
      TH(row) = s.theta;
      U(row) = s.u;
      W(row) = s.omega;
      M(row) = static_cast<std::uint8_t>(s.mode);
      UC(row) = s.u_cmd;
      WC(row) = s.omega_cmd;
      S(row) = s.slip;
    }
  py::dict out;
  out["t"] = t;
  out["robot"] = robot;
  out["x"] = x;
  out["y"] = y;
  out["theta"] = theta;
  out["u"] = u;
  out["omega"] = omega;
  out["mode"] = mode;
  out["u_cmd"] = u_cmd;
  out["omega_cmd"] = omega_cmd;
  out["slip"] = slip;
  return out;
}

/// What swarmbox.run returns.
struct RunOutput {
  std::string scenario;  // the scenario's name
  std::string law;
  std::int64_t steps = 0;
  double wall_seconds = 0.0;  // of the step loop alone, as in summary.json
  py::dict metrics;
  py::dict trajectory;
};

/// A Simulation with the Scenario it runs (which must outlive it).
class PySimulation {
 public:
  PySimulation(const std::string& scenario, const std::optional<std::string>& physics,
               const std::optional<py::dict>& set)
      : scenario_(std::make_unique<Scenario>(load(scenario, physics, set))),
        simulation_(std::make_unique<Simulation>(*scenario_)),
        views_(simulation_->most_neighbours()) {}

  int robots() const { return simulation_->robot_count(); }
  double time() const { return simulation_->time(); }
  double dt() const { return scenario_->dt; }
  std::int64_t steps() const { return simulation_->steps_done(); }
  std::int64_t step_count() const { return simulation_->step_count(); }
  bool done() const { return simulation_->done(); }
  std::string law() const { return scenario_->controller.law().name; }

  py::array_t<double> state() const {
    const auto states = simulation_->states();
    py::array_t<double> out({static_cast<py::ssize_t>(states.size()), py::ssize_t{3}});
    auto a = out.mutable_unchecked<2>();
    for (std::size_t i = 0; i < states.size(); ++i) {
      const auto k = static_cast<py::ssize_t>(i);
      a(k, 0) = states[i].x;
      a(k, 1) = states[i].y;
      a(k, 2) = states[i].theta;
    }
    return out;
  }

  void step(const std::optional<py::array_t<double, py::array::c_style | py::array::forcecast>>&
                commands) {
    if (!commands) {
      py::gil_scoped_release release;
      simulation_->step();
      return;
    }
    const auto& c = *commands;
    if (c.ndim() != 2 || c.shape(1) != 2 || c.shape(0) != robots())
      throw InputError("step: commands must be an (n, 2) array of (u, omega) with n = " +
                       std::to_string(robots()) + " robots");
    const auto a = c.unchecked<2>();
    commands_.resize(static_cast<std::size_t>(robots()));
    for (py::ssize_t i = 0; i < c.shape(0); ++i)
      commands_[static_cast<std::size_t>(i)] = {a(i, 0), a(i, 1)};
    py::gil_scoped_release release;
    simulation_->step(commands_);
  }

  /// Every robot's Observation for the coming step as arrays: neighbours in one flat list,
  /// robot i's at [offsets[i], offsets[i+1]).
  py::dict observe() {
    const int n = robots();
    std::vector<NeighbourView> flat;
    std::vector<std::int64_t> offsets{0};
    std::vector<double> ranges;
    std::vector<std::uint8_t> robot_hits;  // per beam: its first hit is a robot
    std::vector<std::int32_t> robot_ids;   // per beam: that robot's id, or -1
    py::array_t<double> position({static_cast<py::ssize_t>(n), py::ssize_t{2}});
    py::array_t<double> theta(n);
    auto P = position.mutable_unchecked<2>();
    auto TH = theta.mutable_unchecked<1>();
    const std::size_t beams = simulation_->ray_angles().size();
    for (int i = 0; i < n; ++i) {
      const Observation o = simulation_->observe(i, views_);
      P(i, 0) = o.position.x();
      P(i, 1) = o.position.y();
      TH(i) = o.theta;
      flat.insert(flat.end(), o.neighbours.begin(), o.neighbours.end());
      offsets.push_back(static_cast<std::int64_t>(flat.size()));
      if (o.ranges.size() == beams) ranges.insert(ranges.end(), o.ranges.begin(), o.ranges.end());
      if (o.ranges.size() == beams) {
        if (o.robot_hits.size() == beams)
          robot_hits.insert(robot_hits.end(), o.robot_hits.begin(), o.robot_hits.end());
        else
          robot_hits.insert(robot_hits.end(), beams, 0);
        if (o.robot_ids.size() == beams)
          robot_ids.insert(robot_ids.end(), o.robot_ids.begin(), o.robot_ids.end());
        else
          robot_ids.insert(robot_ids.end(), beams, -1);
      }
    }
    const auto m = static_cast<py::ssize_t>(flat.size());
    py::array_t<std::int64_t> id(m);
    py::array_t<double> npos({m, py::ssize_t{2}}), rel({m, py::ssize_t{2}}), spacing(m), c(m);
    auto ID = id.mutable_unchecked<1>();
    auto NP = npos.mutable_unchecked<2>(), RL = rel.mutable_unchecked<2>();
    auto SP = spacing.mutable_unchecked<1>(), C = c.mutable_unchecked<1>();
    for (py::ssize_t e = 0; e < m; ++e) {
      const NeighbourView& v = flat[static_cast<std::size_t>(e)];
      ID(e) = v.id;
      NP(e, 0) = v.position.x();
      NP(e, 1) = v.position.y();
      RL(e, 0) = v.relative.x();
      RL(e, 1) = v.relative.y();
      SP(e) = v.spacing;
      C(e) = v.c;
    }
    py::array_t<double> scan(
        {static_cast<py::ssize_t>(ranges.empty() ? 0 : n), static_cast<py::ssize_t>(beams)});
    std::copy(ranges.begin(), ranges.end(), scan.mutable_data());
    py::array_t<bool> robots_seen(
        {static_cast<py::ssize_t>(ranges.empty() ? 0 : n), static_cast<py::ssize_t>(beams)});
    std::transform(robot_hits.begin(), robot_hits.end(), robots_seen.mutable_data(),
                   [](std::uint8_t hit) { return hit != 0; });
    py::array_t<std::int64_t> ids_seen(
        {static_cast<py::ssize_t>(ranges.empty() ? 0 : n), static_cast<py::ssize_t>(beams)});
    std::copy(robot_ids.begin(), robot_ids.end(), ids_seen.mutable_data());
    const auto angles = simulation_->ray_angles();
    py::dict neighbours;
    neighbours["offsets"] =
        py::array_t<std::int64_t>(static_cast<py::ssize_t>(offsets.size()), offsets.data());
    neighbours["id"] = id;
    neighbours["position"] = npos;
    neighbours["relative"] = rel;
    neighbours["spacing"] = spacing;
    neighbours["c"] = c;
    py::dict out;
    out["time"] = time();
    out["dt"] = dt();
    out["position"] = position;
    out["theta"] = theta;
    out["neighbours"] = neighbours;
    out["ranges"] = scan;
    out["robot_hits"] = robots_seen;
    out["robot_ids"] = ids_seen;
    out["ray_angles"] = py::array_t<double>(static_cast<py::ssize_t>(angles.size()), angles.data());
    return out;
  }

  py::dict metrics() { return metrics_dict(simulation_->metrics()); }
  py::dict trajectory() const { return trajectory_dict(simulation_->recording()); }

 private:
  std::unique_ptr<Scenario> scenario_;
  std::unique_ptr<Simulation> simulation_;
  std::vector<NeighbourView> views_;
  std::vector<UnicycleCommand> commands_;
};

RunOutput run(const std::string& scenario_name, const std::optional<std::string>& physics,
              const std::optional<py::dict>& set) {
  const Scenario scenario = load(scenario_name, physics, set);
  // Ctrl-C: the run checks Python's signals now and then (with the GIL) and stops at the next
  // step; the KeyboardInterrupt is then raised as for any Python code.
  std::atomic<bool> cancel{false};
  bool interrupted = false;
  RunOptions options;
  options.cancel = &cancel;
  options.progress = [&](double) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      interrupted = true;
      cancel = true;
    }
  };
  RunResult result;
  try {
    py::gil_scoped_release release;
    result = run_scenario(scenario, options);
  } catch (const RuntimeFailure&) {
    if (interrupted) throw py::error_already_set();
    throw;
  }
  RunOutput out;
  out.scenario = scenario.name;
  out.law = scenario.controller.law().name;
  out.steps = result.steps;
  out.wall_seconds = result.wall_seconds;
  out.metrics = metrics_dict(result.metrics);
  out.trajectory = trajectory_dict(result.recording);
  return out;
}

std::string joined(const InputError& e) {
  std::string text;
  for (const std::string& line : e.messages()) text += (text.empty() ? "" : "\n") + line;
  return text;
}

}  // namespace

PYBIND11_MODULE(_swarmbox, m) {
  m.doc() = "swarmbox simulator core (use the `swarmbox` package)";
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<RuntimeFailure> runtime_failure(m, "RuntimeFailure", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(input_error.ptr(), joined(e).c_str());
    } catch (const RuntimeFailure& e) {
      PyErr_SetString(runtime_failure.ptr(), e.what());
    }
  });

  m.def("_set_installed_scenario_dir", &app::set_installed_scenario_dir);
  m.def("scenario_dir", &app::scenario_dir, "The folder of shipped scenarios in use.");

  py::class_<RunOutput>(m, "RunResult")
      .def_readonly("scenario", &RunOutput::scenario)
      .def_readonly("law", &RunOutput::law)
      .def_readonly("steps", &RunOutput::steps)
      .def_readonly("wall_seconds", &RunOutput::wall_seconds)
      .def_readonly("metrics", &RunOutput::metrics)
      .def_readonly("trajectory", &RunOutput::trajectory);

  m.def("run", &run, py::arg("scenario"), py::arg("physics") = py::none(),
        py::arg("set") = py::none(),
        "Runs a scenario (file path or shipped name) to its end; returns .metrics and "
        ".trajectory.");

  py::class_<PySimulation>(m, "Simulation")
      .def(py::init<const std::string&, const std::optional<std::string>&,
                    const std::optional<py::dict>&>(),
           py::arg("scenario"), py::arg("physics") = py::none(), py::arg("set") = py::none())
      .def_property_readonly("robots", &PySimulation::robots)
      .def_property_readonly("time", &PySimulation::time)
      .def_property_readonly("dt", &PySimulation::dt)
      .def_property_readonly("steps", &PySimulation::steps)
      .def_property_readonly("step_count", &PySimulation::step_count)
      .def_property_readonly("done", &PySimulation::done)
      .def_property_readonly("law", &PySimulation::law)
      .def("state", &PySimulation::state, "(n, 3) array of x, y, theta")
      .def("step", &PySimulation::step, py::arg("commands") = py::none(),
           "One control period; `commands`, an (n, 2) array of (u, omega), replaces the law.")
      .def("observe", &PySimulation::observe, "What the law sees for the coming step.")
      .def("metrics", &PySimulation::metrics, "summary.json's metrics so far")
      .def("trajectory", &PySimulation::trajectory, "the trajectory so far, as run() gives it");
}
