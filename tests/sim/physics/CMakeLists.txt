nasgrasp_add_test(world_test SOURCES world_test.cc LIBS nasgrasp_sim)
nasgrasp_add_test(world_soft_test SOURCES world_soft_test.cc LIBS nasgrasp_sim)
nasgrasp_add_test(round_fit_test SOURCES round_fit_test.cc LIBS nasgrasp_sim)
