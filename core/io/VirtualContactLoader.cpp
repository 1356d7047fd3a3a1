#include "core/io/VirtualContactLoader.h"

#include <tinyxml2.h>

#include <algorithm>
#include <limits>

#include "core/io/XmlDocument.h"

namespace evograsp::io {

std::vector<VirtualContact> loadVirtualContacts(const std::filesystem::path& file,
                                                const HandModel& hand) {
  XmlDocument doc(file);
  const tinyxml2::XMLElement& root = doc.root("virtual_contacts");
  std::vector<VirtualContact> contacts;
  // <num_contacts> is informational in GraspIt! too: every <virtual_contact> counts.
  for (const auto* e = root.FirstChildElement("virtual_contact"); e;
       e = e->NextSiblingElement("virtual_contact")) {
    VirtualContact c;
    const int chains = static_cast<int>(hand.chains.size());
    const int finger = doc.childInteger(*e, "finger_number", -1, std::max(chains - 1, -1));
    const int link = doc.childInteger(*e, "link_number", 0, std::numeric_limits<int>::max());
    c.link = hand.findLink(finger, finger < 0 ? 0 : link);
    if (c.link < 0)
      doc.fail(*e, "finger " + std::to_string(finger) + ", link " + std::to_string(link) +
                       " is not a link of the hand");
    c.p_L = doc.position(doc.child(*e, "location"));
    const Eigen::Vector3d n = doc.vector3(doc.child(*e, "normal"));
    if (n.norm() < 1e-9) doc.fail(doc.child(*e, "normal"), "zero normal");
    c.n_L = n.normalized();
    if (const auto* rotation = e->FirstChildElement("rotation")) {
      const auto q = doc.numbers(*rotation, 4);
      c.R_LC = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
      if (c.R_LC.norm() < 1e-9) doc.fail(*rotation, "zero quaternion");
      c.R_LC.normalize();
    } else {
      c.R_LC = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), c.n_L);
    }
    c.mu = doc.childNumber(*e, "sCof");
    if (c.mu < 0) doc.fail(doc.child(*e, "sCof"), "friction coefficient must not be negative");
    if (const auto* edges = e->FirstChildElement("friction_edges")) {
      for (const auto* edge = edges->FirstChildElement("friction_edge"); edge;
           edge = edge->NextSiblingElement("friction_edge")) {
        const auto v = doc.numbers(*edge, 6);
        c.friction_edges.push_back(Eigen::Map<const Vector6d>(v.data()));
      }
    }
    contacts.push_back(std::move(c));
  }
  return contacts;
}

}  // namespace evograsp::io
