#include "core/physics/raw_hand.h"

#include <algorithm>
#include <cmath>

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
  const ContactModelConfig& c = config.contact;
  for (int i = 0; i < ngeom_; ++i)
    for (int j = 0; j < ngeom_; ++j) {
      RawPairContact& p = pairs_[static_cast<size_t>(i) * ngeom_ + j];
      const ContactProperties props = model.contact(geoms[i].material, geoms[j].material);
      p.friction = props.friction;
      p.restitution = props.restitution;
      const double ma = geoms[i].mass, mb = geoms[j].mass;
      const double m_eff = ma > 0 && mb > 0 ? std::min(ma, mb) : std::max(ma, mb);
      p.mass = m_eff;
      p.stiffness = c.stiffness;
      p.damping = 2 * c.damping_ratio * std::sqrt(c.stiffness * m_eff);
      p.erp = config.dt * p.stiffness / (config.dt * p.stiffness + p.damping);
      p.cfm = 1.0 / (config.dt * p.stiffness + p.damping);
    }
}

}  // namespace graspsim
