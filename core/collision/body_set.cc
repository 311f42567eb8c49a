#include "core/collision/body_set.h"

#include <algorithm>
#include <iterator>

namespace graspsim {

namespace {

// Sorted, unique vectors keep membership tests logarithmic and set algebra linear.
void insertSorted(std::vector<int>& v, int x) {
  auto it = std::lower_bound(v.begin(), v.end(), x);
  if (it == v.end() || *it != x) v.insert(it, x);
}

std::vector<int> unite(const std::vector<int>& a, const std::vector<int>& b) {
  std::vector<int> out;
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

std::vector<int> subtract(const std::vector<int>& a, const std::vector<int>& b) {
  std::vector<int> out;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

}  // namespace

BodySet BodySet::all(const SceneModel& model) {
  BodySet s;
  s.bodies.resize(model.bodies.size());
  for (size_t i = 0; i < model.bodies.size(); ++i) s.bodies[i] = static_cast<int>(i);
  return s;
}

BodySet BodySet::ofDevice(const SceneModel& model, int device) {
  GRASPSIM_CHECK(device >= 0 && device < static_cast<int>(model.devices.size()), "device index out of range");
  BodySet s;
  for (int b : model.devices[device].bodies) s.addBody(b);
  return s;
}

BodySet BodySet::ofDevice(const SceneModel& model, const std::string& device) {
  return ofDevice(model, model.device(device));
}

BodySet BodySet::ofBody(int body) {
  BodySet s;
  s.bodies.push_back(body);
  return s;
}

BodySet BodySet::ofExtra(int extra_id) {
  BodySet s;
  s.extras.push_back(extra_id);
  return s;
}

BodySet BodySet::allExcept(const SceneModel& model, const BodySet& excluded) {
  return all(model).remove(excluded);
}

BodySet& BodySet::addBody(int body) {
  insertSorted(bodies, body);
  return *this;
}

BodySet& BodySet::addExtra(int extra_id) {
  insertSorted(extras, extra_id);
  return *this;
}

BodySet& BodySet::add(const BodySet& other) {
  bodies = unite(bodies, other.bodies);
  extras = unite(extras, other.extras);
  return *this;
}

BodySet& BodySet::remove(const BodySet& other) {
  bodies = subtract(bodies, other.bodies);
  extras = subtract(extras, other.extras);
  return *this;
}

BodySet& BodySet::removeBody(int body) {
  auto it = std::lower_bound(bodies.begin(), bodies.end(), body);
  if (it != bodies.end() && *it == body) bodies.erase(it);
  return *this;
}

bool BodySet::hasBody(int body) const { return std::binary_search(bodies.begin(), bodies.end(), body); }

bool BodySet::hasExtra(int extra_id) const { return std::binary_search(extras.begin(), extras.end(), extra_id); }

}  // namespace graspsim
