// evograsp-cli batch: every (hand, object, seed) job planned into a grasp database, on all cores,
// resumable: the jobs already in the database are skipped, and each job is stored in one
// transaction, so a killed batch loses at most the jobs it was running.
#include <chrono>
#include <iostream>
#include <mutex>

#include "app/cli/BatchJobs.h"
#include "app/cli/BatchProgress.h"
#include "app/cli/Commands.h"
#include "app/cli/CompareOptions.h"
#include "app/cli/PhysicsArgs.h"
#include "app/cli/PlanArgs.h"
#include "app/cli/ProblemArgs.h"
#include "app/cli/SharedProblems.h"
#include "app/cli/SlotScheduler.h"
#include "app/cli/StopOnSignals.h"
#include "core/Errors.h"
#include "core/cache/BuildCache.h"
#include "core/io/ResourceLocator.h"
#include "core/physics/PhysicsBatch.h"
#include "core/planners/Planning.h"
#include "core/store/GraspDatabase.h"

namespace evograsp::cli {

namespace fs = std::filesystem;

namespace {

const std::set<std::string> kBatchOptions = {"hand", "objects", "seeds", "db",      "shard",
                                             "jobs", "scale",   "range", "contacts"};

// The options that change what a job computes, as canonical JSON: part of every job's key.
std::string jobParameters(const CommandLine& args) {
  nlohmann::json j = nlohmann::json::object();
  std::set<std::string> names = planOptionNames();
  names.erase("planner");
  names.erase("seed");
  names.erase("threads");  // how many cores a job uses, not what it finds
  for (const std::string& n : physicsOptionNames()) names.insert(n);
  names.insert({"scale", "range", "contacts"});
  for (const std::string& n : names)
    if (const auto v = args.get(n)) j[n] = *v;
  if (args.flag("simulate")) j["simulate"] = true;
  return j.dump();
}

store::GraspRecord graspRecord(const RankedFinalGrasp& g, const PhysicsResult* physics) {
  store::GraspRecord r;
  r.rank = g.rank;
  r.state = g.state;
  r.X_OH = g.grasp.grasp.X_OH;
  r.dofs = g.grasp.grasp.dofs;
  r.joints = g.grasp.grasp.joint_values;
  r.q_pre = g.pre_grasp_energy;
  r.q_final = g.grasp.energy;
  r.epsilon = g.grasp.quality.epsilon;
  r.volume = g.grasp.quality.volume;
  r.force_closure = g.grasp.quality.force_closure;
  for (const GraspContact& c : g.grasp.contacts)
    r.contacts.push_back({c.link, c.point_O, c.normal_O, c.mu});
  if (physics) {
    r.physics_held = physics->held;
    r.physics = physicsResultJson(*physics).dump();
  }
  return r;
}

struct Batch {
  std::vector<BatchModel> hands, objects;
  std::vector<BatchJob> jobs;  // this shard's, not yet in the database
  PlanRequest request;
  std::string parameters;
  std::optional<PhysicsParameters> physics;
};

store::RunRecord runJob(const Batch& batch, const BatchJob& job, const SharedProblems::Loaded* pair,
                        const StopToken& stop) {
  const BatchModel &hand = batch.hands[job.hand], &object = batch.objects[job.object];
  store::RunRecord run;
  run.job = job.key;
  run.hand = {hand.hash, hand.name, hand.file.string()};
  run.object = {object.hash, object.name, object.file.string()};
  run.planner = batch.request.planner;
  run.parameters = batch.parameters;
  run.seed = job.seed;
  run.version = EVOGRASP_VERSION;
  const auto start = std::chrono::steady_clock::now();
  try {
    if (!pair->problem) throw Error(pair->error);
    PlanRequest request = batch.request;
    request.seed = job.seed;
    const PlanResult result = plan(*pair->problem, *pair->space, request, nullptr, &stop);
    if (result.stop_reason == StopReason::StopRequested) throw Error("stopped");
    std::vector<PhysicsResult> physics;
    if (batch.physics) {
      const PhysicsScene scene(pair->problem->hand(), pair->problem->object(), *batch.physics);
      ThreadPool pool(request.threads);
      physics = simulateGrasps(scene, physicsGrasps(result), pool, &stop);
    }
    for (std::size_t i = 0; i < result.final_grasps.size(); ++i)
      run.grasps.push_back(
          graspRecord(result.final_grasps[i], physics.empty() ? nullptr : &physics[i]));
  } catch (const std::exception& e) {
    run.status = "failed";
    run.error = e.what();
    run.grasps.clear();
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

// This shard's jobs that the database lacks; a job whose key came before (the same mesh under
// two names is one object) runs once.
struct Selection {
  std::size_t in_shard = 0, already_done = 0, repeats = 0;
};
Selection selectJobs(Batch& batch, const std::vector<std::uint64_t>& seeds, const Shard& shard,
                     const std::set<std::string>& done) {
  Selection s;
  std::set<std::string> queued;
  for (const BatchJob& job :
       batchJobs(batch.hands, batch.objects, seeds, batch.request.planner, batch.parameters)) {
    if (!shard.owns(job.key)) continue;
    ++s.in_shard;
    if (!queued.insert(job.key).second)
      ++s.repeats;
    else if (done.count(job.key))
      ++s.already_done;
    else
      batch.jobs.push_back(job);
  }
  return s;
}

struct Outcome {
  bool interrupted = false;
  double load_seconds = 0;  // waiting for the job's problem, summed over the jobs run
};

// Every selected job on `at_once` threads, each stored as it ends; a stop (Ctrl-C, SIGTERM) lets
// the running jobs end without storing them.
Outcome runJobs(const Batch& batch, SharedProblems& problems, store::GraspDatabase& db, int at_once,
                int cores, BatchProgress& progress) {
  std::mutex store_mutex;
  StopToken stop;
  Outcome outcome;
  const StopOnSignals signals(stop);
  std::vector<SlotJob> slot_jobs;
  for (const BatchJob& job : batch.jobs)
    slot_jobs.push_back({batch.request.threads, [&, job] {
                           const auto start = std::chrono::steady_clock::now();
                           const auto pair = problems.acquire(job.pair);
                           const std::chrono::duration<double> loading =
                               std::chrono::steady_clock::now() - start;
                           const store::RunRecord run = stop.stopRequested()
                                                            ? store::RunRecord{}
                                                            : runJob(batch, job, pair.get(), stop);
                           if (!stop.stopRequested()) {
                             const std::lock_guard<std::mutex> lock(store_mutex);
                             db.add(run);
                             outcome.load_seconds += loading.count();
                             progress.done(run.grasps.size(), run.status == "failed");
                           }
                           problems.release(job.pair);
                         }});
  runSlotJobs(slot_jobs, at_once, cores, stop);
  outcome.interrupted = signals.signalled();
  return outcome;
}

SharedProblems problemsOf(const Batch& batch, const CommandLine& args,
                          const io::ObjectLoadOptions& load, const BuildCache& cache) {
  std::vector<ModelPair> pairs;
  for (const BatchModel& h : batch.hands)
    for (const BatchModel& o : batch.objects) pairs.push_back({h.name, o.name, h.file, o.file});
  std::vector<int> runs_per_pair(pairs.size(), 0);
  for (const BatchJob& job : batch.jobs) ++runs_per_pair[job.pair];
  return SharedProblems(pairs, load, args.get("range"), runs_per_pair, &cache,
                        contactModeArg(args));
}

Batch batchFromArgs(const CommandLine& args, const io::ObjectLoadOptions& load) {
  Batch batch;
  batch.request = planRequestFromArgs(args.without("seeds"));
  batch.physics = simulateArg(args);
  batch.parameters = jobParameters(args);
  const auto resources = io::ResourceLocator::fromEnvironment();
  for (const std::string& h : splitCommas(args.required("hand")))
    batch.hands.push_back(identifyHand(resources.hand(h)));
  for (const fs::path& o : batchObjects(args.required("objects"), resources))
    batch.objects.push_back(identifyObject(o, load));
  return batch;
}

}  // namespace

nlohmann::json runBatch(const CommandLine& args) {
  std::set<std::string> accepted = planOptionNames();
  accepted.erase("seed");
  accepted.insert(kBatchOptions.begin(), kBatchOptions.end());
  for (const std::string& n : physicsOptionNames()) accepted.insert(n);
  args.accept(accepted, {"no-cache", "simulate"});
  const Shard shard = parseShard(args.get("shard").value_or("0/1"));
  const fs::path db_file = args.required("db");
  const std::vector<std::uint64_t> seeds = parseSeeds(args.get("seeds").value_or("1"));
  const long jobs_at_once = args.integer("jobs").value_or(0);
  if (jobs_at_once < 0) throw UsageError{"--jobs must be 0 (one per core) or more"};
  io::ObjectLoadOptions load;
  if (const auto scale = args.number("scale")) load.bare_mesh_scale = *scale;
  Batch batch = batchFromArgs(args, load);

  store::GraspDatabase db(db_file);
  const Selection selection = selectJobs(batch, seeds, shard, db.jobs());
  const BuildCache cache(args.flag("no-cache") ? fs::path() : BuildCache::defaultDirectory(),
                         &std::cerr);
  SharedProblems problems = problemsOf(batch, args, load, cache);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int at_once = jobs_at_once > 0 ? static_cast<int>(jobs_at_once) : cores;
  std::cerr << "batch: " << selection.in_shard << " jobs in shard " << shard.index << "/"
            << shard.count << ", " << selection.already_done << " already in " << db_file.string()
            << ", " << selection.repeats << " repeats, " << batch.jobs.size() << " to run, "
            << at_once << " at a time\n";
  BatchProgress progress(batch.jobs.size(), std::cerr);
  const Outcome outcome = runJobs(batch, problems, db, at_once, cores, progress);
  if (outcome.interrupted)
    std::cerr << "batch: interrupted; " << progress.finished()
              << " jobs stored, the rest run when the same command is given again\n";
  const double runs = static_cast<double>(std::max<std::size_t>(1, progress.finished()));
  return {{"db", db_file.string()},
          {"shard", std::to_string(shard.index) + "/" + std::to_string(shard.count)},
          {"jobs_in_shard", selection.in_shard},
          {"already_done", selection.already_done},
          {"repeats", selection.repeats},
          {"run", progress.finished()},
          {"failed", progress.failedCount()},
          {"grasps", progress.grasps()},
          {"mean_load_seconds", outcome.load_seconds / runs},
          {"seconds", progress.seconds()},
          {"interrupted", outcome.interrupted}};
}

}  // namespace evograsp::cli
