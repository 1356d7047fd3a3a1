#include "core/io/MeshWriter.h"

#include <cctype>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

#include "core/Errors.h"

namespace evograsp::io {

namespace {

void put(std::string& out, const Eigen::Vector3d& v) {
  const float f[3] = {static_cast<float>(v.x()), static_cast<float>(v.y()),
                      static_cast<float>(v.z())};
  out.append(reinterpret_cast<const char*>(f), sizeof f);
}

}  // namespace

std::string binaryStl(const TriangleMesh& mesh) {
  std::string out(80, '\0');
  const char title[] = "EvoGrasp export";
  out.replace(0, sizeof title - 1, title);
  const auto count = static_cast<std::uint32_t>(mesh.triangleCount());
  out.append(reinterpret_cast<const char*>(&count), sizeof count);
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const Eigen::Vector3d a = mesh.corner(t, 0), b = mesh.corner(t, 1), c = mesh.corner(t, 2);
    const Eigen::Vector3d n = (b - a).cross(c - a);
    put(out, n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero());
    put(out, a);
    put(out, b);
    put(out, c);
    out.append(2, '\0');  // attribute byte count
  }
  return out;
}

void writeBinaryStl(const std::filesystem::path& file, const TriangleMesh& mesh) {
  writeTextFile(file, binaryStl(mesh));
}

std::string offText(const TriangleMesh& mesh) {
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  out << "OFF\n" << mesh.vertices.size() << " " << mesh.triangleCount() << " 0\n";
  for (const auto& v : mesh.vertices) out << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto& t : mesh.triangles) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return out.str();
}

std::string fileStem(const std::string& name) {
  std::string stem = name.empty() ? "hand" : name;
  for (char& c : stem)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  return stem;
}

void writeTextFile(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  out.flush();
  if (!out) throw Error(file.string() + ": cannot write the file");
}

}  // namespace evograsp::io
