#include "app/cli/ProblemArgs.h"

#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>

#include "core/Errors.h"
#include "core/io/HandLoader.h"
#include "core/io/ObjectLoader.h"
#include "core/io/ResourceLocator.h"

namespace evograsp::cli {

std::unique_ptr<GraspProblem> loadProblem(const CommandLine& args) {
  const auto start = std::chrono::steady_clock::now();
  const auto resources = io::ResourceLocator::fromEnvironment();
  HandModel hand = io::loadHand(resources.hand(args.required("hand")));
  io::ObjectLoadOptions options;
  if (const auto scale = args.number("scale")) options.bare_mesh_scale = *scale;
  ObjectModel object = io::loadObject(resources.object(args.required("object")), options);
  for (const auto& w : hand.warnings) std::cerr << "warning: " << w << "\n";
  auto problem = std::make_unique<GraspProblem>(std::move(hand), std::move(object));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cerr << "loaded " << problem->hand().name << " and " << problem->object().name << " in "
            << seconds << " s\n";
  return problem;
}

namespace {
std::string describe(const std::vector<double>& v) {
  std::ostringstream s;
  for (std::size_t i = 0; i < v.size(); ++i) s << (i ? " " : "") << v[i];
  return s.str();
}
}  // namespace

Eigen::Isometry3d parsePose(const CommandLine& args, const std::string& option) {
  const auto v = *args.numbers(option);
  if (v.size() != 7)
    throw InvalidArgument("--" + option + " needs 7 values 'tx ty tz qw qx qy qz', got " +
                          std::to_string(v.size()));
  for (double x : v)
    if (!std::isfinite(x))
      throw InvalidArgument("--" + option + " has a non-finite value: " + describe(v));
  Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
  const double norm = q.norm();
  if (std::abs(norm - 1.0) > 1e-3)
    throw InvalidArgument("--" + option + ": quaternion (" + describe({v[3], v[4], v[5], v[6]}) +
                          ") has norm " + std::to_string(norm) + ", not a unit quaternion");
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  return X;
}

Eigen::VectorXd parseDofs(const CommandLine& args, const HandModel& hand,
                          const std::string& option) {
  const auto v = *args.numbers(option);
  if (static_cast<int>(v.size()) != hand.dofCount())
    throw InvalidArgument("--" + option + " needs " + std::to_string(hand.dofCount()) +
                          " values for " + hand.name + ", got " + std::to_string(v.size()));
  Eigen::VectorXd dofs(hand.dofCount());
  for (int i = 0; i < hand.dofCount(); ++i) {
    const Dof& dof = hand.dofs[static_cast<std::size_t>(i)];
    const double x = v[static_cast<std::size_t>(i)];
    if (!std::isfinite(x))
      throw InvalidArgument("--" + option + ": DOF " + std::to_string(i) + " is not finite");
    // A hair of slack for values printed with limited precision (GraspIt!'s files
    // give 2.513274123).
    const double slack = 1e-7 * std::max(1.0, std::abs(dof.max - dof.min));
    if (x < dof.min - slack || x > dof.max + slack) {
      std::ostringstream msg;
      msg << "--" << option << ": DOF " << i << " = " << x << " is outside its range [" << dof.min
          << ", " << dof.max << "]";
      throw InvalidArgument(msg.str());
    }
    dofs[i] = std::min(std::max(x, dof.min), dof.max);
  }
  return dofs;
}

std::vector<double> parseState(const CommandLine& args, const SearchSpace& space,
                               const std::string& option) {
  const auto v = *args.numbers(option);
  const std::string problem = space.checkState(v.data(), static_cast<int>(v.size()));
  if (!problem.empty()) throw InvalidArgument("--" + option + ": " + problem);
  return v;
}

}  // namespace evograsp::cli
