#include "app/cli/ModelJson.h"

namespace evograsp::cli {

namespace {
nlohmann::json vec(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}
}  // namespace

nlohmann::json handSummary(const HandModel& hand) {
  nlohmann::json links = nlohmann::json::array();
  std::size_t triangles = 0;
  for (const Link& link : hand.links) {
    links.push_back({{"name", link.name},
                     {"body", link.body},
                     {"chain", link.chain},
                     {"triangle_count", link.mesh.triangleCount()},
                     {"material", link.material.name},
                     {"elastic", link.material.elastic()}});
    triangles += link.mesh.triangleCount();
  }
  nlohmann::json dofs = nlohmann::json::array();
  for (const Dof& dof : hand.dofs)
    dofs.push_back({{"type", dof.type == DofType::Rigid       ? "rigid"
                             : dof.type == DofType::Breakaway ? "breakaway"
                                                              : "compliant"},
                    {"min", dof.min},
                    {"max", dof.max},
                    {"joints", dof.joints}});
  return {{"name", hand.name},
          {"type", hand.type},
          {"file", hand.source_file},
          {"source_format", hand.source_format},
          {"eigengrasp_source", hand.eigengrasp_source},
          {"dof_count", hand.dofCount()},
          {"joint_count", hand.jointCount()},
          {"chain_count", hand.chains.size()},
          {"eigengrasp_count", hand.eigengrasps.count()},
          {"links", links},
          {"triangle_count", triangles},
          {"dofs", dofs},
          {"virtual_contact_count", hand.virtual_contacts.size()},
          {"approach_direction", vec(hand.approachDirection())},
          {"warnings", hand.warnings}};
}

nlohmann::json objectSummary(const ObjectModel& object) {
  const Aabb box = boundingBox(object.mesh);
  const MeshTopologyReport topology = checkTopology(object.mesh);
  return {{"name", object.name},
          {"file", object.source_file},
          {"triangle_count", object.mesh.triangleCount()},
          {"vertex_count", object.mesh.vertices.size()},
          {"bbox_mm", {{"min", vec(box.min)}, {"max", vec(box.max)}, {"size", vec(box.size())}}},
          {"material", object.material.name},
          {"mass_g", object.mass_g},
          {"cog_mm", vec(object.cog)},
          {"max_radius_mm", object.max_radius},
          {"watertight", topology.watertight()},
          {"open_edges", topology.open_edges},
          {"warnings", object.warnings}};
}

}  // namespace evograsp::cli
