// MJCF text of an export model: nested bodies with hinge and slide joints about z, STL mesh
// assets (millimetres, scaled to metres), joint equalities for coupled joints, and contact
// excludes for the disabled collisions.
#include <iomanip>
#include <limits>
#include <sstream>

#include "core/io/HandExportModel.h"

namespace evograsp::io {

namespace {

constexpr double kMmToMetre = 1e-3;

class MjcfText {
 public:
  MjcfText(const ExportModel& model, const MjcfScene& scene) : model_(model), scene_(scene) {
    out_ << std::setprecision(std::numeric_limits<double>::max_digits10);
    joint_of_child_.assign(model.frames.size(), -1);
    for (std::size_t j = 0; j < model.joints.size(); ++j)
      joint_of_child_[static_cast<std::size_t>(model.joints[j].child)] = static_cast<int>(j);
  }

  std::string text() {
    out_ << "<!-- Written by evograsp-cli export-hand. -->\n<mujoco model=\"" << model_.name
         << "\">\n  <compiler angle=\"radian\" autolimits=\"true\"/>\n"
         << scene_.head << "  <asset>\n";
    for (std::size_t f = 0; f < model_.frames.size(); ++f)
      if (!meshFileOf(model_, f).empty() &&
          (f >= scene_.frame_geoms.size() || scene_.frame_geoms[f].empty()))
        out_ << "    <mesh name=\"" << model_.frames[f].name << "\" file=\""
             << meshFileOf(model_, f) << "\" scale=\"0.001 0.001 0.001\"/>\n";
    out_ << scene_.assets << "  </asset>\n  <worldbody>\n";
    body(0, 2);
    out_ << scene_.world << "  </worldbody>\n";
    equalities();
    excludes();
    out_ << scene_.tail << "</mujoco>\n";
    return out_.str();
  }

 private:
  void body(std::size_t f, int indent) {
    const std::string pad(static_cast<std::size_t>(indent) * 2, ' ');
    const ExportFrame& frame = model_.frames[f];
    out_ << pad << "<body name=\"" << frame.name << "\"" << (f == 0 ? scene_.palm_attributes : "");
    const int j = joint_of_child_[f];
    if (j >= 0) {
      const ExportJoint& joint = model_.joints[static_cast<std::size_t>(j)];
      const Eigen::Vector3d p = joint.origin.translation() * kMmToMetre;
      const Eigen::Quaterniond q(joint.origin.linear());
      out_ << " pos=\"" << p.x() << " " << p.y() << " " << p.z() << "\" quat=\"" << q.w() << " "
           << q.x() << " " << q.y() << " " << q.z() << "\"";
    }
    out_ << ">\n";
    out_ << pad << "  <inertial pos=\"0 0 0\" mass=\"" << frame.mass_g * 1e-3
         << "\" diaginertia=\"1e-6 1e-6 1e-6\"/>\n";
    if (j >= 0) {
      const ExportJoint& joint = model_.joints[static_cast<std::size_t>(j)];
      const double unit = joint.prismatic ? kMmToMetre : 1.0;
      out_ << pad << "  <joint name=\"" << joint.name << "\" type=\""
           << (joint.prismatic ? "slide" : "hinge") << "\" axis=\"0 0 " << joint.axis_sign
           << "\" range=\"" << joint.lower * unit << " " << joint.upper * unit << "\""
           << (joint.prismatic ? scene_.slide_attributes : scene_.hinge_attributes) << "/>\n";
    }
    if (f < scene_.frame_geoms.size() && !scene_.frame_geoms[f].empty())
      out_ << scene_.frame_geoms[f];
    else if (!meshFileOf(model_, f).empty())
      out_ << pad << "  <geom type=\"mesh\" mesh=\"" << frame.name << "\"/>\n";
    for (const ExportJoint& child : model_.joints)
      if (static_cast<std::size_t>(child.parent) == f)
        body(static_cast<std::size_t>(child.child), indent + 1);
    out_ << pad << "</body>\n";
  }

  void equalities() {
    bool any = false;
    for (const ExportJoint& j : model_.joints) {
      if (j.driver < 0) continue;
      const ExportJoint& d = model_.joints[static_cast<std::size_t>(j.driver)];
      if (!any) out_ << "  <equality>\n";
      any = true;
      // q_j = multiplier · q_driver inside (mm, rad); MuJoCo's in metres and radians.
      const double a1 = j.multiplier * (d.prismatic ? 1e3 : 1.0) * (j.prismatic ? kMmToMetre : 1.0);
      out_ << "    <joint joint1=\"" << j.name << "\" joint2=\"" << d.name << "\" polycoef=\"0 "
           << a1 << " 0 0 0\"/>\n";
    }
    if (any) out_ << "  </equality>\n";
  }

  void excludes() {
    if (model_.sidecar.disabled_collisions.empty()) return;
    out_ << "  <contact>\n";
    for (const auto& [a, b] : model_.sidecar.disabled_collisions)
      out_ << "    <exclude body1=\"" << a << "\" body2=\"" << b << "\"/>\n";
    out_ << "  </contact>\n";
  }

  const ExportModel& model_;
  const MjcfScene& scene_;
  std::ostringstream out_;
  std::vector<int> joint_of_child_;
};

}  // namespace

std::string mjcfText(const ExportModel& model, const MjcfScene& scene) {
  return MjcfText(model, scene).text();
}

}  // namespace evograsp::io
