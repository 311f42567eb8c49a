#include "core/io/mesh_wire.h"

#include <cerrno>
#include <unistd.h>

namespace graspsim::mesh_wire {

namespace {

bool writeAll(int fd, const void* data, size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t k = ::write(fd, p, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= static_cast<size_t>(k);
  }
  return true;
}

bool writeFlat(int fd, const FlatMesh& mesh) {
  return writeAll(fd, mesh.xyz.data(), mesh.xyz.size() * sizeof(double)) &&
         writeAll(fd, mesh.triangles.data(), mesh.triangles.size() * sizeof(int32_t));
}

}  // namespace

bool writeMesh(int fd, const Imported& mesh) {
  Header h;
  h.status = static_cast<uint32_t>(Status::Mesh);
  h.vertices = mesh.surface.xyz.size() / 3;
  h.triangles = mesh.surface.triangles.size() / 3;
  h.mass_vertices = mesh.mass_solid.xyz.size() / 3;
  h.mass_triangles = mesh.mass_solid.triangles.size() / 3;
  return writeAll(fd, &h, sizeof h) && writeAll(fd, &mesh.repair, sizeof mesh.repair) && writeFlat(fd, mesh.surface) &&
         writeFlat(fd, mesh.mass_solid);
}

bool writeError(int fd, const std::string& message) {
  Header h;
  h.status = static_cast<uint32_t>(Status::Error);
  h.message_bytes = static_cast<uint32_t>(message.size());
  return writeAll(fd, &h, sizeof h) && writeAll(fd, message.data(), message.size());
}

}  // namespace graspsim::mesh_wire
