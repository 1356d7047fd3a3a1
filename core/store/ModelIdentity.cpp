#include "core/store/ModelIdentity.h"

#include "core/cache/ContentHash.h"

namespace evograsp::store {

namespace {

void addMesh(ContentHash& h, const TriangleMesh& mesh) {
  h.array(mesh.vertices);
  h.array(mesh.triangles);
}

void addPose(ContentHash& h, const Eigen::Isometry3d& X) {
  const Eigen::Matrix4d m = X.matrix();
  h.bytes(m.data(), sizeof(double) * 16);
}

void addMatrix(ContentHash& h, const Eigen::MatrixXd& m) {
  h.value(static_cast<std::int64_t>(m.rows()));
  h.value(static_cast<std::int64_t>(m.cols()));
  h.bytes(m.data(), sizeof(double) * static_cast<std::size_t>(m.size()));
}

void addMaterial(ContentHash& h, const Material& m) {
  h.text(m.name);
  h.value(m.youngs_pa.value_or(-1.0));
}

}  // namespace

std::string objectContentHash(const ObjectModel& object) {
  ContentHash h;
  h.text("evograsp object 1");
  addMesh(h, object.mesh);
  addMaterial(h, object.material);
  return h.digest().hex();
}

std::string handContentHash(const HandModel& hand) {
  ContentHash h;
  h.text("evograsp hand 1");
  h.value(static_cast<std::uint64_t>(hand.links.size()));
  for (const Link& l : hand.links) {
    addMesh(h, l.mesh);
    addMaterial(h, l.material);
    h.value(l.chain);
    h.value(l.index);
    h.value(l.last_joint);
    h.value(static_cast<int>(l.collides));
  }
  h.value(static_cast<std::uint64_t>(hand.chains.size()));
  for (const Chain& c : hand.chains) {
    addPose(h, c.X_HB);
    h.array(c.links);
  }
  h.value(static_cast<std::uint64_t>(hand.joints.size()));
  for (const Joint& j : hand.joints) {
    h.value(static_cast<int>(j.type));
    h.value(j.chain);
    h.value(j.dof);
    for (const double v : {j.ratio, j.offset, j.theta, j.d, j.a, j.alpha, j.min, j.max}) h.value(v);
    addPose(h, j.X_pre);
  }
  h.value(static_cast<std::uint64_t>(hand.dofs.size()));
  for (const Dof& d : hand.dofs) {
    h.value(static_cast<int>(d.type));
    for (const double v : {d.default_velocity, d.max_effort, d.breakaway_torque, d.min, d.max})
      h.value(v);
    h.array(d.joints);
  }
  h.value(static_cast<std::uint64_t>(hand.virtual_contacts.size()));
  for (const VirtualContact& c : hand.virtual_contacts) {
    h.value(c.link);
    h.value(c.p_L);
    h.value(c.n_L);
    h.value(c.mu);
  }
  addPose(h, hand.X_HA);
  addMatrix(h, hand.eigengrasps.vectors);
  addMatrix(h, hand.eigengrasps.origin);
  addMatrix(h, hand.eigengrasps.scale);
  addMatrix(h, hand.eigengrasps.amplitude_min);
  addMatrix(h, hand.eigengrasps.amplitude_max);
  h.array(hand.disabled_collisions);
  return h.digest().hex();
}

}  // namespace evograsp::store
