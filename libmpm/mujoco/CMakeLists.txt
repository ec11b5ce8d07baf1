# The MuJoCo layer: scene loading and composition, arm discovery, collision checks (MuJoCo's
# own and the native planar one).
add_library(mpm_mujoco STATIC
  src/arm_checker_factory.cpp
  src/checker_pool.cpp
  src/collision_checker.cpp
  src/collision_pairs.cpp
  src/geometry_3d.cpp
  src/plan_replay.cpp
  src/planar_arm_checker.cpp
  src/planar_clearance.cpp
  src/planar_model.cpp
  src/planar_pairs.cpp
  src/planar_poses.cpp
  src/primitive_contacts.cpp
  src/scene.cpp)
add_library(mpm::mujoco ALIAS mpm_mujoco)
set_target_properties(mpm_mujoco PROPERTIES EXPORT_NAME mujoco POSITION_INDEPENDENT_CODE ON)
target_include_directories(mpm_mujoco PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mpm_mujoco PUBLIC mpm::lattice PRIVATE mujoco::mujoco $<BUILD_INTERFACE:mpm_warnings>)
