# Thread-safety tests: the checkers and validators OMPL's multi-threaded planners share,
# asked from 2 and 8 threads at once, and pRRT / pSBL with them. Labelled `threads`: the
# tsan preset runs these (make test-tsan).
add_executable(thread_tests
  checker_pool_threads_test.cpp
  parallel_planners_test.cpp
  progress_properties_threads_test.cpp
  validity_threads_test.cpp)
target_include_directories(thread_tests PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_SOURCE_DIR}/tests/ompl_bridge)
target_compile_definitions(thread_tests PRIVATE MPM_SCENES_DIR="${MPM_SCENES_DIR}")
target_link_libraries(thread_tests PRIVATE mpm_bench mpm::ompl_bridge mujoco::mujoco Threads::Threads
  GTest::gtest_main mpm_warnings)
gtest_discover_tests(thread_tests PROPERTIES LABELS threads)
