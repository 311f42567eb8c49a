// The geometry of a recorded trial, posed at any recorded frame, for the report's 3D snapshots.
//
// A recording stores poses, not geometry; the scene comes from the header: meta.scene_file (else
// the header's "source") names the scene XML, and when that scene lacks a recorded body (the
// trial adds its object in code), meta.object {"name", "mesh", "scale"} supplies it: a mesh file
// (stood on the table centre, as trials place mesh objects), or a database object
// <assets>/objects/<name>.xml.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/sim/recording.h"
#include "render/render_scene.h"

namespace graspsim::report {

class RecordedScene {
 public:
  // Throws InputError naming the scene (or mesh) file when it cannot be loaded. `asset_dir` may
  // be empty: then the scene file's grandparent folder (assets/scenes/x.xml -> assets) is tried.
  RecordedScene(const nlohmann::json& header, const std::string& trial_dir, const std::string& asset_dir);

  const SceneModel& model() const { return *model_; }
  // Recorded bodies at their recorded poses; bodies the recording lacks stay at the initial state.
  render::RenderScene at(const RecordedFrame& frame) const;
  // World bounds of the hand (bodies named "sdh*") and of the object at a frame (empty boxes
  // when the scene has no such bodies).
  struct Focus {
    Eigen::AlignedBox3d hand, object;
  };
  Focus focusBounds(const RecordedFrame& frame) const;
  // Recording body index of the grasped object (meta.object.name, else "object"), or -1.
  int objectBody() const { return object_recorded_; }
  // Whether recording body `b` belongs to the hand.
  bool isHandBody(int b) const;

 private:
  SceneModelPtr model_;
  std::unique_ptr<render::RenderModel> render_model_;
  SimState initial_;
  std::vector<int> model_body_;  // (recorded body) -> model body, -1 when the model lacks it
  std::vector<bool> hand_;       // (recorded body)
  int object_recorded_ = -1;
};

}  // namespace graspsim::report
