add_executable(sim_bench sim_bench.cc)
target_link_libraries(sim_bench PRIVATE nasgrasp_sim)
target_compile_options(sim_bench PRIVATE -Wall -Wextra)

add_executable(render_bench render_bench.cc)
target_link_libraries(render_bench PRIVATE nasgrasp_sim)
target_compile_options(render_bench PRIVATE -Wall -Wextra)

add_executable(soft_bench soft_bench.cc)
target_link_libraries(soft_bench PRIVATE nasgrasp_objects)
target_compile_options(soft_bench PRIVATE -Wall -Wextra)

add_executable(protocol_antipodal_server protocol_antipodal_server.cc)
target_link_libraries(protocol_antipodal_server PRIVATE nasgrasp_model nlohmann_json::nlohmann_json)
target_compile_options(protocol_antipodal_server PRIVATE -Wall -Wextra)

add_executable(detector_bench detector_bench.cc)
target_link_libraries(detector_bench PRIVATE nasgrasp_runner)
target_compile_definitions(detector_bench PRIVATE NASGRASP_BENCH_DIR="${CMAKE_CURRENT_BINARY_DIR}"
                           NASGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(detector_bench PRIVATE -Wall -Wextra)
add_dependencies(detector_bench protocol_antipodal_server)

add_executable(labeller_bench labeller_bench.cc)
target_link_libraries(labeller_bench PRIVATE nasgrasp_runner)
target_compile_options(labeller_bench PRIVATE -Wall -Wextra)

add_executable(clutter_bench clutter_bench.cc)
target_link_libraries(clutter_bench PRIVATE nasgrasp_runner)
target_compile_definitions(clutter_bench PRIVATE NASGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(clutter_bench PRIVATE -Wall -Wextra)

# The trainer's allocator set-up (app/CMakeLists.txt): without it a step is several times slower.
add_executable(trainer_bench trainer_bench.cc ${PROJECT_SOURCE_DIR}/app/jemalloc_conf.cc)
target_link_libraries(trainer_bench PRIVATE nasgrasp_model)
if(NOT NASGRASP_SANITIZE)
  target_link_libraries(trainer_bench PRIVATE ${JEMALLOC_LIBRARY})
endif()
target_compile_options(trainer_bench PRIVATE -Wall -Wextra)

add_executable(sweep_bench sweep_bench.cc)
target_link_libraries(sweep_bench PRIVATE nasgrasp_runner)
target_compile_definitions(sweep_bench PRIVATE NASGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(sweep_bench PRIVATE -Wall -Wextra)
