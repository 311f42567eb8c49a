#include "core/physics/mujoco/mujoco_contacts.h"

#include <algorithm>

namespace graspsim {

namespace {

Vec3 vec3(const mjtNum* v) { return Vec3(v[0], v[1], v[2]); }

// MuJoCo's mjContact::exclude: 0 a constraint, 1 within the margin but outside the gap (no force).
constexpr int kIncluded = 0, kInGap = 1;

}  // namespace

void readMujocoContacts(const mjModel* m, const mjData* d, const std::vector<MjGeomOrigin>& origin, ContactList& out) {
  out.reserve(out.size() + d->ncon);
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& con = d->contact[i];
    if (con.exclude != kIncluded && con.exclude != kInGap) continue;
    Contact c;
    c.body_a = origin[con.geom1].body;
    c.geom_a = origin[con.geom1].geom;
    c.body_b = origin[con.geom2].body;
    c.geom_b = origin[con.geom2].geom;
    c.p_W = vec3(con.pos);  // midway between the surfaces
    c.n_W = vec3(con.frame);
    c.depth = std::max(0.0, -con.dist);
    mjtNum f[6];
    mj_contactForce(m, d, i, f);  // zero for points in the gap
    c.normal_force = std::max(0.0, f[0]);
    c.friction_W = f[1] * vec3(con.frame + 3) + f[2] * vec3(con.frame + 6);
    out.push_back(c);
  }
}

}  // namespace graspsim
