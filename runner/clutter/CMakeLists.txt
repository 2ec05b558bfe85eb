# Clutter removal: rounds of grasps among several objects, each judged, and their records.
# Depends on trials (the detectors, the camera, the grasp planning) and sim/ (the scene).
add_library(nasgrasp_runner_clutter
  clutter_record.cc
  clutter_round.cc
)
target_include_directories(nasgrasp_runner_clutter PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nasgrasp_runner_clutter PUBLIC nasgrasp_runner_trials PRIVATE ${OpenCV_LIBS})
target_include_directories(nasgrasp_runner_clutter SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_options(nasgrasp_runner_clutter PRIVATE -Wall -Wextra)
