#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace evograsp {

// Surface material of a body. Elastic bodies (Young's modulus given) make soft-finger contacts.
struct Material {
  std::string name = "wood";  // GraspIt!'s default when a body file names none
  std::optional<double> youngs_pa;

  bool elastic() const { return youngs_pa.has_value(); }
};

// Coulomb friction between pairs of materials. The defaults are GraspIt!'s built-in table
// (static and kinetic); a value type so that planners can carry their own.
class FrictionTable {
 public:
  static constexpr std::size_t kMaterialCount = 7;

  FrictionTable();  // GraspIt!'s defaults

  // Index of a material name, or nullopt when the table has no such material.
  std::optional<std::size_t> indexOf(std::string_view name) const;
  bool knows(std::string_view name) const { return indexOf(name).has_value(); }
  const std::array<std::string, kMaterialCount>& names() const { return names_; }

  // Throws InvalidArgument for unknown names.
  double staticFriction(std::string_view a, std::string_view b) const;
  double kineticFriction(std::string_view a, std::string_view b) const;

 private:
  std::array<std::string, kMaterialCount> names_;
  std::array<std::array<double, kMaterialCount>, kMaterialCount> static_{};
  std::array<std::array<double, kMaterialCount>, kMaterialCount> kinetic_{};
};

}  // namespace evograsp
