add_executable(apps_tests
  cspace_command_test.cpp
  plan_command_test.cpp
  render_command_test.cpp
  replay_command_test.cpp
  spatial_goals_command_test.cpp
  tasks_command_test.cpp)
target_include_directories(apps_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(apps_tests PRIVATE
  MPM_EXECUTABLE="$<TARGET_FILE:mpm_cli_main>"
  MPM_SCENES_DIR="${MPM_SCENES_DIR}")
target_link_libraries(apps_tests PRIVATE mpm::render nlohmann_json::nlohmann_json GTest::gtest_main
  mpm_warnings)
add_dependencies(apps_tests mpm_cli_main)
gtest_discover_tests(apps_tests)
