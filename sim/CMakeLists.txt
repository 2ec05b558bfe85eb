add_library(nasgrasp_sim
  arm_effector.cc
  camera.cc
  convex_parts.cc
  mass_properties.cc
  rigid_object.cc
  depth_sensor.cc
  egl_context.cc
  render_look.cc
  render_meshes.cc
  render_shaders.cc
  render_output.cc
  renderer.cc
  floating_gripper.cc
  grasp_executor.cc
  gripper_labeller.cc
  grasp_outcome.cc
  memory_tuning.cc
  parallel_gripper.cc
  primitive_object.cc
  round_fit.cc
  robot.cc
  robot_description.cc
  scene_object.cc
  settle_check.cc
  squeeze_check.cc
  single_trial.cc
  source_root.cc
  trajectory.cc
  triangle_mesh.cc
  ur5_kinematics.cc
  urdf_parser.cc
  world.cc
  world_multibody.cc
  world_soft.cc
  world_solver.cc
  world_table_contact.cc
)
target_include_directories(nasgrasp_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nasgrasp_sim
  PUBLIC Eigen3::Eigen nasgrasp_bullet nasgrasp_common
  PRIVATE urdfdom::urdfdom_model assimp::assimp OpenGL::OpenGL OpenGL::EGL ${OpenCV_LIBS}
          nlohmann_json::nlohmann_json)
target_include_directories(nasgrasp_sim SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(nasgrasp_sim PRIVATE NASGRASP_SOURCE_ROOT_DEFAULT="${NASGRASP_SOURCE_ROOT}")
target_compile_options(nasgrasp_sim PRIVATE -Wall -Wextra)
