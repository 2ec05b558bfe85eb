# The simulated training set: scenes drawn, grasp candidates planned and labelled by the
# gantry labeller, statistics, and the labeller's agreement with the full trial.
add_library(nasgrasp_runner_dataset
  dataset_candidates.cc
  dataset_generator.cc
  dataset_scene.cc
  dataset_stats.cc
  label_agreement.cc
)
target_include_directories(nasgrasp_runner_dataset PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nasgrasp_runner_dataset PUBLIC nasgrasp_runner_trials)
target_compile_options(nasgrasp_runner_dataset PRIVATE -Wall -Wextra -Wno-unused-parameter)
