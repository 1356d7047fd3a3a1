#include "support/TestPaths.h"

#include <sys/wait.h>
#include <unistd.h>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace evograsp::test {

namespace fs = std::filesystem;

namespace {
// The compile-time location, unless $EVOGRASP_TEST_SHARED_DIR names another (point it at a
// missing folder to run the suite as a checkout without ../shared would).
fs::path sharedRoot() {
  const char* override_dir = std::getenv("EVOGRASP_TEST_SHARED_DIR");
  return override_dir && *override_dir ? fs::path(override_dir)
                                       : fs::path(EVOGRASP_TEST_SHARED_DIR);
}
}  // namespace

fs::path sharedModelsDir() {
  const fs::path dir = sharedRoot() / "graspit-models" / "models";
  return fs::is_directory(dir) ? dir : fs::path();
}

fs::path graspitResultsDir() {
  const fs::path dir = sharedRoot() / "reference" / "graspit-results";
  return fs::is_directory(dir) ? dir : fs::path();
}

std::string missingSharedReason(const std::string& what) {
  static bool said = false;
  if (said) return "GraspIt! cross-check (" + what + " absent, see the first skip)";
  said = true;
  return "GraspIt!'s own files are not beside the checkout (" + what + " under " +
         sharedRoot().string() +
         "): skipping the GraspIt! cross-checks in this run; every other test uses the built-in "
         "hands and objects";
}

fs::path resourceDir() {
  return fs::path(EVOGRASP_TEST_RESOURCE_DIR);
}

fs::path cliPath() {
  return fs::path(EVOGRASP_TEST_CLI);
}

CommandResult runCommand(const std::string& command) {
  // stderr goes to a temporary file so that stdout (the JSON) stays clean.
  char err_name[] = "/tmp/evograsp-test-err-XXXXXX";
  const int fd = mkstemp(err_name);
  if (fd >= 0) close(fd);
  CommandResult result;
  const std::string full = command + " 2>" + err_name;
  FILE* pipe = popen(full.c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err_file(err_name);
  std::stringstream ss;
  ss << err_file.rdbuf();
  result.err = ss.str();
  std::remove(err_name);
  return result;
}

}  // namespace evograsp::test
