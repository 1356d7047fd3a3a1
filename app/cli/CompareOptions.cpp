#include "app/cli/CompareOptions.h"

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <thread>
#include <tuple>

#include "app/cli/SizeArg.h"
#include "core/Errors.h"
#include "core/planners/PlanRequest.h"

namespace evograsp::cli {

std::vector<std::string> splitCommas(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) items.push_back(item);
  if (!text.empty() && text.back() == ',') items.emplace_back();  // "1,2," has an empty last item
  return items;
}

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// A whole non-negative decimal number, or nullopt.
std::optional<long long> wholeNumber(const std::string& s) {
  if (s.empty() || s.size() > 18 || s.find_first_not_of("0123456789") != std::string::npos)
    return std::nullopt;
  return std::stoll(s);
}

int positiveCount(const CommandLine& args, const std::string& option, int fallback) {
  const long n = args.integer(option).value_or(fallback);
  if (n < 1) throw InvalidArgument("--" + option + " must be at least 1, got " + std::to_string(n));
  return static_cast<int>(std::min(n, 4096L));
}

std::vector<std::string> parsePlanners(const std::string& text) {
  std::vector<std::string> planners;
  for (const std::string& name : splitCommas(text)) {
    const auto& valid = plannerNames();
    if (std::find(valid.begin(), valid.end(), name) == valid.end())
      throw UsageError{"--planners: unknown planner '" + name + "' (valid: " + joined(valid) + ")"};
    if (std::find(planners.begin(), planners.end(), name) != planners.end())
      throw UsageError{"--planners names '" + name + "' twice"};
    planners.push_back(name);
  }
  if (planners.empty()) throw UsageError{"--planners needs at least one planner"};
  return planners;
}

}  // namespace

std::set<std::string> compareOptionNames() {
  return {"planners", "pairs",   "seeds",     "threads", "jobs",
          "cores",    "out-dir", "plot-size", "scale",   "contacts"};
}

std::vector<std::uint64_t> parseSeeds(const std::string& text) {
  // A bound on the matrix, so a typo like 1-1000000000 is refused rather than exhausting memory.
  constexpr long long kMaxSeeds = 100000;
  std::vector<std::uint64_t> seeds;
  for (const std::string& item : splitCommas(text)) {
    const auto dash = item.find('-');
    const auto first = wholeNumber(item.substr(0, dash));
    const auto last = dash == std::string::npos ? first : wholeNumber(item.substr(dash + 1));
    if (!first || !last || *last < *first)
      throw UsageError{"--seeds expects seeds and ranges like 1-10 or 1-3,7, got '" + item + "'"};
    if (*last - *first + static_cast<long long>(seeds.size()) >= kMaxSeeds)
      throw UsageError{"--seeds " + text + ": more than " + std::to_string(kMaxSeeds) + " seeds"};
    for (long long s = *first; s <= *last; ++s) {
      const auto seed = static_cast<std::uint64_t>(s);
      if (std::find(seeds.begin(), seeds.end(), seed) != seeds.end())
        throw UsageError{"--seeds " + text + ": seed " + std::to_string(s) + " is given twice"};
      seeds.push_back(seed);
    }
  }
  return seeds;
}

std::map<std::string, int> parseThreads(const std::string& text,
                                        const std::vector<std::string>& planners) {
  int fallback = 1;
  std::map<std::string, int> named;
  for (const std::string& item : splitCommas(text)) {
    const auto eq = item.find('=');
    const std::string count = eq == std::string::npos ? item : item.substr(eq + 1);
    char* end = nullptr;
    const long n = std::strtol(count.c_str(), &end, 10);
    if (count.empty() || end != count.c_str() + count.size())
      throw UsageError{"--threads expects a number or PLANNER=N,... (e.g. evo=2,sa=1), got '" +
                       item + "'"};
    if (n < 1)
      throw InvalidArgument("--threads: each run needs at least 1 thread, got '" + item + "'");
    const int threads = static_cast<int>(std::min(n, 4096L));
    if (eq == std::string::npos) {
      fallback = threads;
      continue;
    }
    const std::string planner = item.substr(0, eq);
    if (std::find(planners.begin(), planners.end(), planner) == planners.end())
      throw UsageError{"--threads: '" + planner + "' is not one of --planners (" +
                       joined(planners) + ")"};
    named[planner] = threads;
  }
  std::map<std::string, int> threads;
  for (const std::string& p : planners) threads[p] = named.count(p) ? named[p] : fallback;
  return threads;
}

CompareOptions compareOptionsFromArgs(const CommandLine& args) {
  CompareOptions o;
  o.planners = parsePlanners(args.get("planners").value_or("evo,sa"));
  o.seeds = parseSeeds(args.get("seeds").value_or("1-10"));
  o.threads = parseThreads(args.get("threads").value_or("1"), o.planners);
  const unsigned hardware = std::thread::hardware_concurrency();
  o.cores = positiveCount(args, "cores", hardware > 0 ? static_cast<int>(hardware) : 1);
  int narrowest = o.cores;
  for (const auto& [planner, t] : o.threads) narrowest = std::min(narrowest, t);
  o.jobs = positiveCount(args, "jobs", std::max(1, o.cores / std::max(1, narrowest)));
  o.pairs = args.get("pairs").value_or("default");
  o.out_dir = args.get("out-dir").value_or("compare-out");
  if (const auto size = args.get("plot-size"))
    std::tie(o.plot_width, o.plot_height) = parseSize(*size, "plot-size");
  return o;
}

}  // namespace evograsp::cli
