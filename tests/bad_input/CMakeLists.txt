# Bad input end to end through the mpm executable, the library APIs where the command line
# does not reach them, and the reliability checks of docs/RELIABILITY.md (limits,
# determinism, committed task sets replayed).
add_executable(bad_input_tests
  bad_input.cpp
  command_line_test.cpp
  committed_plans_test.cpp
  determinism_test.cpp
  library_test.cpp
  limits_test.cpp
  numeric_options_test.cpp
  plan_files_test.cpp
  scene_files_test.cpp
  task_files_test.cpp)
target_include_directories(bad_input_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(bad_input_tests PRIVATE
  MPM_EXECUTABLE="$<TARGET_FILE:mpm_cli_main>"
  MPM_SCENES_DIR="${MPM_SCENES_DIR}")
target_link_libraries(bad_input_tests PRIVATE mpm::mujoco mpm::tasks nlohmann_json::nlohmann_json
  GTest::gtest_main mpm_warnings)
add_dependencies(bad_input_tests mpm_cli_main)
gtest_discover_tests(bad_input_tests)
