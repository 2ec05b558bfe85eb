# The code that reads the catalogue (the data is catalogue.yaml and meshes/) and makes the
# procedural training objects.
find_package(yaml-cpp REQUIRED)
add_library(nasgrasp_objects catalogue.cc procedural_objects.cc)
target_include_directories(nasgrasp_objects PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nasgrasp_objects PUBLIC nasgrasp_sim nasgrasp_common PRIVATE yaml-cpp)
target_compile_options(nasgrasp_objects PRIVATE -Wall -Wextra)
