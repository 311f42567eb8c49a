#include "bench/baselines/raw_hand.h"

namespace graspsim {

RawContactTable::RawContactTable(const SceneModel& model, const PhysicsConfig& config) {
  struct Geom {
    int material;
    double mass;  // of its body, 0 unless rigid
  };
  std::vector<Geom> geoms;
  for (const Body& b : model.bodies) {
    first_.push_back(static_cast<int>(geoms.size()));
    const double mass = b.kind == BodyKind::Rigid ? b.mass.mass : 0.0;
    for (const Geometry& g : b.geometries) geoms.push_back({g.material, mass});
    if (b.geometries.empty()) geoms.push_back({b.material, mass});  // keeps index() valid
  }
  ngeom_ = static_cast<int>(geoms.size());
  pairs_.resize(static_cast<size_t>(ngeom_) * ngeom_);
  for (int i = 0; i < ngeom_; ++i)
    for (int j = 0; j < ngeom_; ++j) {
      RawPairContact& p = pairs_[static_cast<size_t>(i) * ngeom_ + j];
      const ContactProperties props = model.contact(geoms[i].material, geoms[j].material);
      p.friction = props.friction;
      p.restitution = props.restitution;
      p.spring = contactSpring(config.contact, geoms[i].mass, geoms[j].mass);
      p.soft = softConstraint(p.spring, config.dt);
    }
}

}  // namespace graspsim
