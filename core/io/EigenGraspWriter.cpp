#include "core/io/EigenGraspWriter.h"

#include <iomanip>
#include <limits>
#include <sstream>

namespace evograsp::io {

namespace {

void dimVals(std::ostream& out, const Eigen::VectorXd& values) {
  out << "    <DimVals";
  for (Eigen::Index d = 0; d < values.size(); ++d) out << " d" << d << "=\"" << values[d] << "\"";
  out << "/>\n";
}

}  // namespace

std::string eigenGraspsXml(const EigenGraspBasis& basis) {
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  out << "<?xml version=\"1.0\" ?>\n<EigenGrasps dimensions=\"" << basis.dimension() << "\">\n";
  for (int e = 0; e < basis.count(); ++e) {
    out << "  <EG>\n    <EigenValue value=\""
        << (static_cast<std::size_t>(e) < basis.eigenvalues.size()
                ? basis.eigenvalues[static_cast<std::size_t>(e)]
                : 0.5)
        << "\"/>\n    <Limits min=\"" << basis.amplitude_min[e] << "\" max=\""
        << basis.amplitude_max[e] << "\"/>\n";
    dimVals(out, basis.vectors.row(e).transpose());
    out << "  </EG>\n";
  }
  out << "  <ORIGIN>\n    <EigenValue value=\"0\"/>\n";
  dimVals(out, basis.origin);
  out << "  </ORIGIN>\n  <NORM>\n    <EigenValue value=\"0\"/>\n";
  dimVals(out, basis.scale);
  out << "  </NORM>\n</EigenGrasps>\n";
  return out.str();
}

}  // namespace evograsp::io
