// The object recipes. Dimensions are in metres and follow real objects closely enough that a
// grasp which works here would be worth trying on the real thing; all fit the SDH's span
// (narrowest horizontal extent 4-12 cm) and weigh 50-500 g. The paper set is squashed to 10 cm
// tall (see kMaxObjectHeight); the full-size set keeps everyday heights (18-25 cm).
#include "assets/generator/objects.h"

#include <algorithm>
#include <cmath>

#include "assets/generator/number_format.h"
#include "assets/generator/object_shapes.h"

namespace graspsim::objectgen {

namespace {

constexpr double kDeg = kPi / 180.0;
constexpr int kAround = 48;  // segments around revolved and swept shapes: smooth in a 640 px image

ObjectMesh shell(const std::string& stem, TriMesh mesh) { return {"shell", stem + ".obj", std::move(mesh)}; }

// --- revolved objects -------------------------------------------------------------------------

TriMesh sodaCan() {
  // The underside is an inward dome (a spherical cap through the centre at 10 mm and its rim
  // at r = 22 mm, z = 2.5 mm) inside a standing ring, as on a real can.
  const double rim_r = 0.022, rim_z = 0.0025, top_z = 0.010, drop = top_z - rim_z;
  const double rho = (rim_r * rim_r + drop * drop) / (2 * drop);
  const double rim_deg = std::acos(rim_r / rho) / kDeg;
  Profile p(0, top_z);
  p.arc(0, top_z - rho, rho, 90, rim_deg, 8)
      .arc(0.0245, 0.0025, 0.0025, 180, 330, 6)  // standing ring
      .to(0.0310, 0.0065)                         // chime
      .ease(0.0330, 0.0140, 4)
      .to(0.0330, 0.1040)                         // body, 66 mm across
      .ease(0.0275, 0.1160, 6)                    // necked shoulder
      .to(0.0275, 0.1195)
      .arc(0.0265, 0.1195, 0.0010, 0, 180, 4)     // rolled rim
      .to(0.0255, 0.1170)
      .to(0.0240, 0.1165)
      .to(0, 0.1165);                             // lid, recessed below the rim
  return lathe(p, kAround);
}

// A PET bottle: a base standing on its rim, a body with a grip waist, a shoulder easing into the
// neck, a support ring and a screw cap 27 mm tall above the neck.
struct BottleSpec {
  double radius;                                   // body [m]
  double waist_depth;                              // [m] how much narrower the grip waist is
  double waist_start, waist_middle, waist_end;     // [m] heights
  double shoulder_start, neck;                     // [m] heights: body top, neck bottom
  int shoulder_steps;
};

TriMesh bottleOf(const BottleSpec& b) {
  const double r = b.radius, neck_r = 0.0135;
  Profile p(0, 0.003);  // base pushed in slightly so it stands on its rim
  p.to(r - 0.005, 0)
      .arc(r - 0.005, 0.005, 0.005, 270, 360, 5)
      .to(r, b.waist_start)
      .ease(r - b.waist_depth, b.waist_middle, 4)  // grip waist
      .ease(r, b.waist_end, 4)
      .to(r, b.shoulder_start)
      .ease(neck_r, b.neck, b.shoulder_steps)      // shoulder into the neck
      .to(neck_r, b.neck + 0.004)
      .to(0.0175, b.neck + 0.0045)                 // support ring below the cap
      .to(0.0175, b.neck + 0.0065)
      .to(neck_r, b.neck + 0.007)
      .to(neck_r, b.neck + 0.009)
      .to(0.0155, b.neck + 0.009)                  // screw cap
      .to(0.0155, b.neck + 0.026)
      .arc(0.0145, b.neck + 0.026, 0.001, 0, 90, 3)
      .to(0, b.neck + 0.027);
  return lathe(p, kAround);
}

// Half-litre water bottle, 65 mm across, 199 mm tall.
TriMesh bottle() { return bottleOf({0.0325, 0.003, 0.085, 0.095, 0.105, 0.125, 0.172, 12}); }

// A tapered drinking vessel with a cavity: the profile runs out along the base, up the outer
// wall, over a rounded lip, down the inner wall and in along the floor.
struct VesselSpec {
  double r_bottom, r_top, height;  // outer wall from (r_bottom, 0) to (r_top, height)
  double wall, floor;              // thicknesses
  double fillet;                   // outer bottom edge radius
};

TriMesh vessel(const VesselSpec& v, double base_recess) {
  const double taper = std::atan2(v.r_top - v.r_bottom, v.height);
  const double outer_at = v.r_bottom;  // outer wall: r = outer_at + z tan(taper)
  const double inner_at = v.r_bottom - v.wall / std::cos(taper);
  // Fillet centre where a circle of radius `fillet` touches both the base and the outer wall.
  const double fillet_r = outer_at + v.fillet * std::tan(taper) - v.fillet / std::cos(taper);
  // With a recess the vessel stands on a 3 mm foot ring and the base inside it is raised.
  Profile p(0, base_recess);
  if (base_recess > 0) p.to(fillet_r - 0.004, base_recess).to(fillet_r - 0.003, 0);
  p.to(fillet_r, 0)
      .arc(fillet_r, v.fillet, v.fillet, 270, 360 - taper / kDeg, 4)
      .to(v.r_top, v.height);
  const double lip = 0.5 * (v.r_top - (inner_at + v.height * std::tan(taper)));
  p.arc(v.r_top - lip, v.height, lip, 0, 180, 8)
      .to(inner_at + v.floor * std::tan(taper), v.floor)
      .to(0, v.floor);
  return lathe(p, kAround);
}

TriMesh cup() { return vessel({0.030, 0.040, 0.110, 0.003, 0.005, 0.003}, 0); }

TriMesh mugBody() { return vessel({0.040, 0.040, 0.0925, 0.005, 0.008, 0.002}, 0.0015); }

// D-shaped handle: an elliptical section swept along a half circle in the x-z plane, bulging
// out along +x from the mug wall (outer radius 40 mm). Its ends run on 3 mm into the wall so
// the two shells overlap instead of leaving a seam a physics engine could catch on.
TriMesh mugHandle() {
  const double wall_r = 0.040, centre_z = 0.050, bend = 0.025, embed = 0.003;
  const double end = kPi / 2 + std::asin(embed / bend);
  SweepSpec spec;
  spec.path = [=](double s) {
    const double phi = -end + 2 * end * s;
    return Vec3(wall_r + bend * std::cos(phi), 0, centre_z + bend * std::sin(phi));
  };
  spec.binormal_hint = Vec3::UnitY();  // normal is then radial in the x-z plane
  spec.section = [](double, double theta) { return Vec2(0.0045 * std::cos(theta), 0.0065 * std::sin(theta)); };
  spec.stations = uniformStations(32);
  spec.segments = 24;
  return sweep(spec);
}

TriMesh sprayBottleBody() {
  Profile p(0, 0);
  p.to(0.031, 0)
      .arc(0.031, 0.004, 0.004, 270, 360, 4)
      .to(0.035, 0.125)                            // body, 70 mm across
      .ease(0.0155, 0.158, 12)                     // shoulder
      .to(0.0155, 0.163)
      .to(0.0190, 0.163)                           // screw collar of the trigger head
      .to(0.0190, 0.180)
      .arc(0.0180, 0.180, 0.001, 0, 90, 2)
      .to(0, 0.181);
  return lathe(p, kAround);
}

// Trigger head: a rounded block on the collar, overhanging forward (+x) where the nozzle is.
// Its base sits 3 mm into the collar so the shells overlap.
TriMesh sprayBottleHead() {
  TriMesh head = chamferedBox({0.060, 0.028, 0.036}, 0.005);
  head.transform(makePose({0.011, 0, 0.178 + 0.018}));
  return head;
}

// --- other primitives ---------------------------------------------------------------------------

TriMesh ball() { return uvSphere(0.035, 24, kAround); }

// 9.5 cm long, so that standing on its end it is no taller than the 10 cm the paper set is squashed to.
TriMesh cerealBox() { return box({0.095, 0.055, 0.190}); }

TriMesh block() { return chamferedBox({0.060, 0.060, 0.060}, 0.004); }

// Lying on its side, curved in the table plane: a ridged (rounded-pentagon) section swept along
// an 80-degree arc of radius 14 cm, swelling from a 9 mm stem to 37 mm and back to the tip nub.
TriMesh banana() {
  const double arc_r = 0.14, arc = 80 * kDeg, stem = 0.07;  // stem: fraction of the length
  const double thin = 0.0045, thick = 0.0185;
  SweepSpec spec;
  spec.path = [=](double s) {
    const double a = -arc / 2 + arc * s;
    return Vec3(arc_r * std::cos(a), arc_r * std::sin(a), 0);
  };
  spec.binormal_hint = Vec3::UnitZ();  // sections stand vertical; theta = -90 deg points down
  spec.section = [=](double s, double theta) {
    // Clamped: rounding can put the last station a hair past 1, where sin() turns negative.
    const double u = std::clamp((s - stem) / (1 - stem), 0.0, 1.0);
    const double r = thin + (thick - thin) * std::pow(std::max(0.0, std::sin(kPi * u)), 0.7);
    // Five ridges; phase puts a flat face (not a ridge) at the bottom so it lies steadily.
    const double ridged = r * (1 + 0.04 * std::cos(5 * (theta - 18 * kDeg)));
    return Vec2(ridged * std::cos(theta), ridged * std::sin(theta));
  };
  spec.stations = {0, stem / 2};
  // Cosine spacing: dense where the radius changes fast, near both ends of the fruit.
  const int n = 40;
  for (int k = 0; k <= n; ++k) spec.stations.push_back(stem + (1 - stem) * 0.5 * (1 - std::cos(kPi * k / n)));
  spec.segments = 30;  // a multiple of 5, so every ridge gets the same samples
  return sweep(spec);
}

// Stand-up toothpaste tube on its flip-top cap: round at the cap, flattening upward into a
// crimped seam. Half-widths along x and y at height z; continuous so station rounding is harmless.
Vec2 tubeHalfWidths(double z) {
  const double r0 = 0.021, seam_a = kPi * r0 / 2, seam_b = 0.001;  // flattening keeps the perimeter
  // Cap: chamfered bottom edge, cap body, groove at the cap joint, up to the tube's radius.
  static const double cap[][2] = {{0, 0.0205},      {0.0015, 0.0215}, {0.020, 0.0215},
                                  {0.0203, 0.0200}, {0.0213, 0.0200}, {0.022, r0}};
  if (z <= 0.022) {
    for (int k = 1; k < 6; ++k) {
      if (z <= cap[k][0]) {
        const double w = (z - cap[k - 1][0]) / (cap[k][0] - cap[k - 1][0]);
        return Vec2::Constant(cap[k - 1][1] + w * (cap[k][1] - cap[k - 1][1]));
      }
    }
  }
  if (z >= 0.170) return {seam_a, seam_b};
  const double u = (z - 0.022) / (0.170 - 0.022);
  const double w = u * u * (3 - 2 * u);
  return {r0 + (seam_a - r0) * w, r0 + (seam_b - r0) * w};
}

TriMesh tube() {
  const double length = 0.180;
  SweepSpec spec;
  spec.path = [=](double s) { return Vec3(0, 0, length * s); };
  spec.binormal_hint = Vec3::UnitY();  // section x along the seam, y across the flat
  spec.section = [=](double s, double theta) {
    const Vec2 half = tubeHalfWidths(length * s);
    return Vec2(half.x() * std::cos(theta), half.y() * std::sin(theta));
  };
  for (double z : {0.0, 0.0015, 0.020, 0.0203, 0.0213}) spec.stations.push_back(z / length);
  const int n = 30;
  for (int k = 0; k <= n; ++k) spec.stations.push_back((0.022 + (0.170 - 0.022) * k / n) / length);
  spec.stations.push_back(1.0);
  spec.segments = kAround;
  return sweep(spec);
}

// --- full-size recipes ------------------------------------------------------------------------

// 1 litre PET water bottle: 72 mm across, 250 mm tall (typical of 1 l still-water bottles).
TriMesh bottleTall() { return bottleOf({0.036, 0.0035, 0.095, 0.110, 0.125, 0.160, 0.223, 14}); }

// Family-size cereal box standing upright: 19 x 7 x 25 cm (a 375 g box).
TriMesh cerealBoxTall() { return box({0.190, 0.070, 0.250}); }

// Crisps tube (as Pringles): 75 mm across, 230 mm tall, rolled rim at the lid.
TriMesh snackCan() {
  Profile p(0, 0);
  p.to(0.0355, 0)
      .arc(0.0355, 0.002, 0.002, 270, 360, 3)
      .to(0.0375, 0.226)
      .arc(0.0365, 0.226, 0.001, 0, 90, 2)         // lid rim
      .to(0.0355, 0.227)
      .to(0.0355, 0.229)
      .arc(0.0345, 0.229, 0.001, 0, 90, 2)
      .to(0, 0.230);
  return lathe(p, kAround);
}

// --- placement --------------------------------------------------------------------------------

// The database's frame convention: base at z = 0 and the centroid on the z axis. Then snap to the
// printed precision so what we report is what a reader of the files computes.
void placeOnTable(ObjectRecipe& object) {
  const ObjectSummary summary = summarize(object);
  const Vec3 shift(-summary.centroid.x(), -summary.centroid.y(), -summary.bounds.min().z());
  for (ObjectMesh& part : object.meshes) {
    for (Vec3& v : part.mesh.vertices) {
      v += shift;
      for (int k = 0; k < 3; ++k) v[k] = snapToPrinted(v[k], kMeshDecimals);
    }
  }
}

}  // namespace

ObjectSummary summarize(const ObjectRecipe& object) {
  ObjectSummary summary;
  Vec3 moment = Vec3::Zero();
  for (const ObjectMesh& part : object.meshes) {
    const SolidProperties props = solidProperties(part.mesh);
    summary.volume += props.volume;
    moment += props.volume * props.centroid;
    summary.bounds.extend(part.mesh.bounds());
  }
  summary.mass = object.density * summary.volume;
  if (summary.volume > 0) summary.centroid = moment / summary.volume;
  return summary;
}

// The SDH reaches about 0.22 m below its palm, and the planner keeps the palm above the tallest
// object (zmax) while the fingertips touch below the lowest (zmin): zmax - zmin must stay under
// ~0.10 m, and the proximal links (14 mm capsules around axes 0.09 m below the palm) must clear
// zmax too. Taller recipes are squashed to this height (widths, which the grasp depends on, stay).
constexpr double kMaxObjectHeight = 0.10;

static void fitHeight(ObjectRecipe& object, double max_height) {
  Eigen::AlignedBox3d box;
  for (const ObjectMesh& part : object.meshes) box.extend(part.mesh.bounds());
  const double height = box.max().z() - box.min().z();
  if (height <= max_height) return;
  const double k = max_height / height;
  for (ObjectMesh& part : object.meshes) {
    part.mesh.transform(makePose(Vec3(0, 0, -box.min().z())));
    part.mesh.scale(Vec3(1, 1, k));
  }
}

std::vector<ObjectRecipe> makeObjectDatabase() {
  // Colours: HSV saturation 0.9, value 0.92, hues 0 30 60 90 130 175 205 240 275 315 degrees
  // (red can, orange box, yellow banana, lime tube, green bottle, cyan sprayer, azure cup, blue
  // ball, purple mug, magenta block): every pair at least 30 degrees apart for segmentation.
  std::vector<ObjectRecipe> db = {
      {"mug", "ceramic coffee mug with a D-shaped handle; hollow, glass stands in for ceramic", "glass", 2300,
       {0.57, 0.09, 0.92}, {{"body", "mug.obj", mugBody()}, {"handle", "mug_handle.obj", mugHandle()}}},
      {"bottle", "small PET water bottle, two-thirds full, with grip waist and screw cap (10 cm)", "plastic", 700,
       {0.09, 0.92, 0.23}, {shell("bottle", bottle())}},
      {"soda_can", "small (250 ml) aluminium drinks can, full", "aluminum", 860, {0.92, 0.09, 0.09},
       {shell("soda_can", sodaCan())}},
      {"cereal_box", "single-serve cereal box, 9.5 x 5.5 x 10 cm", "cardboard", 150, {0.92, 0.51, 0.09},
       {shell("cereal_box", cerealBox())}},
      {"ball", "7 cm rubber ball", "rubber", 550, {0.09, 0.09, 0.92}, {shell("ball", ball())}},
      {"banana", "banana lying on its side, curved in the table plane, with five ridges", "plastic", 950,
       {0.92, 0.92, 0.09}, {shell("banana", banana())}},
      {"cup", "tapered plastic tumbler with 3 mm walls; hollow", "plastic", 1050, {0.09, 0.58, 0.92},
       {shell("cup", cup())}},
      {"spray_bottle", "small trigger spray bottle, half full; the head overhangs forward (+x) (10 cm)", "plastic", 600,
       {0.09, 0.92, 0.85},
       {{"body", "spray_bottle.obj", sprayBottleBody()}, {"head", "spray_bottle_head.obj", sprayBottleHead()}}},
      {"block", "6 cm wooden toy block with chamfered edges", "wood", 650, {0.92, 0.09, 0.71},
       {shell("block", block())}},
      {"tube", "travel toothpaste tube standing on its flip-top cap, flattening to a crimped seam (10 cm)", "plastic", 1200,
       {0.51, 0.92, 0.09}, {shell("tube", tube())}},
  };
  for (ObjectRecipe& object : db) fitHeight(object, kMaxObjectHeight);
  // Full-size objects: everyday heights, not squashed. Each keeps the colour of its paper
  // counterpart (the camera sees one object at a time; colours differ within a set).
  const std::vector<ObjectRecipe> full_size = {
      {"bottle_tall", "1 l PET water bottle, half full, 7.2 cm across and 25 cm tall", "plastic", 530,
       {0.09, 0.92, 0.23}, {shell("bottle_tall", bottleTall())}, "full_size"},
      {"cereal_box_tall", "family-size cereal box, 19 x 7 x 25 cm, 375 g of cereal", "cardboard", 130,
       {0.92, 0.51, 0.09}, {shell("cereal_box_tall", cerealBoxTall())}, "full_size"},
      {"spray_bottle_tall", "500 ml trigger spray bottle, half full, 21.4 cm; the head overhangs forward (+x)",
       "plastic", 600, {0.09, 0.92, 0.85},
       {{"body", "spray_bottle_tall.obj", sprayBottleBody()}, {"head", "spray_bottle_tall_head.obj", sprayBottleHead()}},
       "full_size"},
      {"tube_tall", "large (125 ml) toothpaste tube standing on its flip-top cap, 18 cm, flattening to a crimped seam",
       "plastic", 1200, {0.51, 0.92, 0.09}, {shell("tube_tall", tube())}, "full_size"},
      {"snack_can", "crisps tube, 7.5 cm across and 23 cm tall, 165 g of crisps in a card can", "cardboard", 190,
       {0.92, 0.09, 0.09}, {shell("snack_can", snackCan())}, "full_size"},
  };
  db.insert(db.end(), full_size.begin(), full_size.end());
  for (ObjectRecipe& object : db) placeOnTable(object);
  return db;
}

}  // namespace graspsim::objectgen
