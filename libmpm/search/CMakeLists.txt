# mpm::search -- best-first search over an abstract SearchProblem. It depends on the
# standard library only, so the lattice and MuJoCo layers can sit on top of it and the
# search can be tested (and reused) without either.
add_library(mpm_search STATIC
  src/anytime_search.cpp
  src/best_first_search.cpp
  src/recording_problem.cpp
  src/search_problem.cpp
  src/search_result.cpp)
add_library(mpm::search ALIAS mpm_search)

set_target_properties(mpm_search PROPERTIES
  EXPORT_NAME search
  POSITION_INDEPENDENT_CODE ON)

target_include_directories(mpm_search
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/src)

target_compile_features(mpm_search PUBLIC cxx_std_17)
# BUILD_INTERFACE: a static library carries its PRIVATE links into its exported interface
# (as LINK_ONLY), and the warning flags must not become part of an installed package.
target_link_libraries(mpm_search PRIVATE $<BUILD_INTERFACE:mpm_warnings>)
