cmake_minimum_required(VERSION 3.16)
project(nasgrasp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(NASGRASP_BUILD_TESTS "Build the unit and end-to-end tests" ON)
option(NASGRASP_BUILD_BENCH "Build the benchmarks" ON)
# Sanitizers for every target, e.g. -DNASGRASP_SANITIZE=address,undefined (`make sanitize`).
# Errors abort (no recovery), so a test that trips one fails. -g1 gives file:line in the reports;
# -O1 comes after the build type's -O3: quicker to compile, and the reports stay exact.
set(NASGRASP_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list (empty: none)")
if(NASGRASP_SANITIZE)
  add_compile_options(-fsanitize=${NASGRASP_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer -g1 -O1)
  add_link_options(-fsanitize=${NASGRASP_SANITIZE})
endif()

# Coverage for every target (`make coverage`, scripts/coverage.sh): gcov counters; -O1 keeps the
# physics tests within their timeouts while most lines still map to their code.
option(NASGRASP_COVERAGE "Build with gcov coverage counters" OFF)
if(NASGRASP_COVERAGE)
  add_compile_options(--coverage -O1)
  add_link_options(--coverage)
endif()

# Where the data folders live, so the binaries find robots/ and objects/ from any working directory.
set(NASGRASP_SOURCE_ROOT "${CMAKE_CURRENT_SOURCE_DIR}")

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Bullet CONFIG REQUIRED)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(OpenCV REQUIRED COMPONENTS core dnn imgcodecs imgproc photo)
find_package(Torch REQUIRED)

# Debian's BulletConfig gives paths relative to its root.
add_library(nasgrasp_bullet INTERFACE)
target_include_directories(nasgrasp_bullet SYSTEM INTERFACE "${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR}")
foreach(lib ${BULLET_LIBRARIES})
  target_link_libraries(nasgrasp_bullet INTERFACE "${BULLET_ROOT_DIR}/${BULLET_LIBRARY_DIRS}/lib${lib}.so")
endforeach()

include(cmake/nasgrasp_helpers.cmake)

add_subdirectory(common)
add_subdirectory(sim)
add_subdirectory(objects)
add_subdirectory(model)
add_subdirectory(experiments)
add_subdirectory(runner)
add_subdirectory(app)

if(NASGRASP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(NASGRASP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
