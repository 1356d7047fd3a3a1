// evograsp-cli: the headless scripting surface. JSON result on stdout; progress and errors on
// stderr; exit 0 on success, 1 on bad input, 2 on bad usage.
#include <exception>
#include <iostream>
#include <map>

#include "app/cli/Commands.h"
#include "core/Errors.h"

namespace {
const char* kUsage =
    "usage: evograsp-cli <command> [options]\n"
    "commands:\n"
    "  info --hand H [--object O] [--scale S]   describe a hand and/or object (built-in name or "
    "file)\n"
    "  energy --hand H --object O (--state \"v...\" | --pose \"tx ty tz qw qx qy qz\" --dofs "
    "\"d...\"\n"
    "         [--joints \"j...\"])                a closed grasp's joint values (final grasps' "
    "\"joints\")\n"
    "         [--contacts]                      legality and contact energy Q_pre of one hand "
    "placement\n"
    "  energy|quality ... --states FILE|-      many placements in one call: JSON lines in, one\n"
    "                                           JSON line out per line (with \"line\"; a bad "
    "line\n"
    "                                           gives {\"line\", \"error\"}, exit 1 at the end)\n"
    "  --no-cache                               (energy, quality, plan, render, compare) "
    "rebuild the\n"
    "                                           distance field instead of using "
    "~/.cache/evograsp\n"
    "  --contacts preset|live|auto              (energy, quality, plan, render, info, compare) "
    "the\n"
    "                                           contact"
    " energy's contacts: the hand file's, each link's\n"
    "                                           closest point, or generated from the links;\n"
    "                                           absent: preset if the hand has them, else live\n"
    "  --hand FILE.urdf [--package-path DIR[:DIR]] [--hand-root LINK] [--approach-direction "
    "\"x y z\"]\n"
    "                                           a URDF or MJCF hand (any command taking --hand "
    "but compare)\n"
    "  info --hand H --contacts auto --write-contacts FILE   save the generated contacts\n"
    "                                           (GraspIt!'s virtual-contact format)\n"
    "  plan --hand H --object O [--planner evo|ga|sa|random] [--population N] [--generations G]\n"
    "       [--chains M] [--chain-steps S] [--epoch-steps E] [--selection F] [--selection-start "
    "F]\n"
    "       [--late-chains L] [--neighbour-tries N] [--final-grasps K] [--final-candidates C]\n"
    "       [--refine-steps R] [--legal-target F] [--adapt-start F]\n"
    "       [--steps S] [--evaluations E] [--time-limit SEC] [--pc P] [--pm P] [--alpha A]\n"
    "       [--sampling 1..6] [--mutation repeat|truncate] [--k-sigma K] [--seed S]\n"
    "       [--threads T] [--energy contact|final] [--random lecuyer|xoshiro]\n"
    "       [--range NAME=MIN:MAX,...] [--target-energy E] [--best-size K] [--out FILE]\n"
    "       [--simulate [physics options]]    each final grasp's physics check, as \"physics\"\n"
    "  quality --hand H --object O (--pose \"...\" --dofs \"...\" | --state \"...\")\n"
    "       [--no-approach] [--no-close] [--approach-mm D] [--point-contacts]\n"
    "                                           final grasp: approach, close, contacts, eps, nu\n"
    "  render --hand H --object O [--pose \"tx ty tz qw qx qy qz\" --dofs \"d...\" | --state "
    "\"v...\" |\n"
    "         --session PLAN.json] --out FILE.png [--size WxH] [--label TEXT] "
    "[--virtual-contacts]\n"
    "                                           draw a hand placement to a PNG, no display needed\n"
    "  compare [--planners evo,sa] [--pairs default|builtin|FILE] [--seeds 1-10]\n"
    "          [--threads T | --threads evo=2,sa=1] [--jobs J] [--cores C] [--out-dir "
    "compare-out]\n"
    "          [--plot-size 1000x700] [--scale S] [any plan option but --planner and --seed]\n"
    "          [--simulate [physics options]]   physics_held_of_force_closure, mean_physics_held\n"
    "                                           every planner x pair x seed: summary.csv/json,\n"
    "                                           runs.jsonl and mean-curve plots\n"
    "  export-hand --hand H --format urdf|mjcf|graspit --out DIR\n"
    "                                           write the hand as a new folder in that format\n"
    "  simulate --hand H --object O (--pose \"...\" --dofs \"...\" [--start-dofs \"...\"] | --plan "
    "FILE)\n"
    "         [--mass-kg M] [--friction MU|graspit] [--push-acceleration A] [--push-seconds S] "
    "...\n"
    "                                           MuJoCo test: squeeze, push six ways, held or "
    "not\n"
    "  batch --hand H[,H2] --objects DIR|LIST --db grasps.sqlite [--seeds 1-3] [--shard i/N]\n"
    "        [--jobs J] [--simulate] [any plan option but --seed]\n"
    "                                           plan every job into the database; resumes\n"
    "  db merge A.sqlite B.sqlite ... --out ALL.sqlite | db top --db D [--object O] [--k 10]\n"
    "     | db export --db D --format jsonl [--out FILE]\n";
}  // namespace

int main(int argc, char** argv) {
  using namespace evograsp::cli;
  using Runner = nlohmann::json (*)(const CommandLine&);
  const std::map<std::string, Runner> commands = {{"info", &runInfo},
                                                  {"energy", &runEnergy},
                                                  {"plan", &runPlan},
                                                  {"quality", &runQuality},
                                                  {"render", &runRender},
                                                  {"compare", &runCompare},
                                                  {"export-hand", &runExportHand},
                                                  {"simulate", &runSimulate},
                                                  {"batch", &runBatch},
                                                  {"db", &runDb}};
  try {
    const CommandLine args(argc, argv);
    if (args.command().empty() || args.command() == "help" || args.flag("help")) {
      std::cerr << kUsage;
      return args.command().empty() ? 2 : 0;
    }
    const auto it = commands.find(args.command());
    if (it == commands.end()) throw UsageError{"unknown command '" + args.command() + "'"};
    // A command that streams its output (--states) has printed it already.
    const nlohmann::json result = it->second(args);
    if (!result.is_discarded()) std::cout << result.dump(2) << "\n";
    return 0;
  } catch (const UsageError& e) {
    std::cerr << "evograsp-cli: " << e.message << "\n" << kUsage;
    return 2;
  } catch (const evograsp::Error& e) {
    std::cerr << "evograsp-cli: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "evograsp-cli: internal error: " << e.what() << "\n";
    return 3;
  }
}
