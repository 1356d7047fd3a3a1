#include "core/io/OffReader.h"

#include <limits>
#include <vector>

#include "core/Errors.h"
#include "core/io/MeshText.h"
#include "core/io/PolygonMeshBuilder.h"

namespace evograsp::io {

namespace {
// The shortest a vertex line can be ("0 0 0\n") and a face line ("1 0\n"): a header whose
// counts need more bytes than the file has is refused before anything is read.
constexpr unsigned long long kMinVertexBytes = 6;
constexpr unsigned long long kMinFaceBytes = 4;
constexpr long long kMaxCount = std::numeric_limits<int>::max();

bool isOffKeyword(std::string_view word) {
  // [ST][C][N]OFF; the 4 (4D) and n (nD) variants are not 3D meshes.
  std::size_t k = 0;
  if (word.substr(k, 2) == "ST") k += 2;
  if (word.substr(k, 1) == "C") ++k;
  if (word.substr(k, 1) == "N") ++k;
  return word.substr(k) == "OFF";
}

class OffParser {
 public:
  OffParser(std::string_view bytes, const std::string& file) : text_(bytes), file_(file) {}

  TriangleMesh parse() {
    const std::string_view keyword = text_.token();
    if (!isOffKeyword(keyword))
      fail("expected the OFF keyword, found " + quoted(keyword) +
           (keyword.size() > 3 && keyword.substr(keyword.size() - 3) == "OFF"
                ? " (only 3D [ST][C][N]OFF is read)"
                : ""));
    std::string_view first = text_.token(true);
    if (first == "BINARY") fail("binary OFF is not supported; write it as text");
    if (first.empty()) first = text_.token();
    const long long vertices = count(first, "vertex count");
    const long long faces = count(text_.token(true), "face count");
    text_.skipLine();  // the edge count, unused

    const unsigned long long needed = static_cast<unsigned long long>(vertices) * kMinVertexBytes +
                                      static_cast<unsigned long long>(faces) * kMinFaceBytes;
    if (needed > text_.remaining() + 1)
      fail("the header claims " + std::to_string(vertices) + " vertices and " +
           std::to_string(faces) + " faces, which need at least " + std::to_string(needed) +
           " bytes, but only " + std::to_string(text_.remaining()) + " bytes follow it");

    std::vector<Eigen::Vector3d> positions;
    positions.reserve(static_cast<std::size_t>(vertices));
    for (long long v = 0; v < vertices; ++v) {
      if (!text_.nextDataLine())
        fail("the file ends after " + std::to_string(v) + " of " + std::to_string(vertices) +
             " vertices");
      Eigen::Vector3d p;
      for (int k = 0; k < 3; ++k) {
        const std::string_view token = text_.token(true);
        const auto value = parseCoordinate(token);
        if (!value)
          fail("vertex " + std::to_string(v) + ": " +
               (token.empty() ? std::string("fewer than 3 coordinates")
                              : "coordinate " + quoted(token) + " is not a finite number"));
        p[k] = *value;
      }
      positions.push_back(p);
    }

    PolygonMeshBuilder builder(std::move(positions));
    std::vector<int> corners;
    for (long long f = 0; f < faces; ++f) {
      if (!text_.nextDataLine())
        fail("the file ends after " + std::to_string(f) + " of " + std::to_string(faces) +
             " faces");
      const std::string_view n_token = text_.token(true);
      // A face's corners must fit on its line: at most one per two bytes left.
      const auto n = parseWhole(n_token, 1, static_cast<long long>(text_.remaining() / 2 + 1));
      if (!n)
        fail("face " + std::to_string(f) + ": corner count " + quoted(n_token) +
             " is not a whole number from 1 to the corners the line can hold");
      corners.clear();
      for (long long k = 0; k < *n; ++k) {
        const std::string_view token = text_.token(true);
        if (token.empty())
          fail("face " + std::to_string(f) + " lists " + std::to_string(*n) +
               " corners but the line holds " + std::to_string(k));
        const auto index = parseWhole(token, 0, vertices - 1);
        if (!index)
          fail("face " + std::to_string(f) + ": vertex index " + quoted(token) +
               " is not one of the " + std::to_string(vertices) + " vertices (0 to " +
               std::to_string(vertices - 1) + ")");
        corners.push_back(static_cast<int>(*index));
      }
      builder.addPolygon(corners.data(), corners.size());
    }
    return builder.take();
  }

 private:
  long long count(std::string_view token, const char* what) {
    const auto value = parseWhole(token, 0, kMaxCount);
    if (!value)
      fail(std::string(what) + " " + quoted(token) + " is not a whole number from 0 to " +
           std::to_string(kMaxCount));
    return *value;
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw LoadError(file_, "", "line " + std::to_string(text_.line()) + ": " + message);
  }

  TextCursor text_;
  const std::string& file_;
};
}  // namespace

TriangleMesh readOff(std::string_view bytes, const std::string& file) {
  return OffParser(bytes, file).parse();
}

}  // namespace evograsp::io
