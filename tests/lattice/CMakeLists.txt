add_executable(lattice_tests
  cost_model_test.cpp
  lattice_planner_test.cpp
  lattice_test.cpp
  lattice_states_test.cpp
  goal_set_distance_test.cpp
  path_shortcut_test.cpp
  prefix_distance_test.cpp
  prefix_escalation_test.cpp)
target_include_directories(lattice_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(lattice_tests PRIVATE mpm::lattice GTest::gtest_main mpm_warnings)
gtest_discover_tests(lattice_tests)
