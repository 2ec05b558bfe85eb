add_executable(nasgrasp
  main.cc
  jemalloc_conf.cc
  mpi_ranks.cc
  arg_parsing.cc
  dataset_command.cc
  detect_command.cc
  eval_command.cc
  grasp_command.cc
  info_command.cc
  model_command.cc
  object_flags.cc
  objects_command.cc
  physics_check_command.cc
  proxy_study_command.cc
  render_command.cc
  results_command.cc
  run_command.cc
  search_command.cc
  train_command.cc
)
target_link_libraries(nasgrasp PRIVATE nasgrasp_runner CLI11::CLI11 nlohmann_json::nlohmann_json
  assimp::assimp)
# jemalloc keeps freed memory (see malloc_conf in main.cc): training steps were 6x slower with
# glibc's allocator returning the large activation buffers to the OS (page faults).
# Not with a sanitizer: AddressSanitizer must own malloc to see heap errors, and a jemalloc linked
# in would take the allocations from it. model/memory_release.cc is then a no-op.
if(NOT NASGRASP_SANITIZE)
  find_library(JEMALLOC_LIBRARY NAMES jemalloc libjemalloc.so.2 REQUIRED)
  target_link_libraries(nasgrasp PRIVATE ${JEMALLOC_LIBRARY})
endif()
# MPI is optional: with it, `mpirun -np K nasgrasp run ...` shares the trials over the ranks.
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  target_link_libraries(nasgrasp PRIVATE MPI::MPI_CXX)
  target_compile_definitions(nasgrasp PRIVATE NASGRASP_WITH_MPI=1)
endif()
target_compile_options(nasgrasp PRIVATE -Wall -Wextra)
set_target_properties(nasgrasp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
