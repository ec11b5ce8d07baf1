# Loads every MJCF file under scenes/ and checks the conventions of scenes/README.md.
add_executable(scene_files_tests scene_files_test.cpp spatial_scene_files_test.cpp)
target_link_libraries(scene_files_tests PRIVATE mujoco::mujoco GTest::gtest_main mpm_warnings)
# The test enumerates the source tree's scenes/ at run time, so new files are covered.
target_compile_definitions(scene_files_tests PRIVATE MPM_SCENES_DIR="${MPM_SCENES_DIR}")
gtest_discover_tests(scene_files_tests)

# The committed files are the generators' output: a script edited without re-running it,
# or an XML file edited by hand, fails here.
foreach(generator generate_maps generate_spatial_scenes)
  add_test(NAME scenes.${generator}_is_current
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/${generator}.py --check
      --out ${MPM_SCENES_DIR})
endforeach()
