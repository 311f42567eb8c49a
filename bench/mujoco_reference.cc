// The MuJoCo reference of the grasp scene (bench/bench_hand.h): the compiled SceneModel written
// as MJCF by graspsim's one MJCF writer, as `graspsim export --mjcf` writes it
// (core/physics/mjcf_writer.h: the mujoco engine's model, the kinematic palm a mocap body), loaded
// from disk with mj_loadXML and stepped with the same dt, gravity, iterations and PD controller.
// Built only when CMake finds MuJoCo (GRASPSIM_HAVE_MUJOCO); otherwise the reference rows are skipped.
#include <stdexcept>

#include "bench/bench_hand.h"
#include "core/physics/articulation.h"
#include "core/physics/mjcf_writer.h"

#ifdef GRASPSIM_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#endif

namespace graspsim::bench {

#ifdef GRASPSIM_HAVE_MUJOCO
namespace {

class MujocoSide : public GraspSide {
 public:
  MujocoSide(const GraspScene& scene, const std::string& path) : scene_(scene), pd_(scene.controller()), state_(scene.initial) {
    char error[1000] = "";
    model_ = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
    if (!model_) throw std::runtime_error("MuJoCo cannot load " + path + ": " + error);
    data_ = mj_makeData(model_);
    for (const JointAttachment& a : describeArticulation(*scene.model).joints) {
      const int id = mj_name2id(model_, mjOBJ_JOINT, mjJointName(a.joint).c_str());
      joints_.push_back({a.joint, model_->jnt_qposadr[id], model_->jnt_dofadr[id]});
      data_->qpos[joints_.back().qpos] = scene.initial.q[a.joint];
    }
    object_ = mj_name2id(model_, mjOBJ_BODY, mjBodyName(scene.object).c_str());
    table_ = mj_name2id(model_, mjOBJ_BODY, mjBodyName(scene.table).c_str());
    tau_ = VecX::Zero(scene.model->joints.size());
    mj_forward(model_, data_);
  }
  ~MujocoSide() override {
    mj_deleteData(data_);
    mj_deleteModel(model_);
  }
  void step() override {
    readJoints();
    scene_.setReferences(pd_, data_->time);
    tau_.setZero();
    pd_.computeEfforts(state_, tau_);
    for (const J& j : joints_) data_->qfrc_applied[j.dof] = tau_[j.joint];
    mj_step(model_, data_);
  }
  GraspEnd end() const override {
    GraspEnd e;
    e.q = state_.q;
    for (const J& j : joints_) e.q[j.joint] = data_->qpos[j.qpos];  // after the last step
    for (int i = 0; i < data_->ncon; ++i) {
      const int b1 = model_->geom_bodyid[data_->contact[i].geom1], b2 = model_->geom_bodyid[data_->contact[i].geom2];
      const int other = b1 == object_ ? b2 : b2 == object_ ? b1 : table_;
      e.hand_contacts += other != table_;
    }
    e.object_com = Vec3(data_->xipos[3 * object_], data_->xipos[3 * object_ + 1], data_->xipos[3 * object_ + 2]);
    return e;
  }

 private:
  struct J {
    int joint, qpos, dof;
  };
  void readJoints() {
    for (const J& j : joints_) {
      state_.q[j.joint] = data_->qpos[j.qpos];
      state_.qd[j.joint] = data_->qvel[j.dof];
    }
  }
  const GraspScene& scene_;
  PdController pd_;
  SimState state_;
  VecX tau_;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  std::vector<J> joints_;
  int object_ = -1, table_ = -1;
};

}  // namespace

bool writeMujocoScene(const GraspScene& scene, const std::string& path, std::string&) {
  writeMjcfFiles(exportMjcf(*scene.model, scene.config), path);
  return true;
}
std::unique_ptr<GraspSide> makeMujocoSide(const GraspScene& scene, const std::string& path) {
  return std::make_unique<MujocoSide>(scene, path);
}
std::string mujocoVersion() { return mj_versionString(); }

#else

bool writeMujocoScene(const GraspScene&, const std::string&, std::string& why) {
  why = "MuJoCo not found: reference row skipped";
  return false;
}
std::unique_ptr<GraspSide> makeMujocoSide(const GraspScene&, const std::string&) { return nullptr; }
std::string mujocoVersion() { return ""; }

#endif

}  // namespace graspsim::bench
