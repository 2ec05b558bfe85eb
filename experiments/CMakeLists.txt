# The small amount of code that reads experiment files; the data is the *.yaml next to it.
find_package(yaml-cpp REQUIRED)
add_library(nasgrasp_experiments experiment_file.cc experiment_sweep.cc)
target_include_directories(nasgrasp_experiments PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nasgrasp_experiments PUBLIC nasgrasp_objects nasgrasp_common PRIVATE yaml-cpp)
target_compile_options(nasgrasp_experiments PRIVATE -Wall -Wextra)
