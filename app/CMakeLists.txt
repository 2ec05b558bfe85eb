add_executable(nasgrasp
  main.cc
  arg_parsing.cc
  detect_command.cc
  grasp_command.cc
  info_command.cc
  model_command.cc
  object_flags.cc
  objects_command.cc
  render_command.cc
)
target_link_libraries(nasgrasp PRIVATE nasgrasp_sim nasgrasp_objects nasgrasp_model CLI11::CLI11 nlohmann_json::nlohmann_json
  assimp::assimp)
target_compile_options(nasgrasp PRIVATE -Wall -Wextra)
set_target_properties(nasgrasp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
