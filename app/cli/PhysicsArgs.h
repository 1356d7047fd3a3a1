#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>

#include "app/cli/CommandLine.h"
#include "core/physics/PhysicsCheck.h"

namespace evograsp::cli {

// The options that set the physics check's parameters (--mass-kg, --friction VALUE|graspit, ...).
std::set<std::string> physicsOptionNames();
// PhysicsParameters from those options, the defaults for the rest. UsageError for bad values.
PhysicsParameters physicsParametersArg(const CommandLine& args);
// For plan and compare: the parameters when the --simulate flag is given, else none (and any
// physics option without it is a UsageError).
std::optional<PhysicsParameters> simulateArg(const CommandLine& args);

nlohmann::json physicsParametersJson(const PhysicsParameters& p);
// held, failure, directions (force, displacement_mm, rotation_deg, held), penetration_mm,
// seconds and warnings.
nlohmann::json physicsResultJson(const PhysicsResult& r);

}  // namespace evograsp::cli
