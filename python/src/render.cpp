// mpm.render: a picture of a scene as an H x W x 3 uint8 array, drawn as `mpm render` draws
// its PNGs (apps/render_command.cpp): MuJoCo's renderer offscreen, or the 2D drawing where
// no OpenGL context can be made.
#include <pybind11/stl.h>

#include <optional>

#include "bindings.h"
#include "mpm/mujoco/collision_checker.h"
#include "mpm/render/mujoco_renderer.h"
#include "mpm/render/planar_drawer.h"
#include "mpm/render/planar_geometry.h"

namespace mpm::python {
namespace {

/// What to draw: one pose, or a path (its start solid, its end faded, the end effector's
/// trace), and an xy goal.
struct Request {
  std::vector<std::vector<double>> path;
  std::optional<render::GoalMarker> goal;
};

Request requestOf(PyScene& self, const py::object& what, const py::object& goal_xy,
                  const py::object& goal_tolerance) {
  Request r;
  py::object q = what;
  const py::module_ mpm = py::module_::import("mpm");
  if (py::isinstance(what, mpm.attr("Plan"))) {
    q = what.attr("path");
    const py::dict request = what.attr("request");
    if (goal_xy.is_none() && request.contains("goal_xy")) {
      const auto xy = request["goal_xy"].cast<std::vector<double>>();
      r.goal = render::GoalMarker{{xy[0], xy[1]}, request["goal_tolerance"].cast<double>()};
    }
    if (py::len(q) == 0) {  // an unsolved plan: its task
      const double step = 2.0 * M_PI / request["units"].cast<double>();
      std::vector<double> start;
      for (const auto& u : request["start_units"]) start.push_back(u.cast<int>() * step);
      r.path.push_back(start);
      if (request.contains("goal_units")) {
        std::vector<double> goal;
        for (const auto& u : request["goal_units"]) goal.push_back(u.cast<int>() * step);
        r.path.push_back(goal);
      }
      q = py::none();
    }
  }
  const std::vector<JointRange> joints = self.scene().jointRanges();
  if (q.is_none() && r.path.empty()) {
    r.path.emplace_back(self.scene().dof(), 0.0);
  } else if (!q.is_none()) {
    const Configurations c = configurations(q, self.scene().dof(), "q");
    for (std::size_t i = 0; i < c.count; ++i) {
      if (const std::string p = configurationProblem(c, i, joints); !p.empty()) {
        throw py::value_error("q: " + p);
      }
      r.path.emplace_back(c.row(i), c.row(i) + c.dof);
    }
    if (r.path.empty()) throw py::value_error("q: no configuration to draw");
  }
  if (!goal_xy.is_none()) {
    const EndEffectorGoal g = goalXyArg(goal_xy, goal_tolerance);
    r.goal = render::GoalMarker{{g.x, g.y}, g.tolerance};
  }
  return r;
}

py::array_t<std::uint8_t> renderPicture(PyScene& self, const py::object& what, int width,
                                        int height, const std::string& renderer_name,
                                        const py::object& goal_xy,
                                        const py::object& goal_tolerance) {
  integerIn("width", width, 16, 4096);
  integerIn("height", height, 16, 4096);
  if (renderer_name != "auto" && renderer_name != "mujoco" && renderer_name != "2d") {
    throw py::value_error("renderer: expected auto, mujoco or 2d, got '" + renderer_name + "'");
  }
  const Request request = requestOf(self, what, goal_xy, goal_tolerance);
  render::Image image;
  {
    py::gil_scoped_release release;
    render::Picture picture;
    picture.goal = request.goal;
    if (request.path.size() > 1) {
      picture.poses.push_back({request.path.back(), render::style::kFadedOpacity});
      mujoco::CollisionChecker checker(self.ptr());
      for (const auto& q : request.path) {
        const auto p = checker.endEffector(q.data());
        picture.trace.push_back(p);
      }
    }
    picture.poses.push_back({request.path.front(), 1.0});
    const render::PlanarGeometry geometry(self.ptr());
    render::Bounds bounds = geometry.bounds();
    if (picture.goal) bounds.add(picture.goal->xy(), picture.goal->radius);
    const render::View view = render::fitView(bounds, width, height);
    std::unique_ptr<render::PictureRenderer> renderer;
    if (renderer_name != "2d") {
      std::string why;
      renderer = render::MujocoRenderer::create(self.ptr(), view, &why);
      if (!renderer && renderer_name == "mujoco") {
        throw std::runtime_error("renderer 'mujoco': no OpenGL context: " + why);
      }
    }
    if (!renderer) renderer = std::make_unique<render::PlanarRenderer>(self.ptr(), view);
    image = renderer->render(picture);
  }
  py::array_t<std::uint8_t> out({image.height(), image.width(), 3});
  std::copy(image.bytes().begin(), image.bytes().end(), out.mutable_data());
  return out;
}

}  // namespace

void defineRender(py::module_& m) {
  m.def("render", &renderPicture, py::arg("scene"), py::arg("q") = py::none(), py::kw_only(),
        py::arg("width") = 640, py::arg("height") = 640, py::arg("renderer") = "auto",
        py::arg("goal_xy") = py::none(), py::arg("goal_tolerance") = py::none(),
        R"doc(A picture of `scene` seen from above, as an H x W x 3 uint8 array (RGB, rows top
to bottom), drawn as `mpm render` draws a PNG.

q: one configuration (radians), or an M x dof path (its start solid, its end faded, the
end effector's trace), or an mpm.Plan (its path, or its task when unsolved, and its xy
goal); None: all joints at 0. goal_xy / goal_tolerance mark an xy goal. renderer:
'auto' (MuJoCo's offscreen renderer, else the 2D drawing), 'mujoco' or '2d'.)doc");
}

}  // namespace mpm::python
