#include "render/gpu_mesh_cache.h"

#include <vector>

#include "core/common/error.h"

namespace graspsim::render {

GpuMeshCache::~GpuMeshCache() {
  for (auto& [key, entry] : entries_) release(entry.gpu);
}

void GpuMeshCache::release(GpuMesh& gpu) {
  glDeleteVertexArrays(1, &gpu.vao);
  glDeleteBuffers(1, &gpu.vertex_buffer);
  glDeleteBuffers(1, &gpu.index_buffer);
  gpu = GpuMesh{};
}

const GpuMesh& GpuMeshCache::get(const std::shared_ptr<const RenderMesh>& mesh) {
  GRASPSIM_CHECK(mesh != nullptr, "drawable without a mesh");
  auto it = entries_.find(mesh.get());
  if (it != entries_.end()) {
    if (it->second.mesh.lock() == mesh) return it->second.gpu;
    release(it->second.gpu);  // a dead mesh's address reused by a new one
    entries_.erase(it);
  }
  GRASPSIM_CHECK(mesh->positions.size() == mesh->normals.size(), "mesh positions and normals differ in count");
  // Interleaved position + normal, 6 floats a vertex.
  std::vector<float> interleaved;
  interleaved.reserve(mesh->positions.size() * 6);
  for (size_t i = 0; i < mesh->positions.size(); ++i) {
    const auto &p = mesh->positions[i], &n = mesh->normals[i];
    interleaved.insert(interleaved.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
  }
  Entry entry;
  entry.mesh = mesh;
  GpuMesh& gpu = entry.gpu;
  glGenVertexArrays(1, &gpu.vao);
  glBindVertexArray(gpu.vao);
  glGenBuffers(1, &gpu.vertex_buffer);
  glBindBuffer(GL_ARRAY_BUFFER, gpu.vertex_buffer);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)), interleaved.data(),
               GL_STATIC_DRAW);
  glGenBuffers(1, &gpu.index_buffer);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.index_buffer);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh->indices.size() * sizeof(std::uint32_t)),
               mesh->indices.data(), GL_STATIC_DRAW);
  const GLsizei stride = 6 * sizeof(float);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(3 * sizeof(float)));
  glBindVertexArray(0);
  gpu.index_count = static_cast<GLsizei>(mesh->indices.size());
  gl::checkError("uploading a mesh");
  return entries_.emplace(mesh.get(), std::move(entry)).first->second.gpu;
}

void GpuMeshCache::purgeExpired() {
  for (auto it = entries_.begin(); it != entries_.end();) {
    if (it->second.mesh.expired()) {
      release(it->second.gpu);
      it = entries_.erase(it);
    } else {
      ++it;
    }
  }
}

}  // namespace graspsim::render
