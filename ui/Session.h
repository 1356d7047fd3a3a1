#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "core/planners/PlanTypes.h"
#include "core/search/SearchSpace.h"
#include "ui/PlannerSettings.h"

namespace evograsp::ui {

// A planning session as saved by File ▸ Save session: what was loaded, the dialog's parameters
// and, when a plan has run, its results. The JSON uses the field names of `evograsp-cli plan`
// (planner, parameters, seed, evaluations, illegal_repeats, seconds, best, curves) so scripts
// read both alike; "hand" and "object" hold the built-in name or path that was loaded.
struct Session {
  std::string hand;
  std::string object;
  PlannerSettings settings;
  std::optional<PlanResult> result;
};

// `space` gives each best state's pose and DOFs, written beside it as the CLI does.
nlohmann::json sessionJson(const Session& session, const SearchSpace& space);
// Throws Error naming the offending field.
Session sessionFromJson(const nlohmann::json& json);

// Throw Error naming the file.
void writeSession(const std::filesystem::path& file, const Session& session,
                  const SearchSpace& space);
Session readSession(const std::filesystem::path& file);

}  // namespace evograsp::ui
