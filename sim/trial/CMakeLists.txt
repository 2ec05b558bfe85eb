# A trial's scene and its run: objects placed (one, or clutter), the grasp sequence executed and judged, the
# gantry labeller, the settle and squeeze checks. Depends on robot, render and physics.
add_library(nasgrasp_sim_trial
  clutter_scene.cc
  gripper_labeller.cc
  scene_object.cc
  settle_check.cc
  single_trial.cc
  squeeze_check.cc
)
target_include_directories(nasgrasp_sim_trial PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nasgrasp_sim_trial
  PUBLIC nasgrasp_sim_robot nasgrasp_sim_render
  PRIVATE ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
target_include_directories(nasgrasp_sim_trial SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_options(nasgrasp_sim_trial PRIVATE -Wall -Wextra)
