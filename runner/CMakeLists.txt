# The experiment runner: ties the simulated robot (sim/), the catalogue (objects/) and the
# detectors (model/) together. app/ -> runner -> sim + model.
add_library(nasgrasp_runner
  dataset_candidates.cc
  dataset_scene.cc
  dataset_stats.cc
  command_detector.cc
  dataset_generator.cc
  detector.cc
  experiment_run.cc
  physics_checks.cc
  pixel_grasp_command.cc
  grasp_depth_figure.cc
  label_agreement.cc
  report.cc
  results_table.cc
  run_identity.cc
  run_merge.cc
  run_provenance.cc
  trial_record.cc
  trial_runner.cc
)
target_include_directories(nasgrasp_runner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nasgrasp_runner PUBLIC nasgrasp_sim nasgrasp_objects nasgrasp_experiments nasgrasp_model
                      PUBLIC nlohmann_json::nlohmann_json)
target_compile_options(nasgrasp_runner PRIVATE -Wall -Wextra -Wno-unused-parameter)
