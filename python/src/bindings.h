// The graspsim Python module (docs/python.md), one file per area; each adds its part to the module.
// The module sits on top of the libraries like app/: it may use everything, nothing includes it.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

#include "core/io/scene_xml.h"

namespace graspsim::python {

namespace py = pybind11;

void bindErrors(py::module_& m);      // errors.cc: InputError, SimulationError
void bindScene(py::module_& m);       // scene.cc: load_scene, Scene
void bindSimulator(py::module_& m);   // simulator.cc: Simulator, state, contacts (sensors.cc: its sensors)
void bindPlanning(py::module_& m);    // planning.cc: plan
void bindTrial(py::module_& m);       // trial.cc: run_trial
void bindQuality(py::module_& m);     // quality.cc: grasp_quality
void bindResults(py::module_& m);     // results.cc: campaign results

// The asset directory the module uses (set once by graspsim/__init__.py; the build's by default).
const std::string& assetDir();
void setAssetDir(const std::string& dir);
// Scene loads from Python may read the scene's own directory, the assets and `allowed`.
SceneLoadOptions sceneLoadOptions(const std::vector<std::string>& allowed);

// nlohmann JSON <-> Python objects (dict, list, str, float, int, bool, None), for results, plans
// and contact sets: the library's one JSON writer/reader of each stays the definition.
py::object toPython(const nlohmann::json& j);
py::object toPython(const nlohmann::ordered_json& j);
nlohmann::json fromPython(const py::handle& o);

}  // namespace graspsim::python
