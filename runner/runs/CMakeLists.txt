# Run folders: experiments run over worker processes, resumed, sharded and merged; what made
# them (provenance, identity); their reports, the baseline check and the README's results table.
add_library(nasgrasp_runner_runs
  calibration_report.cc
  clutter_report.cc
  clutter_run.cc
  experiment_run.cc
  report.cc
  results_table.cc
  run_identity.cc
  sweep_run.cc
  sweep_check.cc
  json_file.cc
  run_folder.cc
  run_merge.cc
  run_provenance.cc
)
target_include_directories(nasgrasp_runner_runs PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nasgrasp_runner_runs PUBLIC nasgrasp_runner_trials nasgrasp_runner_clutter)
target_compile_options(nasgrasp_runner_runs PRIVATE -Wall -Wextra -Wno-unused-parameter)
