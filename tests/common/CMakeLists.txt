nasgrasp_add_test(sha256_test SOURCES sha256_test.cc LIBS nasgrasp_common)
nasgrasp_add_test(statistics_test SOURCES statistics_test.cc LIBS nasgrasp_common)
