#pragma once
// An off-screen OpenGL 3.3+ core context through EGL, with no window and no display server:
// Mesa's surfaceless platform first, then EGL devices, then the default display. Every EGL call is
// checked; failures throw with eglGetError() and the Debian package that provides what is missing.

#include <memory>
#include <string>

namespace nasgrasp {

class EglContext {
 public:
  /// @throws std::runtime_error naming what is missing (EGL display, GL 3.3 core context) and the
  ///   package to install (libegl-mesa0, libgl1-mesa-dri).
  EglContext();
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  /// Makes the context current on the calling thread (one context per thread).
  void MakeCurrent();

  const std::string& platform() const { return platform_; }   ///< "surfaceless", "device", ...
  const std::string& renderer() const { return renderer_; }   ///< GL_RENDERER, e.g. "llvmpipe"
  const std::string& gl_version() const { return gl_version_; }

 private:
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  std::string platform_;
  std::string renderer_;
  std::string gl_version_;
};

/// Throws std::runtime_error with `what` and the current glGetError() when it is not GL_NO_ERROR.
void CheckGl(const char* what);

}  // namespace nasgrasp
