// TeleopSession's recordings (each a trial directory the viewer plays: scene.xml and
// recording.gsrec, docs/recording-format.md) and its status for the live page.
#include <cstdio>
#include <filesystem>

#include "grasp/live/teleop_session_rig.h"

namespace graspsim {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// OUT/live-001, live-002, ...: the first that does not exist yet.
fs::path nextRecordingDir(const std::string& out_dir, int& counter) {
  for (;;) {
    char name[32];
    std::snprintf(name, sizeof name, "live-%03d", ++counter);
    const fs::path dir = fs::path(out_dir) / name;
    if (!fs::exists(dir)) return dir;
  }
}

// The scene file and what it brings along (a mesh object's object_mesh.EXT beside it).
void copyScene(const std::string& scene_file, const fs::path& dir) {
  const fs::path from(scene_file);
  fs::copy_file(from, dir / "scene.xml", fs::copy_options::overwrite_existing);
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(from.parent_path(), ec))
    if (entry.is_regular_file() && entry.path().stem() == "object_mesh")
      fs::copy_file(entry.path(), dir / entry.path().filename(), fs::copy_options::overwrite_existing);
}

}  // namespace

TeleopReply TeleopSession::record(bool on) {
  TeleopReply r;
  if (!on) {
    if (!recording_) return {false, "no recording is running", json::object()};
    r.detail = {{"dir", recording_dir_}, {"frames", recording_->framesWritten()}};
    recording_.reset();
    return r;
  }
  if (recording_) return {false, "already recording to " + recording_dir_, json::object()};
  const fs::path dir = nextRecordingDir(options_.out_dir, recordings_);
  fs::create_directories(dir);
  copyScene(scene_.scene_file, dir);
  json meta{{"command", "live"}, {"trial", dir.filename().string()}, {"scene_file", fs::absolute(dir / "scene.xml").string()}};
  if (scene_.object >= 0) meta["object"] = {{"name", scene_.model->bodies[scene_.object].name}};
  recording_ = std::make_unique<RecordingWriter>((dir / "recording.gsrec").string(), *scene_.model, &rig_->tactile, dt(),
                                                 options_.physics.engine, meta);
  recording_dir_ = dir.string();
  recording_->write(captureFrame(rig_->sim, &rig_->tactile, &rig_->sensors));  // starts where the robot is now
  r.detail = {{"dir", recording_dir_}};
  return r;
}

json TeleopSession::status() const {
  const Pose palm = palmPose();
  const Vec3 p = palm.translation();
  const Vec3 x = palm.linear().col(0);  // the hand points down; its x axis turns about the vertical
  json s{{"t", time()},
         {"palm", {p.x(), p.y(), p.z()}},
         {"yaw", std::atan2(x.y(), x.x())},
         {"phi", rig_->sim.state().q[scene_.hand.knuckleJoint()]},
         {"moving", time() < path_->t0 + path_->duration()},
         {"controller", nullptr},
         {"contacts", handObjectContacts()},
         {"object_z", nullptr},
         {"recording", nullptr},
         {"failure", nullptr}};
  if (rig_->controller)
    s["controller"] = {{"kind", rig_->tactile_controller ? "tactile" : "closing"}, {"phase", graspPhaseName(rig_->controller->phase())}};
  if (scene_.object >= 0) s["object_z"] = rig_->sim.bodyStates()[scene_.object].X_WB.translation().z();
  if (recording_) s["recording"] = {{"dir", recording_dir_}, {"frames", recording_->framesWritten()}};
  if (rig_->sim.failure()) s["failure"] = rig_->sim.failure()->message;
  return s;
}

}  // namespace graspsim
