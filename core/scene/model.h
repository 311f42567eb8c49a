// SceneModel: the immutable, validated description of a scene. Compiled once from a SceneSpec
// (scene/spec.h); one model backs any number of SimStates (scene/state.h), one per trial or thread.
// Everything is referred to by index; index -1 means "none" and frame 0 is the world.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/common/error.h"
#include "core/common/math.h"
#include "core/scene/geometry.h"
#include "core/scene/sensor_params.h"

namespace graspsim {

enum class BodyKind {
  Fixed,      // static obstacle: never moves
  Kinematic,  // moved by the program (pose or joints); pushes rigid bodies, is not pushed
  Rigid,      // full dynamics: mass, centre of mass, inertia
};
const char* bodyKindName(BodyKind kind);

enum class JointType { Revolute, Prismatic };
const char* jointTypeName(JointType type);

// How a frame moves relative to its parent.
enum class FrameMotion {
  Welded,    // constant offset X_PF
  Joint,     // X_PF * motion(q of its joint)
  Floating,  // 6-DOF pose held in SimState (only for children of the world)
};

struct Frame {
  std::string name;
  int parent = -1;             // parent frame, -1 only for the world (frame 0)
  Pose X_PF = Pose::Identity();  // offset from the parent (the joint's zero position for Joint frames)
  FrameMotion motion = FrameMotion::Welded;
  int joint = -1;     // joint moving this frame (motion == Joint)
  int floating = -1;  // index into SimState's floating poses (motion == Floating)
  int body = -1;      // body whose frame this is, if any
  SourceLoc loc;
};

struct JointLimits {
  double lower = -kPi, upper = kPi;  // [rad] or [m]
  double velocity = 1.0;             // [rad/s] or [m/s], > 0
  double acceleration = 10.0;        // [rad/s^2] or [m/s^2], > 0
  double effort = 10.0;              // [N m] or [N], > 0
};

struct Joint {
  std::string name;
  JointType type = JointType::Revolute;
  int frame = -1;         // the frame it moves (child side)
  Vec3 axis = Vec3::UnitZ();  // unit axis in the child frame
  JointLimits limits;
  double damping = 0;     // viscous [N m s/rad] or [N s/m]
  // Coupling: q = gain * q[mimic] + offset. Coupled joints are not independent degrees of freedom.
  int mimic = -1;
  double gain = 1, offset = 0;
  int device = -1;
  SourceLoc loc;
};

struct Geometry {
  std::string name;
  Shape shape;
  Pose X_BG = Pose::Identity();  // in the body frame
  Rgba color;
  int material = 0;
  SourceLoc loc;
};

struct Body {
  std::string name;
  BodyKind kind = BodyKind::Rigid;
  int frame = -1;
  std::vector<Geometry> geometries;
  MassProperties mass;  // in the body frame; mass 0 allowed only for fixed/kinematic bodies
  // Where mass properties computed from geometry are not those of the surface that collides, one
  // line per geometry ("shell: inertia from the convex hull: 412 boundary edges").
  std::vector<std::string> mass_notes;
  int material = 0;     // default material of its geometries
  int device = -1;
  SourceLoc loc;
};

struct Material {
  std::string name;
  double density = 0;  // [kg/m^3], 0 if not given
  SourceLoc loc;
};

struct ContactProperties {
  double friction = 0.5;     // Coulomb coefficient, >= 0
  double restitution = 0.0;  // in [0, 1]
};

// Named joint chain or tree: the joints it drives, in order.
struct Device {
  std::string name;
  std::vector<int> joints;  // all joints of the device, including coupled ones
  std::vector<int> dofs;    // the independent (actuated) joints, in order
  std::vector<int> bodies;
  int base_frame = -1;      // frame the device is mounted on
  SourceLoc loc;
};

enum class SensorKind { Camera, Scanner3D, LineScanner, Range1D, Switch, Tactile };
const char* sensorKindName(SensorKind kind);
using SensorParams = std::variant<CameraParams, Scanner3DParams, LineScannerParams, Range1DParams, SwitchParams,
                                  TactileParams>;

struct Sensor {
  std::string name;
  SensorKind kind = SensorKind::Camera;
  int frame = -1;                // frame it is mounted on
  Pose X_FS = Pose::Identity();  // sensor pose in that frame
  SensorParams params;
  int body = -1;  // body of the mounting frame (tactile pads and switches need one)
  SourceLoc loc;
};

class SceneModel {
 public:
  std::string name;
  std::string source;  // top-level file
  Vec3 gravity{0, 0, -9.81};

  std::vector<Frame> frames;  // frames[0] is "world"; parents precede children
  std::vector<Joint> joints;
  std::vector<Body> bodies;
  std::vector<Material> materials;  // materials[0] is "default"
  std::vector<Device> devices;
  std::vector<Sensor> sensors;
  int num_floating = 0;  // frames with FrameMotion::Floating

  // Lookup by name; -1 when absent.
  int findFrame(const std::string& name) const;
  int findBody(const std::string& name) const;
  int findJoint(const std::string& name) const;
  int findDevice(const std::string& name) const;
  int findSensor(const std::string& name) const;
  int findMaterial(const std::string& name) const;
  // Same, but throws InputError naming what was asked for.
  int frame(const std::string& name) const;
  int body(const std::string& name) const;
  int joint(const std::string& name) const;
  int device(const std::string& name) const;
  int sensor(const std::string& name) const;

  ContactProperties contact(int material_a, int material_b) const;
  double totalMass() const;
  // Body of a frame, walking up welded frames (a tool frame belongs to its link). -1: none.
  int bodyOfFrame(int frame) const;
  // Body the given body is attached to through its frame chain (joint or weld), -1 for the world.
  int parentBody(int body) const;
  // Whether `frame` is `ancestor` or hangs below it (so moves whenever `ancestor` moves).
  bool isAtOrBelow(int frame, int ancestor) const;

  // Friction table, symmetric: key (min index, max index).
  std::map<std::pair<int, int>, ContactProperties> contact_pairs;
  ContactProperties default_contact;

 private:
  friend class SceneCompiler;
  std::map<std::string, int> frame_index_, body_index_, joint_index_, device_index_, sensor_index_,
      material_index_;
};

using SceneModelPtr = std::shared_ptr<const SceneModel>;

}  // namespace graspsim
