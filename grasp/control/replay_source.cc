#include "grasp/control/replay_source.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "core/kinematics/forward.h"

namespace graspsim {

namespace {

int modelJointOrThrow(const SceneModel& model, const std::string& name, const std::string& path) {
  const int j = model.findJoint(name);
  if (j < 0) throw InputError(SourceLoc{path, 0}, "recorded joint '" + name + "' is not in the trial's scene");
  return j;
}

const ControlStreamHeader& controlHeaderOrThrow(const Recording& rec, const std::string& path) {
  if (!rec.control)
    throw InputError(SourceLoc{path, 0}, "recording has no control stream (recorded before graspsim wrote one, or not by a trial)");
  return *rec.control;
}

}  // namespace

ReplayHand::ReplayHand(const SceneModel& model, const Recording& rec, const std::string& path)
    : model_(model), path_(path), header_(controlHeaderOrThrow(rec, path)), state_(makeInitialState(model)) {
  for (const auto& name : rec.header->at("joints")) recorded_joint_.push_back(modelJointOrThrow(model, name.get<std::string>(), path));
  commanded_slot_.assign(model.joints.size(), -1);
  for (size_t k = 0; k < header_.joints.size(); ++k) commanded_slot_[modelJointOrThrow(model, header_.joints[k], path)] = static_cast<int>(k);
  targets_.assign(header_.joints.size() * 2, 0.0);
}

void ReplayHand::load(const ControlSamples& s, size_t k, bool take_targets) {
  const size_t nj = recorded_joint_.size();
  state_.time = s.time[k];
  for (size_t i = 0; i < nj; ++i) {
    state_.q[recorded_joint_[i]] = s.q[k * nj + i];
    state_.qd[recorded_joint_[i]] = s.qd[k * nj + i];
  }
  forwardKinematics(model_, state_);
  if (take_targets) std::copy_n(s.target.begin() + static_cast<long>(k * targets_.size()), targets_.size(), targets_.begin());
}

int ReplayHand::slotOrThrow(int joint) const {
  const int slot = joint >= 0 && joint < static_cast<int>(commanded_slot_.size()) ? commanded_slot_[joint] : -1;
  if (slot < 0)
    throw InputError(SourceLoc{path_, 0}, "the controller uses joint '" + model_.joints.at(joint).name +
                                              "', which the recording's control stream does not command");
  return slot;
}

double ReplayHand::positionGain(int joint) const { return header_.kp[slotOrThrow(joint)]; }

void ReplayHand::commandJoint(int joint, double q_target, double qd_target) {
  const int slot = slotOrThrow(joint);
  targets_[2 * slot] = q_target;
  targets_[2 * slot + 1] = qd_target;
}

ReplayTactile::ReplayTactile(const SceneModel& model, const Recording& rec, const std::string& path)
    : slot_(model.sensors.size(), -1) {
  const auto& pads = rec.header->at("tactile");
  frames_.resize(pads.size());
  for (size_t p = 0; p < pads.size(); ++p) {
    const std::string name = pads[p].at("name").get<std::string>();
    const int sensor = model.findSensor(name);
    if (sensor < 0) throw InputError(SourceLoc{path, 0}, "recorded tactile pad '" + name + "' is not in the trial's scene");
    slot_[sensor] = static_cast<int>(p);
  }
}

void ReplayTactile::load(const ControlSamples& s, size_t k) {
  const size_t np = frames_.size();
  for (size_t p = 0; p < np; ++p) {
    const double* v = s.tactile.data() + (k * np + p) * ControlSamples::kPadFields;
    TactileFrame& f = frames_[p];
    f.time = v[0];
    f.total_force = v[1];
    f.centroid_W = Vec3(v[2], v[3], v[4]);
    f.normal_W = Vec3(v[5], v[6], v[7]);
  }
}

const TactileFrame* ReplayTactile::frame(int sensor) const {
  if (sensor < 0 || sensor >= static_cast<int>(slot_.size()) || slot_[sensor] < 0) return nullptr;
  return &frames_[slot_[sensor]];
}

namespace {

// The largest difference between the replayed and the recorded targets of sample k.
ReplayStep compareTargets(const ReplayHand& hand, const ControlSamples& s, size_t k) {
  ReplayStep step;
  step.time = s.time[k];
  const std::vector<double>& mine = hand.targets();
  for (size_t i = 0; i < mine.size(); ++i) {
    const double d = std::abs(mine[i] - s.target[k * mine.size() + i]);
    if (d > step.deviation || std::isnan(d)) {
      step.deviation = std::isnan(d) ? INFINITY : d;
      step.worst = static_cast<int>(i / 2);
    }
  }
  return step;
}

}  // namespace

ReplayReport replayController(GraspController& controller, ReplayHand& hand, ReplayTactile& tactile, const Recording& rec,
                              double tolerance) {
  ReplayReport report;
  report.tolerance = tolerance;
  report.joints = hand.commandedNames();
  const double period = rec.control ? rec.control->period : 0;
  bool started = false;
  for (const RecordedFrame& frame : rec.frames) {
    const ControlSamples& s = frame.control;
    for (size_t k = 0; k < s.size(); ++k) {
      const bool start = s.kind[k] == ControlSamples::kStart;
      hand.load(s, k, start);
      tactile.load(s, k);
      if (start) {
        controller.start(hand);
        started = true;
        continue;
      }
      if (!started) continue;  // updates before the controller took over are not its commands
      controller.update(hand, period);
      ReplayStep step = compareTargets(hand, s, k);
      step.phase = controller.phase();
      if (report.steps.empty() || step.deviation > report.max_deviation) {
        report.max_deviation = step.deviation;
        report.worst_step = report.steps.size();
      }
      report.mismatches += step.deviation > tolerance;
      report.steps.push_back(step);
    }
  }
  return report;
}

}  // namespace graspsim
