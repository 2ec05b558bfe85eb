nasgrasp_add_test(grasp_command_test SOURCES grasp_command_test.cc LIBS nlohmann_json::nlohmann_json)
add_dependencies(grasp_command_test nasgrasp)
nasgrasp_add_test(render_command_test SOURCES render_command_test.cc
  LIBS nlohmann_json::nlohmann_json ${OpenCV_LIBS})
target_include_directories(render_command_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
add_dependencies(render_command_test nasgrasp)
nasgrasp_add_test(detect_command_test SOURCES detect_command_test.cc LIBS nlohmann_json::nlohmann_json)
add_dependencies(detect_command_test nasgrasp)
nasgrasp_add_test(run_command_test SOURCES run_command_test.cc LIBS nlohmann_json::nlohmann_json TIMEOUT 300)
add_dependencies(run_command_test nasgrasp)
nasgrasp_add_test(detect_agrees_with_run_test SOURCES detect_agrees_with_run_test.cc
  LIBS nasgrasp_runner nlohmann_json::nlohmann_json ${OpenCV_LIBS})
add_dependencies(detect_agrees_with_run_test nasgrasp)
nasgrasp_add_test(user_sphere_mesh_test SOURCES user_sphere_mesh_test.cc
  LIBS nasgrasp_sim nlohmann_json::nlohmann_json TIMEOUT 300)
add_dependencies(user_sphere_mesh_test nasgrasp)
nasgrasp_add_test(run_external_detectors_test SOURCES run_external_detectors_test.cc LIBS nasgrasp_runner TIMEOUT 300)
add_dependencies(run_external_detectors_test nasgrasp)
nasgrasp_add_test(search_command_test SOURCES search_command_test.cc
  LIBS nlohmann_json::nlohmann_json ${OpenCV_LIBS} TIMEOUT 600)
target_include_directories(search_command_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
add_dependencies(search_command_test nasgrasp)
nasgrasp_add_test(main_test SOURCES main_test.cc TIMEOUT 300)
add_dependencies(main_test nasgrasp)
