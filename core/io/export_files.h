// A model written for another program (MJCF for MuJoCo, URDF): its main file and the mesh files
// it names by relative paths, written side by side. Shared by every exporter.
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace graspsim {

struct ExportFile {
  std::string name;   // file name, relative to the main file's directory
  std::string bytes;  // its contents
};

// Numbers separated by spaces, each with the 17 significant digits that read back as the same
// double, in the classic locale, and -0 written as 0: how writers of XML formats give numbers.
std::string exactNumbers(std::initializer_list<double> values);

// Binary STL (little-endian floats, normals left 0 for the reader to compute) of a mesh.
std::string binaryStl(const TriMesh& mesh);

// Writes `text` to `path` and every file of `beside` into path's directory (each atomically).
// Throws InputError naming the file that cannot be written.
void writeExportFiles(const std::string& path, const std::string& text, const std::vector<ExportFile>& beside);

}  // namespace graspsim
