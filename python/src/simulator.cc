// graspsim.Simulator: stepping, state (time, joint positions and velocities, body poses and
// velocities), commands and contacts. Sensors are in sensors.cc.
#include "python/src/simulator.h"

#include <algorithm>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "core/kinematics/forward.h"
#include "python/src/bindings.h"

namespace graspsim::python {

namespace {

const char* loopEndName(LoopEnd end) {
  switch (end) {
    case LoopEnd::Elapsed: return "elapsed";
    case LoopEnd::Done: return "done";
    case LoopEnd::Failed: return "failed";
    case LoopEnd::Stopped: return "stopped";
  }
  return "unknown";
}

SimState initialState(const SceneModel& m, const std::map<std::string, double>& joint_positions) {
  SimState s = makeInitialState(m);
  for (const auto& [name, q] : joint_positions) {
    const JointLimits& L = m.joints[m.joint(name)].limits;
    if (!(q >= L.lower && q <= L.upper))
      throw InputError(SourceLoc{"joint_positions", 0}, "'" + name + "' = " + std::to_string(q) +
                                                            " is outside the joint's limits [" + std::to_string(L.lower) +
                                                            ", " + std::to_string(L.upper) + "]");
    s.q[m.joint(name)] = q;
  }
  applyCouplings(m, s);
  forwardKinematics(m, s);
  return s;
}

PhysicsConfig physicsConfig(const SimulatorOptions& o) {
  if (!(o.dt > 0 && o.dt <= 0.01)) throw InputError(SourceLoc{"dt", 0}, "must be in (0, 0.01] s");
  if (!(o.control_period >= o.dt && o.control_period <= 0.1))
    throw InputError(SourceLoc{"control_period", 0}, "must be between dt and 0.1 s");
  PhysicsConfig config;
  config.engine = o.engine;
  config.dt = o.dt;
  return config;
}

py::object failureInfo(const Simulator& sim) {
  if (!sim.failure()) return py::none();
  const SimulationFailure& f = *sim.failure();
  py::dict d;
  d["kind"] = f.kind;
  d["body"] = f.body >= 0 ? sim.model().bodies[f.body].name : std::string();
  d["step"] = f.step;
  d["time"] = f.time;
  d["message"] = f.message;
  return std::move(d);
}

py::list contactList(const Simulator& sim) {
  const SceneModel& m = sim.model();
  auto name = [&](int b) { return b >= 0 ? py::object(py::str(m.bodies[b].name)) : py::object(py::none()); };
  py::list out;
  for (const Contact& c : sim.contacts()) {
    py::dict d;
    d["body_a"] = name(c.body_a);
    d["body_b"] = name(c.body_b);
    d["point"] = Vec3(c.p_W);
    d["normal"] = Vec3(c.n_W);
    d["depth"] = c.depth;
    d["normal_force"] = c.normal_force;
    d["friction"] = Vec3(c.friction_W);
    out.append(d);
  }
  return out;
}

// Teleports a rigid body (a perturbation or a drop); kinematic and fixed bodies are not the
// simulation's to move.
void setBodyPosition(PySimulator& s, const std::string& name, const Vec3& p_W, const Vec3& v_W) {
  const int b = s.model().body(name);
  if (s.model().bodies[b].kind != BodyKind::Rigid)
    throw InputError(SourceLoc{"body", 0}, "'" + name + "' is not a rigid body: only rigid bodies can be moved");
  BodyState state = s.sim().bodyStates()[b];
  state.X_WB.translation() = p_W;
  state.V_WB = Twist{v_W, Vec3::Zero()};
  s.sim().setBodyState(b, state);
}

}  // namespace

PySimulator::PySimulator(const Scene& scene, const SimulatorOptions& options)
    : model_(scene.model),
      sim_(model_, physicsConfig(options), initialState(*model_, options.joint_positions)),
      tactile_(*model_),
      pd_(PdController::forRigidDeviceJoints(*model_)),
      loop_(sim_, pd_, &tactile_, LoopTiming{options.control_period, 0}) {
  pd_.holdCurrent(sim_.state());
}

std::string PySimulator::step(long steps) {
  if (steps < 0) throw InputError(SourceLoc{"steps", 0}, "must be >= 0");
  return loopEndName(loop_.runSteps(steps, [](double) {}));
}

std::string PySimulator::run(double duration) {
  if (!(duration >= 0 && duration <= 3600)) throw InputError(SourceLoc{"duration", 0}, "must be in [0, 3600] s");
  return loopEndName(loop_.run(duration, [](double) {}));
}

void PySimulator::setJointTarget(const std::string& joint, double q, double qd) {
  const int j = model_->joint(joint);
  const int body = model_->frames[model_->joints[j].frame].body;
  if (model_->bodies[body].kind == BodyKind::Kinematic) sim_.commandKinematicJoint(j, q, qd);
  else if (std::find(pd_.joints().begin(), pd_.joints().end(), j) != pd_.joints().end()) pd_.setReference(j, q, qd);
  else throw InputError(SourceLoc{"joint", 0}, "'" + joint + "' is not a device joint: nothing drives it");
}

// What the simulation is at now: time, joint coordinates, body poses and velocities, contacts.
static void bindState(py::class_<PySimulator>& simulator) {
  simulator.def_property_readonly("time", [](const PySimulator& s) { return s.sim().time(); }, "[s] simulated")
      .def_property_readonly("step_count", [](const PySimulator& s) { return s.sim().stepCount(); })
      .def_property_readonly("dt", [](const PySimulator& s) { return s.sim().dt(); }, "[s]")
      .def_property_readonly("engine", [](const PySimulator& s) { return s.sim().engine().name(); })
      .def_property_readonly("q", [](const PySimulator& s) { return VecX(s.sim().state().q); },
                             "Joint positions (scene.joints order) [rad | m], a copy")
      .def_property_readonly("qd", [](const PySimulator& s) { return VecX(s.sim().state().qd); },
                             "Joint velocities [rad/s | m/s], a copy")
      .def("joint_position", [](const PySimulator& s, const std::string& j) { return s.sim().state().q[s.model().joint(j)]; },
           py::arg("joint"), "[rad | m]")
      .def("joint_velocity", [](const PySimulator& s, const std::string& j) { return s.sim().state().qd[s.model().joint(j)]; },
           py::arg("joint"), "[rad/s | m/s]")
      .def("body_pose", [](const PySimulator& s, const std::string& b) {
             return Eigen::Matrix4d(s.sim().bodyStates()[s.model().body(b)].X_WB.matrix());
           },
           py::arg("body"), "4x4 homogeneous pose of the body frame in the world [m]")
      .def("body_position", [](const PySimulator& s, const std::string& b) {
             return Vec3(s.sim().bodyStates()[s.model().body(b)].X_WB.translation());
           },
           py::arg("body"), "Position of the body frame's origin in the world [m]")
      .def("body_velocity", [](const PySimulator& s, const std::string& b) {
             const Twist& v = s.sim().bodyStates()[s.model().body(b)].V_WB;
             return std::make_pair(Vec3(v.linear), Vec3(v.angular));
           },
           py::arg("body"), "(linear [m/s] of the body frame's origin, angular [rad/s]), world axes")
      .def_property_readonly("contacts", [](const PySimulator& s) { return contactList(s.sim()); },
                             "Contacts of the last step: body names, point [m], normal (a to b), depth [m], "
                             "normal_force [N], friction [N] on b")
      .def_property_readonly("failure", [](const PySimulator& s) { return failureInfo(s.sim()); },
                             "None, or why the simulation stopped (kind, body, step, time, message)");
}

void bindSimulator(py::module_& m) {
  py::class_<PySimulator> simulator(m, "Simulator",
                          "One scene on one physics engine, stepped by the library's stepping loop (PD control, "
                          "physics step, tactile arrays).");
  simulator.def(py::init([](const Scene& scene, const std::string& engine, double dt, double control_period,
                       const std::map<std::string, double>& joint_positions) {
             return std::make_unique<PySimulator>(scene, SimulatorOptions{engine, dt, control_period, joint_positions});
           }),
           py::arg("scene"), py::arg("engine") = kCommandDefaultEngine, py::arg("dt") = 0.0005, py::arg("control_period") = 0.001,
           py::arg("joint_positions") = std::map<std::string, double>{},
           "engine: bullet, ode or mujoco (graspsim.engines()); dt [s] physics step; control_period [s]; "
           "joint_positions: initial q by joint name [rad | m]")
      .def("step", &PySimulator::step, py::arg("steps") = 1, py::call_guard<py::gil_scoped_release>(),
           "Advance `steps` physics steps; 'elapsed', or 'failed' when the simulation blew up (see failure)")
      .def("run", &PySimulator::run, py::arg("duration"), py::call_guard<py::gil_scoped_release>(),
           "Advance `duration` [s] of simulated time")
      .def("set_joint_target", &PySimulator::setJointTarget, py::arg("joint"), py::arg("q"), py::arg("qd") = 0.0,
           "Drive a joint to q [rad | m] (PD for joints with rigid links, a kinematic command for arm joints)")
      .def("apply_force", [](PySimulator& s, const std::string& body, const Vec3& f, const Vec3& t) {
             s.sim().addBodyWrench(s.model().body(body), f, t);
           },
           py::arg("body"), py::arg("force"), py::arg("torque") = Vec3(Vec3::Zero()),
           "A force [N] and torque [N m] (world frame, at the centre of mass) on a rigid body for the next step")
      .def("set_body_position", &setBodyPosition, py::arg("body"), py::arg("position"),
           py::arg("velocity") = Vec3(Vec3::Zero()),
           "Move a rigid body's frame to `position` [m] (orientation kept) with linear `velocity` [m/s], now");
  bindState(simulator);
  bindSensors(simulator);
  m.def("engines", &availableEngines, "The physics engines built in, e.g. ['bullet', 'mujoco', 'ode']");
}

}  // namespace graspsim::python
