#pragma once

#include <filesystem>
#include <string>

namespace evograsp::test {

// GraspIt!'s models beside the checkout (../shared/graspit-models/models), or empty when absent.
std::filesystem::path sharedModelsDir();
// GraspIt!'s reference results (../shared/reference/graspit-results), or empty when absent.
std::filesystem::path graspitResultsDir();
// The project's own resources/ folder.
std::filesystem::path resourceDir();
// The evograsp-cli executable built with the tests.
std::filesystem::path cliPath();

// Runs a command, capturing stdout and stderr separately; returns the exit status.
struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};
CommandResult runCommand(const std::string& command);

// Why a GraspIt! cross-check is skipped: the full explanation the first time in a process,
// then a short reference to it, so a run without ../shared says it once.
std::string missingSharedReason(const std::string& what);

}  // namespace evograsp::test

// Skip the current test, a GraspIt! cross-check, when GraspIt!'s shared files are missing.
#define EVOGRASP_REQUIRE_SHARED_MODELS()                                                 \
  do {                                                                                   \
    if (::evograsp::test::sharedModelsDir().empty())                                     \
      GTEST_SKIP() << ::evograsp::test::missingSharedReason("../shared/graspit-models"); \
  } while (0)

#define EVOGRASP_REQUIRE_GRASPIT_RESULTS()                   \
  do {                                                       \
    if (::evograsp::test::graspitResultsDir().empty())       \
      GTEST_SKIP() << ::evograsp::test::missingSharedReason( \
          "../shared/reference/graspit-results");            \
  } while (0)
