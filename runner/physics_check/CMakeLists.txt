# The known-answer physics table (`nasgrasp physics-check`).
add_library(nasgrasp_runner_physics_check
  physics_checks.cc
)
target_include_directories(nasgrasp_runner_physics_check PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nasgrasp_runner_physics_check PUBLIC nasgrasp_sim nasgrasp_objects nlohmann_json::nlohmann_json)
target_compile_options(nasgrasp_runner_physics_check PRIVATE -Wall -Wextra -Wno-unused-parameter)
