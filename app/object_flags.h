#pragma once
// The object flags shared by `grasp` and `render`: --object, --size, --scale, --mass.

#include <string>

#include "sim/trial/scene_object.h"

namespace nasgrasp::app {

/// Resolves --object (primitive, catalogue name or mesh file) and applies --size (primitives
/// only), --scale and --mass (0 = the object's default).
/// @throws std::invalid_argument / std::runtime_error naming the flag or the file.
ObjectSpec ObjectFromFlags(const std::string& object, const std::string& size, double scale,
                           double mass_kg);

}  // namespace nasgrasp::app
