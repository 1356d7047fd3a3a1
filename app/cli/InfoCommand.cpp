#include "app/cli/Commands.h"
#include "app/cli/ModelJson.h"
#include "core/io/HandLoader.h"
#include "core/io/ObjectLoader.h"
#include "core/io/ResourceLocator.h"

namespace evograsp::cli {

nlohmann::json runInfo(const CommandLine& args) {
  args.accept({"hand", "object", "scale"});
  const auto resources = io::ResourceLocator::fromEnvironment();
  nlohmann::json result;
  if (!args.has("hand") && !args.has("object"))
    throw UsageError{"'info' needs --hand and/or --object"};
  if (const auto hand = args.get("hand"))
    result["hand"] = handSummary(io::loadHand(resources.hand(*hand)));
  if (const auto object = args.get("object")) {
    io::ObjectLoadOptions options;
    if (const auto scale = args.number("scale")) options.bare_mesh_scale = *scale;
    result["object"] = objectSummary(io::loadObject(resources.object(*object), options));
  }
  return result;
}

}  // namespace evograsp::cli
