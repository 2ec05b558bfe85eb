add_library(nasgrasp_sim
  robot_description.cc
  triangle_mesh.cc
  urdf_parser.cc
  ur5_kinematics.cc
)
target_include_directories(nasgrasp_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nasgrasp_sim
  PUBLIC Eigen3::Eigen nasgrasp_bullet
  PRIVATE urdfdom::urdfdom_model assimp::assimp)
target_compile_options(nasgrasp_sim PRIVATE -Wall -Wextra)
