#include "sim/render/egl_context.h"

#define EGL_EGLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstring>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace nasgrasp {
namespace {

constexpr const char* kPackages =
    "install the Mesa EGL/GL drivers: apt-get install libegl-mesa0 libgl1-mesa-dri libegl1";

std::string EglErrorName(EGLint error) {
  switch (error) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: {
      std::ostringstream out;
      out << "0x" << std::hex << error;
      return out.str();
    }
  }
}

bool HasExtension(const char* list, const char* name) {
  return list != nullptr && std::strstr(list, name) != nullptr;
}

// Tries the platforms in order; returns an initialised display or nullptr, collecting why not.
EGLDisplay OpenDisplay(std::string* platform, std::string* why) {
  const char* client_extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto try_display = [&](EGLDisplay display, const char* name) -> EGLDisplay {
    if (display == EGL_NO_DISPLAY) {
      *why += std::string(name) + ": no display (" + EglErrorName(eglGetError()) + "); ";
      return EGL_NO_DISPLAY;
    }
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) {
      *why += std::string(name) + ": eglInitialize failed (" + EglErrorName(eglGetError()) + "); ";
      return EGL_NO_DISPLAY;
    }
    *platform = name;
    return display;
  };
  if (HasExtension(client_extensions, "EGL_MESA_platform_surfaceless")) {
    EGLDisplay d = try_display(
        eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr),
        "surfaceless");
    if (d != EGL_NO_DISPLAY) return d;
  } else {
    *why += "surfaceless: EGL_MESA_platform_surfaceless not offered; ";
  }
  if (HasExtension(client_extensions, "EGL_EXT_platform_device")) {
    auto query_devices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    EGLint count = 0;
    if (query_devices != nullptr && query_devices(0, nullptr, &count) && count > 0) {
      std::vector<EGLDeviceEXT> devices(count);
      query_devices(count, devices.data(), &count);
      for (EGLint i = 0; i < count; ++i) {
        EGLDisplay d = try_display(
            eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr), "device");
        if (d != EGL_NO_DISPLAY) return d;
      }
    } else {
      *why += "device: no EGL devices; ";
    }
  }
  return try_display(eglGetDisplay(EGL_DEFAULT_DISPLAY), "default");
}

}  // namespace

void CheckGl(const char* what) {
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    std::ostringstream out;
    out << "OpenGL error 0x" << std::hex << error << " in " << what;
    throw std::runtime_error(out.str());
  }
}

EglContext::EglContext() {
  std::string why;
  EGLDisplay display = OpenDisplay(&platform_, &why);
  if (display == EGL_NO_DISPLAY) {
    throw std::runtime_error("no usable EGL display for off-screen rendering (" + why + "); " +
                             kPackages);
  }
  display_ = display;
  const EGLint config_attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                      EGL_OPENGL_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8,
                                      EGL_BLUE_SIZE, 8, EGL_DEPTH_SIZE, 24, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint num_configs = 0;
  // Surfaceless contexts need no config; still ask for one so drivers that want it are served.
  if (!eglChooseConfig(display, config_attributes, &config, 1, &num_configs) || num_configs == 0) {
    config = nullptr;
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    throw std::runtime_error("eglBindAPI(EGL_OPENGL_API) failed (" + EglErrorName(eglGetError()) +
                             "); " + kPackages);
  }
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                       EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attributes);
  if (context == EGL_NO_CONTEXT) {
    throw std::runtime_error("cannot create an OpenGL 3.3 core context on EGL platform '" +
                             platform_ + "' (" + EglErrorName(eglGetError()) + "); " + kPackages);
  }
  context_ = context;
  MakeCurrent();
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  renderer_ = renderer ? renderer : "?";
  gl_version_ = version ? version : "?";
}

EglContext::~EglContext() {
  if (display_ != nullptr) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != nullptr) eglDestroyContext(display_, context_);
    // Other contexts may share the display; eglTerminate would invalidate them.
  }
}

void EglContext::MakeCurrent() {
  if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
    throw std::runtime_error("eglMakeCurrent failed (" + EglErrorName(eglGetError()) + ")");
  }
}

}  // namespace nasgrasp
