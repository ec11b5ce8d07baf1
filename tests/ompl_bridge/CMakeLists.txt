add_executable(ompl_bridge_tests
  benchmark_test.cpp
  end_effector_goal_region_test.cpp
  spatial_goal_region_test.cpp
  lattice_path_cost_test.cpp
  lattice_planner_test.cpp
  motion_validator_test.cpp
  sampling_planners_test.cpp
  state_space_test.cpp
  state_validity_checker_test.cpp)
target_include_directories(ompl_bridge_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(ompl_bridge_tests PRIVATE MPM_SCENES_DIR="${MPM_SCENES_DIR}")
target_link_libraries(ompl_bridge_tests PRIVATE mpm::ompl_bridge mujoco::mujoco Threads::Threads
  GTest::gtest_main mpm_warnings)
gtest_discover_tests(ompl_bridge_tests)

# The installed package works for a separate project: cmake --install this tree into a
# scratch prefix, build tests/cmake_export against it, run it.
if(CMAKE_SKIP_INSTALL_RULES)
  return()
endif()
add_test(NAME ompl_bridge.package
  COMMAND ${CMAKE_COMMAND}
    -DMPM_BUILD_DIR=${PROJECT_BINARY_DIR}
    "-DINSTALLED_TARGETS=mpm_search$<SEMICOLON>mpm_lattice$<SEMICOLON>mpm_tasks$<SEMICOLON>mpm_mujoco$<SEMICOLON>mpm_ompl_bridge"
    -DCONSUMER_DIR=${PROJECT_SOURCE_DIR}/tests/cmake_export
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_test
    -DSCENE=${MPM_SCENES_DIR}/default.xml
    -DBUILD_TYPE=$<CONFIG>
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
    "-DEXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
    -DCOMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    -P ${PROJECT_SOURCE_DIR}/tests/cmake_export/run_package_test.cmake)
set_tests_properties(ompl_bridge.package PROPERTIES LABELS package TIMEOUT 900)
