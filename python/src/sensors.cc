// Sensors of a Simulator as numpy arrays. Tactile pressures are read-only views of the simulator's
// own buffers (no copy: the array shows each step's new frame, as a live sensor would; copy() it
// to keep a frame). Camera images are rendered on demand (OSMesa) and handed over without a copy.
#include <memory>
#include <utility>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "python/src/bindings.h"
#include "python/src/simulator.h"
#include "render/render_scene.h"

namespace graspsim::python {

namespace {

const TactileArray& tactileArray(const PySimulator& s, const std::string& name) {
  const TactileArray* a = s.tactile().find(name);
  if (!a) throw InputError(SourceLoc{"sensor", 0}, "no tactile sensor named '" + name + "' in scene '" + s.model().name + "'");
  return *a;
}

// A read-only (rows, cols) float32 view of the array's pressure buffer [Pa]; `owner` keeps the
// simulator (and so the buffer, which never moves) alive while the view lives.
py::array_t<float> pressureView(const TactileArray& a, py::handle owner) {
  const TactileFrame& f = a.frame();
  const std::vector<py::ssize_t> shape{f.rows, f.cols};
  const std::vector<py::ssize_t> strides{static_cast<py::ssize_t>(f.cols * sizeof(float)), sizeof(float)};
  py::array_t<float> view(shape, strides, f.pressure.data(), owner);
  py::detail::array_proxy(view.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return view;
}

py::dict tactileSummary(const TactileArray& a) {
  const TactileFrame& f = a.frame();
  py::dict d;
  d["total_force"] = f.total_force;
  d["active_cells"] = f.active_cells;
  d["centroid"] = Vec3(f.centroid_W);
  d["normal"] = Vec3(f.normal_W);
  d["time"] = f.time;
  d["cell_area"] = a.cellArea();
  return d;
}

// Moves an image's pixels into a numpy array of element type T and the given shape, no copy.
template <typename T, typename Pixel>
py::array_t<T> adopt(std::vector<Pixel>&& data, std::vector<py::ssize_t> shape) {
  static_assert(sizeof(Pixel) % sizeof(T) == 0, "a pixel is a whole number of elements");
  auto* owned = new std::vector<Pixel>(std::move(data));
  py::capsule free_when_done(owned, [](void* p) { delete static_cast<std::vector<Pixel>*>(p); });
  return py::array_t<T>(shape, reinterpret_cast<const T*>(owned->data()), free_when_done);
}

py::tuple cameraImages(PySimulator& s, const std::string& camera, int width, int height) {
  render::RenderedImages images = s.render(camera, width, height);
  const py::ssize_t w = images.rgb.width, h = images.rgb.height;
  return py::make_tuple(adopt<std::uint8_t>(std::move(images.rgb.data), {h, w, 3}),
                        adopt<float>(std::move(images.depth.data), {h, w}));
}

}  // namespace

render::RenderedImages PySimulator::render(const std::string& camera, int width, int height) {
  if (!renderer_) renderer_ = std::make_unique<render::Renderer>();
  const render::CameraView view = render::cameraViewFromSensor(*model_, sim_.state(), camera, width, height);
  return renderer_->render(render::makeRenderScene(*model_, sim_.state()), view);
}

void bindSensors(py::class_<PySimulator>& sim) {
  sim.def_property_readonly("tactile_sensors", [](const PySimulator& s) {
       std::vector<std::string> names;
       for (const TactileArray& a : s.tactile().arrays()) names.push_back(s.model().sensors[a.sensor()].name);
       return names;
     }, "Names of the scene's tactile arrays");
  sim.def("tactile", [](py::object self, const std::string& name) {
       return pressureView(tactileArray(self.cast<const PySimulator&>(), name), self);
     },
     py::arg("sensor"), "Pressure [Pa] of a tactile array as a read-only (rows, cols) float32 view: no copy, it "
                        "follows the simulation (row i along the pad's x)");
  sim.def("tactile_summary", [](const PySimulator& s, const std::string& name) { return tactileSummary(tactileArray(s, name)); },
          py::arg("sensor"), "total_force [N], active_cells, centroid and normal in the world, time [s] of the frame");
  sim.def("camera_image", &cameraImages, py::arg("camera") = "overhead", py::arg("width") = 0, py::arg("height") = 0,
          "(rgb (h, w, 3) uint8, depth (h, w) float32 camera z [m], inf where nothing is seen) of a camera sensor "
          "now; width/height 0: the sensor's own");
}

}  // namespace graspsim::python
