#include "sim/render/egl_context.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>

namespace nasgrasp {
namespace {

// Must run before anything in the process touches EGL: glvnd reads the variable once.
TEST(EglContextTest, MissingEglIsReportedWithThePackageToInstall) {
  // glvnd reads its vendor list from this variable: pointing it nowhere removes every driver.
  setenv("__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent/egl_vendor.json", 1);
  try {
    EglContext context;
    FAIL() << "an EGL context was created without any EGL driver";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("libegl-mesa0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("EGL"), std::string::npos) << e.what();
  }
  unsetenv("__EGL_VENDOR_LIBRARY_FILENAMES");
}

}  // namespace
}  // namespace nasgrasp
