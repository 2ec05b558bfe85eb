nasgrasp_add_test(dataset_generator_test SOURCES dataset_generator_test.cc LIBS nasgrasp_runner TIMEOUT 300)
nasgrasp_add_test(dataset_stats_test SOURCES dataset_stats_test.cc LIBS nasgrasp_runner TIMEOUT 300)
nasgrasp_add_test(label_agreement_test SOURCES label_agreement_test.cc LIBS nasgrasp_runner TIMEOUT 300)
nasgrasp_add_test(experiment_run_test SOURCES experiment_run_test.cc LIBS nasgrasp_runner TIMEOUT 300)
nasgrasp_add_test(pixel_grasp_command_test SOURCES pixel_grasp_command_test.cc LIBS nasgrasp_runner)
nasgrasp_add_test(physics_checks_test SOURCES physics_checks_test.cc LIBS nasgrasp_runner TIMEOUT 300)
# The whole known-answer table (every force, the mesh twins, contact heights, rolling): exits 0
# only when every row passes. About 40 s on 2 cores.
add_test(NAME PhysicsCheck.all_rows COMMAND $<TARGET_FILE:nasgrasp> physics-check --json)
set_tests_properties(PhysicsCheck.all_rows PROPERTIES TIMEOUT 600)
nasgrasp_add_test(command_detector_test SOURCES command_detector_test.cc LIBS nasgrasp_runner)
nasgrasp_add_test(run_merge_test SOURCES run_merge_test.cc LIBS nasgrasp_runner TIMEOUT 300)
nasgrasp_add_test(run_identity_test SOURCES run_identity_test.cc LIBS nasgrasp_runner TIMEOUT 300)
nasgrasp_add_test(results_table_test SOURCES results_table_test.cc LIBS nasgrasp_runner)
