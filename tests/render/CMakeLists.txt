add_executable(render_tests
  bitmap_font_test.cpp
  camera_test.cpp
  cspace_figure_test.cpp
  cspace_test.cpp
  drawing_test.cpp
  elementary_solution_test.cpp
  gif_codec_test.cpp
  mujoco_renderer_test.cpp
  picture_geoms_test.cpp
  planar_drawer_test.cpp
  planar_geometry_test.cpp
  png_codec_test.cpp
  svg_writer_test.cpp
  view_test.cpp)
target_include_directories(render_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(render_tests PRIVATE mpm::render mpm::mujoco mujoco::mujoco GTest::gtest_main
  mpm_warnings)
gtest_discover_tests(render_tests)
