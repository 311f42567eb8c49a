// graspsim quality CONTACTS.json: grasp quality of a contact set (docs/quality.md), JSON on stdout.
// The file is read by grasp/quality/contacts_file.h: every problem is reported as "file: field:
// message", exit 2.
#include <iostream>

#include <nlohmann/json.hpp>

#include "grasp/quality/contacts_file.h"
#include "app/commands.h"

namespace graspsim::cli {

Runner addQualityCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "quality",
      "Grasp quality of a contact set (docs/quality.md). CONTACTS.json holds {\"contacts\": [{\"p\": [x,y,z], "
      "\"n\": [x,y,z] (unit, into the object), \"mu\": 0.5}, ...], \"com\": [x,y,z], \"rho\": 0.05, "
      "\"edges\": 8 (optional)}; prints {\"force_closure\", \"epsilon\", \"f\", \"t\", \"volume\", ...} as JSON.");
  auto path = std::make_shared<std::string>();
  cmd->add_option("CONTACTS", *path, "Contact set as JSON (see docs/quality.md)")->required();
  return [path]() {
    const ContactsFile file = readContactsFile(*path);
    const GraspQuality q = evaluateGrasp(file.contacts, file.com, file.options);
    std::cout << graspQualityToJson(q).dump() << "\n";
    return 0;
  };
}

}  // namespace graspsim::cli
