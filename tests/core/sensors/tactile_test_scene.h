// Shared by the tactile tests: a pad on the top face of a fixed slab at z = 0 looking up (pad
// frame = world frame), and a synthetic contact pressing on it.
#pragma once

#include <string>

#include "core/io/scene_xml.h"
#include "core/physics/contact.h"

namespace graspsim {

// `extra`: more attributes of the pad (rows, cols and pitch may be overridden through `pad`).
inline SceneModelPtr padScene(const std::string& extra = "",
                              const std::string& pad = "rows='14' cols='6' pitch='0.0034'") {
  return loadSceneString(R"(<graspsim>
    <body name="slab" kind="kinematic">
      <geom type="box" size="0.1 0.1 0.01" pos="0 0 -0.005"/>
      <sensor name="pad" kind="tactile" )" + pad + " " + extra + R"(/>
    </body>
    <body name="object" kind="rigid" density="1000" pos="0 0 0.02"><geom type="sphere" radius="0.02"/></body>
  </graspsim>)");
}

// The object pressing on the pad at p_W with `force` along -n_W (n_W: from the pad to the object).
inline Contact pressOnPad(const SceneModel& m, const Vec3& p_W, double force, const Vec3& n_W = Vec3::UnitZ()) {
  Contact c;
  c.body_a = m.body("slab");
  c.body_b = m.body("object");
  c.p_W = p_W;
  c.n_W = n_W;  // from the pad (a) towards the object (b)
  c.normal_force = force;  // the pad pushes the object out, so the object presses the pad in
  return c;
}

}  // namespace graspsim
