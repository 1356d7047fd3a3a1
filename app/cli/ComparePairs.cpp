#include "app/cli/ComparePairs.h"

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "core/Errors.h"
#include "core/io/HandLoader.h"

namespace evograsp::cli {

namespace fs = std::filesystem;

namespace {

// The default comparison, thesis chapter 4: GraspIt!'s two hands on its three objects.
const char* const kGraspItHands[] = {"robots/Barrett/Barrett.xml",
                                     "robots/HumanHand/HumanHand20DOF.xml"};
const char* const kGraspItObjects[] = {"objects/glass.xml", "objects/mug.xml", "objects/flask.xml"};
const char* const kBuiltinHands[] = {"barrett", "human"};
const char* const kBuiltinObjects[] = {"glass", "bottle", "mug", "spray_bottle"};

bool isBuiltinName(const std::string& s) {
  return s.find('/') == std::string::npos && s.find('.') == std::string::npos;
}

std::string shortName(const std::string& token) {
  return isBuiltinName(token) ? token : fs::path(token).stem().string();
}

std::vector<ModelPair> defaultPairs() {
  const fs::path models = graspitModelsDir() / "models";
  std::vector<ModelPair> pairs;
  for (const char* hand : kGraspItHands)
    for (const char* object : kGraspItObjects) {
      ModelPair p{fs::path(hand).stem().string(), fs::path(object).stem().string(), models / hand,
                  models / object};
      for (const fs::path& f : {p.hand_file, p.object_file})
        if (!fs::is_regular_file(f))
          throw LoadError(f.string(), "",
                          "GraspIt! model missing (set EVOGRASP_GRASPIT_MODELS to the folder "
                          "holding models/robots and models/objects)");
      pairs.push_back(std::move(p));
    }
  return pairs;
}

std::vector<ModelPair> builtinPairs(const io::ResourceLocator& resources) {
  std::vector<ModelPair> pairs;
  for (const char* hand : kBuiltinHands)
    for (const char* object : kBuiltinObjects)
      pairs.push_back({hand, object, resources.hand(hand), resources.object(object)});
  return pairs;
}

// A model named on a pairs-file line: a path relative to the file's folder (or absolute), or a
// built-in name.
fs::path resolveModel(const std::string& token, bool is_hand, const fs::path& folder,
                      const io::ResourceLocator& resources, const std::string& where) {
  const fs::path candidate = fs::path(token).is_absolute() ? fs::path(token) : folder / token;
  if (fs::is_regular_file(candidate)) return candidate;
  const std::string what = is_hand ? "hand" : "object";
  if (!isBuiltinName(token))
    throw LoadError(where, "",
                    what + " '" + token + "': no such file (" + candidate.string() + ")");
  try {
    return is_hand ? resources.hand(token) : resources.object(token);
  } catch (const LoadError& e) {
    throw LoadError(where, "", what + " '" + token + "': " + e.message());
  }
}

std::vector<ModelPair> filePairs(const fs::path& file, const io::ResourceLocator& resources) {
  if (!fs::exists(file))
    throw LoadError(file.string(), "",
                    "no such pairs file (--pairs takes default, builtin or a file of 'HAND OBJECT' "
                    "lines)");
  std::ifstream in(file);
  if (!in) throw LoadError(file.string(), "", "cannot read the pairs file");
  const fs::path folder = fs::absolute(file).parent_path();
  std::vector<ModelPair> pairs;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::istringstream words(line.substr(0, line.find('#')));
    std::vector<std::string> tokens;
    for (std::string w; words >> w;) tokens.push_back(w);
    if (tokens.empty()) continue;
    const std::string where = file.string() + ":" + std::to_string(number);
    if (tokens.size() != 2)
      throw LoadError(where, "", "expected 'HAND OBJECT', got '" + line + "'");
    pairs.push_back({shortName(tokens[0]), shortName(tokens[1]),
                     resolveModel(tokens[0], true, folder, resources, where),
                     resolveModel(tokens[1], false, folder, resources, where)});
  }
  if (pairs.empty()) throw LoadError(file.string(), "", "no 'HAND OBJECT' lines");
  return pairs;
}

// Two pairs with the same short names (files of the same name in different folders) get
// numbered, so their rows and plot files stay apart.
void makeNamesDistinct(std::vector<ModelPair>& pairs) {
  std::set<std::string> seen;
  for (ModelPair& p : pairs) {
    const std::string object = p.object;
    for (int k = 2; !seen.insert(p.label()).second; ++k)
      p.object = object + "-" + std::to_string(k);
  }
}

}  // namespace

fs::path graspitModelsDir() {
  if (const char* env = std::getenv("EVOGRASP_GRASPIT_MODELS"); env && *env) {
    if (!fs::is_directory(env)) throw LoadError(env, "", "EVOGRASP_GRASPIT_MODELS names no folder");
    return env;
  }
  std::vector<fs::path> candidates;
#ifdef EVOGRASP_CLI_SHARED_DIR
  candidates.push_back(fs::path(EVOGRASP_CLI_SHARED_DIR) / "graspit-models");
#endif
  candidates.push_back(fs::current_path().parent_path() / "shared" / "graspit-models");
  std::string tried;
  for (const fs::path& c : candidates) {
    if (fs::is_directory(c / "models")) return c;
    tried += (tried.empty() ? "" : ", ") + c.lexically_normal().string();
  }
  throw LoadError(tried, "",
                  "GraspIt!'s models not found for --pairs default (set EVOGRASP_GRASPIT_MODELS "
                  "to the graspit-models folder)");
}

std::vector<ModelPair> comparePairs(const std::string& spec, const io::ResourceLocator& resources) {
  std::vector<ModelPair> pairs = spec == "default"   ? defaultPairs()
                                 : spec == "builtin" ? builtinPairs(resources)
                                                     : filePairs(spec, resources);
  makeNamesDistinct(pairs);
  return pairs;
}

std::unique_ptr<GraspProblem> loadPairProblem(const ModelPair& pair,
                                              const io::ObjectLoadOptions& options,
                                              const BuildCache* cache,
                                              std::optional<ContactMode> contacts) {
  const auto start = std::chrono::steady_clock::now();
  HandModel hand = io::loadHand(pair.hand_file);
  ObjectModel object = io::loadObject(pair.object_file, options);
  // One write per message: runs on other threads print their progress meanwhile.
  std::ostringstream message;
  for (const auto& w : hand.warnings) message << "warning: " << pair.hand << ": " << w << "\n";
  for (const auto& w : object.warnings) message << "warning: " << pair.object << ": " << w << "\n";
  GraspProblemOptions problem_options;
  problem_options.cache = cache;
  problem_options.contacts = contacts;
  auto problem =
      std::make_unique<GraspProblem>(std::move(hand), std::move(object), problem_options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  message << "loaded " << pair.label() << " in " << seconds << " s\n";
  std::cerr << message.str();
  return problem;
}

}  // namespace evograsp::cli
