#include "grasp/report/recorded_scene.h"

#include <filesystem>

#include "core/common/error.h"
#include "core/io/mesh_import.h"
#include "core/io/scene_xml.h"
#include "core/scene/compile.h"

namespace graspsim::report {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// A path from the header: as written (absolute or relative to the working directory), else
// relative to the trial directory (recordings copied elsewhere with their scene).
std::string resolve(const std::string& path, const std::string& trial_dir) {
  if (path.empty() || fs::exists(path)) return path;
  const fs::path beside = fs::path(trial_dir) / path;
  return fs::exists(beside) ? beside.string() : path;
}

bool hasBody(const SceneSpec& spec, const std::string& name) {
  for (const auto& b : spec.bodies)
    if (b.name == name) return true;
  return false;
}

// The trial's object as trials build it from a mesh file: scaled, lowest point at z = 0 and
// centred on the z axis. Kinematic, so no mass (or closed mesh) is needed just to draw it.
BodySpec meshObject(const std::string& name, const std::string& mesh_file, double scale) {
  TriMesh mesh = importMesh(mesh_file, SourceLoc{mesh_file, 0});
  mesh.scale(Vec3::Constant(scale));
  const Eigen::AlignedBox3d box = mesh.bounds();
  mesh.transform(makePose(Vec3(-box.center().x(), -box.center().y(), -box.min().z())));
  BodySpec b;
  b.name = name;
  b.kind = BodyKind::Kinematic;
  b.loc = SourceLoc{mesh_file, 0};
  GeometrySpec g;
  g.shape = MeshShape{std::make_shared<const TriMesh>(std::move(mesh)), mesh_file, nullptr, {}};
  g.color = Rgba{0.95f, 0.35f, 0.05f, 1.0f};
  g.loc = b.loc;
  b.geometries.push_back(std::move(g));
  return b;
}

void addObject(SceneSpec& spec, const json& meta, const std::vector<std::string>& recorded,
               const std::string& scene_file, const std::string& asset_dir, const std::string& trial_dir) {
  const json object = meta.is_object() && meta.contains("object") ? meta["object"] : json();
  if (!object.is_object()) return;
  const std::string name = object.value("name", std::string());
  const std::string mesh = resolve(object.value("mesh", std::string()), trial_dir);
  // The body the trial made: named after the database object, or "object" for a mesh file.
  std::string body = "object";
  for (const auto& r : recorded)
    if (r == name) body = name;
  if (hasBody(spec, body)) return;
  if (!mesh.empty()) {
    spec.bodies.push_back(meshObject(body, mesh, object.value("scale", 1.0)));
    return;
  }
  if (name.empty()) return;
  const std::string assets = !asset_dir.empty() ? asset_dir : fs::path(scene_file).parent_path().parent_path().string();
  const std::string file = (fs::path(assets) / "objects" / (name + ".xml")).string();
  if (!fs::exists(file)) return;  // the snapshots then show the scene without the object
  SceneLoadOptions options;
  options.allowed_dirs.push_back(assets);
  const SceneSpec object_spec = loadSceneSpecFile(file, options);
  for (const auto& b : object_spec.bodies) spec.bodies.push_back(b);
}

}  // namespace

RecordedScene::RecordedScene(const json& header, const std::string& trial_dir, const std::string& asset_dir) {
  const json meta = header.value("meta", json::object());
  std::string file = meta.is_object() ? meta.value("scene_file", std::string()) : std::string();
  if (file.empty()) file = header.value("source", std::string());
  file = resolve(file, trial_dir);
  if (file.empty() || !fs::exists(file))
    throw InputError(SourceLoc{file.empty() ? "recording.gsrec" : file, 0},
                     "scene file not found (the recording's meta.scene_file / source)");
  std::vector<std::string> recorded;
  for (const auto& b : header.value("bodies", json::array())) recorded.push_back(b.value("name", std::string()));

  SceneLoadOptions options;  // the trial's scene includes the robot cell from the assets it ran with
  if (!asset_dir.empty()) options.allowed_dirs.push_back(asset_dir);
  SceneSpec spec = loadSceneSpecFile(file, options);
  addObject(spec, meta, recorded, file, asset_dir, trial_dir);
  model_ = compileScene(spec);
  render_model_ = std::make_unique<render::RenderModel>(*model_);
  initial_ = makeInitialState(*model_);

  const std::string object_name =
      meta.is_object() && meta.contains("object") && meta["object"].is_object() ? meta["object"].value("name", "") : "";
  for (size_t k = 0; k < recorded.size(); ++k) {
    model_body_.push_back(model_->findBody(recorded[k]));
    hand_.push_back(recorded[k].rfind("sdh", 0) == 0);
    if (recorded[k] == object_name || (object_recorded_ < 0 && recorded[k] == "object"))
      object_recorded_ = static_cast<int>(k);
  }
}

render::RenderScene RecordedScene::at(const RecordedFrame& frame) const {
  SimState state = initial_;
  for (size_t k = 0; k < model_body_.size() && k < frame.X_WB.size(); ++k)
    if (model_body_[k] >= 0) state.X_WF[model_->bodies[model_body_[k]].frame] = frame.X_WB[k];
  return render::makeRenderScene(*render_model_, *model_, state);
}

bool RecordedScene::isHandBody(int b) const { return b >= 0 && b < static_cast<int>(hand_.size()) && hand_[b]; }

RecordedScene::Focus RecordedScene::focusBounds(const RecordedFrame& frame) const {
  Focus focus;
  const render::RenderScene scene = at(frame);
  for (const render::Drawable& d : scene.drawables) {
    // Drawables carry model body indices; map back to the recorded ones.
    for (size_t k = 0; k < model_body_.size(); ++k) {
      if (model_body_[k] != d.body) continue;
      if (hand_[k]) focus.hand.extend(render::boundsInWorld(*d.mesh, d.X_WG));
      if (static_cast<int>(k) == object_recorded_) focus.object.extend(render::boundsInWorld(*d.mesh, d.X_WG));
    }
  }
  return focus;
}

}  // namespace graspsim::report
