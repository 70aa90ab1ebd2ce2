#pragma once
// The pieces of the auvplan._core extension, each registering its classes and functions.

#include <pybind11/pybind11.h>

namespace auvplan::python {

/// Env and VecEnv: the environment of a config file, one or n at a time.
void bind_env(pybind11::module_& m);
/// Policy, evaluate, simulate: what the CLI's evaluate and simulate do.
void bind_policy(pybind11::module_& m);

}  // namespace auvplan::python
