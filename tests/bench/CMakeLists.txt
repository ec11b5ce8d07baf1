# mpm bench end to end, in Python: its output is an SQLite database that Python reads with
# its standard library (Debian's python3, which also runs ompl_benchmark_statistics).
add_test(NAME bench.end_to_end COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench_test.py)
set_tests_properties(bench.end_to_end PROPERTIES
  ENVIRONMENT "MPM_EXECUTABLE=$<TARGET_FILE:mpm_cli_main>;MPM_SCENES_DIR=${MPM_SCENES_DIR}"
  TIMEOUT 600)

# mpm report's anytime part (scripts/bench_report.py) on a hand-made database.
add_test(NAME bench.report_anytime
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench_report_test.py)

# The planner registry of `mpm bench`, in C++: every listed planner runs on the joint space.
add_executable(bench_tests planner_specs_test.cpp)
target_include_directories(bench_tests PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_SOURCE_DIR}/tests/ompl_bridge)
target_compile_definitions(bench_tests PRIVATE MPM_SCENES_DIR="${MPM_SCENES_DIR}")
target_link_libraries(bench_tests PRIVATE mpm_bench mpm::ompl_bridge mujoco::mujoco
  GTest::gtest_main mpm_warnings)
gtest_discover_tests(bench_tests)
