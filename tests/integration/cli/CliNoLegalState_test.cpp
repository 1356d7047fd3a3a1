// A plan whose search ranges leave the hand no legal state (the palm pinned inside the built-in
// box) ends, for every planner, in an error exit saying so, instead of searching forever.
#include <gtest/gtest.h>

#include "support/TestPaths.h"

namespace evograsp {
namespace {

TEST(CliNoLegalState, EveryPlannerReportsItAndExits) {
  for (const char* planner : {"evo", "ga", "sa", "random"}) {
    const auto r = test::runCommand(test::cliPath().string() + " plan --planner " + planner +
                                    " --hand barrett --object box --threads 1 --seed 1 --range "
                                    "Tx=0:0.001,Ty=0:0.001,Tz=0:0.001");
    EXPECT_EQ(r.exit_code, 1) << planner << ": " << r.err;
    EXPECT_NE(r.err.find("no legal state"), std::string::npos) << planner << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << planner << " printed a plan: " << r.out.substr(0, 200);
  }
}

}  // namespace
}  // namespace evograsp
