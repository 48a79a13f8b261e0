// mthrl_highway._core: the C++ side of the Python module (the package mthrl_highway wraps it in
// Gymnasium-style classes). Config errors become ValueError, with the schema's message.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "mthrl/config/error.hpp"
#include "python_config.hpp"
#include "single_env.hpp"
#include "vector_env.hpp"

namespace py = pybind11;
using mthrl_python::SingleEnv;
using mthrl_python::VectorEnv;

namespace {

highway::HighwayConfig config_of(py::handle config) {
  return mthrl_python::highway_config_from_python(config);
}

// Bounds and sizes the Python spaces are built from.
py::dict spec_of(const highway::HighwayConfig& config) {
  py::dict spec;
  py::list shape;
  for (py::ssize_t d : mthrl_python::observation_shape(config)) shape.append(d);
  spec["observation_shape"] = py::tuple(shape);
  spec["max_steering"] = config.action.max_steering;
  spec["max_acceleration"] = config.action.max_acceleration;
  spec["policy_frequency"] = config.policy_frequency;
  spec["simulation_frequency"] = config.simulation_frequency;
  spec["duration"] = config.duration;
  return spec;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "C++ core of mthrl_highway (use the mthrl_highway package, not this module)";
  py::register_exception<mthrl::ConfigError>(m, "ConfigError", PyExc_ValueError);

  py::list columns;
  for (const char* c : mthrl_python::kVehicleColumns) columns.append(c);
  m.attr("VEHICLE_COLUMNS") = py::tuple(columns);

  m.def(
      "check_config", [](py::handle config) { return spec_of(config_of(config)); },
      py::arg("config"), "Validates an env config dict; returns the spec the spaces are made of.");
  m.def(
      "yaml_env_config_spec",
      [](const std::string& path) { return spec_of(mthrl_python::highway_config_from_yaml(path)); },
      py::arg("path"), "Validates the env: section of a YAML file; returns its spec.");

  py::class_<SingleEnv>(m, "Env")
      .def(py::init([](py::handle config) { return new SingleEnv(config_of(config)); }),
           py::arg("config"))
      .def_static(
          "from_yaml",
          [](const std::string& path) {
            return new SingleEnv(mthrl_python::highway_config_from_yaml(path));
          },
          py::arg("path"))
      .def("spec", [](const SingleEnv& e) { return spec_of(e.config()); })
      .def("reset", &SingleEnv::reset, py::arg("seed"))
      .def("reset_from_init_csv", &SingleEnv::reset_from_init_csv, py::arg("path"))
      .def("step", &SingleEnv::step, py::arg("action"))
      .def("observation", [](py::object self) { return self.cast<SingleEnv&>().observation(self); })
      .def("vehicles", &SingleEnv::vehicles)
      .def("info", &SingleEnv::info);

  py::class_<VectorEnv>(m, "VectorEnv")
      .def(py::init([](py::handle config, int num_envs) {
             return new VectorEnv(config_of(config), num_envs);
           }),
           py::arg("config"), py::arg("num_envs"))
      .def_property_readonly("num_envs", &VectorEnv::num_envs)
      .def("reset", &VectorEnv::reset, py::arg("seed"))
      .def("step", &VectorEnv::step, py::arg("actions"))
      .def("observations",
           [](py::object self) { return self.cast<VectorEnv&>().observations(self); })
      .def("rewards", [](py::object self) { return self.cast<VectorEnv&>().rewards(self); })
      .def("terminated", [](py::object self) { return self.cast<VectorEnv&>().terminated(self); })
      .def("truncated", [](py::object self) { return self.cast<VectorEnv&>().truncated(self); })
      .def("elapsed_steps",
           [](py::object self) { return self.cast<VectorEnv&>().elapsed_steps(self); });
}
