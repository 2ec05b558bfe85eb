nasgrasp_add_test(physics_checks_test SOURCES physics_checks_test.cc LIBS nasgrasp_runner TIMEOUT 300)
# The whole known-answer table (every force, the mesh twins, contact heights, rolling): exits 0
# only when every row passes. About 40 s on 2 cores.
add_test(NAME PhysicsCheck.all_rows COMMAND $<TARGET_FILE:nasgrasp> physics-check --json)
set_tests_properties(PhysicsCheck.all_rows PROPERTIES TIMEOUT 600)
