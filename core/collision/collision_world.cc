// CollisionWorld: building, copying and moving the FCL objects. The queries are in
// collision_queries.cc.
#include "core/collision/collision_world.h"

#include <algorithm>
#include <utility>

#include "core/collision/collision_world_impl.h"

namespace graspsim {

using collision_detail::Element;
using collision_detail::SetMask;

namespace {

// A fresh element standing for the same thing as `e`, sharing its (immutable) FCL geometry.
std::unique_ptr<Element> cloneElement(const Element& e) {
  auto c = std::make_unique<Element>();
  c->id = e.id;
  c->order = e.order;
  c->frame = e.frame;
  c->X_BG = e.X_BG;
  c->name = e.name;
  c->geometry = e.geometry;
  c->sphere_as_capsule = e.sphere_as_capsule;
  return c;
}

void place(Element& e, const Pose& X_WG) {
  e.object->setTransform(X_WG);
  e.object->computeAABB();
}

}  // namespace

void CollisionWorld::Impl::attach(Element& e, const Pose& X_WG) {
  e.object = std::make_unique<fcl::CollisionObjectd>(e.geometry, X_WG);
  e.object->setUserData(&e);
  manager.registerObject(e.object.get());
}

SetMask CollisionWorld::Impl::mask(const BodySet& set) const {
  SetMask m;
  m.body.assign(numBodies(), 0);
  for (int b : set.bodies) {
    GRASPSIM_CHECK(b >= 0 && b < numBodies(), "body index out of range in BodySet");
    m.body[b] = 1;
  }
  // Ids of removed extra geometry are skipped, so a planner may keep a set across removals.
  for (int x : set.extras)
    if (extras.count(x)) m.extra.push_back(x);
  std::sort(m.extra.begin(), m.extra.end());  // whatever order the caller's vector had
  m.extra.erase(std::unique(m.extra.begin(), m.extra.end()), m.extra.end());
  return m;
}

std::vector<const Element*> CollisionWorld::Impl::elements(const SetMask& m) const {
  std::vector<const Element*> out;
  for (int b = 0; b < numBodies(); ++b)
    if (m.body[b]) out.insert(out.end(), body_elements[b].begin(), body_elements[b].end());
  for (int x : m.extra) out.push_back(extras.at(x).get());
  return out;
}

CollisionWorld::CollisionWorld(SceneModelPtr model) : impl_(std::make_unique<Impl>()) {
  GRASPSIM_CHECK(model != nullptr, "CollisionWorld needs a model");
  Impl& w = *impl_;
  w.model = std::move(model);
  const SceneModel& m = *w.model;
  const int nb = w.numBodies();

  w.filtered.assign(static_cast<size_t>(nb) * nb, 0);
  for (int b = 0; b < nb; ++b) {
    w.filterPair(b, b);
    if (const int parent = m.parentBody(b); parent >= 0) w.filterPair(b, parent);
    for (int o = 0; o < b; ++o)
      if (m.bodies[b].kind == BodyKind::Fixed && m.bodies[o].kind == BodyKind::Fixed) w.filterPair(b, o);
  }

  // Register everything in one call: the tree is then built top-down, better balanced than by
  // one insertion at a time.
  const SimState s0 = makeInitialState(m);
  std::vector<fcl::CollisionObjectd*> objects;
  w.body_elements.resize(nb);
  for (int b = 0; b < nb; ++b) {
    const Body& body = m.bodies[b];
    for (size_t g = 0; g < body.geometries.size(); ++g) {
      auto e = std::make_unique<Element>();
      e->id = {b, static_cast<int>(g), -1};
      e->order = static_cast<int>(w.scene.size());
      e->frame = body.frame;
      e->X_BG = body.geometries[g].X_BG;
      e->name = body.geometries[g].name;
      e->geometry = w.cache.make(body.geometries[g].shape, ExtraMode::Surface, true);
      e->sphere_as_capsule = collision_detail::sphereAsCapsule(body.geometries[g].shape);
      e->object = std::make_unique<fcl::CollisionObjectd>(e->geometry, s0.X_WF[e->frame] * e->X_BG);
      e->object->setUserData(e.get());
      objects.push_back(e->object.get());
      w.body_elements[b].push_back(e.get());
      w.scene.push_back(std::move(e));
    }
  }
  w.manager.registerObjects(objects);
  w.manager.setup();
}

CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

CollisionWorld::CollisionWorld(const CollisionWorld& other) : impl_(std::make_unique<Impl>()) {
  const Impl& o = *other.impl_;
  Impl& w = *impl_;
  w.model = o.model;
  w.filtered = o.filtered;
  w.next_extra_id = o.next_extra_id;
  w.cache = o.cache;
  w.body_elements.resize(o.body_elements.size());
  std::vector<fcl::CollisionObjectd*> objects;
  auto adopt = [&](const Element& src) {
    auto e = cloneElement(src);
    e->object = std::make_unique<fcl::CollisionObjectd>(e->geometry, src.object->getTransform());
    e->object->setUserData(e.get());
    objects.push_back(e->object.get());
    return e;
  };
  for (const auto& src : o.scene) {
    w.scene.push_back(adopt(*src));
    w.body_elements[src->id.body].push_back(w.scene.back().get());
  }
  for (const auto& [id, src] : o.extras) w.extras[id] = adopt(*src);
  w.manager.registerObjects(objects);
  w.manager.setup();
}

CollisionWorld& CollisionWorld::operator=(const CollisionWorld& other) {
  if (this != &other) {
    CollisionWorld copy(other);
    std::swap(impl_, copy.impl_);
  }
  return *this;
}

const SceneModel& CollisionWorld::model() const { return *impl_->model; }

void CollisionWorld::update(const SimState& state) {
  Impl& w = *impl_;
  GRASPSIM_CHECK(state.X_WF.size() == w.model->frames.size(),
                 "state.X_WF does not match the model (run forwardKinematics first)");
  for (auto& e : w.scene) place(*e, state.X_WF[e->frame] * e->X_BG);
  w.manager.update();
}

int CollisionWorld::addExtraGeometry(const std::string& name, const Shape& shape, const Pose& X_WG, ExtraMode mode) {
  if (const std::string problem = collision_detail::findShapeProblem(shape); !problem.empty())
    throw InputError(SourceLoc{}, "extra geometry '" + name + "': " + problem);
  if (auto* m = std::get_if<MeshShape>(&shape); m && mode == ExtraMode::Convex)
    if (const std::string problem = collision_detail::findConvexProblem(*m->mesh); !problem.empty())
      throw InputError(SourceLoc{}, "extra geometry '" + name + "': " + problem);
  if (!X_WG.matrix().allFinite()) throw InputError(SourceLoc{}, "extra geometry '" + name + "': pose is not finite");
  Impl& w = *impl_;
  const int id = w.next_extra_id++;
  auto e = std::make_unique<Element>();
  e->id = {-1, -1, id};
  e->order = static_cast<int>(w.scene.size()) + id;
  e->name = name;
  e->geometry = w.cache.make(shape, mode, false);
  e->sphere_as_capsule = collision_detail::sphereAsCapsule(shape);
  w.attach(*e, X_WG);
  w.extras[id] = std::move(e);
  return id;
}

void CollisionWorld::setExtraPose(int id, const Pose& X_WG) {
  auto it = impl_->extras.find(id);
  GRASPSIM_CHECK(it != impl_->extras.end(), "no extra geometry with id " + std::to_string(id));
  place(*it->second, X_WG);
  impl_->manager.update(it->second->object.get());
}

void CollisionWorld::removeExtraGeometry(int id) {
  auto it = impl_->extras.find(id);
  GRASPSIM_CHECK(it != impl_->extras.end(), "no extra geometry with id " + std::to_string(id));
  impl_->manager.unregisterObject(it->second->object.get());
  impl_->extras.erase(it);
}

void CollisionWorld::clearExtra() {
  for (auto& [id, e] : impl_->extras) impl_->manager.unregisterObject(e->object.get());
  impl_->extras.clear();
}

bool CollisionWorld::hasExtra(int id) const { return impl_->extras.count(id) != 0; }

const std::string& CollisionWorld::extraName(int id) const {
  auto it = impl_->extras.find(id);
  GRASPSIM_CHECK(it != impl_->extras.end(), "no extra geometry with id " + std::to_string(id));
  return it->second->name;
}

void CollisionWorld::ignorePair(int body_a, int body_b) {
  const int nb = impl_->numBodies();
  GRASPSIM_CHECK(body_a >= 0 && body_a < nb && body_b >= 0 && body_b < nb, "body index out of range");
  impl_->filterPair(body_a, body_b);
}

bool CollisionWorld::isFiltered(int body_a, int body_b) const {
  const int nb = impl_->numBodies();
  GRASPSIM_CHECK(body_a >= 0 && body_a < nb && body_b >= 0 && body_b < nb, "body index out of range");
  return impl_->pairFiltered(body_a, body_b);
}

BodySet CollisionWorld::everything() const {
  BodySet s = BodySet::all(*impl_->model);
  for (const auto& [id, e] : impl_->extras) s.extras.push_back(id);  // map order: sorted
  return s;
}

}  // namespace graspsim
