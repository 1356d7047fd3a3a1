#include "ui/Session.h"

#include <fstream>

#include "core/Errors.h"
#include "core/planners/PlanJson.h"

namespace evograsp::ui {

nlohmann::json sessionJson(const Session& s, const SearchSpace& space) {
  nlohmann::json out = {
      {"format", "evograsp-session"},
      {"version", 1},
      {"hand", s.hand},
      {"object", s.object},
      {"planner", plannerName(s.settings.planner)},
      {"parameters", parametersJson(s.settings, space)},
      {"seed", s.settings.seed},
      // Empty: the default (preset when the hand has virtual contacts).
      {"contacts", s.settings.contacts ? contactModeName(*s.settings.contacts) : ""}};
  if (s.result) writePlanResults(*s.result, space, out);
  return out;
}

Session sessionFromJson(const nlohmann::json& j) {
  const auto field = [&](const char* name) -> const nlohmann::json& {
    if (!j.contains(name)) throw Error(std::string("session: missing field '") + name + "'");
    return j.at(name);
  };
  Session s;
  try {
    s.hand = field("hand").get<std::string>();
    s.object = field("object").get<std::string>();
    const auto seed = j.value("seed", std::uint64_t{1});
    s.settings = settingsFromJson(j.value("planner", std::string("ga")),
                                  j.value("parameters", nlohmann::json::object()), seed);
    if (const std::string mode = j.value("contacts", std::string()); !mode.empty())
      s.settings.contacts = parseContactMode(mode);
    if (j.contains("best")) {
      try {
        s.result = planResultsFromJson(j);
      } catch (const InvalidArgument& e) {
        throw Error(std::string("session: ") + e.what());
      }
      s.result->planner = j.value("planner", std::string("ga"));
      s.result->seed = seed;
    }
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("session: ") + e.what());
  }
  return s;
}

void writeSession(const std::filesystem::path& file, const Session& session,
                  const SearchSpace& space) {
  std::ofstream out(file);
  if (!out) throw Error(file.string() + ": cannot write the session");
  out << sessionJson(session, space).dump(2) << "\n";
  if (!out) throw Error(file.string() + ": writing the session failed");
}

Session readSession(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": cannot open the session");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw Error(file.string() + ": not a JSON session: " + e.what());
  }
  try {
    return sessionFromJson(j);
  } catch (const Error& e) {
    throw Error(file.string() + ": " + e.what());
  }
}

}  // namespace evograsp::ui
