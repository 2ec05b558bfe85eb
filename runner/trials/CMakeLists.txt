# One trial: detectors of every kind (this project's networks, exported ones, external
# commands, the baselines), a pixel grasp planned into a robot command, the trial run and its record.
add_library(nasgrasp_runner_trials
  command_detector.cc
  detector.cc
  grasp_depth_figure.cc
  pixel_grasp_command.cc
  trial_record.cc
  trial_runner.cc
)
target_include_directories(nasgrasp_runner_trials PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nasgrasp_runner_trials PUBLIC nasgrasp_sim nasgrasp_objects nasgrasp_experiments nasgrasp_model nlohmann_json::nlohmann_json)
target_compile_options(nasgrasp_runner_trials PRIVATE -Wall -Wextra -Wno-unused-parameter)
