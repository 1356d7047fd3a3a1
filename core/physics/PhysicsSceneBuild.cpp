#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "core/Errors.h"
#include "core/io/HandExportModel.h"
#include "core/io/MeshWriter.h"
#include "core/physics/ContactPatches.h"
#include "core/physics/PhysicsSceneModel.h"

namespace evograsp {

namespace {

std::ostringstream precise() {
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  return out;
}

// A mesh with a few defective edges among many (GraspIt!'s glass has 6 of 4,200) still encloses
// its volume: the divergence theorem's sum changes by about the small holes' share. More than
// this share of defects and there is no volume to speak of.
constexpr double kDefectiveEdgeShare = 0.01;

// Why the object's mesh gives no mass and inertia, or a warning when it does only nearly.
void checkObject(const ObjectModel& object, std::vector<std::string>& warnings) {
  const MeshTopologyReport topology = checkTopology(object.mesh);
  const std::size_t defects = topology.open_edges + topology.non_manifold_edges;
  const double edges = 1.5 * static_cast<double>(object.mesh.triangleCount());
  const std::string counts = std::to_string(topology.open_edges) + " open, " +
                             std::to_string(topology.non_manifold_edges) +
                             " non-manifold edges of " + std::to_string(std::lround(edges));
  if (static_cast<double>(defects) > kDefectiveEdgeShare * edges)
    throw Error(object.source_file + ": object '" + object.name + "' is not a closed mesh (" +
                counts + "): the physics check needs its volume");
  if (!(signedVolume(object.mesh) > 1.0))
    throw Error(object.source_file + ": object '" + object.name +
                "' has no volume (or faces inward): the physics check needs its inertia");
  if (defects > 0)
    warnings.push_back("object '" + object.name + "' is not quite closed (" + counts +
                       "): its volume and inertia are those of the mesh as it is");
}

// Each number the protocol takes, and whether 0 is allowed for it.
struct NumberRule {
  double PhysicsParameters::*field;
  const char* name;
  bool zero_allowed;
};

const NumberRule kNumberRules[] = {
    {&PhysicsParameters::object_mass_kg, "the object mass", false},
    {&PhysicsParameters::timestep, "the timestep", false},
    {&PhysicsParameters::contact_patch_mm, "the contact patch radius", false},
    {&PhysicsParameters::kp_revolute, "kp for revolute joints", false},
    {&PhysicsParameters::kp_prismatic, "kp for prismatic joints", false},
    {&PhysicsParameters::max_displacement_mm, "the displacement limit", false},
    {&PhysicsParameters::max_rotation_deg, "the rotation limit", false},
    {&PhysicsParameters::sliding_friction, "the sliding friction", true},
    {&PhysicsParameters::torsional_friction, "the torsional friction", true},
    {&PhysicsParameters::squeeze_rad, "the squeeze", true},
    {&PhysicsParameters::squeeze_mm, "the squeeze", true},
    {&PhysicsParameters::drive_seconds, "the drive time", true},
    {&PhysicsParameters::push_seconds, "the push time", true},
    {&PhysicsParameters::push_acceleration, "the push acceleration", true},
    {&PhysicsParameters::max_penetration_mm, "the penetration limit", true},
    {&PhysicsParameters::settle_seconds, "the settling time", true},
    {&PhysicsParameters::contact_bulge_mm, "the contact patch bulge", true},
};

void checkParameters(const PhysicsParameters& p) {
  for (const NumberRule& rule : kNumberRules) {
    const double v = p.*rule.field;
    if (!std::isfinite(v) || v < 0 || (v == 0 && !rule.zero_allowed))
      throw InvalidArgument(std::string("physics: ") + rule.name +
                            (rule.zero_allowed ? " must be finite and not negative"
                                               : " must be positive and finite"));
  }
  if (p.max_contacts < 1) throw InvalidArgument("physics: the contact buffer needs room");
  if (p.directions.empty()) throw InvalidArgument("physics: no push direction");
  for (const auto& d : p.directions)
    if (!d.allFinite() || d.norm() < 1e-9)
      throw InvalidArgument("physics: push directions must be finite and non-zero");
}

// Constraint rows: an elliptic cone of condim 4 takes 4 per contact, and each joint at most
// one for its limit and one for its coupling. MuJoCo 2.2 sizes dense arrays by the square of this,
// so it is what the contacts need, not more: every test resets and copies them.
int constraintRows(const PhysicsParameters& p, std::size_t joints) {
  return 4 * p.max_contacts + 2 * static_cast<int>(joints) + 8;
}

std::string sceneHead(const PhysicsParameters& p, std::size_t joints) {
  auto out = precise();
  // Elliptic cones and a high impratio keep the friction of a held object from creeping.
  out << "  <option timestep=\"" << p.timestep
      << "\" gravity=\"0 0 0\" cone=\"elliptic\" impratio=\"10\"/>\n"
      << "  <size nconmax=\"" << p.max_contacts << "\" njmax=\"" << constraintRows(p, joints)
      << "\"/>\n"
      << "  <default>\n    <geom condim=\"4\"/>\n  </default>\n";
  return out.str();
}

// Each link as contact patches (ContactPatches.h): one mesh asset and geom per patch. Hand geoms
// touch the object only (contype 2 meets conaffinity 2), never each other.
void addHandGeoms(io::MjcfScene& extras, const io::ExportModel& model, const HandModel& hand,
                  const ObjectModel& object, const PhysicsParameters& p,
                  const FrictionTable& friction) {
  auto assets = precise();
  for (std::size_t f = 0; f < model.frames.size(); ++f) {
    const io::ExportFrame& frame = model.frames[f];
    double mu = p.sliding_friction;
    if (p.graspit_friction && frame.link >= 0)
      mu = friction.staticFriction(hand.links[static_cast<std::size_t>(frame.link)].material.name,
                                   object.material.name);
    auto geoms = precise();
    const auto patches = contactPatches(model.meshes[f], p.contact_patch_mm, 1.0);
    for (std::size_t i = 0; i < patches.size(); ++i) {
      const std::string name = frame.name + "_patch" + std::to_string(i);
      assets << "    <mesh name=\"" << name << "\" scale=\"0.001 0.001 0.001\" vertex=\"";
      for (const auto& v : patches[i]) assets << v.x() << " " << v.y() << " " << v.z() << " ";
      assets << "\"/>\n";
      geoms << "      <geom type=\"mesh\" mesh=\"" << name
            << "\" contype=\"2\" conaffinity=\"1\" friction=\"" << mu << " " << p.torsional_friction
            << " 0.0001\"/>\n";
    }
    extras.frame_geoms.push_back(patches.empty() ? std::string() : geoms.str());
  }
  extras.assets += assets.str();
}

// The object as a free body: its whole mesh, colliding with nothing, gives its mass and inertia;
// its contact patches touch the hand.
// MuJoCo would collide the whole mesh as its convex hull, filling a glass or a mug.
void addObjectBody(io::MjcfScene& extras, const ObjectModel& object, const PhysicsParameters& p) {
  auto assets = precise(), world = precise();
  assets << "    <mesh name=\"evograsp_object\" file=\"evograsp_object.stl\" "
            "scale=\"0.001 0.001 0.001\"/>\n";
  world << "    <body name=\"evograsp_object\">\n      <freejoint name=\"evograsp_object\"/>\n"
        << "      <geom name=\"evograsp_object\" type=\"mesh\" mesh=\"evograsp_object\" mass=\""
        << p.object_mass_kg << "\" contype=\"0\" conaffinity=\"0\" group=\"3\"/>\n";
  const double bulge =
      p.contact_bulge_mm > 0 ? p.contact_bulge_mm : std::numeric_limits<double>::infinity();
  const auto patches = contactPatches(object.mesh, p.contact_patch_mm, 2.0, bulge);
  for (std::size_t i = 0; i < patches.size(); ++i) {
    assets << "    <mesh name=\"evograsp_object_patch" << i
           << "\" scale=\"0.001 0.001 0.001\" vertex=\"";
    for (const auto& v : patches[i]) assets << v.x() << " " << v.y() << " " << v.z() << " ";
    assets << "\"/>\n";
    world << "      <geom type=\"mesh\" mesh=\"evograsp_object_patch" << i
          << "\" density=\"0\" contype=\"1\" conaffinity=\"2\" friction=\"0 0 0\"/>\n";
  }
  world << "    </body>\n";
  extras.assets += assets.str();
  extras.world = world.str();
}

std::string actuators(const io::ExportModel& model, const PhysicsParameters& p) {
  auto out = precise();
  out << "  <actuator>\n";
  for (const io::ExportJoint& j : model.joints)
    if (j.driver < 0)
      out << "    <position name=\"dof" << j.dof << "\" joint=\"" << j.name << "\" kp=\""
          << (j.prismatic ? p.kp_prismatic : p.kp_revolute) << "\"/>\n";
  out << "  </actuator>\n";
  return out.str();
}

void addFile(mjVFS& vfs, const std::string& name, const std::string& bytes) {
  if (mj_makeEmptyFileVFS(&vfs, name.c_str(), static_cast<int>(bytes.size())) != 0)
    throw Error("physics: cannot hold " + name + " in MuJoCo's virtual file system");
  const int index = mj_findFileVFS(&vfs, name.c_str());
  std::copy(bytes.begin(), bytes.end(), static_cast<char*>(vfs.filedata[index]));
}

void mapModel(PhysicsSceneModel& scene, const io::ExportModel& model) {
  const mjModel& m = *scene.mj;
  for (const io::ExportJoint& j : model.joints) {
    SimJoint s;
    const int id = mj_name2id(&m, mjOBJ_JOINT, j.name.c_str());
    s.qpos = m.jnt_qposadr[id];
    s.unit = j.prismatic ? 1e-3 : 1.0;
    s.driver = j.driver;
    s.multiplier = j.multiplier;
    s.dof = j.dof;
    s.dof_scale = j.dof_scale;
    s.axis_sign = j.axis_sign;
    scene.joints.push_back(s);
  }
  scene.actuator_of_dof.assign(static_cast<std::size_t>(scene.dof_count), -1);
  for (int d = 0; d < scene.dof_count; ++d)
    scene.actuator_of_dof[static_cast<std::size_t>(d)] =
        mj_name2id(&m, mjOBJ_ACTUATOR, ("dof" + std::to_string(d)).c_str());
  scene.object_body = mj_name2id(&m, mjOBJ_BODY, "evograsp_object");
  scene.object_qpos = m.jnt_qposadr[m.body_jntadr[scene.object_body]];
  scene.palm_mocap = m.body_mocapid[mj_name2id(&m, mjOBJ_BODY, model.frames[0].name.c_str())];
}

}  // namespace

void buildPhysicsModel(PhysicsSceneModel& scene, const HandModel& hand, const ObjectModel& object,
                       const FrictionTable& friction) {
  const PhysicsParameters& p = scene.parameters;
  checkParameters(p);
  checkObject(object, scene.warnings);
  scene.dof_count = hand.dofCount();
  bool closes = false;
  for (const Dof& dof : hand.dofs) {
    const double side = dof.default_velocity > 0 ? 1.0 : dof.default_velocity < 0 ? -1.0 : 0.0;
    const bool prismatic =
        hand.joints[static_cast<std::size_t>(dof.joints.front())].type == JointType::Prismatic;
    scene.squeeze.push_back(side * (prismatic ? p.squeeze_mm : p.squeeze_rad));
    closes = closes || side != 0;
  }
  if (!closes)
    throw Error(hand.source_file + ": hand '" + hand.name +
                "' has no DOF that closes (every defaultVelocity is 0): nothing can squeeze");

  io::ExportModel model = io::exportModel(hand);
  io::MjcfScene extras;
  extras.head = sceneHead(p, model.joints.size());
  // Far from the object until a grasp places it, so the compiler's own step finds no contacts.
  extras.palm_attributes = " mocap=\"true\" pos=\"0 0 100\"";
  // Damping near critical for each actuator's gain, so a finger settles on the object within
  // the drive time instead of ringing against it; armature keeps light links stable.
  const auto joint = [](double kp, double mass_kg) {
    auto out = precise();
    out << " damping=\"" << 2.0 * std::sqrt(kp * mass_kg) << "\" armature=\"" << mass_kg << "\"";
    return out.str();
  };
  extras.slide_attributes = joint(p.kp_prismatic, 0.3);
  extras.hinge_attributes = joint(p.kp_revolute, 0.001);
  addHandGeoms(extras, model, hand, object, p, friction);
  addObjectBody(extras, object, p);
  extras.tail = actuators(model, p);

  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  addFile(*vfs, "evograsp_object.stl", io::binaryStl(object.mesh));
  addFile(*vfs, "scene.xml", io::mjcfText(model, extras));
  scene.mj =
      io::compileMjcf("scene.xml", vfs.get(), scene.warnings, "physics scene for " + hand.name);
  mj_deleteVFS(vfs.get());
  mapModel(scene, model);
  scene.object_bins = std::make_unique<TriangleBins>(object.mesh);
}

}  // namespace evograsp
