// Scenes: load_scene / load_scene_string (the XML format of docs/scene-format.md, through the one
// strict loader, so a bad file raises InputError with the CLI's "file:line: message" lines) and
// what a loaded scene holds, by name.
#include "python/src/bindings.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "python/src/scene.h"

namespace graspsim::python {

namespace {

template <typename Item>
std::vector<std::string> namesOf(const std::vector<Item>& items) {
  std::vector<std::string> names;
  for (const auto& item : items) names.push_back(item.name);
  return names;
}

std::vector<std::string> deviceJointNames(const SceneModel& m, const std::string& device, bool dofs_only) {
  const Device& d = m.devices[m.device(device)];
  std::vector<std::string> names;
  for (int j : dofs_only ? d.dofs : d.joints) names.push_back(m.joints[j].name);
  return names;
}

py::dict bodyInfo(const SceneModel& m, const std::string& name) {
  const Body& b = m.bodies[m.body(name)];
  py::dict info;
  info["name"] = b.name;
  info["kind"] = bodyKindName(b.kind);
  info["mass"] = b.mass.mass;
  info["geometries"] = b.geometries.size();
  info["device"] = b.device >= 0 ? py::object(py::str(m.devices[b.device].name)) : py::object(py::none());
  info["mass_notes"] = b.mass_notes;
  return info;
}

py::dict jointInfo(const SceneModel& m, const std::string& name) {
  const Joint& j = m.joints[m.joint(name)];
  py::dict info;
  info["name"] = j.name;
  info["type"] = jointTypeName(j.type);
  info["lower"] = j.limits.lower;
  info["upper"] = j.limits.upper;
  info["velocity"] = j.limits.velocity;
  info["effort"] = j.limits.effort;
  info["coupled_to"] = j.mimic >= 0 ? py::object(py::str(m.joints[j.mimic].name)) : py::object(py::none());
  return info;
}

}  // namespace

void bindScene(py::module_& m) {
  py::class_<Scene>(m, "Scene", "An immutable, validated scene; any number of Simulators share one.")
      .def_property_readonly("name", [](const Scene& s) { return s.model->name; })
      .def_property_readonly("source", [](const Scene& s) { return s.model->source; })
      .def_property_readonly("gravity", [](const Scene& s) { return Vec3(s.model->gravity); }, "[m/s^2] in the world")
      .def_property_readonly("total_mass", [](const Scene& s) { return s.model->totalMass(); }, "[kg]")
      .def_property_readonly("bodies", [](const Scene& s) { return namesOf(s.model->bodies); })
      .def_property_readonly("joints", [](const Scene& s) { return namesOf(s.model->joints); })
      .def_property_readonly("frames", [](const Scene& s) { return namesOf(s.model->frames); })
      .def_property_readonly("devices", [](const Scene& s) { return namesOf(s.model->devices); })
      .def_property_readonly("sensors", [](const Scene& s) { return namesOf(s.model->sensors); })
      .def("body", [](const Scene& s, const std::string& name) { return bodyInfo(*s.model, name); }, py::arg("name"),
           "kind, mass [kg], geometries, device and mass notes of a body (InputError for an unknown name)")
      .def("joint", [](const Scene& s, const std::string& name) { return jointInfo(*s.model, name); }, py::arg("name"),
           "type, limits [rad | m], velocity [rad/s | m/s], effort [N m | N] and coupling of a joint")
      .def("device_joints", [](const Scene& s, const std::string& d) { return deviceJointNames(*s.model, d, false); },
           py::arg("device"), "All joints of a device, coupled ones included")
      .def("device_dofs", [](const Scene& s, const std::string& d) { return deviceJointNames(*s.model, d, true); },
           py::arg("device"), "The independent (actuated) joints of a device")
      .def("__repr__", [](const Scene& s) {
        return "<graspsim.Scene '" + s.model->name + "': " + std::to_string(s.model->bodies.size()) + " bodies, " +
               std::to_string(s.model->joints.size()) + " joints>";
      });

  m.def("load_scene", [](const std::string& path, const std::vector<std::string>& allow) {
          return Scene{loadScene(path, sceneLoadOptions(allow))};
        },
        py::arg("path"), py::arg("allow_paths") = std::vector<std::string>{},
        "Load and validate a scene file (docs/scene-format.md). Raises InputError with every problem as "
        "'file:line: message', as `graspsim validate` prints them. allow_paths: directories the scene may "
        "also include from, besides its own and the assets (--allow-path).");
  m.def("load_scene_string", [](const std::string& xml, const std::string& name, const std::string& base_dir,
                               const std::vector<std::string>& allow) {
          return Scene{loadSceneString(xml, name, base_dir, sceneLoadOptions(allow))};
        },
        py::arg("xml"), py::arg("name") = "<string>", py::arg("base_dir") = ".",
        py::arg("allow_paths") = std::vector<std::string>{},
        "Load a scene from XML text; `name` stands for the file in messages, relative paths resolve against base_dir.");
}

}  // namespace graspsim::python
