#include "core/scene/model.h"

namespace graspsim {

const char* bodyKindName(BodyKind kind) {
  switch (kind) {
    case BodyKind::Fixed: return "fixed";
    case BodyKind::Kinematic: return "kinematic";
    case BodyKind::Rigid: return "rigid";
  }
  return "?";
}

const char* jointTypeName(JointType type) { return type == JointType::Revolute ? "revolute" : "prismatic"; }

const char* sensorKindName(SensorKind kind) {
  switch (kind) {
    case SensorKind::Camera: return "camera";
    case SensorKind::Scanner3D: return "scanner3d";
    case SensorKind::LineScanner: return "line_scanner";
    case SensorKind::Range1D: return "range1d";
    case SensorKind::Switch: return "switch";
    case SensorKind::Tactile: return "tactile";
  }
  return "?";
}

namespace {
int lookup(const std::map<std::string, int>& index, const std::string& name) {
  auto it = index.find(name);
  return it == index.end() ? -1 : it->second;
}
int lookupOrThrow(const std::map<std::string, int>& index, const std::string& name, const char* what,
                  const std::string& scene) {
  const int i = lookup(index, name);
  if (i < 0) throw InputError(SourceLoc{scene, 0}, std::string("no ") + what + " named '" + name + "'");
  return i;
}
}  // namespace

int SceneModel::findFrame(const std::string& n) const { return lookup(frame_index_, n); }
int SceneModel::findBody(const std::string& n) const { return lookup(body_index_, n); }
int SceneModel::findJoint(const std::string& n) const { return lookup(joint_index_, n); }
int SceneModel::findDevice(const std::string& n) const { return lookup(device_index_, n); }
int SceneModel::findSensor(const std::string& n) const { return lookup(sensor_index_, n); }
int SceneModel::findMaterial(const std::string& n) const { return lookup(material_index_, n); }
int SceneModel::frame(const std::string& n) const { return lookupOrThrow(frame_index_, n, "frame", source); }
int SceneModel::body(const std::string& n) const { return lookupOrThrow(body_index_, n, "body", source); }
int SceneModel::joint(const std::string& n) const { return lookupOrThrow(joint_index_, n, "joint", source); }
int SceneModel::device(const std::string& n) const { return lookupOrThrow(device_index_, n, "device", source); }
int SceneModel::sensor(const std::string& n) const { return lookupOrThrow(sensor_index_, n, "sensor", source); }

ContactProperties SceneModel::contact(int a, int b) const {
  auto it = contact_pairs.find({std::min(a, b), std::max(a, b)});
  return it == contact_pairs.end() ? default_contact : it->second;
}

double SceneModel::totalMass() const {
  double m = 0;
  for (const auto& b : bodies) m += b.mass.mass;
  return m;
}

int SceneModel::bodyOfFrame(int f) const {
  while (f >= 0) {
    if (frames[f].body >= 0) return frames[f].body;
    if (frames[f].motion != FrameMotion::Welded) return -1;
    f = frames[f].parent;
  }
  return -1;
}

int SceneModel::parentBody(int b) const {
  // Walk up from the parent frame to the first frame that belongs to a body (a link or its tool frames).
  for (int f = frames[bodies[b].frame].parent; f > 0; f = frames[f].parent)
    if (frames[f].body >= 0) return frames[f].body;
  return -1;
}

bool SceneModel::isAtOrBelow(int frame, int ancestor) const {
  int f = frame;
  while (f > 0 && f != ancestor) f = frames[f].parent;
  return f == ancestor;
}

}  // namespace graspsim
