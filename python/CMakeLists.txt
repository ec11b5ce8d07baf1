# The Python module `mpm` (pybind11): scenes, batched collision queries, planning and task
# sets from Python, through the same library calls as the mpm tool (docs/PYTHON.md). Built
# when pybind11 (Debian: pybind11-dev) and Python's headers are found, skipped otherwise.
# Debian's interpreter, whose python3-numpy and python3-pytest the tests use, before any
# other python3 on the PATH (pyenv's, a virtualenv's); -DPython3_EXECUTABLE=... overrides.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "mpm: Python module not built (needs pybind11-dev and python3-dev)")
  return()
endif()
# A sanitized extension cannot load into the uninstrumented interpreter ("ASan runtime does
# not come first"), so the sanitizer builds leave it out; the release build tests it.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  message(STATUS "mpm: Python module not built under sanitizers")
  return()
endif()

# NO_EXTRAS: no link-time optimisation (a minute of a 2-core build for a thin layer over
# static libraries built without it) and no stripping.
pybind11_add_module(mpm_python NO_EXTRAS
  src/module.cpp
  src/convert.cpp
  src/signals.cpp
  src/scene.cpp
  src/plan.cpp
  src/render.cpp
  src/tasks.cpp
  src/bench.cpp)
set_target_properties(mpm_python PROPERTIES
  OUTPUT_NAME mpm
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_compile_definitions(mpm_python PRIVATE MPM_SCENES_DIR="${MPM_SCENES_DIR}"
  MPM_VERSION="${PROJECT_VERSION}")
# The static libraries' symbols stay inside the module: calls between them are then bound
# at link time, not through the PLT as calls to a shared object's exported functions are.
target_link_options(mpm_python PRIVATE "LINKER:--exclude-libs,ALL")
target_link_libraries(mpm_python PRIVATE mpm_cli mpm_bench mpm::mujoco mpm::tasks mpm::render mpm_warnings)

# Debian's interpreter looks in lib/python3/dist-packages under /usr and /usr/local.
set(MPM_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
  "Where `cmake --install` puts the Python module, relative to the prefix")
install(TARGETS mpm_python
  LIBRARY DESTINATION ${MPM_PYTHON_INSTALL_DIR} COMPONENT mpm_python)

if(MPM_BUILD_TESTS)
  add_test(NAME python.pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest ${CMAKE_CURRENT_SOURCE_DIR}/tests -q
            -p no:cacheprovider
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.pytest PROPERTIES
    LABELS python
    TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MPM_CLI=$<TARGET_FILE:mpm_cli_main>;PYTHONDONTWRITEBYTECODE=1")
endif()
