// RenderMeshes uploaded to GL buffers, once per mesh, for as long as the mesh lives. Internal to
// the renderer; needs its context current.
#pragma once

#include <memory>
#include <unordered_map>

#include "render/gl_api.h"
#include "render/render_mesh.h"

namespace graspsim::render {

struct GpuMesh {
  GLuint vao = 0, vertex_buffer = 0, index_buffer = 0;
  GLsizei index_count = 0;
};

class GpuMeshCache {
 public:
  GpuMeshCache() = default;
  ~GpuMeshCache();  // the owning context must be current
  GpuMeshCache(const GpuMeshCache&) = delete;
  GpuMeshCache& operator=(const GpuMeshCache&) = delete;

  // The uploaded copy of `mesh`, uploading it on first use.
  const GpuMesh& get(const std::shared_ptr<const RenderMesh>& mesh);
  // Frees the buffers of meshes nobody holds any more (call once per frame).
  void purgeExpired();
  size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    // Weak, so the cache never keeps a model's meshes alive; also tells a freed mesh from a new one
    // that happens to reuse its address.
    std::weak_ptr<const RenderMesh> mesh;
    GpuMesh gpu;
  };
  static void release(GpuMesh& gpu);
  std::unordered_map<const RenderMesh*, Entry> entries_;
};

}  // namespace graspsim::render
