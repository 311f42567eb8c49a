// Checks of a URDF document before urdfdom parses it, so that every error names the file and
// line (urdfdom reports none, and accepts a negative mass or NaN): the robot is one tree of
// uniquely named links and joints whose parent and child links exist, every number is finite,
// every mass > 0, and only joint types graspsim has are used. Used by the URDF import only.
#pragma once

#include <map>
#include <string>

#include <pugixml.hpp>

#include "core/common/error.h"
#include "core/io/xml_element.h"

namespace graspsim {

// The <link> and <joint> elements of a checked document, by name.
struct UrdfElements {
  pugi::xml_node robot;
  std::map<std::string, pugi::xml_node> links, joints;
};

// Records every problem in `diag` as path:line; the returned elements are valid when none was.
UrdfElements checkUrdfDocument(const pugi::xml_document& doc, const std::string& path, const LineIndex& lines,
                               Diagnostics& diag);

}  // namespace graspsim
