# The experiment runner: ties the simulated robot (sim/), the catalogue (objects/) and the
# detectors (model/) together, in rooms: trials <- clutter <- runs, dataset; physics_check beside them.
# app/ -> runner -> sim + model.
add_subdirectory(trials)
add_subdirectory(clutter)
add_subdirectory(runs)
add_subdirectory(dataset)
add_subdirectory(physics_check)
# All of it, for app/ and the tests.
add_library(nasgrasp_runner INTERFACE)
target_link_libraries(nasgrasp_runner INTERFACE nasgrasp_runner_runs nasgrasp_runner_dataset nasgrasp_runner_physics_check)
