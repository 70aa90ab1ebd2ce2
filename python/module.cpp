// auvplan._core: the library for Python. The classes here are thin: the pure-Python
// package (python/auvplan) wraps them in the Gymnasium API.

#include <pybind11/pybind11.h>

#include "auvplan/core/error.hpp"
#include "auvplan/rl/trainer.hpp"
#include "auvplan/runs/evaluation.hpp"
#include "bindings.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
  m.doc() = "auvplan's C++ library: environments, policies, evaluation and simulation";
  // The library's errors keep their one-line message. Registered base first: pybind11
  // tries the last registered translator first, so the subclasses win.
  py::register_exception<auvplan::Error>(m, "Error", PyExc_RuntimeError);
  py::register_exception<auvplan::ConfigError>(m, "ConfigError", PyExc_ValueError);
  py::register_exception<auvplan::IoError>(m, "IoError", PyExc_OSError);
  m.def("training_episode_seed", &auvplan::rl::training_episode_seed, py::arg("seed"),
        py::arg("episode"),
        "The env reset seed of episode `episode` of a run with master seed `seed`");
  m.def("evaluation_seed", &auvplan::runs::evaluation_seed, py::arg("seed"), py::arg("episode"),
        "The env reset seed of test episode `episode` of `auvplan evaluate --seed seed`");
  auvplan::python::bind_env(m);
  auvplan::python::bind_policy(m);
}
