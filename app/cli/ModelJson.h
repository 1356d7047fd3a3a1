#pragma once

#include <nlohmann/json.hpp>

#include "core/model/HandModel.h"
#include "core/model/ObjectModel.h"

namespace evograsp::cli {

nlohmann::json handSummary(const HandModel& hand);
nlohmann::json objectSummary(const ObjectModel& object);

}  // namespace evograsp::cli
