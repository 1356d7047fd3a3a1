#pragma once

#include <optional>
#include <string>

#include "core/model/HandModel.h"

namespace evograsp {

// Where the contact energy's contacts come from.
//  - Preset: the hand file's virtual contacts.
//  - Live: GraspIt!'s CONTACT_LIVE, one contact per link (palm included) at its point closest to
//    the object, recomputed on every evaluation.
//  - Auto: virtual contacts generated from the link geometry when the problem is built.
enum class ContactMode { Preset, Live, Auto };

// "preset", "live", "auto".
const char* contactModeName(ContactMode mode);
// The inverse of contactModeName; throws InvalidArgument naming the value otherwise.
ContactMode parseContactMode(const std::string& name);

// What GraspIt!'s planner dialog selects when none is chosen: preset when the hand has virtual
// contacts, otherwise live.
ContactMode defaultContactMode(const HandModel& hand);
ContactMode resolveContactMode(std::optional<ContactMode> chosen, const HandModel& hand);

}  // namespace evograsp
