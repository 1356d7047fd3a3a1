// evograsp-cli compare: thesis chapter 4's experiments in one command. Every planner on every
// pair for every seed, the runs spread over the cores; tables of the best energies and plots of
// the mean curves.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "app/cli/Commands.h"
#include "app/cli/CompareLog.h"
#include "app/cli/CompareOptions.h"
#include "app/cli/ComparePairs.h"
#include "app/cli/ComparePlots.h"
#include "app/cli/CompareRun.h"
#include "app/cli/CompareSummary.h"
#include "app/cli/PhysicsArgs.h"
#include "app/cli/PlanArgs.h"
#include "app/cli/ProblemArgs.h"
#include "app/cli/SharedProblems.h"
#include "app/cli/SlotScheduler.h"
#include "app/cli/StopOnSignals.h"
#include "core/Errors.h"
#include "core/cache/BuildCache.h"

namespace evograsp::cli {

namespace fs = std::filesystem;

namespace {

void acceptCompareOptions(const CommandLine& args) {
  // compare runs several planners and seeds; the plan options naming one of each are refused
  // with the option to use instead.
  if (args.has("planner") || args.flag("planner"))
    throw UsageError{"compare takes --planners (a comma list, e.g. ga,evo,sa), not --planner"};
  if (args.has("seed") || args.flag("seed"))
    throw UsageError{"compare takes --seeds (e.g. 1-10 or 1-3,7), not --seed"};
  std::set<std::string> accepted = planOptionNames();
  accepted.erase("planner");
  accepted.erase("seed");
  const std::set<std::string> own = compareOptionNames();
  accepted.insert(own.begin(), own.end());
  for (const std::string& name : physicsOptionNames()) accepted.insert(name);
  args.accept(accepted, {"no-cache", "simulate"});
}

// Pairs first, then planners, then seeds: the runs of one pair come together, so few problems
// are in memory at a time.
std::vector<RunSpec> runMatrix(std::size_t pair_count, const CompareOptions& o) {
  std::vector<RunSpec> specs;
  for (std::size_t p = 0; p < pair_count; ++p)
    for (const std::string& planner : o.planners)
      for (const std::uint64_t seed : o.seeds)
        specs.push_back({specs.size(), p, planner, seed, o.threads.at(planner)});
  return specs;
}

void writeText(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out) throw Error(file.string() + ": cannot write");
}

}  // namespace

nlohmann::json runCompare(const CommandLine& args) {
  acceptCompareOptions(args);
  const CompareOptions options = compareOptionsFromArgs(args);
  // The per-planner --threads is compare's own; every other plan option goes to every run.
  const PlanRequest base = planRequestFromArgs(args.without("threads"));
  const std::optional<PhysicsParameters> physics = simulateArg(args);
  const PhysicsParameters* simulate = physics ? &*physics : nullptr;
  const std::vector<ModelPair> pairs =
      comparePairs(options.pairs, io::ResourceLocator::fromEnvironment());
  io::ObjectLoadOptions load;
  if (const auto scale = args.number("scale")) load.bare_mesh_scale = *scale;
  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (!fs::is_directory(options.out_dir))
    throw Error(options.out_dir.string() + ": cannot create the output folder");

  const std::vector<RunSpec> specs = runMatrix(pairs.size(), options);
  std::vector<int> runs_per_pair(pairs.size(), 0);
  for (const RunSpec& s : specs) ++runs_per_pair[s.pair];
  const BuildCache cache(
      args.flag("no-cache") ? std::filesystem::path() : BuildCache::defaultDirectory(), &std::cerr);
  SharedProblems problems(pairs, load, args.get("range"), runs_per_pair, &cache,
                          contactModeArg(args));
  CompareLog log(options.out_dir / "runs.jsonl", specs.size(), pairs);
  std::cerr << "compare: " << pairs.size() << " pairs x " << options.planners.size()
            << " planners x " << options.seeds.size() << " seeds = " << specs.size()
            << " runs, at most " << options.jobs << " at a time on " << options.cores << " cores\n";

  StopToken stop;
  bool interrupted = false;
  {
    const StopOnSignals signals(stop);  // before the worker threads, which inherit its mask
    std::vector<SlotJob> jobs;
    for (const RunSpec& spec : specs)
      jobs.push_back({spec.threads, [&, spec] {
                        // A stop during the pair's load leaves the run unstarted, not a row.
                        const auto pair =
                            stop.stopRequested() ? nullptr : problems.acquire(spec.pair);
                        if (pair && !stop.stopRequested())
                          log.add(runComparisonRun(spec, *pair, base, stop, simulate));
                        problems.release(spec.pair);
                      }});
    runSlotJobs(jobs, options.jobs, options.cores, stop);
    interrupted = signals.signalled();
  }

  const std::vector<RunRow> rows = log.rows();
  const std::vector<SummaryRow> summary = summarise(rows, pairs.size(), options.planners);
  writeText(options.out_dir / "summary.csv", summaryCsv(summary, pairs));

  nlohmann::json result = {{"out_dir", options.out_dir.string()},
                           {"planners", options.planners},
                           {"seeds", options.seeds},
                           {"threads", options.threads},
                           {"jobs", options.jobs},
                           {"cores", options.cores},
                           {"energy", base.energy},
                           {"planned_runs", specs.size()},
                           {"finished_runs", rows.size()},
                           {"interrupted", interrupted}};
  for (const ModelPair& p : pairs)
    result["pairs"].push_back({{"pair", p.label()},
                               {"hand", p.hand},
                               {"object", p.object},
                               {"hand_file", p.hand_file.string()},
                               {"object_file", p.object_file.string()}});
  result["summary"] = nlohmann::json::array();
  for (const SummaryRow& s : summary) result["summary"].push_back(summaryRowJson(s, pairs[s.pair]));
  result["runs"] = nlohmann::json::array();
  for (const RunRow& r : rows) result["runs"].push_back(runRowJson(r, pairs[r.spec.pair]));

  std::string plot_error;
  result["plots"] = nlohmann::json::array();
  try {
    const std::string energy =
        base.energy == "final" ? "best final-grasp energy Q_final" : "best contact energy Q_pre";
    for (const fs::path& f : writeComparePlots(rows, pairs, options, energy))
      result["plots"].push_back(f.string());
  } catch (const Error& e) {
    plot_error = e.what();
    result["plot_error"] = plot_error;
  }
  writeText(options.out_dir / "summary.json", result.dump(2) + "\n");
  if (!plot_error.empty())
    throw Error(plot_error + " (the tables are written to " + options.out_dir.string() + ")");
  if (interrupted)
    std::cerr << "compare: interrupted; " << rows.size() << " of " << specs.size()
              << " runs recorded\n";
  return result;
}

}  // namespace evograsp::cli
