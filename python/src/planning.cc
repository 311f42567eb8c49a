// plan: step 1 of the method alone (camera image -> blob -> bounding volume -> f2D search with
// every candidate collision- and IK-checked), through the trial's own setup, perceive and plan
// phases, so a Python plan is the plan a trial of the same object, placement and seed makes.
#include <filesystem>

#include <pybind11/stl.h>

#include "grasp/planning/plan_json.h"
#include "grasp/trial/trial_phases.h"
#include "python/src/bindings.h"
#include "python/src/trial_args.h"

namespace graspsim::python {

namespace {

nlohmann::json planFor(const ObjectArgs& args, const std::string& height_source, const std::string& out) {
  TrialConfig cfg = trialConfigFor(args);
  cfg.planner.seed = cfg.seed;  // as runTrial passes it down
  if (height_source == "depth") cfg.planner.height_source = HeightSource::Depth;
  else if (!height_source.empty() && height_source != "blind")
    throw InputError(SourceLoc{"height_source", 0}, "must be 'blind' or 'depth', not '" + height_source + "'");
  cfg.validate();
  std::filesystem::create_directories(out);
  const TrialSetup setup = setupTrial(cfg, assetDir(), out);
  const Perception seen = perceivePhase(setup, homeState(setup, cfg), out);
  if (!seen.blob.found) throw InputError(SourceLoc{"plan", 0}, "no object found in the camera image: " + seen.blob.problem);
  const PlanResult plan = planPhase(setup, cfg, seen, out);
  nlohmann::json j = planToJson(plan, setup.planner);
  j["found"] = plan.found();
  return j;
}

}  // namespace

void bindPlanning(py::module_& m) {
  m.def("plan",
        [](const std::string& out, const std::string& object, const std::string& mesh, double scale, double fit, int support,
           double x, double y, double yaw, uint64_t seed, const std::string& height_source) {
          nlohmann::json j;
          {
            py::gil_scoped_release release;
            j = planFor(ObjectArgs{object, mesh, scale, fit, support, x, y, yaw, seed}, height_source, out);
          }
          return toPython(j);
        },
        py::arg("out"), py::kw_only(), GRASPSIM_PY_OBJECT_ARGS, py::arg("height_source") = "",
        "Plan the approach for an object as a trial would (docs/approach-objective.md): writes scene.xml, camera.png "
        "and plan.json into `out`, returns the plan as a dict ('found', 'chosen', 'ranked', counts, ...).");
}

}  // namespace graspsim::python
