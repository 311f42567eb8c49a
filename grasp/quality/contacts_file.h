// The contact set file of `graspsim quality` (docs/quality.md): contacts, the centre of mass, the
// torque scale and the friction cone edges. This is its one definition, read and written here.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "grasp/quality/wrench_space.h"

namespace graspsim {

struct ContactsFile {
  std::vector<GraspContact> contacts;  // may be empty
  Vec3 com = Vec3::Zero();             // [m] centre of mass, in the contacts' frame
  QualityOptions options;              // rho [m] (required, > 0), edges (optional, 3..64)
};

// JSON (or YAML as .yaml/.yml). Checked strictly, and every problem is reported at once: one
// InputError whose lines read "file: field: message".
ContactsFile readContactsFile(const std::string& path);
ContactsFile contactsFromJson(const nlohmann::json& j, const std::string& where);
nlohmann::json contactsToJson(const ContactsFile& file);
// What `graspsim quality` prints for a contact set's quality (docs/quality.md), in that order.
nlohmann::ordered_json graspQualityToJson(const GraspQuality& quality);

}  // namespace graspsim
