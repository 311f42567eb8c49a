#include "core/io/mesh_importer/assimp_reader.h"

#include <new>
#include <stdexcept>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

namespace graspsim::mesh_importer {

namespace {

struct Caps {
  uint64_t max_triangles, max_vertices;
};

void checkCaps(const mesh_wire::FlatMesh& out, const Caps& caps) {
  if (out.triangles.size() / 3 > caps.max_triangles)
    throw std::runtime_error("has more than " + std::to_string(caps.max_triangles) + " triangles (the limit)");
  if (out.xyz.size() / 3 > caps.max_vertices)
    throw std::runtime_error("has more than " + std::to_string(caps.max_vertices) + " vertices (the limit)");
}

void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, const Caps& caps,
             mesh_wire::FlatMesh& out) {
  const aiMatrix4x4 X = parent * node->mTransformation;
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[i]];
    const auto offset = static_cast<int32_t>(out.xyz.size() / 3);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = X * mesh->mVertices[v];
      out.xyz.insert(out.xyz.end(), {double(p.x), double(p.y), double(p.z)});
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      for (int k = 0; k < 3; ++k) out.triangles.push_back(offset + static_cast<int32_t>(face.mIndices[k]));
    }
    checkCaps(out, caps);
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect(scene, node->mChildren[c], X, caps, out);
}

}  // namespace

mesh_wire::FlatMesh readWithAssimp(const std::string& path, uint64_t max_triangles, uint64_t max_vertices) {
  Assimp::Importer importer;
  // Triangulate polygons; keep everything else as written so graspsim's own checks see the real data.
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
    const std::string why = importer.GetErrorString();
    if (why == "std::bad_alloc") throw std::bad_alloc();  // assimp turns exceptions into messages
    throw std::runtime_error("cannot be read: " + why);
  }
  mesh_wire::FlatMesh out;
  collect(scene, scene->mRootNode, aiMatrix4x4(), Caps{max_triangles, max_vertices}, out);
  return out;
}

}  // namespace graspsim::mesh_importer
