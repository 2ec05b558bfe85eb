# What the camera sees: EGL off-screen rendering of the world's bodies, the depth-sensor
# model, the look, camera presets. Depends on physics only.
add_library(nasgrasp_sim_render
  camera.cc
  depth_sensor.cc
  egl_context.cc
  render_look.cc
  render_meshes.cc
  render_output.cc
  render_shaders.cc
  renderer.cc
)
target_include_directories(nasgrasp_sim_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nasgrasp_sim_render
  PUBLIC nasgrasp_sim_physics
  PRIVATE OpenGL::OpenGL OpenGL::EGL ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
target_include_directories(nasgrasp_sim_render SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_options(nasgrasp_sim_render PRIVATE -Wall -Wextra)
