#include "app/cli/PhysicsArgs.h"

#include <cmath>

namespace evograsp::cli {

namespace {

struct NumberOption {
  const char* name;
  double PhysicsParameters::*field;
};

const NumberOption kNumbers[] = {
    {"mass-kg", &PhysicsParameters::object_mass_kg},
    {"torsional-friction", &PhysicsParameters::torsional_friction},
    {"squeeze-rad", &PhysicsParameters::squeeze_rad},
    {"squeeze-mm", &PhysicsParameters::squeeze_mm},
    {"kp-revolute", &PhysicsParameters::kp_revolute},
    {"kp-prismatic", &PhysicsParameters::kp_prismatic},
    {"drive-seconds", &PhysicsParameters::drive_seconds},
    {"push-acceleration", &PhysicsParameters::push_acceleration},
    {"push-seconds", &PhysicsParameters::push_seconds},
    {"max-displacement-mm", &PhysicsParameters::max_displacement_mm},
    {"max-rotation-deg", &PhysicsParameters::max_rotation_deg},
    {"max-penetration-mm", &PhysicsParameters::max_penetration_mm},
    {"timestep", &PhysicsParameters::timestep},
    {"contact-patch-mm", &PhysicsParameters::contact_patch_mm},
    {"settle-seconds", &PhysicsParameters::settle_seconds},
    {"contact-bulge-mm", &PhysicsParameters::contact_bulge_mm},
};

}  // namespace

std::set<std::string> physicsOptionNames() {
  std::set<std::string> names = {"friction"};
  for (const NumberOption& o : kNumbers) names.insert(o.name);
  return names;
}

PhysicsParameters physicsParametersArg(const CommandLine& args) {
  PhysicsParameters p;
  for (const NumberOption& o : kNumbers)
    if (const auto v = args.number(o.name)) {
      if (!std::isfinite(*v)) throw UsageError{std::string("--") + o.name + " must be finite"};
      p.*o.field = *v;
    }
  if (const auto friction = args.get("friction")) {
    if (*friction == "graspit") {
      p.graspit_friction = true;
    } else {
      const auto mu = args.number("friction");
      if (!mu || !(*mu >= 0) || !std::isfinite(*mu))
        throw UsageError{"--friction takes a coefficient (0 or more) or 'graspit'"};
      p.sliding_friction = *mu;
    }
  }
  return p;
}

std::optional<PhysicsParameters> simulateArg(const CommandLine& args) {
  if (args.flag("simulate")) return physicsParametersArg(args);
  for (const std::string& name : physicsOptionNames())
    if (args.has(name))
      throw UsageError{"--" + name + " sets the physics check: it needs --simulate"};
  return std::nullopt;
}

nlohmann::json physicsParametersJson(const PhysicsParameters& p) {
  nlohmann::json j = {{"friction", p.graspit_friction ? nlohmann::json("graspit")
                                                      : nlohmann::json(p.sliding_friction)}};
  for (const NumberOption& o : kNumbers) j[o.name] = p.*o.field;
  nlohmann::json directions = nlohmann::json::array();
  for (const auto& d : p.directions) directions.push_back({d.x(), d.y(), d.z()});
  j["directions"] = directions;
  return j;
}

nlohmann::json physicsResultJson(const PhysicsResult& r) {
  nlohmann::json directions = nlohmann::json::array();
  for (const PushResult& d : r.directions)
    directions.push_back({{"force", {d.force_n.x(), d.force_n.y(), d.force_n.z()}},
                          {"displacement_mm", d.displacement_mm},
                          {"rotation_deg", d.rotation_deg},
                          {"held", d.held},
                          {"seconds", d.seconds}});
  return {{"held", r.held},           {"failure", r.failure},
          {"directions", directions}, {"penetration_mm", r.penetration_mm},
          {"seconds", r.seconds},     {"warnings", r.warnings}};
}

}  // namespace evograsp::cli
