// evograsp-cli db: reading and combining grasp databases. `db merge A B … --out ALL` adds every
// run of the inputs that ALL lacks (by job: the same job from two shards is stored once), `db top
// --db D [--object O] [--k 10]` lists the best grasps, `db export --db D --format jsonl [--out F]`
// writes one grasp per line.
#include <fstream>
#include <iostream>

#include "app/cli/Commands.h"
#include "core/Errors.h"
#include "core/planners/PlanJson.h"
#include "core/store/GraspDatabase.h"

namespace evograsp::cli {

namespace {

nlohmann::json graspJson(const store::StoredGrasp& s) {
  const store::GraspRecord& g = s.grasp;
  nlohmann::json contacts = nlohmann::json::array();
  for (const store::ContactRecord& c : g.contacts)
    contacts.push_back({{"link", c.link},
                        {"point", {c.point_O.x(), c.point_O.y(), c.point_O.z()}},
                        {"normal", {c.normal_O.x(), c.normal_O.y(), c.normal_O.z()}},
                        {"mu", c.mu}});
  nlohmann::json j = {{"hand", s.hand.path},
                      {"hand_name", s.hand.name},
                      {"hand_hash", s.hand.hash},
                      {"object", s.object.path},
                      {"object_name", s.object.name},
                      {"object_hash", s.object.hash},
                      {"planner", s.planner},
                      {"seed", s.seed},
                      {"job", s.job},
                      {"rank", g.rank},
                      {"state", g.state},
                      {"pose", poseJson(g.X_OH)},
                      {"dofs", vectorJson(g.dofs)},
                      {"joints", vectorJson(g.joints)},
                      {"q_pre", g.q_pre},
                      {"q_final", g.q_final},
                      {"epsilon", g.epsilon},
                      {"volume", g.volume},
                      {"force_closure", g.force_closure},
                      {"contacts", contacts}};
  j["physics_held"] = g.physics_held ? nlohmann::json(*g.physics_held) : nlohmann::json();
  if (!g.physics.empty()) j["physics"] = nlohmann::json::parse(g.physics, nullptr, false);
  return j;
}

nlohmann::json merge(const CommandLine& args) {
  args.accept({"out"}, {}, true);
  const std::vector<std::string>& p = args.positionals();
  if (p.size() < 2)
    throw UsageError{"'db merge' needs the databases to merge: db merge A B … --out ALL"};
  store::GraspDatabase out(args.required("out"));
  nlohmann::json added = nlohmann::json::object();
  for (std::size_t i = 1; i < p.size(); ++i) added[p[i]] = out.merge(p[i]);
  return {{"out", args.required("out")}, {"added_runs", added}, {"runs", out.jobs().size()}};
}

nlohmann::json top(const CommandLine& args) {
  args.accept({"db", "object", "k"}, {}, true);
  const long k = args.integer("k").value_or(10);
  if (k < 1) throw UsageError{"--k must be at least 1"};
  const store::GraspDatabase db(args.required("db"), store::GraspDatabase::Access::ReadOnly);
  nlohmann::json grasps = nlohmann::json::array();
  for (const store::StoredGrasp& g :
       db.grasps(args.get("object").value_or(""), static_cast<std::size_t>(k)))
    grasps.push_back(graspJson(g));
  if (args.has("object") && grasps.empty())
    throw Error(args.required("db") + ": no grasps of an object named '" + *args.get("object") +
                "' (give its name or its path as stored)");
  return {{"db", args.required("db")}, {"grasps", grasps}};
}

nlohmann::json exportGrasps(const CommandLine& args) {
  args.accept({"db", "format", "out", "object"}, {}, true);
  if (args.get("format").value_or("jsonl") != "jsonl")
    throw UsageError{"db export writes --format jsonl"};
  const store::GraspDatabase db(args.required("db"), store::GraspDatabase::Access::ReadOnly);
  const auto grasps = db.grasps(args.get("object").value_or(""));
  std::ofstream file;
  if (const auto out = args.get("out")) {
    file.open(*out);
    if (!file) throw Error(*out + ": cannot write the export");
  }
  std::ostream& out = args.has("out") ? static_cast<std::ostream&>(file) : std::cout;
  for (const store::StoredGrasp& g : grasps) out << graspJson(g).dump() << "\n";
  if (!out) throw Error(args.get("out").value_or("stdout") + ": the export was not written whole");
  if (!args.has("out")) return nlohmann::json(nlohmann::json::value_t::discarded);
  return {{"out", *args.get("out")}, {"grasps", grasps.size()}};
}

}  // namespace

nlohmann::json runDb(const CommandLine& args) {
  const std::string what = args.positionals().empty() ? "" : args.positionals().front();
  if (what == "merge") return merge(args);
  if (args.positionals().size() > 1)
    throw UsageError{"unexpected argument '" + args.positionals()[1] + "'"};
  if (what == "top") return top(args);
  if (what == "export") return exportGrasps(args);
  throw UsageError{"'db' takes merge, top or export"};
}

}  // namespace evograsp::cli
