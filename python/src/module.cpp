// The Python module `mpm`: one file per concept (scene.cpp, plan.cpp, tasks.cpp, render.cpp,
// bench.cpp),
// the exceptions here. C++ exceptions become Python exceptions with the same messages:
// std::invalid_argument (misuse, bad arguments) ValueError (pybind11's own translation),
// mujoco::SceneError mpm.SceneError, TaskFileError mpm.TaskFileError, cli::UsageError
// ValueError, any other std::exception RuntimeError.
#include "bindings.h"
#include "cli/arguments.h"

PYBIND11_MODULE(mpm, m) {
  namespace py = pybind11;
  m.doc() =
      "mpm: lattice motion planning for manipulators (A*, WA*, Lazy A* on a lattice of joint "
      "angles) with MuJoCo collision checking. See docs/PYTHON.md.";
  m.attr("__version__") = MPM_VERSION;

  py::register_exception<mpm::mujoco::SceneError>(m, "SceneError", PyExc_RuntimeError).doc() =
      "A scene that cannot be loaded: unreadable or malformed MJCF, not an arm mpm "
      "plans for.";
  py::register_exception<mpm::TaskFileError>(m, "TaskFileError", PyExc_RuntimeError).doc() =
      "A task file that cannot be read, does not parse or does not fit the arm.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const mpm::cli::UsageError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  mpm::python::defineScene(m);
  mpm::python::definePlan(m);
  mpm::python::defineTasks(m);
  mpm::python::defineRender(m);
  mpm::python::defineBench(m);
}
