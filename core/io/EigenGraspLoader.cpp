#include "core/io/EigenGraspLoader.h"

#include <tinyxml2.h>

#include <limits>
#include <optional>

#include "core/io/XmlDocument.h"

namespace evograsp::io {

namespace {
// "d<digits>" → the digits' value when it is below D, else nullopt. Read digit by digit: the
// index is never converted from a double, so d1e300 or d4294967296 cannot overflow.
std::optional<int> dimensionIndex(const char* name, int D) {
  if (name[0] != 'd' || name[1] == '\0') return std::nullopt;
  long long index = 0;
  for (const char* c = name + 1; *c; ++c) {
    if (*c < '0' || *c > '9') return std::nullopt;
    index = index * 10 + (*c - '0');
    if (index >= D) return std::nullopt;
  }
  return static_cast<int>(index);
}

// <DimVals d0=".." d3=".."/>: absent dimensions are 0. Unknown attributes are refused so that a
// typo such as "d12" on a 4-DOF hand does not vanish silently.
Eigen::VectorXd readDimVals(const XmlDocument& doc, const tinyxml2::XMLElement& parent, int D) {
  const tinyxml2::XMLElement& dims = doc.child(parent, "DimVals");
  Eigen::VectorXd v = Eigen::VectorXd::Zero(D);
  for (const tinyxml2::XMLAttribute* a = dims.FirstAttribute(); a; a = a->Next()) {
    const char* name = a->Name();
    const auto index = dimensionIndex(name, D);
    if (!index)
      doc.fail(dims, std::string("unknown attribute '") + name + "' (expected d0 ... d" +
                         std::to_string(D - 1) + " for the " + std::to_string(D) +
                         " dimensions of the file)");
    v[*index] = doc.attributeNumber(dims, name);
  }
  return v;
}
}  // namespace

EigenGraspBasis loadEigenGrasps(const std::filesystem::path& file, const Eigen::VectorXd& dof_min,
                                const Eigen::VectorXd& dof_max,
                                std::vector<std::string>& warnings) {
  XmlDocument doc(file);
  const tinyxml2::XMLElement& root = doc.root("EigenGrasps");
  const int D = static_cast<int>(dof_min.size());
  const int dimensions =
      doc.integerAttribute(root, "dimensions", 1, std::numeric_limits<int>::max());
  if (dimensions != D)
    doc.fail(root, "dimensions=\"" + std::to_string(dimensions) + "\" but the hand has " +
                       std::to_string(D) + " DOFs");

  std::vector<Eigen::VectorXd> rows;
  EigenGraspBasis basis;
  std::vector<double> mins, maxs;
  for (const auto* eg = root.FirstChildElement("EG"); eg; eg = eg->NextSiblingElement("EG")) {
    Eigen::VectorXd v = readDimVals(doc, *eg, D);
    const double norm = v.norm();
    if (norm < 1e-12) doc.fail(*eg, "eigengrasp " + std::to_string(rows.size()) + " is zero");
    rows.push_back(v / norm);
    const auto* value = eg->FirstChildElement("EigenValue");
    basis.eigenvalues.push_back(value ? doc.attributeNumber(*value, "value") : 0.5);
    double lo = -4.0, hi = 4.0;  // GraspIt!'s hard-coded search range without Limits
    if (const auto* limits = eg->FirstChildElement("Limits")) {
      lo = doc.attributeNumber(*limits, "min");
      hi = doc.attributeNumber(*limits, "max");
      if (!(lo < hi)) doc.fail(*limits, "min must be less than max");
    }
    mins.push_back(lo);
    maxs.push_back(hi);
  }
  if (rows.empty()) doc.fail(root, "no <EG> element");

  const auto b = static_cast<Eigen::Index>(rows.size());
  basis.vectors.resize(b, D);
  for (Eigen::Index i = 0; i < b; ++i) basis.vectors.row(i) = rows[static_cast<std::size_t>(i)];
  basis.amplitude_min = Eigen::Map<Eigen::VectorXd>(mins.data(), b);
  basis.amplitude_max = Eigen::Map<Eigen::VectorXd>(maxs.data(), b);
  if (Eigen::FullPivLU<Eigen::MatrixXd>(basis.vectors).rank() < b)
    doc.fail(root, "eigengrasps are linearly dependent");

  if (const auto* origin = root.FirstChildElement("ORIGIN")) {
    basis.origin = readDimVals(doc, *origin, D);
    const Eigen::VectorXd clamped = basis.origin.cwiseMax(dof_min).cwiseMin(dof_max);
    if ((clamped - basis.origin).norm() > 0)
      warnings.push_back(file.string() + ": <ORIGIN> clamped into the DOF ranges");
    basis.origin = clamped;
  } else {
    basis.origin = 0.5 * (dof_min + dof_max);
  }
  basis.scale = Eigen::VectorXd::Ones(D);
  if (const auto* norm = root.FirstChildElement("NORM")) {
    basis.scale = readDimVals(doc, *norm, D);
    if ((basis.scale.array() == 0).any()) doc.fail(*norm, "scale factors must be non-zero");
  }
  return basis;
}

}  // namespace evograsp::io
