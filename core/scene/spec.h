// SceneSpec: a scene as written, before validation. References are by name and values are as the
// user gave them; compileScene() (scene/compile.h) resolves, checks and turns it into a SceneModel.
// Loaders (io/scene_xml.h) and tests that build scenes in code both produce this.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/scene/model.h"

namespace graspsim {

struct GeometrySpec {
  std::string name;        // optional; defaults to "<body>/<index>"
  Shape shape;
  Pose pose = Pose::Identity();  // in the body frame
  std::optional<Rgba> color;
  std::string material;    // empty: the body's material
  SourceLoc loc;
};

struct InertialSpec {
  double mass = 0;
  Vec3 com = Vec3::Zero();
  Mat3 inertia = Mat3::Zero();  // about com, body axes
  SourceLoc loc;
};

struct JointSpec {
  std::string name;
  JointType type = JointType::Revolute;
  Vec3 axis = Vec3::UnitZ();
  JointLimits limits;
  double damping = 0;
  std::string mimic;  // name of the joint this one follows, empty: independent
  double gain = 1, offset = 0;
  SourceLoc loc;
};

struct BodySpec {
  std::string name;
  BodyKind kind = BodyKind::Rigid;
  std::string parent;  // frame or body name; empty: the world
  Pose pose = Pose::Identity();  // in the parent frame (joint zero position if a joint is given)
  std::optional<JointSpec> joint;
  std::vector<GeometrySpec> geometries;
  std::optional<InertialSpec> inertial;  // if absent, computed from geometries and density
  std::optional<double> density;         // [kg/m^3]; else the material's density
  std::optional<double> mass;            // rescale the computed inertia to this total mass
  std::string material;
  std::string device;  // device it belongs to, empty: none
  SourceLoc loc;
};

struct FrameSpec {
  std::string name;
  std::string parent;  // frame or body name; empty: the world
  Pose pose = Pose::Identity();
  SourceLoc loc;
};

struct SensorSpec {
  std::string name;
  SensorKind kind = SensorKind::Camera;
  std::string parent;  // frame or body name; empty: the world
  Pose pose = Pose::Identity();
  SensorParams params;
  SourceLoc loc;
};

struct MaterialSpec {
  std::string name;
  std::optional<double> density;
  SourceLoc loc;
};

struct ContactPairSpec {
  std::string a, b;  // material names; "*" in both: the default for pairs not listed
  double friction = 0.5;
  double restitution = 0.0;
  SourceLoc loc;
};

struct DeviceSpec {
  std::string name;
  SourceLoc loc;
};

struct SceneSpec {
  std::string name;
  std::string source;  // top-level file
  Vec3 gravity{0, 0, -9.81};
  SourceLoc gravity_loc;
  std::vector<MaterialSpec> materials;
  std::vector<ContactPairSpec> contact_pairs;
  std::vector<DeviceSpec> devices;
  std::vector<BodySpec> bodies;  // any order; parents are resolved by name
  std::vector<FrameSpec> frames;
  std::vector<SensorSpec> sensors;
};

// The built-in materials and friction table (RobWorkSim's values, sdh-lwa3-facts §4): plastic,
// rubber, aluminum, wood, steel, cardboard, glass; scenes may add and override.
void addDefaultMaterials(SceneSpec& spec);

}  // namespace graspsim
