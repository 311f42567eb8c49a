// Process-wide MuJoCo housekeeping shared by every engine instance: the error and warning handlers
// (MuJoCo has one of each per process, mju_user_error / mju_user_warning) and loading a model from
// MJCF held in memory. Everything else MuJoCo does is per mjModel/mjData, so engines in different
// threads need no lock while stepping.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <stdexcept>

#include "core/physics/mjcf_writer.h"

namespace graspsim {

// MuJoCo reported an error (mju_error) while a MujocoErrorScope was alive on the thread.
class MujocoFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// While one is alive on a thread, MuJoCo errors on that thread throw MujocoFailure (through
// MuJoCo's C frames, which Debian's library builds with unwind tables) instead of ending the
// process. Outside one, an error prints "mujoco: ..." and aborts, as MuJoCo itself would exit.
// Warnings always print "mujoco: ..." to stderr (never MuJoCo's MUJOCO_LOG.TXT in the working
// directory). Constructing one installs the handlers on first use.
class MujocoErrorScope {
 public:
  MujocoErrorScope();
  ~MujocoErrorScope();
  MujocoErrorScope(const MujocoErrorScope&) = delete;
  MujocoErrorScope& operator=(const MujocoErrorScope&) = delete;
};

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

// Compiles `mjcf` (model and mesh files, through a virtual file system) into an mjModel. A model
// MuJoCo rejects is an InputError with MuJoCo's message, its names explained (explainMjNames).
// Serialised by a process-wide lock: MuJoCo 2.2's XML loader keeps the last model process-wide.
MjModelPtr loadMujocoModel(const Mjcf& mjcf, const SceneModel& model);

}  // namespace graspsim
