// A URDF hand, beside a small OFF mesh that mutated mesh references can find. Loading may fail
// only with a LoadError.
#include <filesystem>

#include "core/Errors.h"
#include "core/io/HandLoader.h"
#include "fuzz/FuzzFile.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  std::filesystem::create_directories(evograsp::fuzz::workDirectory() / "urdf");
  evograsp::fuzz::copyResource("objects/box.off", "urdf/box.off");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = evograsp::fuzz::writeInput("urdf/fuzz.urdf", data, size);
  try {
    evograsp::io::loadHand(file);
  } catch (const evograsp::LoadError&) {
  }
  return 0;
}
