// What the Python plan() and run_trial() take to say which object stands where: the object (a
// database or foreign name, or a mesh file), its support mode and placement, and the seed, as the
// CLI's --object/--mesh/--scale/--fit/--support/--x/--y/--yaw/--seed options give them.
#pragma once

#include <cstdint>
#include <string>

#include <pybind11/pybind11.h>

#include "grasp/trial/trial_config.h"

namespace graspsim::python {

struct ObjectArgs {
  std::string object, mesh;
  double scale = 1.0, fit = 0;
  int support = 0;
  double x = 0, y = 0, yaw = 0;  // [m] [m] [rad] on the table, (0, 0) its centre
  uint64_t seed = 1;
};

// A trial config for these arguments, the rest at the CLI's defaults; InputError when neither an
// object nor a mesh is given.
TrialConfig trialConfigFor(const ObjectArgs& args);

// The keyword arguments of ObjectArgs, in this order, for a binding's signature.
#define GRASPSIM_PY_OBJECT_ARGS                                                                          \
  pybind11::arg("object") = "", pybind11::arg("mesh") = "", pybind11::arg("scale") = 1.0,                \
  pybind11::arg("fit") = 0.0, pybind11::arg("support") = 0, pybind11::arg("x") = 0.0,                    \
  pybind11::arg("y") = 0.0, pybind11::arg("yaw") = 0.0, pybind11::arg("seed") = 1

}  // namespace graspsim::python
