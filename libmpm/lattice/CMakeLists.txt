# The planning problem on the joint lattice: lattice, actions, cost models, heuristics,
# edge checks through the ArmChecker interface. Knows nothing of MuJoCo or OMPL.
add_library(mpm_lattice STATIC
  src/cost_model.cpp
  src/lattice.cpp
  src/lattice_planner.cpp
  src/lattice_problem.cpp
  src/spatial_goal.cpp
  src/goal_set_distance.cpp
  src/path_shortcut.cpp
  src/prefix_distance.cpp)
add_library(mpm::lattice ALIAS mpm_lattice)
set_target_properties(mpm_lattice PROPERTIES EXPORT_NAME lattice POSITION_INDEPENDENT_CODE ON)
target_include_directories(mpm_lattice PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mpm_lattice PUBLIC mpm::search PRIVATE $<BUILD_INTERFACE:mpm_warnings>)
