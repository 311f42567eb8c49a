#include "core/io/mesh_import.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <map>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

namespace graspsim {

namespace fs = std::filesystem;

namespace {
const std::array<const char*, 5> kAllowed = {".stl", ".obj", ".ply", ".off", ".dae"};

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, TriMesh& out) {
  const aiMatrix4x4 X = parent * node->mTransformation;
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[i]];
    const int offset = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = X * mesh->mVertices[v];
      out.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      out.triangles.push_back({offset + static_cast<int>(face.mIndices[0]), offset + static_cast<int>(face.mIndices[1]),
                               offset + static_cast<int>(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect(scene, node->mChildren[c], X, out);
}

// Merge vertices with bit-identical coordinates; keeps first-seen order.
void weldIdenticalVertices(TriMesh& mesh) {
  std::map<std::array<double, 3>, int> index;
  std::vector<int> remap(mesh.vertices.size());
  std::vector<Vec3> unique;
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3& v = mesh.vertices[i];
    auto [it, fresh] = index.emplace(std::array<double, 3>{v.x(), v.y(), v.z()}, static_cast<int>(unique.size()));
    if (fresh) unique.push_back(v);
    remap[i] = it->second;
  }
  for (auto& t : mesh.triangles)
    for (int& k : t) k = (k >= 0 && k < static_cast<int>(remap.size())) ? remap[k] : k;
  mesh.vertices = std::move(unique);
}
}  // namespace

bool isAllowedMeshExtension(const std::string& path) {
  const std::string ext = lowerExtension(path);
  return std::find(kAllowed.begin(), kAllowed.end(), ext) != kAllowed.end();
}

std::string allowedMeshExtensions() {
  std::string s;
  for (const char* e : kAllowed) s += (s.empty() ? "" : ", ") + std::string(e);
  return s;
}

TriMesh importMesh(const std::string& path, const SourceLoc& where, const MeshImportLimits& limits) {
  auto fail = [&](const std::string& what) -> TriMesh { throw InputError(where, "mesh '" + path + "': " + what); };
  if (!isAllowedMeshExtension(path))
    return fail("unsupported format '" + lowerExtension(path) + "' (allowed: " + allowedMeshExtensions() + ")");
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return fail("no such file");
  const auto size = fs::file_size(path, ec);
  if (ec) return fail("cannot read file size");
  if (size == 0) return fail("file is empty");
  if (size > limits.max_file_bytes) return fail("file is larger than " + std::to_string(limits.max_file_bytes >> 20) + " MiB");

  Assimp::Importer importer;
  // Triangulate polygons; keep everything else as written so our own checks see the real data.
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    return fail(std::string("cannot be read: ") + importer.GetErrorString());
  TriMesh mesh;
  collect(scene, scene->mRootNode, aiMatrix4x4(), mesh);
  if (mesh.triangles.size() > limits.max_triangles)
    return fail("has " + std::to_string(mesh.triangles.size()) + " triangles, more than the limit " +
                std::to_string(limits.max_triangles));
  if (auto defect = findMeshDefect(mesh); !defect.empty()) return fail(defect);
  weldIdenticalVertices(mesh);
  return mesh;
}

}  // namespace graspsim
