#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace tinyxml2 {
class XMLDocument;
class XMLElement;
}  // namespace tinyxml2

namespace evograsp::io {

// A parsed XML file that remembers its path so every error names the file and element.
class XmlDocument {
 public:
  // Throws LoadError when the file is missing or not well-formed XML.
  explicit XmlDocument(const std::filesystem::path& file);
  ~XmlDocument();
  XmlDocument(const XmlDocument&) = delete;
  XmlDocument& operator=(const XmlDocument&) = delete;

  const std::filesystem::path& file() const { return file_; }
  // The root element, which must be called `name`.
  const tinyxml2::XMLElement& root(const char* name) const;

  // Helpers that throw LoadError naming this file and the element.
  [[noreturn]] void fail(const tinyxml2::XMLElement& element, const std::string& message) const;
  const tinyxml2::XMLElement& child(const tinyxml2::XMLElement& parent, const char* name) const;
  std::string text(const tinyxml2::XMLElement& element) const;
  double number(const tinyxml2::XMLElement& element) const;
  double childNumber(const tinyxml2::XMLElement& parent, const char* name) const;
  std::optional<double> optionalChildNumber(const tinyxml2::XMLElement& parent,
                                            const char* name) const;
  std::vector<double> numbers(const tinyxml2::XMLElement& element, std::size_t expected) const;
  Eigen::Vector3d vector3(const tinyxml2::XMLElement& element) const;
  // Lengths and positions in mm must lie within ±kMaxLengthMm (1 km): later stages size grids
  // and integer keys from them, and nothing graspable is larger.
  static constexpr double kMaxLengthMm = 1e6;
  double childLength(const tinyxml2::XMLElement& parent, const char* name) const;
  Eigen::Vector3d position(const tinyxml2::XMLElement& element) const;
  void checkLength(const tinyxml2::XMLElement& element, double mm) const;
  double attributeNumber(const tinyxml2::XMLElement& element, const char* name) const;
  // Counts and indices: the value must be a whole number from lo to hi. Checked before any
  // conversion, so 1e300, 2^31 or 0.5 are refused with the value named, not cast.
  int integerAttribute(const tinyxml2::XMLElement& element, const char* name, int lo, int hi) const;
  int childInteger(const tinyxml2::XMLElement& parent, const char* name, int lo, int hi) const;
  // A GraspIt! <transform>: children composed left to right, rotations in degrees.
  Eigen::Isometry3d transform(const tinyxml2::XMLElement& element) const;

 private:
  std::filesystem::path file_;
  std::unique_ptr<tinyxml2::XMLDocument> doc_;
};

// Parses a whole string as one floating-point number (no trailing garbage, finite).
std::optional<double> parseNumber(const std::string& text);

// A whole number from lo to hi written as digits or as a number with no fraction ("3", "3.0",
// "-1"); nullopt for anything else, including values beyond the range.
std::optional<int> parseInteger(const std::string& text, int lo, int hi);

}  // namespace evograsp::io
