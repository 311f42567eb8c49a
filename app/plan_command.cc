// graspsim plan (--object NAME | --mesh FILE [--scale S | --fit SIZE]) [--support K] --out plan.json [--report plan.png]
// Step 1 of the method alone: camera image -> blob -> bounding volume -> f2D search with every
// candidate collision-checked and IK-checked.
#include <filesystem>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "core/kinematics/forward.h"
#include "grasp/planning/plan_json.h"
#include "grasp/report/plan_report.h"
#include "grasp/trial/object_fit.h"
#include "grasp/trial/object_scene.h"
#include "grasp/trial/perception.h"
#include "grasp/trial/database_heights.h"
#include "grasp/trial/support_modes.h"
#include "render/png_io.h"
#include "app/commands.h"

namespace graspsim::cli {

namespace {

struct PlanOptions {
  ObjectSource object;
  int support = 0;
  std::string out, report, config_file, volume = "prism", height_source;
  uint64_t seed = 1;
  int threads = 2;
};

// The planner config of `plan`: defaults, --config, the options, blind heights from the database.
PlannerConfig plannerConfigFor(const PlanOptions& o) {
  PlannerConfig config;
  config.seed = o.seed;
  config.threads = o.threads;
  config.volume = o.volume == "view_cone" ? BoundingVolumeKind::ViewCone : BoundingVolumeKind::Prism;
  if (!o.config_file.empty()) readPlannerConfigFile(o.config_file, config);
  if (!o.height_source.empty()) config.height_source = o.height_source == "depth" ? HeightSource::Depth : HeightSource::Blind;
  if (config.height_source == HeightSource::Blind)
    resolveDatabaseHeights(config, assetDir(), heightSetFor(assetDir(), o.object.name, !o.object.mesh.empty()));
  return config;
}

int runPlan(const PlanOptions& o) {
  const ObjectScene scene = buildObjectScene(assetDir(), o.object);
  const SceneModel& m = *scene.model;
  for (const std::string& note : meshObjectNotes(scene, handSpan(HandModel(scene.model))))
    std::cerr << "graspsim plan: " << note << "\n";
  if (o.support < 0) throw InputError(SourceLoc{"--support", 0}, "must be >= 0");
  const SupportMode mode = supportModeOrThrow(scene, o.support, "--support");
  SimState state = makeInitialState(m);
  setFloatingPose(m, state, m.bodies[scene.object_body].frame, mode.X_WB);

  const PlannerConfig config = plannerConfigFor(o);

  render::Renderer renderer;
  const render::RenderModel render_model(m);
  const Perception seen = perceive(renderer, render_model, m, state, scene.object_body);
  if (!seen.blob.found) {
    std::cerr << "graspsim plan: no object found in the camera image: " << seen.blob.problem << "\n";
    return 1;
  }
  const ApproachPlanner planner(scene.model, config);
  const PlanResult plan = planner.plan(seen.blob.contour, seen.camera.X_WC.translation(), &seen.heights);

  nlohmann::json j = planToJson(plan, config);
  j["object"] = o.object.label();
  j["support"] = {{"index", o.support}, {"probability", mode.probability}, {"height", mode.height}};
  nlohmann::json outline = nlohmann::json::array();
  for (const auto& p : seen.blob.outline_px) outline.push_back({p.x(), p.y()});
  j["blob"] = {{"area_px", seen.blob.area_px},
               {"centroid_px", {seen.blob.centroid_px.x(), seen.blob.centroid_px.y()}},
               {"outline_px", outline},
               {"contour_area_m2", seen.blob.contour.area()},
               {"contour_centroid_m", {seen.blob.contour.centroid().x(), seen.blob.contour.centroid().y()}}};
  std::ofstream(o.out) << j.dump(2) << "\n";
  if (!o.report.empty())
    render::writePng(o.report, drawPlanReport(seen, plan, "graspsim plan: " + o.object.label() + ", support mode " +
                                                                   std::to_string(o.support)));
  std::cout << "planned '" << o.object.label() << "' (support " << o.support << ") in " << plan.seconds << " s: "
            << plan.verified << " candidates verified (" << (plan.seconds > 0 ? plan.verified / plan.seconds : 0)
            << " per second), " << plan.ranked.size() << " accepted, " << plan.rejected_collision << " collide, "
            << plan.rejected_unreachable << " unreachable, " << plan.missed_boundary << " of " << plan.evaluated
            << " samples miss the boundary\n";
  if (!plan.found()) {
    std::cout << "no approach found (no_approach)\n";
    return 1;
  }
  const Approach& a = plan.chosen();
  std::cout << "chosen: x " << a.x << " y " << a.y << " theta " << a.theta << " phi " << a.phi << " h " << a.h << " f2D "
            << a.objective.terms.f2d << "\nwrote " << o.out << (o.report.empty() ? "" : " and " + o.report) << "\n";
  return 0;
}

}  // namespace

void addObjectOptions(CLI::App* cmd, ObjectSource& object) {
  auto* name = cmd->add_option("--object", object.name, "Database object (assets/objects/objects.json) or foreign object (assets/objects/foreign/foreign.json)");
  auto* mesh = cmd->add_option("--mesh", object.mesh,
                               "Any mesh file instead (.stl .obj .ply .off .dae .gltf .glb .3mf); repaired on import, "
                               "open ones get the mass properties of their convex hull");
  name->excludes(mesh);
  auto* scale = cmd->add_option("--scale", object.scale, "Scale of --mesh (e.g. 0.001 for millimetres)")->capture_default_str();
  cmd->add_option("--fit", object.fit, "Scale --mesh so that its largest extent is SIZE [m] (instead of --scale)")
      ->excludes(scale);
  cmd->add_option("--density", object.density, "Density of --mesh [kg/m^3]")->capture_default_str();
  cmd->add_option("--material", object.material, "Material of --mesh (see docs/scene-format.md)")->capture_default_str();
  cmd->add_option("--friction", object.friction, "Override the object's friction with everything (e.g. 0)");
  cmd->add_option("--grip-friction", object.grip_friction,
                  "Override the object's friction with the robot only (hand and arm; the table keeps its own)");
  addAllowPathOption(cmd, object.allowed_dirs);
}

Runner addPlanCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("plan", "Plan an approach from the overhead camera image of one object (step 1 of the "
                                         "method); write the ranked approaches as JSON and optionally a report PNG.");
  auto o = std::make_shared<PlanOptions>();
  addObjectOptions(cmd, o->object);
  cmd->add_option("--support", o->support, "Support mode (0 = most probable resting pose)")->capture_default_str();
  cmd->add_option("--out", o->out, "Output JSON file")->required();
  cmd->add_option("--report", o->report, "Report PNG (camera image, contour, bounding volume, candidates)");
  cmd->add_option("--config", o->config_file, "Planner parameters as JSON (docs/approach-objective.md)");
  cmd->add_option("--height-source", o->height_source, "Object heights: blind (database limits) or depth (camera depth image); overrides the config")
      ->check(CLI::IsMember({"blind", "depth"}));
  cmd->add_option("--volume", o->volume, "Bounding volume: prism or view_cone")
      ->check(CLI::IsMember({"prism", "view_cone"}))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Random seed of the search")->capture_default_str();
  cmd->add_option("--threads", o->threads, "Worker threads for candidate verification")->capture_default_str();
  return [o]() {
    if (o->object.name.empty() && o->object.mesh.empty())
      throw InputError(SourceLoc{"graspsim plan", 0}, "give --object NAME or --mesh FILE");
    return runPlan(*o);
  };
}

}  // namespace graspsim::cli
