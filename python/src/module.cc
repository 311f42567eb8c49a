// PYBIND11_MODULE for graspsim._graspsim: the areas' bindings and the asset directory.
#include "python/src/bindings.h"

namespace graspsim::python {

namespace {
std::string& assetDirStorage() {
  static std::string dir = GRASPSIM_ASSET_DIR;
  return dir;
}
}  // namespace

const std::string& assetDir() { return assetDirStorage(); }
void setAssetDir(const std::string& dir) { assetDirStorage() = dir; }

SceneLoadOptions sceneLoadOptions(const std::vector<std::string>& allowed) {
  return sceneLoadOptionsAllowing(assetDir(), allowed);
}

}  // namespace graspsim::python

PYBIND11_MODULE(_graspsim, m) {
  using namespace graspsim::python;
  m.doc() = "graspsim: plan and test grasps of a Schunk SDH in simulation (docs/python.md)";
  m.attr("__version__") = GRASPSIM_VERSION;
  m.attr("BUILD_ASSET_DIR") = GRASPSIM_ASSET_DIR;
  m.def("asset_dir", &assetDir, "The asset directory scenes, objects and trials read from.");
  m.def("set_asset_dir", &setAssetDir, py::arg("path"), "Use another asset directory (graspsim/__init__.py sets it).");
  bindErrors(m);
  bindScene(m);
  bindSimulator(m);
  bindPlanning(m);
  bindTrial(m);
  bindQuality(m);
  bindResults(m);
}
