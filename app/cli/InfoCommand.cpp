#include <iostream>

#include "app/cli/Commands.h"
#include "app/cli/ModelJson.h"
#include "app/cli/ProblemArgs.h"
#include "core/Errors.h"
#include "core/energy/AutoVirtualContacts.h"
#include "core/energy/ContactMode.h"
#include "core/io/HandLoader.h"
#include "core/io/ObjectLoader.h"
#include "core/io/ResourceLocator.h"
#include "core/io/VirtualContactWriter.h"

namespace evograsp::cli {

namespace {
// The hand's contact mode (--contacts, else its default) in its summary; with --write-contacts,
// the mode's virtual contacts written in GraspIt!'s format (live contacts depend on the object
// and have no file).
void describeContacts(const CommandLine& args, const HandModel& hand, nlohmann::json& summary) {
  const ContactMode mode = resolveContactMode(contactModeArg(args), hand);
  summary["contact_mode"] = contactModeName(mode);
  std::vector<VirtualContact> contacts;
  if (mode == ContactMode::Auto) {
    contacts = generateVirtualContacts(hand);
    summary["auto_contact_count"] = contacts.size();
  } else if (mode == ContactMode::Preset) {
    if (hand.virtual_contacts.empty())
      throw InvalidArgument(hand.source_file + ": hand '" + hand.name +
                            "' has no virtual contacts for --contacts preset; use live or auto");
    contacts = hand.virtual_contacts;
  }
  const auto file = args.get("write-contacts");
  if (!file) return;
  if (mode == ContactMode::Live)
    throw UsageError{
        "--write-contacts needs --contacts auto or preset: live contacts are found "
        "anew at every evaluation and have no file"};
  io::writeVirtualContacts(*file, hand, contacts);
  summary["contacts_file"] = *file;
  std::cerr << "wrote " << contacts.size() << " " << contactModeName(mode)
            << " virtual contacts to " << *file << "\n";
}
}  // namespace

nlohmann::json runInfo(const CommandLine& args) {
  args.accept(withHandFileOptions({"hand", "object", "scale", "contacts", "write-contacts"}));
  const auto resources = io::ResourceLocator::fromEnvironment();
  nlohmann::json result;
  if (!args.has("hand") && !args.has("object"))
    throw UsageError{"'info' needs --hand and/or --object"};
  if ((args.has("contacts") || args.has("write-contacts")) && !args.has("hand"))
    throw UsageError{"--contacts and --write-contacts need --hand"};
  if (args.has("hand")) {
    const HandModel model = loadHandArg(args, resources);
    result["hand"] = handSummary(model);
    describeContacts(args, model, result["hand"]);
  }
  if (const auto object = args.get("object")) {
    io::ObjectLoadOptions options;
    if (const auto scale = args.number("scale")) options.bare_mesh_scale = *scale;
    result["object"] = objectSummary(io::loadObject(resources.object(*object), options));
  }
  return result;
}

}  // namespace evograsp::cli
