#include "grasp/trial/shared_approach.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "core/io/durable_files.h"
#include "grasp/planning/plan_json.h"
#include "grasp/trial/trial_phases.h"

namespace graspsim {

namespace fs = std::filesystem;

namespace {

// Fields appended with a separator each; numbers as their exact bits, so that equal keys mean
// equal values (NaN friction overrides included), not values that print alike.
class KeyText {
 public:
  KeyText& add(const std::string& s) {
    text_ += std::to_string(s.size()) + ':' + s + ';';
    return *this;
  }
  KeyText& add(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    return add(std::to_string(bits));
  }
  KeyText& add(long long v) { return add(std::to_string(v)); }
  KeyText& add(const VecX& v) {
    add(static_cast<long long>(v.size()));
    for (Eigen::Index i = 0; i < v.size(); ++i) add(v[i]);
    return *this;
  }
  KeyText& add(const Pose& X) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) add(X.matrix()(r, c));
    return *this;
  }
  std::string str() const { return text_; }

 private:
  std::string text_;
};

// The file's bytes, or nothing when it cannot be read whole.
std::optional<std::string> readBytes(const std::string& path) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  if (!(bytes << in.rdbuf()) || bytes.str().size() != size) return std::nullopt;
  return bytes.str();
}

// Every planner setting: its JSON form and the two names that form leaves out.
std::string plannerSettings(const PlannerConfig& c) {
  return KeyText().add(plannerConfigToJson(c).dump()).add(c.arm_device).add(c.arm_flange).str();
}

// A field added to one of these must be added to the key if perception, planning or the trial's
// setup reads it: these fail to compile until the sizes here are updated (checked where they are
// known: x86-64, libstdc++).
#if defined(__x86_64__) && defined(__GLIBCXX__)
static_assert(sizeof(ObjectSource) == 160, "new ObjectSource field: add it to approachSharingKey if setup reads it");
static_assert(sizeof(PlacementSampling) == 64, "new PlacementSampling field: add it to approachSharingKey");
static_assert(sizeof(PlannerConfig) == 312, "new PlannerConfig field: add it to plannerSettings unless its JSON has it");
static_assert(sizeof(TrialConfig) == 1032, "new TrialConfig field: add it to approachSharingKey if setup, perception or planning read it");
#endif

}  // namespace

std::string approachSharingKey(const TrialConfig& cfg) {
  KeyText k;
  const ObjectSource& o = cfg.object;
  k.add(o.name).add(o.mesh).add(o.scale).add(o.fit).add(o.density).add(o.material).add(o.friction).add(o.grip_friction);
  k.add(static_cast<long long>(o.allowed_dirs.size()));
  for (const std::string& d : o.allowed_dirs) k.add(d);
  k.add(static_cast<long long>(cfg.support));
  k.add(cfg.placement.x).add(cfg.placement.y).add(cfg.placement.yaw).add(static_cast<long long>(cfg.placement.index));
  k.add(cfg.sampling ? 1LL : 0LL);
  if (const auto& s = cfg.sampling) {
    k.add(static_cast<long long>(s->count)).add(s->x_min).add(s->x_max).add(s->y_min).add(s->y_max).add(s->yaw_min);
    k.add(s->yaw_max).add(s->first_centred ? 1LL : 0LL);
  }
  k.add(static_cast<long long>(cfg.seed));
  k.add(plannerSettings(cfg.planner));
  return k.str();
}

std::string approachInputs(const TrialConfig& cfg, const std::string& asset_dir, const TrialSetup& setup,
                           const SimState& home) {
  KeyText k;
  k.add(approachSharingKey(cfg)).add(asset_dir).add(plannerSettings(setup.planner));
  k.add(home.q);
  for (const Pose& X : home.X_W_floating) k.add(X);
  return k.str();
}

const SharedApproach* ApproachMemo::find(const std::string& inputs) const {
  for (const Kept& k : kept_)
    if (k.inputs == inputs) return &k.approach;
  return nullptr;
}

void ApproachMemo::keep(std::string inputs, const PlanResult& plan, const std::string& trial_dir) {
  auto camera = readBytes((fs::path(trial_dir) / "camera.png").string());
  auto plan_json = readBytes((fs::path(trial_dir) / "plan.json").string());
  if (!camera || !plan_json) return;
  file_bytes_ += camera->size() + plan_json->size();
  kept_.push_front({std::move(inputs), SharedApproach{plan, std::move(*camera), std::move(*plan_json)}});
  while (kept_.size() > 1 && (kept_.size() > kMaxKept || file_bytes_ > kMaxKeptFileBytes)) {
    file_bytes_ -= kept_.back().approach.camera_png.size() + kept_.back().approach.plan_json.size();
    kept_.pop_back();
  }
}

void ApproachMemo::writeFiles(const SharedApproach& approach, const std::string& trial_dir) {
  writeFileAtomically((fs::path(trial_dir) / "camera.png").string(), approach.camera_png);
  writeFileAtomically((fs::path(trial_dir) / "plan.json").string(), approach.plan_json);
}

}  // namespace graspsim
