#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/model/HandModel.h"

namespace evograsp::io {

// Writes `hand` as a GraspIt! robot into `dir`: NAME.xml, iv/ with one body file and OFF mesh
// per link, eigen/ and virtual/ files. Returns the robot file's name. GraspIt! joints are pure
// DH: a hand whose joints have frames ahead of their DH motion (URDF and MJCF hands) is written
// with DH chains rebuilt from its joint axes (withDhJoints).
std::filesystem::path writeGraspItFiles(const HandModel& hand, const std::filesystem::path& dir);

}  // namespace evograsp::io
