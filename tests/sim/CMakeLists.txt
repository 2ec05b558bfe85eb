add_subdirectory(physics)
add_subdirectory(render)
add_subdirectory(robot)
add_subdirectory(trial)
