// URDF import (docs/export-import.md): a robot description in ROS's URDF becomes graspsim scene XML, which
// the scene reader then reads like any other file. Scenes <include> a .urdf directly
// (core/io/scene_xml.cc converts it on the fly); `graspsim import` writes the converted file.
// urdfdom (Debian's liburdfdom-dev) parses the robot; a pugixml pass before it (urdf_check.h)
// names file and line for every error, which urdfdom does not.
#pragma once

#include <string>

namespace graspsim {

// `text` is the URDF read from `path` (named in messages). Relative mesh paths stay relative to
// the URDF's directory, unless `relocate_to` names another directory the result will be read
// from: then they are rewritten relative to that one. Throws InputError naming path:line.
std::string urdfToSceneXml(const std::string& text, const std::string& path, const std::string& relocate_to = "");

// True for a file name ending in ".urdf" (any case): what <include> converts.
bool isUrdfPath(const std::string& path);

}  // namespace graspsim
