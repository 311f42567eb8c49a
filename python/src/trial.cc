// run_trial: one full trial (docs/method.md "Evaluation") through the library's runTrial, the same
// call as `graspsim trial`; the result is the typed TrialResult in its one JSON form
// (docs/results-format.md) as a dict, the trial directory as the CLI writes it.
#include <optional>

#include <pybind11/stl.h>

#include "grasp/results/result_json.h"
#include "grasp/trial/trial.h"
#include "python/src/bindings.h"
#include "python/src/trial_args.h"

namespace graspsim::python {

TrialConfig trialConfigFor(const ObjectArgs& a) {
  if (a.object.empty() && a.mesh.empty()) throw InputError(SourceLoc{"object", 0}, "give object=NAME or mesh=FILE");
  TrialConfig c;
  c.object.name = a.object;
  c.object.mesh = a.mesh;
  c.object.scale = a.scale;
  c.object.fit = a.fit;
  c.support = a.support;
  c.placement.x = a.x;
  c.placement.y = a.y;
  c.placement.yaw = a.yaw;
  c.seed = a.seed;
  return c;
}

namespace {

struct TrialArgs {
  int case_id = 1;
  std::string engine = kCommandDefaultEngine, height_source;
  std::optional<double> friction, grip_friction;
  bool write_report = false;
  bool write_recording = true;
};

py::object runTrialFor(const ObjectArgs& object, const TrialArgs& t, const std::string& out) {
  TrialConfig c = trialConfigFor(object);
  c.case_id = t.case_id;
  c.engine = t.engine;
  if (t.friction) c.object.friction = *t.friction;
  if (t.grip_friction) c.object.grip_friction = *t.grip_friction;
  if (!t.height_source.empty()) {
    if (t.height_source != "blind" && t.height_source != "depth")
      throw InputError(SourceLoc{"height_source", 0}, "must be 'blind' or 'depth', not '" + t.height_source + "'");
    c.planner.height_source = t.height_source == "depth" ? HeightSource::Depth : HeightSource::Blind;
  }
  c.write_report = t.write_report;
  c.write_recording = t.write_recording;
  nlohmann::json result;
  {
    py::gil_scoped_release release;  // a trial takes seconds; other Python threads may run
    result = resultToJson(runTrial(c, assetDir(), out));
  }
  return toPython(result);
}

}  // namespace

void bindTrial(py::module_& m) {
  m.def("run_trial",
        [](const std::string& out, const std::string& object, const std::string& mesh, double scale, double fit, int support,
           double x, double y, double yaw, uint64_t seed, int case_id, const std::string& engine,
           std::optional<double> friction, std::optional<double> grip_friction, const std::string& height_source,
           bool write_report, bool write_recording) {
          return runTrialFor(ObjectArgs{object, mesh, scale, fit, support, x, y, yaw, seed},
                             TrialArgs{case_id, engine, height_source, friction, grip_friction, write_report, write_recording},
                             out);
        },
        py::arg("out"), py::kw_only(), GRASPSIM_PY_OBJECT_ARGS, py::arg("case") = 1, py::arg("engine") = kCommandDefaultEngine,
        py::arg("friction") = py::none(), py::arg("grip_friction") = py::none(), py::arg("height_source") = "",
        py::arg("write_report") = false, py::arg("write_recording") = true,
        "One full trial, as `graspsim trial`: writes result.json, plan.json, camera.png, scene.xml, recording.gsrec "
        "(not with write_recording=False: ~7 MB a trial) and report.png (with write_report) into `out` and returns "
        "the result (docs/results-format.md) as a dict. "
        "Outcomes other than success are results, not exceptions; bad arguments raise InputError.");
}

}  // namespace graspsim::python
