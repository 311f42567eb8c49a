// The MuJoCo reference of the grasp scene (bench/bench_hand.h): the compiled SceneModel written
// as MJCF by graspsim's one MJCF writer, as `graspsim export --mjcf` writes it
// (core/physics/mjcf_writer.h: the mujoco engine's model, the kinematic palm a mocap body), loaded
// from disk with mj_loadXML and stepped with the same dt, gravity, iterations and PD controller.
// The close-lift-hold scene (GraspScene::loadLift) is written as the engine's own model instead,
// its palm a free heavy body that this side drives (writeMujocoLiftScene), or read from the export
// with the palm a mocap body moved through mocap_pos (to show that such a palm cannot lift).
// Built only when CMake finds MuJoCo (GRASPSIM_HAVE_MUJOCO); otherwise the reference rows are skipped.
#include <algorithm>
#include <stdexcept>

#include "bench/bench_hand.h"
#include "core/common/math.h"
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
    if (scene.palm >= 0) {
      palm_body_ = mj_name2id(model_, mjOBJ_BODY, mjBodyName(scene.palm).c_str());
      const int id = mj_name2id(model_, mjOBJ_JOINT, ("f" + std::to_string(scene.palm)).c_str());
      if (id >= 0) palm_ = {scene.palm, model_->jnt_qposadr[id], model_->jnt_dofadr[id]};
      else if ((palm_mocap_ = palm_body_ < 0 ? -1 : model_->body_mocapid[palm_body_]) < 0)
        throw std::runtime_error("the MJCF " + path + " has neither a free joint nor a mocap body for the palm");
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
    if (palm_mocap_ >= 0) movePalmMocap();
    if (palm_.joint < 0) {
      mj_step(model_, data_);
      return;
    }
    mj_step1(model_, data_);  // positions, velocities, the mass matrix and qfrc_bias for drivePalm
    drivePalm();
    mj_step2(model_, data_);  // mj_step1 + mj_step2 is mj_step with the Euler integrator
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
    if (palm_body_ >= 0) e.palm_origin = Vec3(data_->xpos[3 * palm_body_], data_->xpos[3 * palm_body_ + 1], data_->xpos[3 * palm_body_ + 2]);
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
  // The palm's free joint follows the scene's lift as a MuJoCo user would drive a heavy body: a
  // stiff, critically damped PD (50 Hz per degree of freedom, scaled by the mass matrix's diagonal)
  // towards the pose and velocity at the end of the step, plus qfrc_bias (gravity and Coriolis of
  // the palm and everything on it), through qfrc_applied. Free joint: position and world linear
  // velocity, quaternion and body-frame angular velocity.
  void drivePalm() {
    constexpr double w = 2 * kPi * 50;  // [rad/s]
    const double t = data_->time + model_->opt.timestep;
    const Pose X_ref = scene_.palmPose(t);
    const double* q = data_->qpos + palm_.qpos;
    const double* v = data_->qvel + palm_.dof;
    const Eigen::Quaterniond quat(q[3], q[4], q[5], q[6]);
    const Eigen::AngleAxisd err(quat.toRotationMatrix().transpose() * X_ref.linear());  // in the body frame
    const Vec3 e_lin = X_ref.translation() - Vec3(q[0], q[1], q[2]), e_ang = err.angle() * err.axis();
    const Vec3 ed_lin = scene_.palmVelocity(t) - Vec3(v[0], v[1], v[2]), ed_ang = -Vec3(v[3], v[4], v[5]);
    for (int i = 0; i < 6; ++i) {
      const int d = palm_.dof + i;
      const double e = i < 3 ? e_lin[i] : e_ang[i - 3], ed = i < 3 ? ed_lin[i] : ed_ang[i - 3];
      data_->qfrc_applied[d] = data_->qfrc_bias[d] + data_->qM[model_->dof_Madr[d]] * (w * w * e + 2 * w * ed);
    }
  }

  // `graspsim export --mjcf`'s palm, a mocap body: placed where the lift has it at the step's end.
  void movePalmMocap() {
    const Pose X = scene_.palmPose(data_->time + model_->opt.timestep);
    const Eigen::Quaterniond quat(X.linear());
    for (int i = 0; i < 3; ++i) data_->mocap_pos[3 * palm_mocap_ + i] = X.translation()[i];
    const double wxyz[4] = {quat.w(), quat.x(), quat.y(), quat.z()};
    std::copy(wxyz, wxyz + 4, data_->mocap_quat + 4 * palm_mocap_);
  }

  const GraspScene& scene_;
  PdController pd_;
  SimState state_;
  VecX tau_;
  J palm_{-1, -1, -1};  // the palm's free joint (its graspsim body as `joint`), when it is driven
  int palm_body_ = -1;
  int palm_mocap_ = -1;  // the palm's mocap index, when it is a mocap body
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
bool writeMujocoLiftScene(const GraspScene& scene, const std::string& path, std::string&) {
  writeMjcfFiles(writeMjcf(*scene.model, scene.config, planMujocoLayout(*scene.model, scene.config), MjcfTarget::Engine), path);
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
bool writeMujocoLiftScene(const GraspScene& scene, const std::string& path, std::string& why) {
  return writeMujocoScene(scene, path, why);
}
std::unique_ptr<GraspSide> makeMujocoSide(const GraspScene&, const std::string&) { return nullptr; }
std::string mujocoVersion() { return ""; }

#endif

}  // namespace graspsim::bench
