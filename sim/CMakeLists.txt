# The simulated robot, in rooms with one-way dependencies: physics <- robot, render <- trial.
add_subdirectory(physics)
add_subdirectory(robot)
add_subdirectory(render)
add_subdirectory(trial)
# All of it, for the libraries above sim/.
add_library(nasgrasp_sim INTERFACE)
target_link_libraries(nasgrasp_sim INTERFACE nasgrasp_sim_trial)
