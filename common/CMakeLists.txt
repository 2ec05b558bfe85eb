# Infrastructure every library shares (no torch, no Bullet): seeding, atomic files and logs, worker
# processes and line-speaking child processes, folder locks, statistics, the config field tables,
# where the shipped data folders are (source_root.h) and the allocator's settings (memory_tuning.h).
find_package(yaml-cpp REQUIRED)
add_library(nasgrasp_common
  atomic_file.cc
  calibration.cc
  child_process.cc
  config_fields.cc
  file_lock.cc
  memory_tuning.cc
  progress_line.cc
  rank_correlation.cc
  sha256.cc
  source_root.cc
  statistics.cc
  worker_processes.cc
)
# common/version.h, generated from version.h.in with the project's version.
configure_file(version.h.in ${PROJECT_BINARY_DIR}/generated/common/version.h @ONLY)
target_include_directories(nasgrasp_common PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(nasgrasp_common PUBLIC yaml-cpp Eigen3::Eigen)
target_compile_options(nasgrasp_common PRIVATE -Wall -Wextra)
target_compile_definitions(nasgrasp_common PRIVATE NASGRASP_SOURCE_ROOT_DEFAULT="${NASGRASP_SOURCE_ROOT}")
