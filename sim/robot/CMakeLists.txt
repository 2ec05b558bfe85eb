# The UR5 and its gripper on the world: URDF parsing, kinematics, trajectories, the grasp
# sequence and its outcomes, the floating gripper of the labeller. Depends on physics only.
add_library(nasgrasp_sim_robot
  arm_effector.cc
  floating_gripper.cc
  grasp_executor.cc
  grasp_outcome.cc
  parallel_gripper.cc
  robot.cc
  trajectory.cc
  ur5_kinematics.cc
  urdf_parser.cc
)
target_include_directories(nasgrasp_sim_robot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nasgrasp_sim_robot
  PUBLIC nasgrasp_sim_physics
  PRIVATE urdfdom::urdfdom_model nlohmann_json::nlohmann_json)
target_compile_options(nasgrasp_sim_robot PRIVATE -Wall -Wextra)
