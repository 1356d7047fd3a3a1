// An eigengrasp file for a 4-DOF hand (the Barrett's ranges). Loading may fail only with a
// LoadError.
#include "core/Errors.h"
#include "core/io/EigenGraspLoader.h"
#include "fuzz/FuzzFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = evograsp::fuzz::writeInput("eigen.xml", data, size);
  Eigen::VectorXd lo(4), hi(4);
  lo << 0, 0, 0, 0;
  hi << 3.14, 2.44, 2.44, 2.44;
  std::vector<std::string> warnings;
  try {
    evograsp::io::loadEigenGrasps(file, lo, hi, warnings);
  } catch (const evograsp::LoadError&) {
  }
  return 0;
}
