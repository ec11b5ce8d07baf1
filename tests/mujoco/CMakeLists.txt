add_executable(mujoco_tests
  checker_pool_test.cpp
  collision_checker_test.cpp
  collision_pairs_test.cpp
  geometric_truth_test.cpp
  geometry_3d_test.cpp
  horn_test.cpp
  planar_arm_checker_test.cpp
  planar_frames_test.cpp
  plan_replay_test.cpp
  prefix_collision_test.cpp
  primitive_contacts_test.cpp
  planning_test.cpp
  scene_test.cpp
  spatial_arm_test.cpp
  spatial_goals_test.cpp)
# The support helpers, and the MuJoCo layer's internal headers (geometry_3d.h,
# primitive_contacts.h), whose tests are white-box.
target_include_directories(mujoco_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support
  ${PROJECT_SOURCE_DIR}/libmpm/mujoco/src)
# The paper's task files live in the shared folder beside the checkout, when it is there.
target_compile_definitions(mujoco_tests PRIVATE MPM_SCENES_DIR="${MPM_SCENES_DIR}"
  MPM_PAPER_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/paper-data")
target_link_libraries(mujoco_tests PRIVATE mpm::mujoco mpm::tasks mujoco::mujoco Threads::Threads
  Eigen3::Eigen GTest::gtest_main mpm_warnings)
gtest_discover_tests(mujoco_tests)
