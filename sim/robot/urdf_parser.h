#pragma once
// Reads URDF robot descriptions with urdfdom; meshes are loaded through assimp.

#include <string>

#include "sim/physics/robot_description.h"

namespace nasgrasp {

/// Parses the URDF file at `path`. Relative mesh paths resolve against the file's folder.
/// @throws std::runtime_error naming the file and the element (link, joint, attribute) at fault:
///   malformed XML, a joint type other than revolute/continuous/prismatic/fixed, a missing or
///   unreadable mesh file, a negative mass.
RobotDescription ParseUrdfFile(const std::string& path);

/// Parses URDF text; `source_name` stands for the file in messages and `base_dir` resolves
/// relative mesh paths.
/// @throws std::runtime_error as ParseUrdfFile.
RobotDescription ParseUrdfString(const std::string& xml, const std::string& source_name,
                                 const std::string& base_dir);

}  // namespace nasgrasp
