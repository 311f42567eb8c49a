#include "grasp/live/teleop_session.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/collision/collision_world.h"
#include "core/kinematics/forward.h"
#include "core/kinematics/ik.h"
#include "grasp/live/teleop_session_rig.h"

namespace graspsim {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

TeleopReply refused(std::string why) { return {false, std::move(why), json::object()}; }

}  // namespace

TeleopSession::TeleopSession(TeleopScene scene, TeleopOptions options)
    : scene_(std::move(scene)), options_(std::move(options)) {
  const SimState& s = scene_.start;
  X_palm_flange_ = s.X_WF[scene_.hand.palmFrame()].inverse() * s.X_WF[scene_.flange];
  world_ = std::make_unique<CollisionWorld>(scene_.model);
  hand_set_ = BodySet::ofDevice(*scene_.model, scene_.hand.device());
  for (size_t b = 0; b < scene_.model->bodies.size(); ++b)
    if (scene_.model->bodies[b].kind == BodyKind::Fixed) fixed_bodies_.push_back(static_cast<int>(b));
  reset();
}

TeleopSession::~TeleopSession() = default;

void TeleopSession::reset() {
  recording_.reset();
  rig_ = std::make_unique<Rig>(scene_, options_, [this] { onFrame(); });
  path_ = std::make_unique<ArmPath>();
  path_->waypoints = {deviceDofs(*scene_.model, scene_.start, scene_.arm)};
  palm_goal_ = scene_.start.X_WF[scene_.hand.palmFrame()];
  onFrame();  // the start state, so a viewer shows the scene before anything moves
}

double TeleopSession::time() const { return rig_->sim.time(); }

Pose TeleopSession::palmPose() const { return rig_->sim.state().X_WF[scene_.hand.palmFrame()]; }

int TeleopSession::handObjectContacts() const {
  int n = 0;
  for (const Contact& c : rig_->sim.contacts())
    if ((c.body_a == scene_.object && hand_set_.hasBody(c.body_b)) || (c.body_b == scene_.object && hand_set_.hasBody(c.body_a))) ++n;
  return n;
}

bool TeleopSession::step() {
  return rig_->loop.runSteps(1, [this](double) { control(); }) != LoopEnd::Failed;
}

void TeleopSession::control() {
  VecX q, qd;
  path_->sample(time(), q, qd);
  rig_->arm.moveJoints(q, qd);
  if (rig_->controller) rig_->controller->update(rig_->hand, rig_->loop.controlPeriod());
}

void TeleopSession::onFrame() {
  const RecordedFrame frame = captureFrame(rig_->sim, &rig_->tactile, &rig_->sensors);
  if (recording_) recording_->write(frame);
  if (frame_sink_) frame_sink_(frame);
}

TeleopReply TeleopSession::apply(const TeleopCommand& c) {
  if (rig_->sim.failure() && c.verb != TeleopVerb::Reset)
    return refused("the simulation has failed (" + rig_->sim.failure()->message + "): reset it");
  switch (c.verb) {
    case TeleopVerb::Move: {
      Pose goal = palm_goal_;
      goal.translation() += Vec3(c.dx, c.dy, c.dz);
      goal.linear() = Eigen::AngleAxisd(c.dyaw, Vec3::UnitZ()).toRotationMatrix() * goal.linear();
      return move(goal, options_.move_speed, "move");
    }
    case TeleopVerb::Lift: {
      Pose goal = palm_goal_;
      goal.translation().z() += c.height;
      return move(goal, options_.lift_speed, "lift");
    }
    case TeleopVerb::Preshape: return preshape(c.phi);
    case TeleopVerb::Open: openFingers(); return {};
    case TeleopVerb::Close: return startController(false);
    case TeleopVerb::Tactile:
      if (c.on) return startController(true);
      if (rig_->controller && rig_->tactile_controller) rig_->controller.reset();
      return {};
    case TeleopVerb::Reset: {
      const bool was_recording = recording_ != nullptr;
      reset();
      TeleopReply r;
      if (was_recording) r.detail["recording_stopped"] = recording_dir_;
      return r;
    }
    case TeleopVerb::Record: return record(c.on);
  }
  return refused("unknown command");
}

}  // namespace graspsim
