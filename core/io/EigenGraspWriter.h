#pragma once

#include <string>

#include "core/model/EigenGraspBasis.h"

namespace evograsp::io {

// `basis` in GraspIt!'s eigengrasp file format, every number printed to round-trip exactly,
// with each amplitude's limits, the origin and the NORM factors: loadEigenGrasps gives it back.
std::string eigenGraspsXml(const EigenGraspBasis& basis);

}  // namespace evograsp::io
