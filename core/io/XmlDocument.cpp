#include "core/io/XmlDocument.h"

#include <tinyxml2.h>

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/Errors.h"
#include "core/io/FileCheck.h"

namespace evograsp::io {

namespace {
constexpr double kDegToRad = M_PI / 180.0;

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}
}  // namespace

std::optional<double> parseNumber(const std::string& text) {
  const std::string t = trim(text);
  if (t.empty()) return std::nullopt;
  char* end = nullptr;
  const double value = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<int> parseInteger(const std::string& text, int lo, int hi) {
  const auto value = parseNumber(text);
  // Range first, on the double: the cast is only defined for values an int can hold.
  if (!value || *value < lo || *value > hi || *value != std::floor(*value)) return std::nullopt;
  return static_cast<int>(*value);
}

namespace {
std::string integerRange(int lo, int hi) {
  return "a whole number from " + std::to_string(lo) + " to " + std::to_string(hi);
}
}  // namespace

XmlDocument::XmlDocument(const std::filesystem::path& file)
    : file_(file), doc_(std::make_unique<tinyxml2::XMLDocument>()) {
  requireFile(file, "file not found");
  if (doc_->LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS) {
    std::ostringstream msg;
    msg << "malformed XML";
    if (doc_->ErrorLineNum() > 0) msg << " at line " << doc_->ErrorLineNum();
    if (doc_->ErrorStr()) msg << " (" << doc_->ErrorStr() << ")";
    throw LoadError(file.string(), "", msg.str());
  }
}

XmlDocument::~XmlDocument() = default;

const tinyxml2::XMLElement& XmlDocument::root(const char* name) const {
  const tinyxml2::XMLElement* root = doc_->RootElement();
  if (!root) throw LoadError(file_.string(), "", "no root element");
  if (std::string(root->Name()) != name)
    throw LoadError(file_.string(), root->Name(),
                    std::string("root element must be <") + name + ">");
  return *root;
}

void XmlDocument::fail(const tinyxml2::XMLElement& element, const std::string& message) const {
  const std::string line =
      element.GetLineNum() > 0 ? "line " + std::to_string(element.GetLineNum()) + ": " : "";
  throw LoadError(file_.string(), element.Name(), line + message);
}

const tinyxml2::XMLElement& XmlDocument::child(const tinyxml2::XMLElement& parent,
                                               const char* name) const {
  const tinyxml2::XMLElement* c = parent.FirstChildElement(name);
  if (!c) fail(parent, std::string("missing required child <") + name + ">");
  return *c;
}

std::string XmlDocument::text(const tinyxml2::XMLElement& element) const {
  const char* t = element.GetText();
  return t ? trim(t) : std::string();
}

double XmlDocument::number(const tinyxml2::XMLElement& element) const {
  const std::string t = text(element);
  const auto value = parseNumber(t);
  if (!value) fail(element, "expected a number, found '" + t + "'");
  return *value;
}

double XmlDocument::childNumber(const tinyxml2::XMLElement& parent, const char* name) const {
  return number(child(parent, name));
}

std::optional<double> XmlDocument::optionalChildNumber(const tinyxml2::XMLElement& parent,
                                                       const char* name) const {
  const tinyxml2::XMLElement* c = parent.FirstChildElement(name);
  if (!c) return std::nullopt;
  return number(*c);
}

std::vector<double> XmlDocument::numbers(const tinyxml2::XMLElement& element,
                                         std::size_t expected) const {
  std::istringstream in(text(element));
  std::vector<double> values;
  std::string token;
  while (in >> token) {
    const auto value = parseNumber(token);
    if (!value) fail(element, "expected numbers, found '" + token + "'");
    values.push_back(*value);
  }
  if (expected > 0 && values.size() != expected)
    fail(element, "expected " + std::to_string(expected) + " numbers, found " +
                      std::to_string(values.size()));
  return values;
}

Eigen::Vector3d XmlDocument::vector3(const tinyxml2::XMLElement& element) const {
  const auto v = numbers(element, 3);
  return {v[0], v[1], v[2]};
}

void XmlDocument::checkLength(const tinyxml2::XMLElement& element, double mm) const {
  if (!(std::abs(mm) <= kMaxLengthMm))
    fail(element, "length " + std::to_string(mm) + " mm is beyond the " +
                      std::to_string(kMaxLengthMm) + " mm a hand or object may span");
}

double XmlDocument::childLength(const tinyxml2::XMLElement& parent, const char* name) const {
  const double mm = childNumber(parent, name);
  checkLength(child(parent, name), mm);
  return mm;
}

Eigen::Vector3d XmlDocument::position(const tinyxml2::XMLElement& element) const {
  const Eigen::Vector3d p = vector3(element);
  for (int k = 0; k < 3; ++k) checkLength(element, p[k]);
  return p;
}

double XmlDocument::attributeNumber(const tinyxml2::XMLElement& element, const char* name) const {
  const char* value = element.Attribute(name);
  if (!value) fail(element, std::string("missing attribute '") + name + "'");
  const auto parsed = parseNumber(value);
  if (!parsed)
    fail(element, std::string("attribute '") + name + "' is not a number: '" + value + "'");
  return *parsed;
}

int XmlDocument::integerAttribute(const tinyxml2::XMLElement& element, const char* name, int lo,
                                  int hi) const {
  const char* value = element.Attribute(name);
  if (!value) fail(element, std::string("missing attribute '") + name + "'");
  const auto parsed = parseInteger(value, lo, hi);
  if (!parsed)
    fail(element, std::string("attribute '") + name + "' is '" + value + "'; expected " +
                      integerRange(lo, hi));
  return *parsed;
}

int XmlDocument::childInteger(const tinyxml2::XMLElement& parent, const char* name, int lo,
                              int hi) const {
  const tinyxml2::XMLElement& c = child(parent, name);
  const std::string t = text(c);
  const auto parsed = parseInteger(t, lo, hi);
  if (!parsed) fail(c, "found '" + t + "'; expected " + integerRange(lo, hi));
  return *parsed;
}

Eigen::Isometry3d XmlDocument::transform(const tinyxml2::XMLElement& element) const {
  Eigen::Isometry3d total = Eigen::Isometry3d::Identity();
  for (const tinyxml2::XMLElement* e = element.FirstChildElement(); e;
       e = e->NextSiblingElement()) {
    const std::string kind = e->Name();
    Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
    if (kind == "translation") {
      step.translation() = position(*e);
    } else if (kind == "rotation") {
      std::istringstream in(text(*e));
      std::string angle_text, axis;
      in >> angle_text >> axis;
      std::string rest;
      const auto angle = parseNumber(angle_text);
      if (!angle || (axis != "x" && axis != "y" && axis != "z") || (in >> rest))
        fail(*e, "expected '<angle in degrees> x|y|z', found '" + text(*e) + "'");
      const Eigen::Vector3d u = axis == "x"   ? Eigen::Vector3d::UnitX()
                                : axis == "y" ? Eigen::Vector3d::UnitY()
                                              : Eigen::Vector3d::UnitZ();
      step.linear() = Eigen::AngleAxisd(*angle * kDegToRad, u).toRotationMatrix();
    } else if (kind == "rotationMatrix") {
      const auto m = numbers(*e, 9);
      // Column-major: the first triple is the image of the local x axis (GraspIt! HEAD).
      Eigen::Matrix3d R;
      R << m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8];
      const Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Eigen::Matrix3d orthonormal = svd.matrixU() * svd.matrixV().transpose();
      if ((orthonormal - R).norm() > 1e-2 || orthonormal.determinant() < 0)
        fail(*e, "not a rotation matrix");
      step.linear() = orthonormal;  // files give 4 decimals; re-orthonormalise
    } else if (kind == "fullTransform") {
      std::string t = text(*e);
      for (char& c : t)
        if (c == '(' || c == ')' || c == '[' || c == ']' || c == ',') c = ' ';
      std::istringstream in(t);
      std::vector<double> v;
      std::string token;
      while (in >> token) {
        const auto value = parseNumber(token);
        if (!value) fail(*e, "expected '(qw qx qy qz)[tx ty tz]', found '" + text(*e) + "'");
        v.push_back(*value);
      }
      if (v.size() != 7) fail(*e, "expected '(qw qx qy qz)[tx ty tz]', found '" + text(*e) + "'");
      Eigen::Quaterniond q(v[0], v[1], v[2], v[3]);
      if (q.norm() < 1e-9) fail(*e, "zero quaternion");
      step.linear() = q.normalized().toRotationMatrix();
      for (int k = 4; k < 7; ++k) checkLength(*e, v[static_cast<std::size_t>(k)]);
      step.translation() = Eigen::Vector3d(v[4], v[5], v[6]);
    } else {
      fail(*e, "unknown transform element <" + kind +
                   "> (expected translation, rotation, rotationMatrix or fullTransform)");
    }
    total = total * step;
  }
  return total;
}

}  // namespace evograsp::io
