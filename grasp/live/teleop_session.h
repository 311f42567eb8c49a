// A teleoperated simulation (`graspsim live`): the simulator of a TeleopScene stepped at a fixed
// dt, with commands applied between steps (the same commands at the same steps give the same
// simulation, bit for bit). The hand moves by arm IK along straight Cartesian paths, its knuckle
// pre-shape and fingers by the hand's PD servos, closing by the trial's grasp controllers (case 1,
// or case 2 with eq. 5 on the tactile pads); recordings are trial directories the viewer plays.
// Single-threaded: TeleopRunner (teleop_runner.h) paces it to real time and takes commands from
// other threads.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "core/collision/body_set.h"
#include "core/physics/physics_config.h"
#include "core/sim/recording.h"
#include "grasp/live/teleop_command.h"
#include "grasp/live/teleop_scene.h"

namespace graspsim {

class CollisionWorld;

struct TeleopOptions {
  PhysicsConfig physics;           // engine and dt
  double control_period = 0.001;   // [s] hand servos and grasp controller
  double record_rate = 100;        // [Hz] recorded (and streamed) frames per simulated second
  double move_speed = 0.10;        // [m/s] the palm along a move's straight line
  double yaw_speed = 0.5;          // [rad/s] the palm's turn about the vertical
  double lift_speed = 0.05;        // [m/s] as in a trial's lift
  std::string out_dir;             // recordings go to OUT/live-NNN/ (scene.xml, recording.gsrec)
};

// The answer to one command: done (ok) or why not, with details for the person driving.
struct TeleopReply {
  bool ok = true;
  std::string error;       // why the command cannot be executed (unreachable pose, collision, ...)
  nlohmann::json detail = nlohmann::json::object();  // e.g. the move's duration, the recording's directory
};

class TeleopSession {
 public:
  TeleopSession(TeleopScene scene, TeleopOptions options);
  ~TeleopSession();
  TeleopSession(const TeleopSession&) = delete;
  TeleopSession& operator=(const TeleopSession&) = delete;

  // Applies a command now, between two steps.
  TeleopReply apply(const TeleopCommand& command);
  // One physics step (with the arm, servos and controller every control period); false once the
  // simulation has failed (then only a reset brings it back).
  bool step();
  // Called with every frame at the record rate (recording or not), e.g. to stream it.
  void setFrameSink(std::function<void(const RecordedFrame&)> sink) { frame_sink_ = std::move(sink); }

  // {"t", "palm": [x, y, z] [m], "yaw" [rad], "phi" [rad], "moving", "controller", "contacts",
  //  "object_z" [m], "recording": {"dir", "frames"} | null, "failure": text | null} (docs/http-api.md)
  nlohmann::json status() const;
  Pose palmPose() const;            // the palm frame in the world now
  int handObjectContacts() const;   // contacts between the hand's bodies and the object now
  double time() const;              // [s] simulated
  double dt() const { return options_.physics.dt; }
  const TeleopScene& scene() const { return scene_; }

 private:
  struct Rig;
  struct ArmPath;
  TeleopReply move(const Pose& X_W_palm_goal, double speed_scale, const char* what);
  // Follows `waypoints` (the arm's path now first), pieces at least the given times apart [s].
  TeleopReply startPath(std::vector<VecX> waypoints, double piece_time_cartesian, double piece_time_turn, const Pose& goal);
  TeleopReply preshape(double phi);
  void openFingers();
  TeleopReply startController(bool tactile);
  TeleopReply record(bool on);
  void reset();
  void control();
  void onFrame();
  std::string collisionAt(const VecX& q_arm) const;  // what the hand would hit there; empty: nothing
  VecX commandedArm() const;                         // the arm's path now

  TeleopScene scene_;
  TeleopOptions options_;
  std::unique_ptr<CollisionWorld> world_;  // for the hand against the fixed bodies at a move's end
  BodySet hand_set_;
  std::vector<int> fixed_bodies_;    // the table and other static obstacles
  Pose X_palm_flange_;              // the flange in the palm frame (fixed: the hand is welded on)
  std::unique_ptr<Rig> rig_;        // simulator, servos, sensors, loop: rebuilt on reset
  std::unique_ptr<ArmPath> path_;   // the arm's current path (its end holds once done)
  Pose palm_goal_;                  // where the last accepted move puts the palm
  std::function<void(const RecordedFrame&)> frame_sink_;
  std::unique_ptr<RecordingWriter> recording_;
  std::string recording_dir_;
  int recordings_ = 0;
};

}  // namespace graspsim
