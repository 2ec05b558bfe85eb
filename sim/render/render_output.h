#pragma once
// Writes a rendered frame as files for people and tools: rgb.png, depth.tiff (float32 metres),
// depth_vis.png (colour-mapped), mask.png (16-bit ids), labels.json, camera.json.

#include <string>

#include "sim/render/camera.h"
#include "sim/render/renderer.h"
#include "sim/physics/world.h"

namespace nasgrasp {

/// Writes every file into `dir` (created if needed); each file is written to a temporary name
/// first and renamed, so a crash never leaves a half-written image.
/// @throws std::runtime_error naming the file that could not be written.
void WriteFrame(const std::string& dir, const RgbdFrame& frame, const World& world,
                const CameraConfig& camera);

/// camera.json's content: width, height, fx, fy, cx, cy, near, far, X_WC (4x4 row-major).
std::string CameraJson(const CameraConfig& camera);

/// A camera from camera.json's content; `source` names it in errors.
/// @throws std::runtime_error naming the source and what is missing.
CameraConfig ParseCameraJson(const std::string& text, const std::string& source);
/// Reads a camera.json (extra keys are ignored). @throws std::runtime_error naming the file.
CameraConfig ReadCameraJson(const std::string& path);

}  // namespace nasgrasp
