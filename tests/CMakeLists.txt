add_subdirectory(common)
add_subdirectory(sim)
add_subdirectory(objects)
add_subdirectory(app)
add_subdirectory(model)
add_subdirectory(experiments)
add_subdirectory(runner)
add_subdirectory(faults)
# One definition per type name across the libraries (scripts/check_unique_types.py says why).
add_test(NAME CodeChecks.UniqueTypeNames
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_unique_types.py ${PROJECT_SOURCE_DIR})
# No tracked file numbers working sessions (scripts/check_no_work_history.py says why).
add_test(NAME CodeChecks.NoWorkHistory
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_no_work_history.py ${PROJECT_SOURCE_DIR})
# The README's results table is the one results/*.json give (nasgrasp results-table).
add_test(NAME CodeChecks.ReadmeResultsTable
  COMMAND $<TARGET_FILE:nasgrasp> results-table --results ${PROJECT_SOURCE_DIR}/results
          --check ${PROJECT_SOURCE_DIR}/README.md)
# Each room includes only from the rooms below it (scripts/check_rooms.py says why).
add_test(NAME CodeChecks.OneWayRooms
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_rooms.py ${PROJECT_SOURCE_DIR})
