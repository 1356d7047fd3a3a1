// A mesh file of one format (EVOGRASP_FUZZ_MESH_EXTENSION picks the reader, as the extension
// does for users). Loading may fail only with a LoadError.
#include "core/Errors.h"
#include "core/io/MeshLoader.h"
#include "fuzz/FuzzFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file =
      evograsp::fuzz::writeInput(std::string("mesh") + EVOGRASP_FUZZ_MESH_EXTENSION, data, size);
  try {
    evograsp::io::loadMesh(file);
  } catch (const evograsp::LoadError&) {
  }
  return 0;
}
