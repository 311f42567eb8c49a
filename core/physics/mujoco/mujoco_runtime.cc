#include "core/physics/mujoco/mujoco_runtime.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>

namespace graspsim {

namespace {

thread_local int error_scopes = 0;  // MujocoErrorScopes alive on this thread

// MuJoCo exits the process when this returns, so inside a scope it throws instead.
void onMujocoError(const char* msg) {
  if (error_scopes > 0) throw MujocoFailure(std::string("MuJoCo error: ") + msg);
  std::fprintf(stderr, "mujoco: error: %s\n", msg);
  std::abort();
}

void onMujocoWarning(const char* msg) { std::fprintf(stderr, "mujoco: %s\n", msg); }

void installHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = &onMujocoError;
    mju_user_warning = &onMujocoWarning;
  });
}

struct VfsDeleter {
  void operator()(mjVFS* vfs) const {
    mj_deleteVFS(vfs);
    delete vfs;
  }
};

void addFile(mjVFS& vfs, const std::string& name, const std::string& bytes) {
  if (mj_makeEmptyFileVFS(&vfs, name.c_str(), static_cast<int>(bytes.size())) != 0)
    throw MujocoFailure("MuJoCo's virtual file system refused '" + name + "' (full or repeated)");
  std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, name.c_str())], bytes.data(), bytes.size());
}

}  // namespace

MujocoErrorScope::MujocoErrorScope() {
  installHandlers();
  ++error_scopes;
}
MujocoErrorScope::~MujocoErrorScope() { --error_scopes; }

MjModelPtr loadMujocoModel(const Mjcf& mjcf, const SceneModel& model) {
  static std::mutex load_mutex;
  const std::lock_guard<std::mutex> lock(load_mutex);
  const MujocoErrorScope errors;
  const SourceLoc where{model.source.empty() ? "<scene>" : model.source, 0};
  if (mjcf.meshes.size() + 1 > mjMAXVFS)
    throw InputError(where, "the MuJoCo engine takes at most " + std::to_string(mjMAXVFS - 1) + " mesh geometries");
  const std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  char error[2000] = "";
  mjModel* m = nullptr;
  try {
    addFile(*vfs, "scene.xml", mjcf.xml);
    for (const MjcfFile& f : mjcf.meshes) addFile(*vfs, f.name, f.bytes);
    m = mj_loadXML("scene.xml", vfs.get(), error, sizeof error);
  } catch (const MujocoFailure& e) {
    throw InputError(where, explainMjNames(model, e.what()));
  }
  if (!m) throw InputError(where, "MuJoCo cannot compile the scene: " + explainMjNames(model, error));
  return MjModelPtr(m);
}

}  // namespace graspsim
