// grasp_quality: force closure, epsilon, f, t and volume of a contact set (docs/quality.md), read
// by the one contact-set reader from the dict (or file) `graspsim quality` takes, answered as that
// command prints it.
#include <pybind11/stl.h>

#include "grasp/quality/contacts_file.h"
#include "python/src/bindings.h"

namespace graspsim::python {

namespace {

py::object qualityOf(const ContactsFile& file) {
  return toPython(graspQualityToJson(evaluateGrasp(file.contacts, file.com, file.options)));
}

}  // namespace

void bindQuality(py::module_& m) {
  m.def("grasp_quality", [](const py::dict& contacts) { return qualityOf(contactsFromJson(fromPython(contacts), "contacts")); },
        py::arg("contacts"),
        "Quality of a contact set given as {'contacts': [{'p': [x,y,z], 'n': [x,y,z] (into the object), 'mu': 0.5}, "
        "...], 'com': [x,y,z], 'rho': 0.05, 'edges': 8}: a dict with force_closure, epsilon, f, t, volume, wrenches, "
        "rank, note. InputError names the field of a bad value.");
  m.def("grasp_quality_file", [](const std::string& path) { return qualityOf(readContactsFile(path)); }, py::arg("path"),
        "The same for a contacts file (JSON or YAML), as `graspsim quality FILE`.");
}

}  // namespace graspsim::python
