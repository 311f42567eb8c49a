#include "grasp/trial/object_fit.h"

#include <algorithm>
#include <sstream>

namespace graspsim {

namespace {

// Largest horizontal distance between two of the points.
double widest(const std::vector<Vec2>& points) {
  double d = 0;
  for (size_t i = 0; i < points.size(); ++i)
    for (size_t j = i + 1; j < points.size(); ++j) d = std::max(d, (points[i] - points[j]).norm());
  return d;
}

// Touch points seen from above with every proximal joint closed by s (knuckle phi).
std::vector<Vec2> touchPointsAt(const HandModel& hand, double phi, double s) {
  SimState state = makeInitialState(hand.model());
  hand.setHandJoints(state, phi, std::vector<double>(hand.numFingers(), s));
  hand.placeHand(state, HandModel::handDownPose(0, 0, 1.0, 0));
  std::vector<Vec2> points;
  for (int i = 0; i < hand.numFingers(); ++i) points.push_back(hand.touchPoint(state, i).head<2>());
  return points;
}

std::string metres(double v) {
  std::ostringstream out;
  out.precision(3);
  out << v << " m";
  return out.str();
}

}  // namespace

HandSpan handSpan(const HandModel& hand) {
  const Joint& knuckle = hand.model().joints[hand.knuckleJoint()];
  constexpr int kSteps = 24;
  HandSpan span;
  span.closed = 1e9;
  for (int k = 0; k <= kSteps; ++k) {
    const double phi = knuckle.limits.lower + (knuckle.limits.upper - knuckle.limits.lower) * k / kSteps;
    std::vector<Vec2> open;
    for (const FingerPath& p : hand.fingerPaths(0, 0, 0, phi)) open.push_back(p.open_point);
    span.open = std::max(span.open, widest(open));
    const double s = hand.closing().s_max * k / kSteps;
    span.closed = std::min(span.closed, widest(touchPointsAt(hand, 0.0, s)));
  }
  return span;
}

std::vector<std::string> meshObjectNotes(const ObjectScene& scene, const HandSpan& span) {
  std::vector<std::string> notes;
  if (scene.source.mesh.empty()) return notes;
  const std::string name = "mesh '" + scene.source.mesh + "'";
  if (const std::string repair = describeRepair(scene.mesh_repair); !repair.empty()) notes.push_back("note: " + name + ": " + repair);
  const Body& body = scene.model->bodies[scene.object_body];
  for (const std::string& n : body.mass_notes) notes.push_back("note: " + name + ": " + n);
  Eigen::AlignedBox3d box;
  for (const Geometry& g : body.geometries) box.extend(shapeBounds(g.shape));
  const Vec3 size = box.sizes();
  const std::string scaled = " (scale " + std::to_string(scene.mesh_scale) + "; --fit SIZE sets its largest extent)";
  if (size.minCoeff() > span.open)
    notes.push_back("warning: " + name + ": its smallest extent " + metres(size.minCoeff()) + " is wider than the SDH opens (" +
                    metres(span.open) + " between the fingertips): no grasp can enclose it" + scaled);
  else if (size.maxCoeff() < span.closed)
    notes.push_back("warning: " + name + ": its largest extent " + metres(size.maxCoeff()) +
                    " is narrower than the SDH's closed fingertips (" + metres(span.closed) + " apart): they cannot hold it" + scaled);
  return notes;
}

}  // namespace graspsim
