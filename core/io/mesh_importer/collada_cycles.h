// Collada nodes may instance other nodes (<instance_node url="#id">); assimp follows them by
// recursion without noticing a cycle, so a node that instances itself, directly or through
// others, overflows its stack. This finds such a cycle before assimp sees the file.
#pragma once

#include <string>

namespace graspsim::mesh_importer {

// The id of a node on an instance_node cycle, or "" when there is none (or the file is not XML
// that pugixml can read: assimp then reports it).
std::string findInstanceCycle(const std::string& path);

}  // namespace graspsim::mesh_importer
