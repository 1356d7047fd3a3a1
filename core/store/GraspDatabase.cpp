#include "core/store/GraspDatabase.h"

#include <iomanip>
#include <limits>
#include <map>
#include <sstream>

#include "core/Errors.h"
#include "core/store/Sqlite.h"

namespace evograsp::store {

namespace {

// Step k takes a database from version k to k + 1.
const char* const kMigrations[] = {
    R"(CREATE TABLE hands(id INTEGER PRIMARY KEY, hash TEXT NOT NULL UNIQUE, name TEXT NOT NULL,
                          path TEXT NOT NULL);
       CREATE TABLE objects(id INTEGER PRIMARY KEY, hash TEXT NOT NULL UNIQUE, name TEXT NOT NULL,
                            path TEXT NOT NULL);
       CREATE TABLE runs(id INTEGER PRIMARY KEY, job TEXT NOT NULL UNIQUE,
                         hand_id INTEGER REFERENCES hands(id),
                         object_id INTEGER REFERENCES objects(id),
                         hand_name TEXT NOT NULL, hand_path TEXT NOT NULL,
                         object_name TEXT NOT NULL, object_path TEXT NOT NULL,
                         planner TEXT NOT NULL, parameters TEXT NOT NULL, seed INTEGER NOT NULL,
                         version TEXT NOT NULL, seconds REAL NOT NULL, status TEXT NOT NULL,
                         error TEXT NOT NULL);
       CREATE TABLE grasps(id INTEGER PRIMARY KEY, run_id INTEGER NOT NULL REFERENCES runs(id),
                           rank INTEGER NOT NULL, state TEXT NOT NULL, pose TEXT NOT NULL,
                           dofs TEXT NOT NULL, joints TEXT NOT NULL, q_pre REAL NOT NULL,
                           q_final REAL NOT NULL, epsilon REAL NOT NULL, volume REAL NOT NULL,
                           force_closure INTEGER NOT NULL);
       CREATE TABLE contacts(id INTEGER PRIMARY KEY,
                             grasp_id INTEGER NOT NULL REFERENCES grasps(id),
                             link INTEGER NOT NULL, px REAL NOT NULL, py REAL NOT NULL,
                             pz REAL NOT NULL, nx REAL NOT NULL, ny REAL NOT NULL,
                             nz REAL NOT NULL, mu REAL NOT NULL);
       CREATE INDEX grasps_of_run ON grasps(run_id);
       CREATE INDEX contacts_of_grasp ON contacts(grasp_id);)",
    R"(ALTER TABLE grasps ADD COLUMN physics_held INTEGER;
       ALTER TABLE grasps ADD COLUMN physics TEXT NOT NULL DEFAULT '';)",
};
static_assert(std::size(kMigrations) == GraspDatabase::kSchemaVersion);

std::string numbersText(const double* v, std::size_t n) {
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  for (std::size_t i = 0; i < n; ++i) out << (i ? " " : "") << v[i];
  return out.str();
}

std::vector<double> numbersOf(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  return v;
}

Eigen::VectorXd vectorOf(const std::string& text) {
  const std::vector<double> v = numbersOf(text);
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

std::string poseText(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  const double v[7] = {
      X.translation().x(), X.translation().y(), X.translation().z(), q.w(), q.x(), q.y(), q.z()};
  return numbersText(v, 7);
}

Eigen::Isometry3d poseOf(const std::string& text, const std::string& file) {
  const std::vector<double> v = numbersOf(text);
  if (v.size() != 7) throw Error(file + ": a stored pose does not have 7 numbers: '" + text + "'");
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(v[3], v[4], v[5], v[6]).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  return X;
}

int userVersion(Sqlite& db) {
  Statement s = db.prepare("PRAGMA user_version");
  s.step();
  return static_cast<int>(s.integer(0));
}

void migrate(Sqlite& db, int from, int to) {
  for (int v = from; v < to; ++v) {
    Sqlite::Transaction t(db);
    db.exec(kMigrations[v]);
    db.exec("PRAGMA user_version = " + std::to_string(v + 1));
    t.commit();
  }
}

// The id of the hand or object with this hash, stored first when new; null for an unloaded one.
std::optional<std::int64_t> modelId(Sqlite& db, const std::string& table, const ModelRecord& m) {
  if (m.hash.empty()) return std::nullopt;
  db.prepare("INSERT OR IGNORE INTO " + table + "(hash, name, path) VALUES(?, ?, ?)")
      .bind(1, m.hash)
      .bind(2, m.name)
      .bind(3, m.path)
      .run();
  Statement s = db.prepare("SELECT id FROM " + table + " WHERE hash = ?");
  s.bind(1, m.hash);
  s.step();
  return s.integer(0);
}

template <class T>
void bindOptional(Statement& s, int index, const std::optional<T>& v) {
  if (v)
    s.bind(index, *v);
  else
    s.bind(index, std::nullopt);
}

void addGrasp(Sqlite& db, std::int64_t run_id, const GraspRecord& g) {
  Statement s = db.prepare(
      "INSERT INTO grasps(run_id, rank, state, pose, dofs, joints, q_pre, q_final, epsilon, "
      "volume, force_closure, physics_held, physics) VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?)");
  s.bind(1, run_id)
      .bind(2, g.rank)
      .bind(3, numbersText(g.state.data(), g.state.size()))
      .bind(4, poseText(g.X_OH))
      .bind(5, numbersText(g.dofs.data(), static_cast<std::size_t>(g.dofs.size())))
      .bind(6, numbersText(g.joints.data(), static_cast<std::size_t>(g.joints.size())))
      .bind(7, g.q_pre)
      .bind(8, g.q_final)
      .bind(9, g.epsilon)
      .bind(10, g.volume)
      .bind(11, g.force_closure ? 1 : 0);
  bindOptional(s, 12, g.physics_held ? std::optional<int>(*g.physics_held ? 1 : 0) : std::nullopt);
  s.bind(13, g.physics);
  s.run();
  const std::int64_t grasp_id = db.lastInsertId();
  Statement c = db.prepare(
      "INSERT INTO contacts(grasp_id, link, px, py, pz, nx, ny, nz, mu) VALUES(?,?,?,?,?,?,?,?,?)");
  for (const ContactRecord& k : g.contacts) {
    c.bind(1, grasp_id).bind(2, k.link);
    for (int i = 0; i < 3; ++i) c.bind(3 + i, k.point_O[i]).bind(6 + i, k.normal_O[i]);
    c.bind(9, k.mu);
    c.run();
  }
}

// The grasps `selection` (joins, WHERE, ORDER BY, LIMIT after "FROM grasps g") picks, with their
// run ids and contacts; `bound`, when not empty, fills its two parameters.
std::vector<std::pair<std::int64_t, GraspRecord>> readGrasps(Sqlite& db,
                                                             const std::string& selection,
                                                             const std::string& bound) {
  Statement s = db.prepare(
      "SELECT g.id, g.run_id, g.rank, g.state, g.pose, g.dofs, g.joints, g.q_pre, g.q_final, "
      "g.epsilon, g.volume, g.force_closure, g.physics_held, g.physics FROM grasps g " +
      selection);
  if (!bound.empty()) s.bind(1, bound).bind(2, bound);
  std::vector<std::pair<std::int64_t, GraspRecord>> out;
  std::map<std::int64_t, std::size_t> index;
  const std::string file = db.file().string();
  while (s.step()) {
    GraspRecord g;
    g.rank = static_cast<int>(s.integer(2));
    g.state = numbersOf(s.text(3));
    g.X_OH = poseOf(s.text(4), file);
    g.dofs = vectorOf(s.text(5));
    g.joints = vectorOf(s.text(6));
    g.q_pre = s.real(7);
    g.q_final = s.real(8);
    g.epsilon = s.real(9);
    g.volume = s.real(10);
    g.force_closure = s.integer(11) != 0;
    if (!s.isNull(12)) g.physics_held = s.integer(12) != 0;
    g.physics = s.text(13);
    index[s.integer(0)] = out.size();
    out.emplace_back(s.integer(1), std::move(g));
  }
  // Only the chosen grasps' contacts.
  Statement c = db.prepare(
      "SELECT grasp_id, link, px, py, pz, nx, ny, nz, mu FROM contacts WHERE grasp_id IN "
      "(SELECT g.id FROM grasps g " +
      selection + ") ORDER BY id");
  if (!bound.empty()) c.bind(1, bound).bind(2, bound);
  while (c.step()) {
    const auto it = index.find(c.integer(0));
    if (it == index.end()) continue;
    ContactRecord k;
    k.link = static_cast<int>(c.integer(1));
    k.point_O = Eigen::Vector3d(c.real(2), c.real(3), c.real(4));
    k.normal_O = Eigen::Vector3d(c.real(5), c.real(6), c.real(7));
    k.mu = c.real(8);
    out[it->second].second.contacts.push_back(k);
  }
  return out;
}

}  // namespace

GraspDatabase::GraspDatabase(const std::filesystem::path& file, Access access)
    : db_(std::make_unique<Sqlite>(file, access == Access::ReadOnly ? Sqlite::Access::ReadOnly
                                                                    : Sqlite::Access::ReadWrite)) {
  version_ = userVersion(*db_);
  if (version_ > kSchemaVersion)
    throw Error(file.string() + ": grasp database schema version " + std::to_string(version_) +
                " is newer than this EvoGrasp reads (up to " + std::to_string(kSchemaVersion) +
                "): use a newer EvoGrasp");
  if (access == Access::ReadOnly) {
    if (version_ < kSchemaVersion)
      throw Error(file.string() + ": grasp database schema version " + std::to_string(version_) +
                  " needs migrating to " + std::to_string(kSchemaVersion) +
                  ": open it for writing once (db merge, or batch)");
    return;
  }
  db_->exec("PRAGMA journal_mode = WAL");
  db_->exec("PRAGMA foreign_keys = ON");
  migrate(*db_, version_, kSchemaVersion);
  version_ = kSchemaVersion;
}

GraspDatabase::~GraspDatabase() = default;

const std::filesystem::path& GraspDatabase::file() const {
  return db_->file();
}

std::set<std::string> GraspDatabase::jobs() const {
  std::set<std::string> out;
  Statement s = db_->prepare("SELECT job FROM runs");
  while (s.step()) out.insert(s.text(0));
  return out;
}

bool GraspDatabase::add(const RunRecord& run) {
  Sqlite::Transaction t(*db_);
  {
    Statement s = db_->prepare("SELECT 1 FROM runs WHERE job = ?");
    s.bind(1, run.job);
    if (s.step()) return false;
  }
  const auto hand = modelId(*db_, "hands", run.hand);
  const auto object = modelId(*db_, "objects", run.object);
  Statement s = db_->prepare(
      "INSERT INTO runs(job, hand_id, object_id, hand_name, hand_path, object_name, object_path, "
      "planner, parameters, seed, version, seconds, status, error) "
      "VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
  s.bind(1, run.job);
  bindOptional(s, 2, hand);
  bindOptional(s, 3, object);
  s.bind(4, run.hand.name)
      .bind(5, run.hand.path)
      .bind(6, run.object.name)
      .bind(7, run.object.path)
      .bind(8, run.planner)
      .bind(9, run.parameters)
      .bind(10, static_cast<std::int64_t>(run.seed))
      .bind(11, run.version)
      .bind(12, run.seconds)
      .bind(13, run.status)
      .bind(14, run.error);
  s.run();
  const std::int64_t run_id = db_->lastInsertId();
  for (const GraspRecord& g : run.grasps) addGrasp(*db_, run_id, g);
  t.commit();
  return true;
}

std::vector<RunRecord> GraspDatabase::runs() const {
  std::vector<RunRecord> out;
  std::map<std::int64_t, std::size_t> index;
  Statement s = db_->prepare(
      "SELECT r.id, r.job, h.hash, r.hand_name, r.hand_path, o.hash, r.object_name, "
      "r.object_path, r.planner, r.parameters, r.seed, r.version, r.seconds, r.status, r.error "
      "FROM runs r LEFT JOIN hands h ON h.id = r.hand_id LEFT JOIN objects o ON o.id = "
      "r.object_id ORDER BY r.id");
  while (s.step()) {
    RunRecord r;
    r.job = s.text(1);
    r.hand = {s.text(2), s.text(3), s.text(4)};
    r.object = {s.text(5), s.text(6), s.text(7)};
    r.planner = s.text(8);
    r.parameters = s.text(9);
    r.seed = static_cast<std::uint64_t>(s.integer(10));
    r.version = s.text(11);
    r.seconds = s.real(12);
    r.status = s.text(13);
    r.error = s.text(14);
    index[s.integer(0)] = out.size();
    out.push_back(std::move(r));
  }
  for (auto& [run_id, g] : readGrasps(*db_, "ORDER BY g.run_id, g.rank", ""))
    out[index.at(run_id)].grasps.push_back(std::move(g));
  return out;
}

std::vector<StoredGrasp> GraspDatabase::grasps(const std::string& object, std::size_t limit) const {
  std::map<std::int64_t, RunRecord> runs_by_id;
  {
    Statement s = db_->prepare(
        "SELECT r.id, r.job, r.planner, r.seed, h.hash, r.hand_name, r.hand_path, o.hash, "
        "r.object_name, r.object_path FROM runs r LEFT JOIN hands h ON h.id = r.hand_id "
        "LEFT JOIN objects o ON o.id = r.object_id");
    while (s.step()) {
      RunRecord& r = runs_by_id[s.integer(0)];
      r.job = s.text(1);
      r.planner = s.text(2);
      r.seed = static_cast<std::uint64_t>(s.integer(3));
      r.hand = {s.text(4), s.text(5), s.text(6)};
      r.object = {s.text(7), s.text(8), s.text(9)};
    }
  }
  const std::string where =
      object.empty()
          ? std::string()
          : "JOIN runs r ON r.id = g.run_id WHERE r.object_name = ? OR r.object_path = ? ";
  std::vector<StoredGrasp> out;
  const std::string order = "ORDER BY g.epsilon DESC, g.q_final ASC, g.id ASC" +
                            (limit > 0 ? " LIMIT " + std::to_string(limit) : std::string());
  for (auto& [run_id, g] : readGrasps(*db_, where + order, object)) {
    const RunRecord& r = runs_by_id.at(run_id);
    out.push_back({r.job, r.planner, r.seed, r.hand, r.object, std::move(g)});
  }
  return out;
}

std::size_t GraspDatabase::merge(const std::filesystem::path& other) {
  if (std::filesystem::exists(other) && std::filesystem::exists(file()) &&
      std::filesystem::equivalent(other, file()))
    return 0;
  const GraspDatabase source(other, Access::ReadOnly);
  std::size_t added = 0;
  for (const RunRecord& r : source.runs()) added += add(r) ? 1 : 0;
  return added;
}

void createGraspDatabaseAtVersion(const std::filesystem::path& file, int version) {
  if (version < 1 || version > GraspDatabase::kSchemaVersion)
    throw InvalidArgument("no grasp database schema version " + std::to_string(version));
  Sqlite db(file, Sqlite::Access::ReadWrite);
  if (userVersion(db) != 0) throw InvalidArgument(file.string() + ": not a new database");
  migrate(db, 0, version);
}

}  // namespace evograsp::store
