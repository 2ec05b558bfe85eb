add_subdirectory(dataset)
add_subdirectory(physics_check)
add_subdirectory(runs)
add_subdirectory(trials)
