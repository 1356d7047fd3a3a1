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

}  // namespace evograsp::test

// Skips the current test with a clear reason when GraspIt!'s shared models are missing.
#define EVOGRASP_REQUIRE_SHARED_MODELS()                                                   \
  do {                                                                                     \
    if (::evograsp::test::sharedModelsDir().empty())                                       \
      GTEST_SKIP() << "GraspIt! models not found beside the checkout (../shared/graspit-models); " \
                      "skipping the cross-check";                                          \
  } while (0)

#define EVOGRASP_REQUIRE_GRASPIT_RESULTS()                                                 \
  do {                                                                                     \
    if (::evograsp::test::graspitResultsDir().empty())                                     \
      GTEST_SKIP() << "GraspIt! reference results not found (../shared/reference/graspit-results)"; \
  } while (0)
