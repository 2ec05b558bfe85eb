add_executable(sim_bench sim_bench.cc)
target_link_libraries(sim_bench PRIVATE nasgrasp_sim)
target_compile_options(sim_bench PRIVATE -Wall -Wextra)
