#include "app/cli/ProblemArgs.h"

#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>

#include "core/Errors.h"
#include "core/cache/BuildCache.h"
#include "core/io/HandLoader.h"
#include "core/io/ObjectLoader.h"
#include "core/io/ResourceLocator.h"

namespace evograsp::cli {

std::optional<ContactMode> contactModeArg(const CommandLine& args) {
  const auto value = args.get("contacts");
  if (!value) return std::nullopt;
  try {
    return parseContactMode(*value);
  } catch (const InvalidArgument& e) {
    throw UsageError{std::string("--contacts: ") + e.what()};
  }
}

std::set<std::string> handFileOptionNames() {
  return {"package-path", "hand-root", "approach-direction"};
}

std::set<std::string> withHandFileOptions(std::set<std::string> accepted) {
  for (const std::string& name : handFileOptionNames()) accepted.insert(name);
  return accepted;
}

HandModel loadHandArg(const CommandLine& args, const io::ResourceLocator& resources) {
  io::HandFileOptions urdf;
  if (const auto paths = args.get("package-path")) {
    std::stringstream list(*paths);
    for (std::string folder; std::getline(list, folder, ':');)
      if (!folder.empty()) urdf.package_paths.emplace_back(folder);
  }
  if (const auto root = args.get("hand-root")) urdf.hand_root = *root;
  if (const auto approach = args.numbers("approach-direction")) {
    if (approach->size() != 3)
      throw UsageError{
          "--approach-direction needs three numbers, the direction x y z in the palm frame"};
    urdf.approach_direction = Eigen::Vector3d((*approach)[0], (*approach)[1], (*approach)[2]);
    if (!urdf.approach_direction->allFinite() || urdf.approach_direction->norm() < 1e-9)
      throw UsageError{"--approach-direction must be a finite, non-zero direction"};
  }
  return io::loadHand(resources.hand(args.required("hand")), FrictionTable{}, urdf);
}

ObjectModel loadObjectArg(const CommandLine& args, const io::ResourceLocator& resources) {
  io::ObjectLoadOptions options;
  if (const auto scale = args.number("scale")) options.bare_mesh_scale = *scale;
  return io::loadObject(resources.object(args.required("object")), options);
}

std::unique_ptr<GraspProblem> loadProblem(const CommandLine& args, FieldFill fill) {
  const auto start = std::chrono::steady_clock::now();
  const auto resources = io::ResourceLocator::fromEnvironment();
  HandModel hand = loadHandArg(args, resources);
  ObjectModel object = loadObjectArg(args, resources);
  for (const auto& w : hand.warnings) std::cerr << "warning: " << w << "\n";
  for (const auto& w : object.warnings) std::cerr << "warning: " << w << "\n";
  const BuildCache cache(
      args.flag("no-cache") ? std::filesystem::path() : BuildCache::defaultDirectory(), &std::cerr);
  GraspProblemOptions problem_options;
  problem_options.cache = &cache;
  problem_options.contacts = contactModeArg(args);
  problem_options.field_fill = fill;
  auto problem =
      std::make_unique<GraspProblem>(std::move(hand), std::move(object), problem_options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cerr << "loaded " << problem->hand().name << " and " << problem->object().name << " in "
            << seconds << " s (" << contactModeName(problem->contactMode()) << " contacts)\n";
  return problem;
}

Eigen::Isometry3d parsePose(const CommandLine& args, const std::string& option) {
  return poseFromValues(*args.numbers(option), "--" + option);
}

Eigen::VectorXd checkedDofs(const std::vector<double>& v, const HandModel& hand,
                            const std::string& what) {
  if (static_cast<int>(v.size()) != hand.dofCount())
    throw InvalidArgument(what + " needs " + std::to_string(hand.dofCount()) + " values for " +
                          hand.name + ", got " + std::to_string(v.size()));
  Eigen::VectorXd dofs(hand.dofCount());
  for (int i = 0; i < hand.dofCount(); ++i) {
    const Dof& dof = hand.dofs[static_cast<std::size_t>(i)];
    const double x = v[static_cast<std::size_t>(i)];
    if (!std::isfinite(x))
      throw InvalidArgument(what + ": DOF " + std::to_string(i) + " is not finite");
    // A hair of slack for values printed with limited precision (GraspIt!'s files
    // give 2.513274123).
    const double slack = 1e-7 * std::max(1.0, std::abs(dof.max - dof.min));
    if (x < dof.min - slack || x > dof.max + slack) {
      std::ostringstream msg;
      msg << what << ": DOF " << i << " = " << x << " is outside its range [" << dof.min << ", "
          << dof.max << "]";
      throw InvalidArgument(msg.str());
    }
    dofs[i] = std::min(std::max(x, dof.min), dof.max);
  }
  return dofs;
}

Eigen::VectorXd checkedJoints(const std::vector<double>& v, const HandModel& hand,
                              const std::string& what) {
  if (v.size() != hand.joints.size())
    throw InvalidArgument(what + " needs " + std::to_string(hand.joints.size()) +
                          " joint values for " + hand.name + ", got " + std::to_string(v.size()));
  Eigen::VectorXd joints(static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Joint& joint = hand.joints[i];
    const double slack = 1e-7 * std::max(1.0, std::abs(joint.max - joint.min));
    if (!std::isfinite(v[i]) || v[i] < joint.min - slack || v[i] > joint.max + slack) {
      std::ostringstream msg;
      msg << what << ": joint " << i << " = " << v[i] << " is outside its range [" << joint.min
          << ", " << joint.max << "]";
      throw InvalidArgument(msg.str());
    }
    joints[static_cast<Eigen::Index>(i)] = std::min(std::max(v[i], joint.min), joint.max);
  }
  return joints;
}

Eigen::VectorXd parseDofs(const CommandLine& args, const HandModel& hand,
                          const std::string& option) {
  return checkedDofs(*args.numbers(option), hand, "--" + option);
}

std::vector<double> checkedState(std::vector<double> v, const SearchSpace& space,
                                 const std::string& what) {
  const std::string problem = space.checkState(v.data(), static_cast<int>(v.size()));
  if (!problem.empty()) throw InvalidArgument(what + ": " + problem);
  return v;
}

std::vector<double> parseState(const CommandLine& args, const SearchSpace& space,
                               const std::string& option) {
  return checkedState(*args.numbers(option), space, "--" + option);
}

}  // namespace evograsp::cli
