#include "mpm/render/camera.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <random>

#include "mjcf.h"
#include "mujoco_fixture.h"
#include "yaw_pitch_arm.h"

namespace mpm::render {
namespace {

using mujoco::Scene;
using mujoco::SceneSource;

const char kMap[] =
    "<geom name=\"floor\" type=\"plane\" size=\"5 5 0.1\"/>"
    "<geom name=\"table\" type=\"box\" size=\"0.3 0.4 0.05\" pos=\"0.9 -0.2 0.3\"/>"
    "<geom name=\"far_ball\" type=\"sphere\" size=\"0.1\" pos=\"-1.5 1 0.8\"/>";

std::shared_ptr<const Scene> spatialScene() {
  return Scene::load(SceneSource::fromString(test::yawPitchPitchArm(kMap)));
}

double dot(const Point3& a, const Point3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

class CameraTest : public test::MujocoTest {};

TEST_F(CameraTest, PoseIsMujocoFreeCamera) {
  const auto scene = spatialScene();
  const mjModel* m = &scene->model();
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  mjvScene scn;
  mjv_defaultScene(&scn);
  mjv_makeScene(m, &scn, 100);
  mjvOption option;
  mjv_defaultOption(&option);
  for (const Camera c : {Camera{135.0, -30.0, 2.5, {0.1, 0.2, 0.3}}, Camera{-20.0, 60.0, 0.7, {}},
                         Camera{400.0, -90.0, 3.0, {1, -1, 0}}}) {
    mjvCamera cam;
    mjv_defaultCamera(&cam);
    cam.type = mjCAMERA_FREE;
    cam.azimuth = c.azimuth;
    cam.elevation = c.elevation;
    cam.distance = c.distance;
    for (int i = 0; i < 3; ++i) cam.lookat[i] = c.lookat[i];
    mjv_updateScene(m, d, &option, nullptr, &cam, mjCAT_ALL, &scn);
    const CameraPose p = poseOf(c);
    for (int i = 0; i < 3; ++i) {
      // MuJoCo's two eyes sit either side of the head, which is where poseOf puts the camera.
      EXPECT_NEAR(0.5 * (scn.camera[0].pos[i] + scn.camera[1].pos[i]), p.position[i], 1e-5);
      EXPECT_NEAR(scn.camera[0].forward[i], p.forward[i], 1e-6);
      EXPECT_NEAR(scn.camera[0].up[i], p.up[i], 1e-6);
    }
  }
  mjv_freeScene(&scn);
  mj_deleteData(d);
}

// Every shown geom's bounding sphere, in every sampled configuration, lies inside the
// default camera's frustum, computed here from the pose and the field of view alone.
void expectFramed(const std::shared_ptr<const Scene>& scene, double aspect) {
  const mjModel* m = &scene->model();
  const double fovy = m->vis.global.fovy;
  const Camera camera = frameSphere(sceneSphere(*scene), fovy, aspect);
  const CameraPose p = poseOf(camera);
  const Point3 right = {p.forward[1] * p.up[2] - p.forward[2] * p.up[1],
                        p.forward[2] * p.up[0] - p.forward[0] * p.up[2],
                        p.forward[0] * p.up[1] - p.forward[1] * p.up[0]};
  const double half_v = 0.5 * fovy * M_PI / 180.0;
  const double half_h = std::atan(aspect * std::tan(half_v));
  mjData* d = mj_makeData(m);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  int checked = 0;
  for (int sample = 0; sample < 50; ++sample) {
    mj_resetData(m, d);
    for (const auto& j : scene->joints()) {
      const double a = angle(rng);
      d->qpos[j.qpos_address] = j.wraps ? a : std::clamp(a, j.lower, j.upper);
    }
    if (sample == 0) mj_resetData(m, d);  // the reference configuration too
    mj_kinematics(m, d);
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_type[g] == mjGEOM_PLANE) continue;
      const Point3 c = {d->geom_xpos[3 * g] - p.position[0],
                        d->geom_xpos[3 * g + 1] - p.position[1],
                        d->geom_xpos[3 * g + 2] - p.position[2]};
      const double x = dot(c, right), y = dot(c, p.up), z = dot(c, p.forward);
      const double r = m->geom_rbound[g];
      // Distances to the four side planes, positive inside.
      EXPECT_GE(z * std::sin(half_v) - y * std::cos(half_v), r) << "geom " << g;
      EXPECT_GE(z * std::sin(half_v) + y * std::cos(half_v), r) << "geom " << g;
      EXPECT_GE(z * std::sin(half_h) - x * std::cos(half_h), r) << "geom " << g;
      EXPECT_GE(z * std::sin(half_h) + x * std::cos(half_h), r) << "geom " << g;
      EXPECT_GT(z - r, 0.0) << "geom " << g;
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
  mj_deleteData(d);
}

TEST_F(CameraTest, DefaultFrustumHoldsEveryGeomOfASpatialArm) {
  expectFramed(spatialScene(), 1.0);
  expectFramed(spatialScene(), 16.0 / 9.0);
  expectFramed(spatialScene(), 0.5);
}

TEST_F(CameraTest, DefaultFrustumHoldsEveryGeomOfAPlanarArm) {
  const std::string obstacles =
      test::sphere("ball", 2.5, 0.0, 0.3) + test::box("crate", -1, 1.5, 0.2, 0.2);
  expectFramed(Scene::load(SceneSource::fromString(test::planarArm(3, 0.8, obstacles))), 1.5);
}

TEST_F(CameraTest, SceneSphereHoldsTheMapAndTheReach) {
  const auto scene = spatialScene();
  const Sphere s = sceneSphere(*scene);
  // The far ball (centre (-1.5, 1, 0.8), radius 0.1) and the arm at full stretch straight up
  // (the tip at (0, 0, 0.25 + 0.9)) are inside.
  auto inside = [&](Point3 c, double r) {
    const Point3 d = {c[0] - s.centre[0], c[1] - s.centre[1], c[2] - s.centre[2]};
    return std::sqrt(dot(d, d)) + r <= s.radius + 1e-12;
  };
  EXPECT_TRUE(inside({-1.5, 1.0, 0.8}, 0.1));
  EXPECT_TRUE(inside({0.0, 0.0, 1.15}, 0.035));
  EXPECT_TRUE(inside({0.0, 0.0, -0.65}, 0.035));
  // The floor plane does not count: the sphere stays the size of the scene.
  EXPECT_LT(s.radius, 3.0);
}

// Two links turning about `axis`, written in a body frame turned by `euler` (degrees).
std::shared_ptr<const Scene> twoLinks(const std::string& euler, const std::string& axis) {
  const std::string joint = "<joint type=\"hinge\" axis=\"" + axis + "\" limited=\"false\"/>";
  const std::string link = "<geom type=\"capsule\" size=\"0.05\" fromto=\"0 0 0 0 0 1\"/>";
  return Scene::load(SceneSource::fromString(
      "<mujoco><compiler angle=\"degree\"/><worldbody><body pos=\"0 0 0.1\" euler=\"" + euler +
      "\">" + joint + link + "<body pos=\"0 0 1\">" + joint + link +
      "<site name=\"ee\" pos=\"0 0 1\"/></body></body></worldbody></mujoco>"));
}

TEST_F(CameraTest, PlanarArmsAreTold) {
  EXPECT_FALSE(isPlanarArm(*spatialScene()));
  EXPECT_TRUE(isPlanarArm(*Scene::load(SceneSource::fromString(test::planarArm(2, 1.0, "")))));
  // Axes along world z written in turned frames (as robots/arm2_cylinder_rotated.xml does):
  // planar; an arm in a vertical plane: not.
  EXPECT_TRUE(isPlanarArm(*twoLinks("0 90 0", "-1 0 0")));
  EXPECT_FALSE(isPlanarArm(*twoLinks("0 0 0", "1 0 0")));
}

TEST_F(CameraTest, BadCamerasAreRefusedByName) {
  struct Case {
    Camera camera;
    std::string message;
  };
  const double nan = std::nan("");
  const Case cases[] = {
      {{nan, -30, 1, {}}, "camera azimuth: nan is not a finite number"},
      {{0, 91, 1, {}}, "camera elevation: 91 is outside [-90, 90]"},
      {{0, nan, 1, {}}, "camera elevation: nan is outside [-90, 90]"},
      {{0, 0, 0, {}}, "camera distance: 0 is not a finite number > 0"},
      {{0, 0, -2, {}}, "camera distance: -2 is not a finite number > 0"},
      {{0, 0, 1, {0, nan, 0}}, "camera lookat: nan is not a finite number"},
  };
  for (const Case& c : cases) {
    try {
      requireValid(c.camera);
      ADD_FAILURE() << "accepted: " << c.message;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), c.message);
    }
  }
  EXPECT_NO_THROW(requireValid(Camera{}));
  EXPECT_THROW(frameSphere({}, 0.0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace mpm::render
