# mpm::ompl_bridge -- the lattice planner as an ompl::base::Planner, and MuJoCo validity
# checking, motion validation and end-effector goals for every OMPL planner.
set(MPM_OMPL_TARGET_GLOBAL ON)
include(${PROJECT_SOURCE_DIR}/cmake/ompl_target.cmake)

add_library(mpm_ompl_bridge STATIC
  src/end_effector_goal_region.cpp
  src/spatial_goal_region.cpp
  src/joint_projection.cpp
  src/lattice_path_cost.cpp
  src/lattice_planner.cpp
  src/motion_validator.cpp
  src/space_arm_checker.cpp
  src/state_space.cpp
  src/state_validity_checker.cpp)
add_library(mpm::ompl_bridge ALIAS mpm_ompl_bridge)
set_target_properties(mpm_ompl_bridge PROPERTIES
  EXPORT_NAME ompl_bridge
  POSITION_INDEPENDENT_CODE ON)
target_include_directories(mpm_ompl_bridge
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mpm_ompl_bridge
  PUBLIC mpm::mujoco ompl::ompl
  PRIVATE $<BUILD_INTERFACE:mpm_warnings>)
