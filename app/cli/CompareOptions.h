#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "app/cli/CommandLine.h"

namespace evograsp::cli {

// What `compare` runs and where it writes, from its own options (the shared plan options are
// read by planRequestFromArgs).
struct CompareOptions {
  std::vector<std::string> planners;   // --planners, in the order given
  std::vector<std::uint64_t> seeds;    // --seeds
  std::map<std::string, int> threads;  // per planner (--threads)
  int cores = 1;                       // --cores: thread slots shared by concurrent runs
  int jobs = 1;                        // --jobs: runs at a time
  std::string pairs = "default";       // --pairs
  std::filesystem::path out_dir = "compare-out";
  int plot_width = 1000, plot_height = 700;
};

// The options `compare` reads itself; with planOptionNames() minus planner and seed, everything
// it accepts.
std::set<std::string> compareOptionNames();

// Throws UsageError for syntax (unknown planner, "--seeds 3-", "--threads x") and
// InvalidArgument for impossible values (zero threads, jobs or cores).
CompareOptions compareOptionsFromArgs(const CommandLine& args);

// The items of a comma list; "1,2," has an empty last item.
std::vector<std::string> splitCommas(const std::string& text);

// "1-10", "1-3,7": distinct non-negative seeds in the order given.
std::vector<std::uint64_t> parseSeeds(const std::string& text);
// "2" (every planner) or "evo=2,sa=1" (unnamed planners get 1), or both ("1,evo=2").
std::map<std::string, int> parseThreads(const std::string& text,
                                        const std::vector<std::string>& planners);

}  // namespace evograsp::cli
