# Pictures: scenes and plans seen from above (MuJoCo's renderer offscreen, or a 2D drawing of
# the planar geometry), configuration-space images, and the PNG, GIF and SVG files they go to.
find_package(PNG REQUIRED)
find_package(GIF REQUIRED)
# EGL (surfaceless Mesa) gives MuJoCo's renderer an OpenGL context without a display; without
# it the 2D drawer is the only renderer.
find_package(OpenGL COMPONENTS EGL)

add_library(mpm_render STATIC
  src/bitmap_font.cpp
  src/camera.cpp
  src/cspace.cpp
  src/cspace_figure.cpp
  src/drawing.cpp
  src/egl_context.cpp
  src/elementary_solution.cpp
  src/gif_codec.cpp
  src/image.cpp
  src/mujoco_renderer.cpp
  src/picture_geoms.cpp
  src/planar_drawer.cpp
  src/planar_geometry.cpp
  src/png_codec.cpp
  src/svg_writer.cpp
  src/view.cpp)
add_library(mpm::render ALIAS mpm_render)
set_target_properties(mpm_render PROPERTIES EXPORT_NAME render POSITION_INDEPENDENT_CODE ON)
target_include_directories(mpm_render PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mpm_render
  PUBLIC mpm::mujoco mpm::lattice
  PRIVATE mujoco::mujoco PNG::PNG GIF::GIF $<BUILD_INTERFACE:mpm_warnings>)
if(OpenGL_EGL_FOUND)
  target_link_libraries(mpm_render PRIVATE OpenGL::EGL)
  target_compile_definitions(mpm_render PRIVATE MPM_RENDER_HAVE_EGL=1)
else()
  message(STATUS "mpm: EGL not found: mpm render will use the 2D drawer only")
endif()
