// The message a campaign object is refused with, for the campaign tests.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "grasp/campaign/campaign.h"

namespace graspsim {

// What campaignFromJson throws for `j` (read as from "c.yaml"), or "(no error)".
inline std::string campaignErrorOf(const nlohmann::json& j) {
  try {
    campaignFromJson(j, "c.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace graspsim
