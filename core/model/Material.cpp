#include "core/model/Material.h"

#include "core/Errors.h"

namespace evograsp {

FrictionTable::FrictionTable()
    : names_{"frictionless", "glass", "metal", "plastic", "wood", "rubber", "stone"} {
  // Upper triangles of GraspIt!'s symmetric default tables (graspit-notes 2.2), row by row.
  const double mu_s[kMaterialCount][kMaterialCount] = {
      {0, 0, 0, 0, 0, 0, 0},           {0, 0.2, 0.2, 0.2, 0.3, 1.0, 0.3},
      {0, 0.2, 0.2, 0.2, 0.3, 1.0, 0.4}, {0, 0.2, 0.2, 0.3, 0.4, 1.0, 0.4},
      {0, 0.3, 0.3, 0.4, 0.4, 1.0, 0.6}, {0, 1.0, 1.0, 1.0, 1.0, 2.0, 1.5},
      {0, 0.3, 0.4, 0.4, 0.6, 1.5, 0.7}};
  const double mu_k[kMaterialCount][kMaterialCount] = {
      {0, 0, 0, 0, 0, 0, 0},           {0, 0.1, 0.1, 0.1, 0.2, 0.9, 0.2},
      {0, 0.1, 0.1, 0.1, 0.2, 0.9, 0.3}, {0, 0.1, 0.1, 0.2, 0.3, 0.9, 0.3},
      {0, 0.2, 0.2, 0.3, 0.3, 0.9, 0.5}, {0, 0.9, 0.9, 0.9, 0.9, 1.9, 1.4},
      {0, 0.2, 0.3, 0.3, 0.5, 1.4, 0.6}};
  for (std::size_t i = 0; i < kMaterialCount; ++i)
    for (std::size_t j = 0; j < kMaterialCount; ++j) {
      static_[i][j] = mu_s[i][j];
      kinetic_[i][j] = mu_k[i][j];
    }
}

std::optional<std::size_t> FrictionTable::indexOf(std::string_view name) const {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return i;
  return std::nullopt;
}

namespace {
std::size_t requireIndex(const FrictionTable& table, std::string_view name) {
  const auto index = table.indexOf(name);
  if (!index) throw InvalidArgument("unknown material '" + std::string(name) + "'");
  return *index;
}
}  // namespace

double FrictionTable::staticFriction(std::string_view a, std::string_view b) const {
  return static_[requireIndex(*this, a)][requireIndex(*this, b)];
}

double FrictionTable::kineticFriction(std::string_view a, std::string_view b) const {
  return kinetic_[requireIndex(*this, a)][requireIndex(*this, b)];
}

}  // namespace evograsp
