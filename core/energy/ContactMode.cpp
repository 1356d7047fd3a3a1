#include "core/energy/ContactMode.h"

#include "core/Errors.h"

namespace evograsp {

const char* contactModeName(ContactMode mode) {
  switch (mode) {
    case ContactMode::Preset:
      return "preset";
    case ContactMode::Live:
      return "live";
    case ContactMode::Auto:
      return "auto";
  }
  return "?";
}

ContactMode parseContactMode(const std::string& name) {
  for (ContactMode mode : {ContactMode::Preset, ContactMode::Live, ContactMode::Auto})
    if (name == contactModeName(mode)) return mode;
  throw InvalidArgument("unknown contact mode '" + name + "' (expected preset, live or auto)");
}

ContactMode defaultContactMode(const HandModel& hand) {
  return hand.virtual_contacts.empty() ? ContactMode::Live : ContactMode::Preset;
}

ContactMode resolveContactMode(std::optional<ContactMode> chosen, const HandModel& hand) {
  return chosen ? *chosen : defaultContactMode(hand);
}

}  // namespace evograsp
