// URDF text of an export model: links with their STL meshes (millimetres, scaled to metres),
// revolute and prismatic joints about z, mimics for coupled joints.
#include <iomanip>
#include <limits>
#include <sstream>

#include "core/io/HandExportModel.h"

namespace evograsp::io {

namespace {

constexpr double kMmToMetre = 1e-3;

void originElement(std::ostream& out, const Eigen::Isometry3d& X) {
  const Eigen::Vector3d ypr = X.linear().eulerAngles(2, 1, 0);  // R = Rz(y)·Ry(p)·Rx(r)
  const Eigen::Vector3d p = X.translation() * kMmToMetre;
  out << "    <origin xyz=\"" << p.x() << " " << p.y() << " " << p.z() << "\" rpy=\"" << ypr[2]
      << " " << ypr[1] << " " << ypr[0] << "\"/>\n";
}

void linkElement(std::ostream& out, const ExportModel& model, std::size_t f) {
  const ExportFrame& frame = model.frames[f];
  out << "  <link name=\"" << frame.name << "\">\n";
  // A small inertia, as the hand's dynamics are not modelled; the mass is the model's.
  out << "    <inertial><mass value=\"" << frame.mass_g * 1e-3
      << "\"/><inertia ixx=\"1e-6\" ixy=\"0\" ixz=\"0\" iyy=\"1e-6\" iyz=\"0\" izz=\"1e-6\"/>"
         "</inertial>\n";
  const std::string mesh = meshFileOf(model, f);
  if (!mesh.empty())
    for (const char* kind : {"visual", "collision"})
      out << "    <" << kind << "><geometry><mesh filename=\"" << mesh
          << "\" scale=\"0.001 0.001 0.001\"/></geometry></" << kind << ">\n";
  out << "  </link>\n";
}

void jointElement(std::ostream& out, const ExportModel& model, const ExportJoint& j) {
  const double unit = j.prismatic ? kMmToMetre : 1.0;
  out << "  <joint name=\"" << j.name << "\" type=\"" << (j.prismatic ? "prismatic" : "revolute")
      << "\">\n";
  out << "    <parent link=\"" << model.frames[static_cast<std::size_t>(j.parent)].name
      << "\"/>\n    <child link=\"" << model.frames[static_cast<std::size_t>(j.child)].name
      << "\"/>\n";
  originElement(out, j.origin);
  out << "    <axis xyz=\"0 0 " << j.axis_sign << "\"/>\n";
  out << "    <limit lower=\"" << j.lower * unit << "\" upper=\"" << j.upper * unit
      << "\" effort=\"" << j.effort << "\" velocity=\"1\"/>\n";
  if (j.driver >= 0) {
    const ExportJoint& d = model.joints[static_cast<std::size_t>(j.driver)];
    const double ratio = j.multiplier * (d.prismatic ? 1e3 : 1.0) * unit;  // native units
    out << "    <mimic joint=\"" << d.name << "\" multiplier=\"" << ratio << "\" offset=\"0\"/>\n";
  }
  out << "  </joint>\n";
}

}  // namespace

std::string urdfText(const ExportModel& model) {
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  out << "<?xml version=\"1.0\"?>\n<!-- Written by evograsp-cli export-hand. -->\n";
  out << "<robot name=\"" << model.name << "\">\n";
  for (std::size_t f = 0; f < model.frames.size(); ++f) linkElement(out, model, f);
  for (const ExportJoint& j : model.joints) jointElement(out, model, j);
  out << "</robot>\n";
  return out.str();
}

}  // namespace evograsp::io
