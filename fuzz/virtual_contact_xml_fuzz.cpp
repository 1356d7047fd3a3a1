// A virtual-contact file for the built-in Barrett hand (loaded once). Loading may fail only
// with a LoadError.
#include <memory>

#include "core/Errors.h"
#include "core/io/HandLoader.h"
#include "core/io/VirtualContactLoader.h"
#include "fuzz/FuzzFile.h"

namespace {
std::unique_ptr<evograsp::HandModel> barrett;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  barrett = std::make_unique<evograsp::HandModel>(evograsp::io::loadHand(
      std::filesystem::path(EVOGRASP_FUZZ_RESOURCE_DIR) / "hands/barrett/barrett.xml"));
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = evograsp::fuzz::writeInput("contacts.xml", data, size);
  try {
    evograsp::io::loadVirtualContacts(file, *barrett);
  } catch (const evograsp::LoadError&) {
  }
  return 0;
}
