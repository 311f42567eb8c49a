#include "core/scene/spec.h"

namespace graspsim {

// Coulomb friction from RobWorkSim's DynamicMaterialDataBase (sdh-lwa3-facts §4) where it has the
// pair; the remaining pairs are typical handbook values for dry contact, chosen between those.
// Restitution 0 throughout, as RobWorkSim uses for hard/soft pairs: grasps are not about bouncing.
void addDefaultMaterials(SceneSpec& spec) {
  const struct {
    const char* name;
    double density;
  } materials[] = {{"plastic", 1050}, {"rubber", 1100}, {"aluminum", 2700}, {"wood", 600},
                   {"steel", 7850},   {"cardboard", 690}, {"glass", 2500}};
  for (const auto& m : materials) spec.materials.push_back({m.name, m.density, {"<built-in>", 0}});
  const struct {
    const char *a, *b;
    double mu;
  } pairs[] = {
      {"plastic", "plastic", 0.4},   {"rubber", "rubber", 1.0},     {"plastic", "rubber", 0.7},
      {"aluminum", "rubber", 0.3},   {"aluminum", "plastic", 0.2},  {"aluminum", "aluminum", 0.3},
      {"wood", "rubber", 0.8},       {"wood", "plastic", 0.4},      {"wood", "wood", 0.5},
      {"wood", "aluminum", 0.35},    {"steel", "rubber", 0.6},      {"steel", "plastic", 0.3},
      {"steel", "wood", 0.4},        {"steel", "steel", 0.6},       {"steel", "aluminum", 0.45},
      {"cardboard", "rubber", 0.7},  {"cardboard", "plastic", 0.4}, {"cardboard", "wood", 0.45},
      {"cardboard", "aluminum", 0.35}, {"cardboard", "steel", 0.4}, {"cardboard", "cardboard", 0.5},
      {"glass", "rubber", 0.6},      {"glass", "plastic", 0.3},     {"glass", "wood", 0.35},
      {"glass", "aluminum", 0.3},    {"glass", "steel", 0.3},       {"glass", "cardboard", 0.35},
      {"glass", "glass", 0.4},
  };
  for (const auto& p : pairs) spec.contact_pairs.push_back({p.a, p.b, p.mu, 0.0, {"<built-in>", 0}});
}

}  // namespace graspsim
