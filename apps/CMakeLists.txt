# Command-line plumbing shared by the subcommands.
add_library(mpm_cli STATIC
  cli/arguments.cpp
  cli/joint_values.cpp
  cli/resident_memory.cpp
  cli/output_file.cpp
  cli/scene_options.cpp
  cli/task_files.cpp
  cli/tool_main.cpp
  plan_json.cpp)
target_include_directories(mpm_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The Python module (python/) links it too, into a shared object.
set_target_properties(mpm_cli PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_definitions(mpm_cli PRIVATE MPM_SCENES_DIR="${MPM_SCENES_DIR}")
target_link_libraries(mpm_cli PUBLIC mpm::mujoco mpm::tasks nlohmann_json::nlohmann_json PRIVATE mpm_warnings)

# The benchmark machinery: OMPL planners by name, Benchmark runs, the report.
add_library(mpm_bench STATIC
  bench/planner_specs.cpp
  bench/report.cpp
  bench_command.cpp
  report_command.cpp)
set_target_properties(mpm_bench PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_definitions(mpm_bench PRIVATE MPM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(mpm_bench PUBLIC mpm_cli mpm::ompl_bridge PRIVATE mpm_warnings)

add_executable(mpm_cli_main
  cspace_command.cpp
  main.cpp
  plan_command.cpp
  plan_reader.cpp
  render_command.cpp
  replay_command.cpp
  tasks_command.cpp)
set_target_properties(mpm_cli_main PROPERTIES OUTPUT_NAME mpm)
target_link_libraries(mpm_cli_main PRIVATE mpm_cli mpm_bench mpm::render mpm_warnings)

# The lattice planners alone on many tasks, for docs/PERFORMANCE.md (not a test).
add_executable(mpm_lattice_benchmark benchmarks/lattice_benchmark.cpp)
target_link_libraries(mpm_lattice_benchmark PRIVATE mpm_cli mpm_warnings)
add_executable(mpm_interned_memory_benchmark benchmarks/interned_memory_benchmark.cpp)
target_link_libraries(mpm_interned_memory_benchmark PRIVATE mpm::lattice mpm_warnings)
add_executable(mpm_checker_benchmark benchmarks/checker_benchmark.cpp)
target_link_libraries(mpm_checker_benchmark PRIVATE mpm_bench mpm_warnings)
