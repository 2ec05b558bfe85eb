add_subdirectory(sim)
add_subdirectory(objects)
add_subdirectory(app)
add_subdirectory(model)
