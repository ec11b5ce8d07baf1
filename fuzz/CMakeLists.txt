# Fuzz targets for the parsers of mpm's inputs: one <name>_fuzzer.cpp each, defining
# LLVMFuzzerTestOneInput (docs/RELIABILITY.md says how to run them).
#
# - With MPM_BUILD_FUZZERS (clang; the `fuzz` preset) each becomes a libFuzzer executable,
#   bin/fuzz_<name>.
# - With the test suite (any compiler) each is also linked with replay_main.cpp, a plain
#   main that feeds it every file of corpus/<name>, and that replay is a CTest test, so the
#   committed corpus and every input that once found a bug (regressions/<name>) run on
#   every build.

# name, then what it links.
set(mpm_fuzz_task_set mpm::tasks)
set(mpm_fuzz_paper_tasks mpm::tasks)
set(mpm_fuzz_scene mpm::mujoco mujoco::mujoco)
set(mpm_fuzz_targets task_set paper_tasks scene)
# The command-line parsers live in the apps.
if(TARGET mpm_bench)
  set(mpm_fuzz_arguments mpm_cli)
  set(mpm_fuzz_planner_specs mpm_bench)
  list(APPEND mpm_fuzz_targets arguments planner_specs)
endif()

foreach(name IN LISTS mpm_fuzz_targets)
  if(MPM_BUILD_FUZZERS)
    add_executable(fuzz_${name} ${name}_fuzzer.cpp)
    target_link_libraries(fuzz_${name} PRIVATE ${mpm_fuzz_${name}} mpm_warnings)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
  if(MPM_BUILD_TESTS)
    add_executable(fuzz_${name}_replay ${name}_fuzzer.cpp replay_main.cpp)
    target_link_libraries(fuzz_${name}_replay PRIVATE ${mpm_fuzz_${name}} mpm_warnings)
    # regressions/<name>: the inputs that found a bug, as found (merging may drop them).
    set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    endif()
    add_test(NAME fuzz.${name}.corpus COMMAND fuzz_${name}_replay ${inputs})
  endif()
endforeach()
