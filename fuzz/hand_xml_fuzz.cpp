// The robot XML, beside the built-in Barrett's bodies, meshes, eigengrasps and contacts, so
// that mutated references still find real files. Loading may fail only with a LoadError.
#include "core/Errors.h"
#include "core/io/HandLoader.h"
#include "fuzz/FuzzFile.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  evograsp::fuzz::copyResource("hands/barrett", "barrett");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = evograsp::fuzz::writeInput("barrett/fuzz.xml", data, size);
  try {
    evograsp::io::loadHand(file);
  } catch (const evograsp::LoadError&) {
  }
  return 0;
}
