# The experiment scripts (experiments/*.py) with --quick: each runs its small slice on this
# build and checks the table it wrote. Select them with `ctest -L experiments`.
set(MPM_EXPERIMENTS 1_collision_resolution 2_heuristic_weight 3_link_count 4_cfg_vs_xy
    5_lazy_astar 6_sampling_planners 7_kinematic_chain)
foreach(name IN LISTS MPM_EXPERIMENTS)
  add_test(NAME experiments.${name}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_quick.py ${name}
            ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set_tests_properties(experiments.${name} PROPERTIES LABELS experiments TIMEOUT 300)
endforeach()
