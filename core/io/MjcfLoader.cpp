#include "core/io/MjcfLoader.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <tuple>

#include "core/Errors.h"
#include "core/geometry/PrimitiveMeshes.h"
#include "core/io/MujocoCompile.h"

namespace evograsp::io {

namespace {

constexpr double kMetreToMm = 1000.0;

Eigen::Isometry3d pose(const mjtNum* pos, const mjtNum* quat) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() =
      Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]) * kMetreToMm;
  return X;
}

// Exactly repeated vertices (MuJoCo keeps one per face corner for some formats) made one.
void weld(TriangleMesh& mesh) {
  std::map<std::tuple<double, double, double>, int> index;
  std::vector<Eigen::Vector3d> vertices;
  std::vector<int> remap(mesh.vertices.size());
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const auto& p = mesh.vertices[v];
    const auto [at, fresh] =
        index.emplace(std::tuple(p.x(), p.y(), p.z()), static_cast<int>(vertices.size()));
    if (fresh) vertices.push_back(p);
    remap[v] = at->second;
  }
  for (auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) t[k] = remap[static_cast<std::size_t>(t[k])];
  mesh.vertices = std::move(vertices);
}

// How one MuJoCo joint follows another: q = ratio · q_driver + shift, in MuJoCo's units.
struct Coupling {
  int driver = -1;
  double ratio = 1.0, shift = 0.0;
};

class MjcfReader {
 public:
  MjcfReader(const std::filesystem::path& file, const HandFileOptions& options,
             const FrictionTable& friction)
      : file_(file.string()),
        options_(options),
        friction_(friction),
        sidecar_(readHandSidecar(file)),
        model_(compileMjcf(file, nullptr, hand_.warnings, file.string())),
        m_(*model_) {}

  HandModel read() {
    hand_.source_file = file_;
    hand_.source_format = "mjcf";
    hand_.type = "mjcf";
    hand_.name = modelName();
    children_.resize(static_cast<std::size_t>(m_.nbody));
    for (int b = 1; b < m_.nbody; ++b)
      children_[static_cast<std::size_t>(m_.body_parentid[b])].push_back(b);
    readCouplings();
    const int root = rootBody();
    hand_.links.emplace_back();
    hand_.links[0].name = "palm";
    hand_.links[0].body = name(mjOBJ_BODY, root);
    hand_.links[0].source_file = file_;
    if (m_.body_mass[root] > 0) hand_.links[0].mass_g = m_.body_mass[root] * 1000.0;
    names_.links.push_back(name(mjOBJ_BODY, root));
    if (m_.body_jntnum[root] > 0)
      throw LoadError(file_, bodyElement(root),
                      "the hand's root body has a joint (a free base?): choose the palm with "
                      "--hand-root, or remove the joint");
    addRigid(root, Eigen::Isometry3d::Identity(), 0);
    if (hand_.links[0].mesh.empty())
      throw LoadError(file_, bodyElement(root),
                      "the hand's root body and the bodies welded to it have no geometry");
    finishRobotHand(hand_, names_, sidecar_, options_, friction_);
    addExcludedPairs();
    return std::move(hand_);
  }

 private:
  std::string name(int type, int id) const {
    const char* n = mj_id2name(&m_, type, id);
    return n && *n ? n : "#" + std::to_string(id);
  }
  std::string modelName() const { return m_.nnames > 0 && m_.names[0] ? m_.names : "mjcf"; }
  std::string bodyElement(int b) const { return "body '" + name(mjOBJ_BODY, b) + "'"; }
  std::string jointElement(int j) const { return "joint '" + name(mjOBJ_JOINT, j) + "'"; }

  int rootBody() const {
    const std::string wanted = !options_.hand_root.empty()   ? options_.hand_root
                               : !sidecar_.hand_root.empty() ? sidecar_.hand_root
                                                             : std::string();
    if (!wanted.empty()) {
      const int b = mj_name2id(&m_, mjOBJ_BODY, wanted.c_str());
      if (b <= 0)
        throw LoadError(file_, "body '" + wanted + "'",
                        "no such body for the hand's root (--hand-root)");
      return b;
    }
    const auto& top = children_[0];
    if (top.empty()) throw LoadError(file_, "worldbody", "no body: nothing to make a hand of");
    if (top.size() > 1) {
      std::string list;
      for (const int b : top) list += (list.empty() ? "" : ", ") + name(mjOBJ_BODY, b);
      throw LoadError(file_, "worldbody",
                      "several top-level bodies (" + list +
                          "): choose the hand's palm with --hand-root or the sidecar's hand_root");
    }
    return top[0];
  }

  void readCouplings() {
    coupling_.resize(static_cast<std::size_t>(m_.njnt));
    for (int e = 0; e < m_.neq; ++e) {
      if (!m_.eq_active[e]) continue;
      const mjtNum* c = m_.eq_data + mjNEQDATA * e;
      const std::string element = "equality #" + std::to_string(e);
      if (m_.eq_type[e] == mjEQ_JOINT)
        coupleJoints(m_.eq_obj1id[e], m_.eq_obj2id[e], c, element);
      else if (m_.eq_type[e] == mjEQ_TENDON)
        coupleByTendon(m_.eq_obj1id[e], m_.eq_obj2id[e], c, element);
      else
        hand_.warnings.push_back(file_ + ": <" + element +
                                 ">: only joint and tendon equalities are couplings; ignored");
    }
  }

  void setCoupling(int joint, const Coupling& coupling, const std::string& element) {
    Coupling& slot = coupling_[static_cast<std::size_t>(joint)];
    if (slot.driver >= 0)
      throw LoadError(file_, element, jointElement(joint) + " is coupled twice");
    if (!std::isfinite(coupling.ratio) || !std::isfinite(coupling.shift) || coupling.ratio == 0)
      throw LoadError(file_, element, "the coupling of " + jointElement(joint) + " is degenerate");
    slot = coupling;
  }

  void coupleJoints(int j1, int j2, const mjtNum* poly, const std::string& element) {
    if (poly[2] != 0 || poly[3] != 0 || poly[4] != 0 || j2 < 0 || poly[1] == 0) {
      hand_.warnings.push_back(file_ + ": <" + element + "> on " + jointElement(j1) +
                               ": not a linear coupling of two joints; ignored");
      return;
    }
    // MuJoCo: q1 − q1⁰ = a0 + a1·(q2 − q2⁰).
    const double q1 = m_.qpos0[m_.jnt_qposadr[j1]], q2 = m_.qpos0[m_.jnt_qposadr[j2]];
    setCoupling(j1, {j2, poly[1], q1 + poly[0] - poly[1] * q2}, element);
  }

  // A fixed tendon over two joints, its length held: c_a·q_a + c_b·q_b = L⁰ + a0.
  void coupleByTendon(int t1, int t2, const mjtNum* poly, const std::string& element) {
    const int adr = m_.tendon_adr[t1];
    const bool two_joints = m_.tendon_num[t1] == 2 && m_.wrap_type[adr] == mjWRAP_JOINT &&
                            m_.wrap_type[adr + 1] == mjWRAP_JOINT;
    if (t2 >= 0 || !two_joints || m_.wrap_prm[adr + 1] == 0) {
      hand_.warnings.push_back(file_ + ": <" + element +
                               ">: only a held two-joint fixed tendon is a coupling; ignored");
      return;
    }
    const double ca = m_.wrap_prm[adr], cb = m_.wrap_prm[adr + 1];
    const double length = m_.tendon_length0[t1] + poly[0];
    setCoupling(m_.wrap_objid[adr + 1], {m_.wrap_objid[adr], -ca / cb, length / cb}, element);
  }

  // The joint that drives `joint`'s DOF, with the composed ratio and shift.
  Coupling resolved(int joint) const {
    Coupling total{joint, 1.0, 0.0};
    for (int steps = 0; coupling_[static_cast<std::size_t>(total.driver)].driver >= 0; ++steps) {
      if (steps > m_.njnt) throw LoadError(file_, jointElement(joint), "its couplings form a loop");
      const Coupling& c = coupling_[static_cast<std::size_t>(total.driver)];
      total.shift += total.ratio * c.shift;
      total.ratio *= c.ratio;
      total.driver = c.driver;
    }
    return total;
  }

  double unitOf(int joint) const { return m_.jnt_type[joint] == mjJNT_SLIDE ? kMetreToMm : 1.0; }

  // Merges body `b` (at X in the frame of link `target`) into the link, or starts a finger link
  // after its joints, then goes on to its children.
  void addRigid(int b, const Eigen::Isometry3d& X, int target) {
    addGeometry(b, X, target);
    body_link_[b] = names_.links[static_cast<std::size_t>(target)];
    for (const int child : children_[static_cast<std::size_t>(b)]) addBody(child, X, target);
  }

  void addBody(int b, const Eigen::Isometry3d& X_target_parent, int target) {
    const Eigen::Isometry3d X = X_target_parent * pose(m_.body_pos + 3 * b, m_.body_quat + 4 * b);
    if (m_.body_jntnum[b] == 0) return addRigid(b, X, target);
    Eigen::Isometry3d X_carry = X;
    int chain = hand_.links[static_cast<std::size_t>(target)].chain;
    for (int j = m_.body_jntadr[b]; j < m_.body_jntadr[b] + m_.body_jntnum[b]; ++j) {
      const Eigen::Isometry3d F = jointFrame(j);
      chain = addJoint(j, X_carry * F, chain);
      X_carry = F.inverse();
    }
    const int link = addLink(b);
    addRigid(b, X_carry, link);
  }

  // The joint's frame in its body: origin at the anchor, z along the axis.
  Eigen::Isometry3d jointFrame(int j) const {
    const Eigen::Vector3d axis(m_.jnt_axis[3 * j], m_.jnt_axis[3 * j + 1], m_.jnt_axis[3 * j + 2]);
    if (!axis.allFinite() || axis.norm() < 1e-9)
      throw LoadError(file_, jointElement(j), "the joint axis must be a non-zero vector");
    Eigen::Isometry3d F = Eigen::Isometry3d::Identity();
    F.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis.normalized())
                     .toRotationMatrix();
    F.translation() =
        Eigen::Vector3d(m_.jnt_pos[3 * j], m_.jnt_pos[3 * j + 1], m_.jnt_pos[3 * j + 2]) *
        kMetreToMm;
    return F;
  }

  // Adds joint j to `chain`, or to a new chain when it is -1; returns the chain.
  int addJoint(int j, const Eigen::Isometry3d& X_pre, int chain) {
    const int type = m_.jnt_type[j];
    if (type != mjJNT_HINGE && type != mjJNT_SLIDE)
      throw LoadError(file_, jointElement(j),
                      std::string("unsupported joint type (") +
                          (type == mjJNT_FREE ? "free" : "ball") +
                          "): a hand's joints are hinges and slides");
    if (chain < 0) {
      chain = static_cast<int>(hand_.chains.size());
      hand_.chains.emplace_back();
      hand_.chains.back().first_joint = hand_.jointCount();
      chain_end_joint_.push_back(hand_.jointCount());
    } else if (hand_.jointCount() != chain_end_joint_[static_cast<std::size_t>(chain)]) {
      throw LoadError(file_, jointElement(j),
                      "a second moving body hangs on a finger link: EvoGrasp hands are a palm "
                      "with serial fingers (choose another --hand-root?)");
    }
    Joint joint = jointFor(j);
    joint.chain = chain;
    joint.X_pre = X_pre;
    hand_.joints.push_back(joint);
    Chain& c = hand_.chains[static_cast<std::size_t>(chain)];
    c.joint_count = hand_.jointCount() - c.first_joint;
    chain_end_joint_[static_cast<std::size_t>(chain)] = hand_.jointCount();
    current_chain_ = chain;
    return chain;
  }

  Joint jointFor(int j) {
    const std::string element = jointElement(j);
    const Coupling c = resolved(j);
    const double unit = unitOf(j);
    double lower = -M_PI, upper = M_PI;
    if (m_.jnt_limited[j]) {
      lower = m_.jnt_range[2 * j];
      upper = m_.jnt_range[2 * j + 1];
    } else if (m_.jnt_type[j] == mjJNT_SLIDE) {
      throw LoadError(file_, element, "a slide joint needs a range (limited=\"true\")");
    }
    if (!std::isfinite(lower) || !std::isfinite(upper))
      throw LoadError(file_, element, "joint range must be finite");
    if (!(lower <= upper))
      throw LoadError(
          file_, element,
          "range lower " + std::to_string(lower) + " is above upper " + std::to_string(upper));
    Joint joint;
    joint.type = m_.jnt_type[j] == mjJNT_SLIDE ? JointType::Prismatic : JointType::Revolute;
    joint.dof = dofFor(c.driver);
    joint.ratio = c.ratio * unit / unitOf(c.driver);
    joint.offset = (c.shift - m_.qpos0[m_.jnt_qposadr[j]]) * unit;
    joint.min = (lower - c.shift) * unit;
    joint.max = (upper - c.shift) * unit;
    hand_.dofs[static_cast<std::size_t>(joint.dof)].joints.push_back(hand_.jointCount());
    return joint;
  }

  int dofFor(int driver) {
    const auto known = dof_of_joint_.find(driver);
    if (known != dof_of_joint_.end()) return known->second;
    if (m_.jnt_type[driver] != mjJNT_HINGE && m_.jnt_type[driver] != mjJNT_SLIDE)
      throw LoadError(file_, jointElement(driver),
                      "is coupled to, but does not move along one axis");
    Dof dof;
    const std::string joint_name = name(mjOBJ_JOINT, driver);
    const auto closing = sidecar_.closing.find(joint_name);
    dof.default_velocity = closing == sidecar_.closing.end() ? 1.0 : closing->second;
    hand_.dofs.push_back(dof);
    names_.dof_joints.push_back(joint_name);
    const int index = hand_.dofCount() - 1;
    dof_of_joint_[driver] = index;
    return index;
  }

  int addLink(int b) {
    Chain& c = hand_.chains[static_cast<std::size_t>(current_chain_)];
    Link link;
    link.name = "chain" + std::to_string(current_chain_) + "_link" + std::to_string(c.links.size());
    link.body = name(mjOBJ_BODY, b);
    link.source_file = file_;
    link.chain = current_chain_;
    link.index = static_cast<int>(c.links.size());
    link.last_joint = hand_.jointCount() - 1;
    if (m_.body_mass[b] > 0) link.mass_g = m_.body_mass[b] * 1000.0;
    hand_.links.push_back(link);
    names_.links.push_back(link.body);
    c.links.push_back(hand_.linkCount() - 1);
    return hand_.linkCount() - 1;
  }

  void addGeometry(int b, const Eigen::Isometry3d& X, int target) {
    std::vector<int> collision, visual;
    for (int g = m_.body_geomadr[b]; g >= 0 && g < m_.body_geomadr[b] + m_.body_geomnum[b]; ++g)
      (m_.geom_contype[g] || m_.geom_conaffinity[g] ? collision : visual).push_back(g);
    if (collision.empty() && !visual.empty())
      hand_.warnings.push_back(file_ + ": <" + bodyElement(b) +
                               ">: no collision geom; its visual geoms are used instead");
    for (const int g : collision.empty() ? visual : collision) {
      TriangleMesh part = geomMesh(g, b);
      transformMesh(part, X * pose(m_.geom_pos + 3 * g, m_.geom_quat + 4 * g));
      appendMesh(hand_.links[static_cast<std::size_t>(target)].mesh, part);
    }
  }

  TriangleMesh geomMesh(int g, int b) const {
    const mjtNum* size = m_.geom_size + 3 * g;
    const Eigen::Vector3d s = Eigen::Vector3d(size[0], size[1], size[2]) * kMetreToMm;
    try {
      switch (m_.geom_type[g]) {
        case mjGEOM_SPHERE:
          return spherePrimitive(s[0]);
        case mjGEOM_CAPSULE:
          return capsulePrimitive(s[0], 2 * s[1]);
        case mjGEOM_CYLINDER:
          return cylinderPrimitive(s[0], 2 * s[1]);
        case mjGEOM_BOX:
          return boxPrimitive(2 * s);
        case mjGEOM_ELLIPSOID: {
          TriangleMesh m = spherePrimitive(1.0);
          for (auto& v : m.vertices) v = v.cwiseProduct(s);
          return m;
        }
        case mjGEOM_MESH:
          return meshOf(m_.geom_dataid[g]);
        default:
          break;
      }
    } catch (const InvalidArgument& e) {
      throw LoadError(file_, bodyElement(b), "geom '" + name(mjOBJ_GEOM, g) + "': " + e.what());
    }
    throw LoadError(file_, bodyElement(b),
                    "geom '" + name(mjOBJ_GEOM, g) +
                        "': unsupported type (planes and height fields cannot be hand links)");
  }

  TriangleMesh meshOf(int mesh) const {
    TriangleMesh m;
    const int v0 = m_.mesh_vertadr[mesh], f0 = m_.mesh_faceadr[mesh];
    for (int v = 0; v < m_.mesh_vertnum[mesh]; ++v) {
      const float* p = m_.mesh_vert + 3 * (v0 + v);
      m.vertices.emplace_back(Eigen::Vector3d(p[0], p[1], p[2]) * kMetreToMm);
    }
    for (int f = 0; f < m_.mesh_facenum[mesh]; ++f) {
      const int* t = m_.mesh_face + 3 * (f0 + f);
      m.triangles.emplace_back(t[0], t[1], t[2]);
    }
    weld(m);
    return m;
  }

  // MJCF's <contact><exclude> pairs, by the links their bodies became; a body outside the hand
  // or on a link without geometry (dropped) has nothing to exclude.
  void addExcludedPairs() {
    const auto linkOf = [&](int body) {
      const auto link = body_link_.find(body);
      if (link == body_link_.end()) return -1;
      const auto at = std::find(names_.links.begin(), names_.links.end(), link->second);
      return at == names_.links.end() ? -1 : static_cast<int>(at - names_.links.begin());
    };
    for (int e = 0; e < m_.nexclude; ++e) {
      const int signature = m_.exclude_signature[e];
      const int a = linkOf((signature >> 16) - 1), b = linkOf((signature & 0xFFFF) - 1);
      if (a >= 0 && b >= 0 && a != b) hand_.disabled_collisions.emplace_back(a, b);
    }
  }

  std::string file_;
  const HandFileOptions& options_;
  const FrictionTable& friction_;
  HandSidecar sidecar_;
  HandModel hand_;
  MujocoModel model_;
  const mjModel& m_;
  RobotFileNames names_;
  std::vector<std::vector<int>> children_;
  std::vector<Coupling> coupling_;
  std::map<int, int> dof_of_joint_;
  std::map<int, std::string> body_link_;
  std::vector<int> chain_end_joint_;
  int current_chain_ = -1;
};

}  // namespace

bool isMjcfFile(const std::filesystem::path& file) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(file.string().c_str()) != tinyxml2::XML_SUCCESS) return false;
  const tinyxml2::XMLElement* root = doc.RootElement();
  return root && std::string(root->Name()) == "mujoco";
}

HandModel loadMjcfHand(const std::filesystem::path& file, const HandFileOptions& options,
                       const FrictionTable& friction) {
  return MjcfReader(file, options, friction).read();
}

}  // namespace evograsp::io
