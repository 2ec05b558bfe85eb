# The Bullet world and what lives in it: rigid and soft bodies, multibodies built from
# descriptions, meshes and their convex parts, the solver and the table's contacts. Nothing above it.
add_library(nasgrasp_sim_physics
  convex_parts.cc
  mass_properties.cc
  primitive_object.cc
  rigid_object.cc
  robot_description.cc
  round_fit.cc
  triangle_mesh.cc
  world.cc
  world_multibody.cc
  world_soft.cc
  world_solver.cc
  world_table_contact.cc
)
target_include_directories(nasgrasp_sim_physics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nasgrasp_sim_physics
  PUBLIC Eigen3::Eigen nasgrasp_bullet nasgrasp_common
  PRIVATE assimp::assimp nlohmann_json::nlohmann_json)
target_compile_options(nasgrasp_sim_physics PRIVATE -Wall -Wextra)
