#include "core/io/VirtualContactWriter.h"

#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <system_error>

#include "core/Errors.h"

namespace evograsp::io {

namespace {
template <typename Vector>
void numbers(std::ostream& out, const Vector& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) out << (i ? " " : "") << v[i];
}
}  // namespace

std::string virtualContactsXml(const HandModel& hand, const std::vector<VirtualContact>& contacts) {
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  out << "<?xml version=\"1.0\" ?>\n<virtual_contacts>\n";
  out << "  <robot_name>" << hand.name << "</robot_name>\n";
  out << "  <num_contacts>" << contacts.size() << "</num_contacts>\n";
  for (const VirtualContact& c : contacts) {
    const Link& link = hand.links.at(static_cast<std::size_t>(c.link));
    out << "  <virtual_contact>\n";
    out << "    <finger_number>" << (link.chain < 0 ? -1 : link.chain) << "</finger_number>\n";
    out << "    <link_number>" << (link.chain < 0 ? 0 : link.index) << "</link_number>\n";
    out << "    <num_friction_edges>" << c.friction_edges.size() << "</num_friction_edges>\n";
    out << "    <friction_edges>\n";
    for (const Vector6d& e : c.friction_edges) {
      out << "      <friction_edge>";
      numbers(out, e);
      out << "</friction_edge>\n";
    }
    out << "    </friction_edges>\n";
    out << "    <location>";
    numbers(out, c.p_L);
    out << "</location>\n";
    out << "    <!--w, x, y, z -->\n    <rotation>" << c.R_LC.w() << " " << c.R_LC.x() << " "
        << c.R_LC.y() << " " << c.R_LC.z() << "</rotation>\n";
    out << "    <!--x, y, z -->\n    <translation>";
    numbers(out, c.p_L);
    out << "</translation>\n";
    out << "    <!--x, y, z -->\n    <normal>";
    numbers(out, c.n_L);
    out << "</normal>\n";
    out << "    <sCof>" << c.mu << "</sCof>\n";
    out << "  </virtual_contact>\n";
  }
  out << "</virtual_contacts>\n";
  return out.str();
}

void writeVirtualContacts(const std::filesystem::path& file, const HandModel& hand,
                          const std::vector<VirtualContact>& contacts) {
  const std::string text = virtualContactsXml(hand, contacts);
  std::filesystem::path temporary = file;
  temporary += ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw Error(file.string() + ": cannot write the virtual-contact file");
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, file, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw Error(file.string() + ": cannot write the virtual-contact file");
  }
}

}  // namespace evograsp::io
