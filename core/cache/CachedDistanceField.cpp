#include "core/cache/CachedDistanceField.h"

#include "core/cache/ByteStream.h"

namespace evograsp {

ContentHash::Digest distanceFieldKey(const TriangleMesh& mesh,
                                     const MeshDistanceFieldOptions& options) {
  ContentHash h;
  h.text("mesh-distance-field");
  h.array(mesh.vertices);
  h.array(mesh.triangles);
  for (const double x : {options.cell_mm, options.margin_mm, options.coarse_cell_mm,
                         options.coarse_margin_mm, options.mid_cell_mm, options.mid_margin_mm})
    h.value(x);
  return h.digest();
}

std::unique_ptr<const MeshDistanceField> cachedDistanceField(
    const TriangleMesh& mesh, const MeshDistanceFieldOptions& options, const BuildCache* cache,
    ThreadPool* pool, FieldFill fill) {
  using Field = std::unique_ptr<const MeshDistanceField>;
  const auto decode = [](const std::uint8_t* data, std::size_t size) -> Field {
    ByteReader in(data, size);
    return MeshDistanceField::fromBytes(in);
  };
  if (fill == FieldFill::OnDemand) {
    if (std::optional<Field> cached =
            cachedLoad<Field>(cache, "distance-field", distanceFieldKey(mesh, options), decode))
      return std::move(*cached);
    return std::make_unique<const MeshDistanceField>(mesh, options, pool, FieldFill::OnDemand);
  }
  return cachedBuild<Field>(
      cache, "distance-field", distanceFieldKey(mesh, options),
      [&] { return std::make_unique<const MeshDistanceField>(mesh, options, pool); },
      [](const Field& field) {
        ByteWriter out;
        field->writeBytes(out);
        return std::move(out.bytes());
      },
      decode);
}

}  // namespace evograsp
