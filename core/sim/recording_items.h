// One recorded frame as a recording item (a JSON object with binary arrays, stored as CBOR), and
// back; recording.cc writes and reads recordings with them, and campaign trial workers send live
// frames in the same form (grasp/campaign/trial_worker.h).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/sim/recording.h"

namespace graspsim {

// An integer field of a recording item within [lo, hi]; anything else (a float such as 1e300 or
// NaN, whose cast to int would be undefined behaviour, a string, a value out of range) is an
// InputError naming `path` and `what` field it is (e.g. "sensor field 'rays'").
int recordedInt(const nlohmann::json& item, const char* field, int lo, int hi, const std::string& what, const std::string& path);

nlohmann::json recordingFrameItem(const RecordedFrame& frame);
// `pad_cells`: rows*cols of each tactile pad in the header's order; `path` names the source in
// errors (InputError).
RecordedFrame frameFromRecordingItem(const nlohmann::json& item, const std::vector<int>& pad_cells, const std::string& path);

// The control stream's header entry and a frame's "control" block (core/sim/control_stream.cc).
nlohmann::json controlHeaderItem(const ControlStreamHeader& header);
ControlStreamHeader controlHeaderFromItem(const nlohmann::json& item, const std::string& path);
nlohmann::json controlSamplesItem(const ControlSamples& samples);
// Checks every array's size against the header: njoint joints, npad pads, the header's commanded joints.
ControlSamples controlSamplesFromItem(const nlohmann::json& item, int njoint, int npad, const ControlStreamHeader& header,
                                      const std::string& path);

// The sampled sensors' header entry and a frame's "sensors" block (core/sim/sensor_stream.cc).
nlohmann::json sensorHeaderItem(const SceneModel& model);
std::vector<RecordedSensor> sensorHeaderFromItem(const nlohmann::json& item, const std::string& path);
nlohmann::json sensorSamplesItem(const std::vector<SensorSample>& samples);
// Checks each sample against the header's sensors: index, payload kind and size.
std::vector<SensorSample> sensorSamplesFromItem(const nlohmann::json& item, const std::vector<RecordedSensor>& sensors,
                                                const std::string& path);

}  // namespace graspsim
