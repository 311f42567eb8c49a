// The MuJoCo reference of the grasp scene (bench/bench_hand.h): the compiled SceneModel written
// as MJCF (body tree at the zero configuration, hinge joints with ranges, the block's free joint,
// masses and full inertias, primitive and mesh geoms, one explicit contact pair per geometry pair
// graspsim lets collide, with the pair's friction and contact spring), loaded with mj_loadXML and
// stepped with the same dt, gravity, iterations and PD controller. Built only when CMake finds
// MuJoCo (GRASPSIM_HAVE_MUJOCO); otherwise the reference rows are skipped.
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "bench/baselines/raw_hand.h"
#include "bench/bench_hand.h"
#include "core/kinematics/forward.h"
#include "core/physics/articulation.h"

#ifdef GRASPSIM_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#endif

namespace graspsim::bench {

#ifdef GRASPSIM_HAVE_MUJOCO
namespace {

std::string str(const Vec3& v) {
  std::ostringstream s;
  s.precision(17);
  s << v.x() << " " << v.y() << " " << v.z();
  return s.str();
}
std::string placement(const Pose& X) {
  const Quat q(X.linear());
  std::ostringstream s;
  s.precision(17);
  s << "pos=\"" << str(X.translation()) << "\" quat=\"" << q.w() << " " << q.x() << " " << q.y() << " " << q.z() << "\"";
  return s.str();
}
std::string geomName(int body, int geom) { return "g" + std::to_string(body) + "_" + std::to_string(geom); }

class MjcfWriter {
 public:
  explicit MjcfWriter(const GraspScene& scene) : scene_(scene), m_(*scene.model), art_(describeArticulation(m_)) {
    zero_ = makeInitialState(m_);  // bodies are placed at q = 0; the episode's q is set as qpos
    zero_.q.setZero();
    forwardKinematics(m_, zero_);
    children_.resize(m_.bodies.size() + 1);
    for (size_t b = 0; b < m_.bodies.size(); ++b) children_[m_.parentBody(static_cast<int>(b)) + 1].push_back(static_cast<int>(b));
    attachment_.assign(m_.bodies.size(), -1);
    for (size_t i = 0; i < art_.joints.size(); ++i) attachment_[art_.joints[i].child_body] = static_cast<int>(i);
  }

  std::string write() {
    const PhysicsConfig& c = scene_.config;
    s_.precision(17);
    s_ << "<mujoco model=\"" << m_.name << "\">\n"
       << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
       << "  <option timestep=\"" << c.dt << "\" iterations=\"" << c.solver_iterations << "\" gravity=\"" << str(m_.gravity) << "\"/>\n"
       << "  <size njmax=\"2000\" nconmax=\"500\"/>\n";
    assets();
    s_ << "  <worldbody>\n";
    for (int b : children_[0]) writeBody(b, Pose::Identity(), 2);
    s_ << "  </worldbody>\n";
    pairs();
    s_ << "</mujoco>\n";
    return s_.str();
  }

 private:
  void assets() {
    s_ << "  <asset>\n";
    for (size_t b = 0; b < m_.bodies.size(); ++b)
      for (size_t k = 0; k < m_.bodies[b].geometries.size(); ++k) {
        const auto* mesh = std::get_if<MeshShape>(&m_.bodies[b].geometries[k].shape);
        if (!mesh || !mesh->mesh) continue;
        s_ << "    <mesh name=\"m" << geomName(static_cast<int>(b), static_cast<int>(k)) << "\" vertex=\"";
        for (const Vec3& v : mesh->mesh->vertices) s_ << str(v) << " ";
        s_ << "\" face=\"";
        for (const auto& t : mesh->mesh->triangles) s_ << t[0] << " " << t[1] << " " << t[2] << " ";
        s_ << "\"/>\n";  // MuJoCo collides with the mesh's convex hull
      }
    s_ << "  </asset>\n";
  }

  void writeBody(int b, const Pose& X_W_parent, int depth) {
    const Body& body = m_.bodies[b];
    const Pose X_WB = zero_.X_WF[body.frame];
    const std::string in(2 * depth, ' ');
    s_ << in << "<body name=\"" << body.name << "\" " << placement(X_W_parent.inverse() * X_WB) << ">\n";
    if (body.kind == BodyKind::Rigid) {
      const int a = attachment_[b];
      if (a >= 0) {
        const Joint& j = m_.joints[art_.joints[a].joint];
        if (j.type != JointType::Revolute) throw InputError(j.loc, "MuJoCo reference: revolute joints only");
        s_ << in << "  <joint name=\"" << j.name << "\" type=\"hinge\" axis=\"" << str(art_.joints[a].axis_J)
           << "\" limited=\"true\" range=\"" << j.limits.lower << " " << j.limits.upper << "\"/>\n";
      } else if (m_.parentBody(b) < 0) {
        s_ << in << "  <freejoint/>\n";  // a floating object; welded rigid bodies need nothing
      }
      const Mat3& I = body.mass.inertia;
      s_ << in << "  <inertial pos=\"" << str(body.mass.com) << "\" mass=\"" << body.mass.mass << "\" fullinertia=\"" << I(0, 0)
         << " " << I(1, 1) << " " << I(2, 2) << " " << I(0, 1) << " " << I(0, 2) << " " << I(1, 2) << "\"/>\n";
    }
    // Kinematic bodies here never move: without a joint they are welded to their parent.
    for (size_t k = 0; k < body.geometries.size(); ++k) geom(b, static_cast<int>(k), in + "  ");
    for (int child : children_[b + 1]) writeBody(child, X_WB, depth + 1);
    s_ << in << "</body>\n";
  }

  void geom(int b, int k, const std::string& in) {
    const Geometry& g = m_.bodies[b].geometries[k];
    s_ << in << "<geom name=\"" << geomName(b, k) << "\" " << placement(g.X_BG) << " contype=\"0\" conaffinity=\"0\" ";
    if (const auto* box = std::get_if<BoxShape>(&g.shape)) s_ << "type=\"box\" size=\"" << str(0.5 * box->size) << "\"";
    else if (const auto* sph = std::get_if<SphereShape>(&g.shape)) s_ << "type=\"sphere\" size=\"" << sph->radius << "\"";
    else if (const auto* cyl = std::get_if<CylinderShape>(&g.shape)) s_ << "type=\"cylinder\" size=\"" << cyl->radius << " " << 0.5 * cyl->length << "\"";
    else if (const auto* cap = std::get_if<CapsuleShape>(&g.shape)) s_ << "type=\"capsule\" size=\"" << cap->radius << " " << 0.5 * cap->length << "\"";
    else s_ << "type=\"mesh\" mesh=\"m" << geomName(b, k) << "\"";
    s_ << "/>\n";
  }

  // Explicit pairs (all geoms have contype 0): exactly graspsim's filter (a rigid body involved,
  // not parent and child), each with its material pair's friction and contact spring. MuJoCo's
  // negative solref is (stiffness, damping) per unit mass: k / m_eff, c / m_eff, with an impedance
  // near 1, so the contact is approximately the same spring-damper. Margin 0: MuJoCo's margin would
  // push at a distance, where Bullet's and ODE's only create force-free points.
  void pairs() {
    const RawContactTable table(m_, scene_.config);
    s_ << "  <contact>\n";
    const int n = static_cast<int>(m_.bodies.size());
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b) {
        const bool rigid = m_.bodies[a].kind == BodyKind::Rigid || m_.bodies[b].kind == BodyKind::Rigid;
        if (!rigid || m_.parentBody(a) == b || m_.parentBody(b) == a) continue;
        for (size_t ga = 0; ga < m_.bodies[a].geometries.size(); ++ga)
          for (size_t gb = 0; gb < m_.bodies[b].geometries.size(); ++gb) {
            const RawPairContact& p = table.at(a, static_cast<int>(ga), b, static_cast<int>(gb));
            s_ << "    <pair geom1=\"" << geomName(a, static_cast<int>(ga)) << "\" geom2=\"" << geomName(b, static_cast<int>(gb))
               << "\" condim=\"3\" friction=\"" << p.friction << " " << p.friction << " 0 0 0\" solref=\"" << -p.spring.stiffness / p.spring.mass
               << " " << -p.spring.damping / p.spring.mass << "\" solimp=\"0.99 0.99 0.001\" margin=\"0\"/>\n";
          }
      }
    s_ << "  </contact>\n";
  }

  const GraspScene& scene_;
  const SceneModel& m_;
  Articulation art_;
  SimState zero_;
  std::vector<std::vector<int>> children_;  // (nbody + 1) children of the world (0) and of each body (b + 1)
  std::vector<int> attachment_;             // (nbody) index into art_.joints, or -1
  std::ostringstream s_;
};

class MujocoSide : public GraspSide {
 public:
  MujocoSide(const GraspScene& scene, const std::string& path) : scene_(scene), pd_(scene.controller()), state_(scene.initial) {
    char error[1000] = "";
    model_ = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
    if (!model_) throw std::runtime_error("MuJoCo cannot load " + path + ": " + error);
    data_ = mj_makeData(model_);
    for (const JointAttachment& a : describeArticulation(*scene.model).joints) {
      const int id = mj_name2id(model_, mjOBJ_JOINT, scene.model->joints[a.joint].name.c_str());
      joints_.push_back({a.joint, model_->jnt_qposadr[id], model_->jnt_dofadr[id]});
      data_->qpos[joints_.back().qpos] = scene.initial.q[a.joint];
    }
    object_ = mj_name2id(model_, mjOBJ_BODY, scene.model->bodies[scene.object].name.c_str());
    table_ = mj_name2id(model_, mjOBJ_BODY, scene.model->bodies[scene.table].name.c_str());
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
  std::ofstream(path) << MjcfWriter(scene).write();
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
