#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/energy/ContactMode.h"
#include "core/evaluation/GraspProblem.h"
#include "core/io/ObjectLoader.h"
#include "core/io/ResourceLocator.h"

namespace evograsp {
class BuildCache;
}

namespace evograsp::cli {

// One hand and one object of a comparison, their files found (they exist) but not yet loaded.
struct ModelPair {
  std::string hand;    // short name: the built-in name or the file's stem ("Barrett")
  std::string object;  // likewise ("glass")
  std::filesystem::path hand_file, object_file;
  std::string label() const { return hand + "/" + object; }
};

// The pairs `--pairs` names: "default" (GraspIt!'s Barrett and HumanHand20DOF on its glass, mug
// and flask), "builtin" (barrett and human on glass, bottle, mug and spray_bottle) or a file of
// "HAND OBJECT" lines. Every model is checked here, so a missing one stops the comparison before
// anything runs: LoadError naming the pairs file, its line and the model.
std::vector<ModelPair> comparePairs(const std::string& spec, const io::ResourceLocator& resources);

// GraspIt!'s models folder (the one holding models/robots and models/objects):
// $EVOGRASP_GRASPIT_MODELS, else ../shared/graspit-models beside the source tree or the current
// folder. Throws LoadError naming the folders looked in.
std::filesystem::path graspitModelsDir();

// Reads both models and builds the problem (a fraction of a second to seconds); warnings and the
// time taken go to stderr. The object's distance field comes from `cache` when given.
// `contacts`: the contact mode (absent: the hand's default).
std::unique_ptr<GraspProblem> loadPairProblem(const ModelPair& pair,
                                              const io::ObjectLoadOptions& options,
                                              const BuildCache* cache = nullptr,
                                              std::optional<ContactMode> contacts = {});

}  // namespace evograsp::cli
