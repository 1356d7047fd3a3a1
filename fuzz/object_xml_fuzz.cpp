// The object (body) XML, beside the built-in meshes it may name. Loading may fail only with a
// LoadError.
#include "core/Errors.h"
#include "core/io/ObjectLoader.h"
#include "fuzz/FuzzFile.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  evograsp::fuzz::copyResource("objects", "objects");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = evograsp::fuzz::writeInput("objects/fuzz.xml", data, size);
  try {
    evograsp::io::loadObject(file);
  } catch (const evograsp::LoadError&) {
  }
  return 0;
}
