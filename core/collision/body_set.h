// BodySet: which collision elements a query looks at. A set names scene bodies (all geometries of
// each) and extra geometries (CollisionWorld::addExtraGeometry ids). Plain value type, so the
// planner can build its sets once and reuse them for thousands of queries.
#pragma once

#include <string>
#include <vector>

#include "core/scene/model.h"

namespace graspsim {

struct BodySet {
  std::vector<int> bodies;  // body indices into SceneModel::bodies, sorted, unique
  std::vector<int> extras;  // extra-geometry ids, sorted, unique

  // Every body of the model (no extra geometry: the model does not know about it; see
  // CollisionWorld::everything()).
  static BodySet all(const SceneModel& model);
  // The bodies of one device (e.g. the hand), by index or name (InputError if unknown).
  static BodySet ofDevice(const SceneModel& model, int device);
  static BodySet ofDevice(const SceneModel& model, const std::string& device);
  static BodySet ofBody(int body);
  static BodySet ofExtra(int extra_id);
  // Every body of the model except those in `excluded` (e.g. everything but the hand).
  static BodySet allExcept(const SceneModel& model, const BodySet& excluded);

  BodySet& addBody(int body);
  BodySet& addExtra(int extra_id);
  BodySet& add(const BodySet& other);       // union
  BodySet& remove(const BodySet& other);    // difference
  BodySet& removeBody(int body);

  bool hasBody(int body) const;
  bool hasExtra(int extra_id) const;
  bool empty() const { return bodies.empty() && extras.empty(); }
};

}  // namespace graspsim
