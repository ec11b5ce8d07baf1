#pragma once
// What the parts of the Python module share: the scene handle every function takes, and
// the conversions between numpy arrays and the library's configurations, with the checks
// and messages the mpm tool gives the same values on its command line.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "mpm/lattice/lattice.h"
#include "mpm/lattice/task.h"
#include "mpm/mujoco/arm_checker_factory.h"
#include "mpm/mujoco/checker_pool.h"
#include "mpm/mujoco/scene.h"
#include "mpm/tasks/task_set.h"

namespace mpm::python {

namespace py = pybind11;

/// A configuration array: C order, float64 (ints and lists converted).
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// mpm.Scene: one loaded scene, shared read-only, and one checker pool per checker kind,
/// made on first use (under the GIL, which serialises their making) and then used from any
/// thread without the GIL (CheckerPool is thread-safe).
class PyScene {
 public:
  explicit PyScene(std::shared_ptr<const mujoco::Scene> scene) : scene_(std::move(scene)) {}
  const std::shared_ptr<const mujoco::Scene>& ptr() const { return scene_; }
  const mujoco::Scene& scene() const { return *scene_; }
  /// Call with the GIL held.
  mujoco::CheckerPool& pool(mujoco::CheckerKind kind);

 private:
  std::shared_ptr<const mujoco::Scene> scene_;
  std::array<std::unique_ptr<mujoco::CheckerPool>, 2> pools_;
};

/// mpm.Task: one task of a task set, its configurations lattice values at `units` per turn.
struct PyTask {
  TaskRecord record;
  int units = Lattice::kDefaultUnits;
};

/// "native" or "mujoco"; ValueError otherwise ("checker: ..."), as `--checker` says.
mujoco::CheckerKind checkerKind(const std::string& name);

/// Configurations given as an N x dof array (or one of dof values, N = 1).
struct Configurations {
  DoubleArray array;
  std::size_t count = 0;
  bool single = false;  ///< given as a 1-D array: answer with a scalar / a 1-D array
  const double* row(std::size_t i) const { return array.data() + i * dof; }
  std::size_t dof = 0;
};

/// Throws ValueError naming `what` unless `values` is a dof-vector or an N x dof array.
Configurations configurations(const py::handle& values, std::size_t dof, const char* what);

/// "" or what is wrong with row `i` of `c` as a configuration of `joints` (not finite,
/// outside a limited joint's range, beyond any angle): the tool's check
/// (cli::jointValuesProblem), prefixed with the row when there are several. Needs no GIL.
std::string configurationProblem(const Configurations& c, std::size_t i,
                                 const std::vector<JointRange>& joints);

/// One configuration (radians) from a sequence or 1-D array; ValueError naming `what` for
/// another shape, a wrong joint count, or a value the tool would refuse.
std::vector<double> configuration(const py::handle& values, const std::vector<JointRange>& joints,
                                  const char* what);

/// A number in [lo, hi] (NaN is not); ValueError "name: v is outside [lo, hi]" otherwise.
double numberIn(const char* name, double v, double lo, double hi);
long integerIn(const char* name, long v, long lo, long hi);
/// The same for a Python object: ValueError "name: expected a number, got str" for what is
/// not one.
double numberArg(const char* name, const py::handle& v, double lo, double hi);
/// goal_xy=(x, y) with goal_tolerance (None: EndEffectorGoal::kDefaultTolerance), checked
/// as `--goal-xy` and `--goal-tolerance` are; ValueError otherwise.
EndEffectorGoal goalXyArg(const py::object& goal_xy, const py::object& goal_tolerance);
/// goal_xyz=(x, y, z) or goal_pose=(x, y, z, qw, qx, qy, qz), validated (spatial_goal.h):
/// ValueError naming the argument otherwise.
Goal spatialGoalArg(const py::object& goal_xyz, const py::object& goal_pose,
                    const py::object& goal_tolerance, const py::object& orientation_tolerance);
long integerArg(const char* name, const py::handle& v, long lo, long hi);

/// An M x dof array of `rows`.
template <typename T, typename Row>
py::array_t<T> matrix(const std::vector<Row>& rows, std::size_t dof) {
  py::array_t<T> out({rows.size(), dof});
  auto m = out.template mutable_unchecked<2>();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (std::size_t j = 0; j < dof; ++j) m(i, j) = static_cast<T>(rows[i][j]);
  }
  return out;
}

/// JSON text as Python objects (json.loads): the tool's JSON fields, key for key.
py::object fromJson(const std::string& text);

void defineScene(py::module_& m);
void definePlan(py::module_& m);
void defineTasks(py::module_& m);
void defineRender(py::module_& m);
void defineBench(py::module_& m);

}  // namespace mpm::python
