#include <cmath>
#include <sstream>

#include <pybind11/stl.h>

#include "bindings.h"
#include "cli/joint_values.h"
#include "mpm/lattice/spatial_goal.h"

namespace mpm::python {

mujoco::CheckerPool& PyScene::pool(mujoco::CheckerKind kind) {
  auto& p = pools_[kind == mujoco::CheckerKind::kNative ? 0 : 1];
  if (!p) p = std::make_unique<mujoco::CheckerPool>(scene_, kind);
  return *p;
}

mujoco::CheckerKind checkerKind(const std::string& name) {
  try {
    return mujoco::checkerKindFromName(name);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(std::string("checker: ") + e.what());
  }
}

namespace {

std::string shapeOf(const py::array& a) {
  std::ostringstream s;
  s << "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s << (i ? ", " : "") << a.shape(i);
  s << (a.ndim() == 1 ? ",)" : ")");
  return s.str();
}

DoubleArray asDoubles(const py::handle& values, const char* what) {
  if (values.is_none()) throw py::value_error(std::string(what) + ": expected numbers, got None");
  // ensure() converts what numpy can (lists, ints) and returns an empty handle, the
  // Python error cleared, for what it cannot.
  DoubleArray a = DoubleArray::ensure(values);
  if (!a) {
    throw py::value_error(std::string(what) + ": expected an array of numbers, got " +
                          std::string(py::str(py::type::of(values).attr("__name__"))));
  }
  return a;
}

}  // namespace

Configurations configurations(const py::handle& values, std::size_t dof, const char* what) {
  Configurations c;
  c.array = asDoubles(values, what);
  c.dof = dof;
  if (c.array.ndim() == 1) {
    c.single = true;
    c.count = 1;
  } else if (c.array.ndim() == 2) {
    c.count = static_cast<std::size_t>(c.array.shape(0));
  }
  const std::size_t cols = c.array.ndim() == 1   ? c.array.shape(0)
                           : c.array.ndim() == 2 ? c.array.shape(1)
                                                 : 0;
  if ((c.array.ndim() != 1 && c.array.ndim() != 2) || cols != dof) {
    throw py::value_error(std::string(what) + ": expected " + std::to_string(dof) +
                          " joint values or an N x " + std::to_string(dof) + " array, got shape " +
                          shapeOf(c.array));
  }
  return c;
}

std::string configurationProblem(const Configurations& c, std::size_t i,
                                 const std::vector<JointRange>& joints) {
  const double* q = c.row(i);
  // The common case, every value fine, without the message's string stream (which cost
  // more than a native collision check per row); any doubt goes to the tool's check.
  bool fine = true;
  for (std::size_t j = 0; j < c.dof && fine; ++j) {
    const JointRange& r = joints[j];
    fine = std::abs(q[j]) <= cli::kMaxAngle &&
           (r.wraps ||
            (q[j] >= r.lower - Lattice::kRangeSlack && q[j] <= r.upper + Lattice::kRangeSlack));
  }
  if (fine) return "";
  std::string problem =
      cli::jointValuesProblem(std::vector<double>(q, q + c.dof), joints, Lattice::kRangeSlack);
  if (!problem.empty() && !c.single) problem = "row " + std::to_string(i) + ": " + problem;
  return problem;
}

std::vector<double> configuration(const py::handle& values, const std::vector<JointRange>& joints,
                                  const char* what) {
  const DoubleArray a = asDoubles(values, what);
  if (a.ndim() != 1) {
    throw py::value_error(std::string(what) + ": expected one configuration (a sequence of " +
                          std::to_string(joints.size()) + " numbers), got shape " + shapeOf(a));
  }
  std::vector<double> q(a.data(), a.data() + a.shape(0));
  if (const std::string p = cli::jointValuesProblem(q, joints, Lattice::kRangeSlack); !p.empty()) {
    throw py::value_error(std::string(what) + ": " + p);
  }
  return q;
}

double numberIn(const char* name, double v, double lo, double hi) {
  if (!(v >= lo && v <= hi)) {
    std::ostringstream msg;
    msg << name << ": " << v << " is outside [" << lo << ", " << hi << "]";
    throw py::value_error(msg.str());
  }
  return v;
}

long integerIn(const char* name, long v, long lo, long hi) {
  if (v < lo || v > hi) {
    throw py::value_error(std::string(name) + ": " + std::to_string(v) + " is outside [" +
                          std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return v;
}

namespace {

std::string typeName(const py::handle& v) { return py::str(py::type::of(v).attr("__name__")); }

}  // namespace

double numberArg(const char* name, const py::handle& v, double lo, double hi) {
  double x = 0.0;
  try {
    x = v.cast<double>();
  } catch (const py::cast_error&) {
    throw py::value_error(std::string(name) + ": expected a number, got " + typeName(v));
  }
  return numberIn(name, x, lo, hi);
}

EndEffectorGoal goalXyArg(const py::object& goal_xy, const py::object& goal_tolerance) {
  std::vector<double> xy;
  try {
    xy = goal_xy.cast<std::vector<double>>();
  } catch (const py::cast_error&) {
  }
  if (xy.size() != 2 || !std::isfinite(xy[0]) || !std::isfinite(xy[1])) {
    throw py::value_error("goal_xy: expected two finite numbers x, y");
  }
  const double tolerance = goal_tolerance.is_none()
                               ? EndEffectorGoal::kDefaultTolerance
                               : numberArg("goal_tolerance", goal_tolerance, 0.0, 1e3);
  return EndEffectorGoal{xy[0], xy[1], tolerance};
}

long integerArg(const char* name, const py::handle& v, long lo, long hi) {
  long x = 0;
  try {
    x = v.cast<long>();
  } catch (const py::cast_error&) {
    throw py::value_error(std::string(name) + ": expected an integer, got " + typeName(v));
  }
  return integerIn(name, x, lo, hi);
}

py::object fromJson(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

Goal spatialGoalArg(const py::object& goal_xyz, const py::object& goal_pose,
                    const py::object& goal_tolerance, const py::object& orientation_tolerance) {
  const bool pose = !goal_pose.is_none();
  const char* name = pose ? "goal_pose" : "goal_xyz";
  const std::size_t count = pose ? 7 : 3;
  std::vector<double> v;
  try {
    v = (pose ? goal_pose : goal_xyz).cast<std::vector<double>>();
  } catch (const py::cast_error&) {
  }
  if (v.size() != count) {
    throw py::value_error(std::string(name) +
                          (pose ? ": expected seven numbers x, y, z, qw, qx, qy, qz"
                                : ": expected three numbers x, y, z"));
  }
  const double tolerance = goal_tolerance.is_none()
                               ? PositionGoal::kDefaultTolerance
                               : numberArg("goal_tolerance", goal_tolerance, 0.0, 1e3);
  try {
    if (!pose) return validated(PositionGoal{v[0], v[1], v[2], tolerance}, name);
    const double angle = orientation_tolerance.is_none()
                             ? PoseGoal::kDefaultOrientationTolerance
                             : numberArg("orientation_tolerance", orientation_tolerance, 0.0, M_PI);
    return validated(PoseGoal{v[0], v[1], v[2], tolerance, {v[3], v[4], v[5], v[6]}, angle}, name);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
}

}  // namespace mpm::python
