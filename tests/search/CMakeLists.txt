add_executable(search_tests
  anytime_search_test.cpp
  best_first_search_test.cpp
  chunked_vector_test.cpp
  open_list_test.cpp
  state_table_test.cpp)
# The open list and the state table are private to mpm::search; their tests reach into its
# source folder rather than making the headers public.
target_include_directories(search_tests PRIVATE $<TARGET_PROPERTY:mpm_search,SOURCE_DIR>/src
                                                ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(search_tests PRIVATE mpm::search GTest::gtest_main mpm_warnings)
gtest_discover_tests(search_tests)
