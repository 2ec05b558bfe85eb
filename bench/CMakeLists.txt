add_executable(sim_bench sim_bench.cc)
target_link_libraries(sim_bench PRIVATE nasgrasp_sim)
target_compile_options(sim_bench PRIVATE -Wall -Wextra)

add_executable(render_bench render_bench.cc)
target_link_libraries(render_bench PRIVATE nasgrasp_sim)
target_compile_options(render_bench PRIVATE -Wall -Wextra)

add_executable(soft_bench soft_bench.cc)
target_link_libraries(soft_bench PRIVATE nasgrasp_objects)
target_compile_options(soft_bench PRIVATE -Wall -Wextra)
