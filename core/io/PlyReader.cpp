#include "core/io/PlyReader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <vector>

#include "core/Errors.h"
#include "core/io/MeshText.h"
#include "core/io/PolygonMeshBuilder.h"

namespace evograsp::io {

namespace {

enum class Scalar { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::optional<Scalar> scalarType(std::string_view name) {
  if (name == "char" || name == "int8") return Scalar::Int8;
  if (name == "uchar" || name == "uint8") return Scalar::UInt8;
  if (name == "short" || name == "int16") return Scalar::Int16;
  if (name == "ushort" || name == "uint16") return Scalar::UInt16;
  if (name == "int" || name == "int32") return Scalar::Int32;
  if (name == "uint" || name == "uint32") return Scalar::UInt32;
  if (name == "float" || name == "float32") return Scalar::Float32;
  if (name == "double" || name == "float64") return Scalar::Float64;
  return std::nullopt;
}

std::size_t scalarSize(Scalar t) {
  switch (t) {
    case Scalar::Int8:
    case Scalar::UInt8:
      return 1;
    case Scalar::Int16:
    case Scalar::UInt16:
      return 2;
    case Scalar::Int32:
    case Scalar::UInt32:
    case Scalar::Float32:
      return 4;
    case Scalar::Float64:
      return 8;
  }
  return 8;
}

bool isInteger(Scalar t) {
  return t != Scalar::Float32 && t != Scalar::Float64;
}

struct Property {
  std::string name;
  bool list = false;
  Scalar count_type = Scalar::UInt8;
  Scalar type = Scalar::Float32;
};

struct Element {
  std::string name;
  long long count = 0;
  std::vector<Property> properties;
};

enum class Format { Ascii, BinaryLittleEndian, BinaryBigEndian };

constexpr long long kMaxCount = std::numeric_limits<int>::max();

// Where in the data a value is read from, for errors: a line in text, a byte offset in binary.
struct Position {
  long line = 0;
  std::size_t byte = 0;
};

class PlyParser {
 public:
  PlyParser(std::string_view bytes, const std::string& file) : bytes_(bytes), file_(file) {}

  TriangleMesh parse() {
    readHeader();
    checkSizes();
    for (std::size_t e = 0; e < elements_.size(); ++e) readElement(elements_[e], e);
    return build();
  }

 private:
  // ---- header -----------------------------------------------------------------------------
  std::vector<std::string_view> headerLine() {
    const std::size_t end = bytes_.find('\n', at_);
    if (end == std::string_view::npos) fail(line_, "the header has no end_header line");
    std::string_view line = bytes_.substr(at_, end - at_);
    at_ = end + 1;
    ++line_;
    std::vector<std::string_view> words;
    TextCursor cursor(line);
    for (std::string_view w = cursor.token(); !w.empty(); w = cursor.token()) words.push_back(w);
    return words;
  }

  void readHeader() {
    auto words = headerLine();
    if (words.size() != 1 || words[0] != "ply") fail(line_, "the file does not start with 'ply'");
    bool have_format = false;
    for (;;) {
      words = headerLine();
      if (words.empty()) continue;
      const std::string_view key = words[0];
      if (key == "comment" || key == "obj_info") continue;
      if (key == "end_header") break;
      if (key == "format") {
        if (words.size() != 3) fail(line_, "expected 'format <ascii|binary_...> 1.0'");
        if (words[1] == "ascii")
          format_ = Format::Ascii;
        else if (words[1] == "binary_little_endian")
          format_ = Format::BinaryLittleEndian;
        else if (words[1] == "binary_big_endian")
          format_ = Format::BinaryBigEndian;
        else
          fail(line_, "unknown format " + quoted(words[1]));
        have_format = true;
      } else if (key == "element") {
        if (words.size() != 3) fail(line_, "expected 'element <name> <count>'");
        const auto count = parseWhole(words[2], 0, kMaxCount);
        if (!count)
          fail(line_, "element '" + std::string(words[1]) + "': count " + quoted(words[2]) +
                          " is not a whole number from 0 to " + std::to_string(kMaxCount));
        elements_.push_back({std::string(words[1]), *count, {}});
      } else if (key == "property") {
        if (elements_.empty()) fail(line_, "a property before any element");
        elements_.back().properties.push_back(readProperty(words));
      } else {
        fail(line_, "unknown header line starting " + quoted(key));
      }
    }
    if (!have_format) fail(line_, "the header has no format line");
    text_line_ = line_ + 1;  // the data's first line
    findMeshElements();
  }

  Property readProperty(const std::vector<std::string_view>& words) {
    Property p;
    if (words.size() == 5 && words[1] == "list") {
      const auto count_type = scalarType(words[2]);
      const auto type = scalarType(words[3]);
      if (!count_type || !isInteger(*count_type))
        fail(line_, "list count type " + quoted(words[2]) + " is not an integer type");
      if (!type) fail(line_, "unknown property type " + quoted(words[3]));
      p.list = true;
      p.count_type = *count_type;
      p.type = *type;
      p.name = std::string(words[4]);
    } else if (words.size() == 3) {
      const auto type = scalarType(words[1]);
      if (!type) fail(line_, "unknown property type " + quoted(words[1]));
      p.type = *type;
      p.name = std::string(words[2]);
    } else {
      fail(line_, "expected 'property <type> <name>' or 'property list <type> <type> <name>'");
    }
    return p;
  }

  void findMeshElements() {
    for (std::size_t e = 0; e < elements_.size(); ++e) {
      const Element& element = elements_[e];
      if (element.name == "vertex" && !vertex_) {
        vertex_ = e;
        for (std::size_t p = 0; p < element.properties.size(); ++p)
          for (int k = 0; k < 3; ++k)
            if (element.properties[p].name == std::string(1, static_cast<char>('x' + k)))
              xyz_[k] = static_cast<int>(p);
        for (int k = 0; k < 3; ++k)
          if (xyz_[k] < 0 || element.properties[static_cast<std::size_t>(xyz_[k])].list)
            fail(line_, std::string("the vertex element has no scalar property ") +
                            static_cast<char>('x' + k));
      } else if (element.name == "face" && !face_) {
        face_ = e;
        for (std::size_t p = 0; p < element.properties.size(); ++p) {
          const Property& property = element.properties[p];
          if (property.name == "vertex_indices" || property.name == "vertex_index") {
            if (!property.list || !isInteger(property.type))
              fail(line_, "the face property " + property.name + " must be a list of integers");
            indices_ = static_cast<int>(p);
          }
        }
        if (indices_ < 0) fail(line_, "the face element has no vertex_indices list");
      }
    }
    if (!vertex_) fail(line_, "the header declares no vertex element");
    if (!face_) fail(line_, "the header declares no face element (a point cloud has no surface)");
  }

  // ---- sizes ------------------------------------------------------------------------------
  // The fewest bytes a record can take: text needs a digit and a separator per value, binary
  // the scalars' sizes (an empty list is just its count).
  unsigned long long minRecordBytes(const Element& element) const {
    unsigned long long bytes = 0;
    for (const Property& p : element.properties)
      bytes += format_ == Format::Ascii ? 2 : scalarSize(p.list ? p.count_type : p.type);
    return bytes;
  }

  void checkSizes() const {
    const unsigned long long available = bytes_.size() - at_ + (format_ == Format::Ascii ? 1 : 0);
    unsigned long long needed = 0;
    for (const Element& element : elements_) {
      const unsigned long long record = minRecordBytes(element);
      const auto count = static_cast<unsigned long long>(element.count);
      if (record > 0 && count > (available - needed) / record)
        fail(line_, "the header claims " + std::to_string(element.count) + " " + element.name +
                        " records of at least " + std::to_string(record) +
                        " bytes each, but only " + std::to_string(bytes_.size() - at_) +
                        " bytes follow it");
      needed += count * record;
    }
  }

  // ---- data -------------------------------------------------------------------------------
  void readElement(const Element& element, std::size_t e) {
    const bool is_vertex = vertex_ && e == *vertex_;
    const bool is_face = face_ && e == *face_;
    if (is_vertex) positions_.reserve(static_cast<std::size_t>(element.count));
    for (long long r = 0; r < element.count; ++r) {
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      for (std::size_t k = 0; k < element.properties.size(); ++k) {
        const Property& property = element.properties[k];
        const Where where{element, r};
        if (property.list) {
          const bool corners = is_face && static_cast<int>(k) == indices_;
          readList(property, where, corners);
        } else if (is_vertex && (static_cast<int>(k) == xyz_[0] || static_cast<int>(k) == xyz_[1] ||
                                 static_cast<int>(k) == xyz_[2])) {
          const int axis = static_cast<int>(k) == xyz_[0]   ? 0
                           : static_cast<int>(k) == xyz_[1] ? 1
                                                            : 2;
          p[axis] = readCoordinate(property, where);
        } else {
          skipScalar(property, where);
        }
      }
      if (is_vertex) positions_.push_back(p);
    }
  }

  struct Where {
    const Element& element;
    long long record;
  };

  std::string describe(const Where& w, const std::string& what) const {
    return w.element.name + " " + std::to_string(w.record) + ": " + what;
  }

  void readList(const Property& property, const Where& where, bool corners) {
    const long long n = readInteger(property.count_type, where, 0, kMaxCount, "list length");
    // Checked against the bytes left before the values are read or stored: text needs a digit
    // and a separator per value.
    const std::size_t item_bytes = format_ == Format::Ascii ? 2 : scalarSize(property.type);
    const std::size_t left = bytes_.size() - at_;
    if (static_cast<unsigned long long>(n) * item_bytes > left + (format_ == Format::Ascii))
      failData(where, "the file ends here: a list of " + std::to_string(n) + " values needs " +
                          std::to_string(n * static_cast<long long>(item_bytes)) + " bytes, " +
                          std::to_string(left) + " remain");
    if (corners) face_sizes_.push_back(static_cast<int>(n));
    const long long vertices = elements_[*vertex_].count;
    for (long long i = 0; i < n; ++i) {
      if (corners)
        corners_.push_back(
            static_cast<int>(readInteger(property.type, where, 0, vertices - 1, "vertex index")));
      else
        skipScalar(Property{property.name, false, property.count_type, property.type}, where);
    }
  }

  // ASCII token or binary bytes of one value; fails at the end of the data.
  std::string_view textToken(const Where& where) {
    TextCursor cursor(bytes_, at_, text_line_);
    const std::string_view token = cursor.token();
    at_ = cursor.offset();
    text_line_ = cursor.line();
    if (token.empty()) failData(where, "the file ends here");
    return token;
  }

  const unsigned char* binaryValue(Scalar t, const Where& where) {
    const std::size_t n = scalarSize(t);
    if (bytes_.size() - at_ < n) failData(where, "the file ends here");
    const auto* p = reinterpret_cast<const unsigned char*>(bytes_.data() + at_);
    at_ += n;
    return p;
  }

  // A binary scalar's value as a double (every PLY integer fits one exactly).
  double binaryNumber(Scalar t, const Where& where) {
    const unsigned char* raw = binaryValue(t, where);
    unsigned char b[8];
    const std::size_t n = scalarSize(t);
    for (std::size_t i = 0; i < n; ++i)
      b[i] = format_ == Format::BinaryBigEndian ? raw[n - 1 - i] : raw[i];
    switch (t) {
      case Scalar::Int8:
        return static_cast<std::int8_t>(b[0]);
      case Scalar::UInt8:
        return b[0];
      case Scalar::Int16: {
        std::int16_t v;
        std::memcpy(&v, b, 2);
        return v;
      }
      case Scalar::UInt16: {
        std::uint16_t v;
        std::memcpy(&v, b, 2);
        return v;
      }
      case Scalar::Int32: {
        std::int32_t v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case Scalar::UInt32: {
        std::uint32_t v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case Scalar::Float32: {
        float v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case Scalar::Float64: {
        double v;
        std::memcpy(&v, b, 8);
        return v;
      }
    }
    return 0;
  }

  long long readInteger(Scalar t, const Where& where, long long lo, long long hi,
                        const char* what) {
    if (format_ == Format::Ascii) {
      const std::string_view token = textToken(where);
      const auto value = parseWhole(token, lo, hi);
      if (!value) failData(where, std::string(what) + " " + quoted(token) + range(lo, hi));
      return *value;
    }
    const double value = binaryNumber(t, where);  // integer types only (checked in the header)
    if (value < static_cast<double>(lo) || value > static_cast<double>(hi))
      failData(where, std::string(what) + " " + std::to_string(static_cast<long long>(value)) +
                          range(lo, hi));
    return static_cast<long long>(value);
  }

  static std::string range(long long lo, long long hi) {
    if (hi < lo) return " has nothing to refer to";
    return " is not a whole number from " + std::to_string(lo) + " to " + std::to_string(hi);
  }

  double readCoordinate(const Property& property, const Where& where) {
    if (format_ == Format::Ascii) {
      const std::string_view token = textToken(where);
      const auto value = parseCoordinate(token);
      if (!value) failData(where, "coordinate " + quoted(token) + " is not a finite number");
      return *value;
    }
    const double value = binaryNumber(property.type, where);
    const float single = static_cast<float>(value);  // stored as float, as assimp did
    if (!std::isfinite(value) || !std::isfinite(single))
      failData(where, "coordinate " + std::to_string(value) + " is not a finite number");
    return single;
  }

  void skipScalar(const Property& property, const Where& where) {
    if (format_ == Format::Ascii)
      textToken(where);
    else
      binaryValue(property.type, where);
  }

  TriangleMesh build() {
    PolygonMeshBuilder builder(std::move(positions_));
    std::size_t next = 0;
    for (const int n : face_sizes_) {
      builder.addPolygon(corners_.data() + next, static_cast<std::size_t>(n));
      next += static_cast<std::size_t>(n);
    }
    return builder.take();
  }

  // ---- errors -----------------------------------------------------------------------------
  [[noreturn]] void fail(long line, const std::string& message) const {
    throw LoadError(file_, "", "line " + std::to_string(line) + ": " + message);
  }
  [[noreturn]] void failData(const Where& where, const std::string& message) const {
    if (format_ == Format::Ascii) fail(text_line_, describe(where, message));
    throw LoadError(file_, "", "byte " + std::to_string(at_) + ": " + describe(where, message));
  }

  std::string_view bytes_;
  const std::string& file_;
  std::size_t at_ = 0;
  long line_ = 0;
  long text_line_ = 0;
  Format format_ = Format::Ascii;
  std::vector<Element> elements_;
  std::optional<std::size_t> vertex_, face_;
  int xyz_[3] = {-1, -1, -1};
  int indices_ = -1;
  std::vector<Eigen::Vector3d> positions_;
  std::vector<int> face_sizes_;
  std::vector<int> corners_;
};

}  // namespace

TriangleMesh readPly(std::string_view bytes, const std::string& file) {
  return PlyParser(bytes, file).parse();
}

}  // namespace evograsp::io
