// mpm.Scene: loading (a file, robot + map, an MJCF string), the arm's joints, and batched
// collision and end-effector queries on the planners' own checkers, the GIL released.
#include <pybind11/stl.h>

#include <cmath>

#include "bindings.h"
#include "cli/scene_options.h"
#include "signals.h"

namespace mpm::python {
namespace {

std::string pathOf(const py::object& path) {
  return py::str(py::module_::import("os").attr("fspath")(path));
}

std::shared_ptr<PyScene> loadScene(const py::object& path, const py::object& robot,
                                   const py::object& map, const py::object& site) {
  // The tool's rules for --scene, --robot and --map, with the arguments' names.
  if (!path.is_none() && (!robot.is_none() || !map.is_none())) {
    throw py::value_error("give path, or robot with map, not both");
  }
  if (!map.is_none() && robot.is_none()) throw py::value_error("map needs robot");
  mujoco::SceneSource source;
  if (!path.is_none()) {
    source.scene_file = pathOf(path);
  } else if (!robot.is_none()) {
    source.robot_file = pathOf(robot);
    if (!map.is_none()) source.map_file = pathOf(map);
  } else {
    source.scene_file = cli::defaultSceneFile();
  }
  if (!site.is_none()) source.site = py::str(site);
  std::shared_ptr<const mujoco::Scene> scene;
  {
    py::gil_scoped_release release;
    scene = mujoco::Scene::load(source);
  }
  return std::make_shared<PyScene>(std::move(scene));
}

std::shared_ptr<PyScene> sceneFromString(const std::string& xml, const py::object& site) {
  mujoco::SceneSource source = mujoco::SceneSource::fromString(xml);
  if (!site.is_none()) source.site = py::str(site);
  std::shared_ptr<const mujoco::Scene> scene;
  {
    py::gil_scoped_release release;
    scene = mujoco::Scene::load(source);
  }
  return std::make_shared<PyScene>(std::move(scene));
}

/// Runs `query(checker, row, i)` on every configuration of `values`, without the GIL, after
/// the tool's checks of every value. Ctrl-C stops a long batch (KeyboardInterrupt).
template <typename Query>
void forEachConfiguration(PyScene& self, const Configurations& c, const std::string& checker,
                          Query query) {
  mujoco::CheckerPool& pool = self.pool(checkerKind(checker));
  const std::vector<JointRange> joints = self.scene().jointRanges();
  std::string problem;
  SignalWatch signals;
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < c.count && problem.empty(); ++i) {
      problem = configurationProblem(c, i, joints);
    }
    if (problem.empty()) {
      const mujoco::CheckerPool::Lease lease = pool.lease();
      for (std::size_t i = 0; i < c.count && !signals.poll(); ++i) query(*lease, c.row(i), i);
    }
  }
  signals.raiseIfInterrupted();
  if (!problem.empty()) throw py::value_error("q: " + problem);
}

py::object isColliding(PyScene& self, const py::object& q, const std::string& checker) {
  const Configurations c = configurations(q, self.scene().dof(), "q");
  py::array_t<bool> out(static_cast<py::ssize_t>(c.count));
  bool* hit = out.mutable_data();
  forEachConfiguration(self, c, checker, [hit](ArmChecker& arm, const double* row, std::size_t i) {
    hit[i] = arm.isColliding(row);
  });
  if (c.single) return py::bool_(hit[0]);
  return std::move(out);
}

py::array_t<double> endEffector(PyScene& self, const py::object& q, const std::string& checker) {
  const Configurations c = configurations(q, self.scene().dof(), "q");
  py::array_t<double> out({c.count, std::size_t{3}});
  double* xyz = out.mutable_data();
  forEachConfiguration(self, c, checker, [xyz](ArmChecker& arm, const double* row, std::size_t i) {
    const std::array<double, 3> p = arm.endEffector(row);
    for (int k = 0; k < 3; ++k) xyz[3 * i + k] = p[k];
  });
  if (c.single) return out.attr("reshape")(3);
  return out;
}

}  // namespace

void defineScene(py::module_& m) {
  m.attr("scenes_dir") = std::string(MPM_SCENES_DIR);
  m.attr("default_scene_file") = cli::defaultSceneFile();

  py::class_<PyScene, std::shared_ptr<PyScene>>(m, "Scene", R"doc(
A MuJoCo scene of an arm, loaded once and shared read-only.

Make one with Scene.load(path), Scene.load(robot=..., map=...) (composed at load time, as
`mpm plan --robot R --map M` does), Scene.load() (the default scene) or
Scene.from_string(mjcf). Errors in the files raise mpm.SceneError with the message the
mpm tool prints.)doc")
      .def_static("load", &loadScene, py::arg("path") = py::none(), py::kw_only(),
                  py::arg("robot") = py::none(), py::arg("map") = py::none(),
                  py::arg("site") = py::none(),
                  "Loads a complete MJCF file, or a robot file and a map file composed at load "
                  "time; no arguments: the default scene (2-link arm, experiment map). `site` "
                  "names the end-effector site (default 'ee', or the only site).")
      .def_static("from_string", &sceneFromString, py::arg("mjcf"), py::kw_only(),
                  py::arg("site") = py::none(), "A scene from an MJCF string.")
      .def_property_readonly(
          "dof", [](const PyScene& s) { return s.scene().dof(); }, "Number of the arm's joints.")
      .def_property_readonly(
          "joint_names",
          [](const PyScene& s) {
            std::vector<std::string> names;
            for (const auto& j : s.scene().joints()) names.push_back(j.name);
            return names;
          },
          "The arm's hinge joints in model order.")
      .def_property_readonly(
          "joint_ranges",
          [](const PyScene& s) {
            std::vector<std::pair<double, double>> ranges;
            for (const auto& j : s.scene().jointRanges()) {
              ranges.emplace_back(j.wraps ? -M_PI : j.lower, j.wraps ? M_PI : j.upper);
            }
            return ranges;
          },
          "(lower, upper) in radians per joint; a wrapping joint's is (-pi, pi), its "
          "values taken modulo 2 pi.")
      .def_property_readonly(
          "joint_wraps",
          [](const PyScene& s) {
            std::vector<bool> wraps;
            for (const auto& j : s.scene().jointRanges()) wraps.push_back(j.wraps);
            return wraps;
          },
          "Whether each joint is unlimited (2 pi periodic).")
      .def_property_readonly(
          "site", [](const PyScene& s) { return s.scene().siteName(); }, "The end-effector site.")
      .def_property_readonly(
          "reach", [](const PyScene& s) { return s.scene().reach().total(); },
          "Upper bound on the end effector's distance from the base, metres.")
      .def_property_readonly(
          "description", [](const PyScene& s) { return s.scene().source().describe(); },
          "Where the scene came from, as messages and plans name it.")
      .def(
          "checker",
          [](PyScene& s, const std::string& checker) {
            return s.pool(checkerKind(checker)).choice().describe();
          },
          py::arg("checker") = "native",
          "The checker a request gets: 'native', 'mujoco', or 'mujoco (native refused: "
          "why)'.")
      .def("is_colliding", &isColliding, py::arg("q"), py::arg("checker") = "native",
           R"doc(Whether configurations collide: q is an N x dof array (radians), the answer
an N-vector of bool; or one configuration, the answer a bool. `checker` is the planners'
('native': the planar checker where the model fits it, its answers MuJoCo's; 'mujoco').
Values the planner would refuse (not finite, outside a limited joint's range) raise
ValueError. Runs without the GIL; Ctrl-C stops a long batch (KeyboardInterrupt).)doc")
      .def("end_effector", &endEffector, py::arg("q"), py::arg("checker") = "native",
           "World position of the end effector: an N x 3 array for an N x dof array, a "
           "3-vector for one configuration.")
      .def("__repr__", [](const PyScene& s) {
        return "<mpm.Scene " + s.scene().source().describe() + ", " +
               std::to_string(s.scene().dof()) + " joints>";
      });
}

}  // namespace mpm::python
