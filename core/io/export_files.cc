#include "core/io/export_files.h"

#include <cstdint>
#include <filesystem>
#include <locale>
#include <sstream>

#include "core/common/error.h"
#include "core/io/durable_files.h"

namespace graspsim {

std::string exactNumbers(std::initializer_list<double> values) {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.precision(17);
  bool first = true;
  for (double v : values) {
    s << (first ? "" : " ") << (v == 0 ? 0.0 : v);
    first = false;
  }
  return s.str();
}

std::string binaryStl(const TriMesh& mesh) {
  std::string out(80, '\0');
  auto put = [&](const void* p, size_t n) { out.append(static_cast<const char*>(p), n); };
  const auto count = static_cast<std::uint32_t>(mesh.triangles.size());
  put(&count, 4);
  for (const auto& t : mesh.triangles) {
    float f[12] = {0, 0, 0};
    for (int v = 0; v < 3; ++v)
      for (int c = 0; c < 3; ++c) f[3 + 3 * v + c] = static_cast<float>(mesh.vertices[t[v]][c]);
    put(f, sizeof f);
    const std::uint16_t attribute = 0;
    put(&attribute, 2);
  }
  return out;
}

void writeExportFiles(const std::string& path, const std::string& text, const std::vector<ExportFile>& beside) {
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  auto write = [](const std::string& file, const std::string& bytes) {
    try {
      writeFileAtomically(file, bytes);
    } catch (const std::exception& e) {
      throw InputError(SourceLoc{file, 0}, std::string("cannot write the export: ") + e.what());
    }
  };
  for (const ExportFile& f : beside) write((dir / f.name).string(), f.bytes);
  write(path, text);
}

}  // namespace graspsim
