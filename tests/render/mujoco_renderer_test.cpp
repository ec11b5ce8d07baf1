#include "mpm/render/mujoco_renderer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mjcf.h"
#include "mpm/render/planar_geometry.h"
#include "mujoco_fixture.h"
#include "yaw_pitch_arm.h"

namespace mpm::render {
namespace {

using mujoco::Scene;
using mujoco::SceneSource;

// Shaded by MuJoCo's lights, a blue obstacle stays blue and the black background black.
std::shared_ptr<const Scene> knownScene() {
  const std::string obstacles =
      "<geom name=\"crate\" type=\"box\" size=\"0.15 0.15 0.3\" pos=\"1.2 0.9 0\" "
      "rgba=\"0.1 0.2 0.9 1\"/>"
      "<geom name=\"ball\" type=\"sphere\" size=\"0.25\" pos=\"-1 -1 0\" rgba=\"0.9 0.1 0.1 1\"/>";
  return Scene::load(SceneSource::fromString(test::planarArm(2, 1.0, obstacles)));
}

Rgb pixelAt(const Image& image, const View& v, Point p) {
  const Point q = v.toPixel(p);
  return image.at(static_cast<int>(q[0]), static_cast<int>(q[1]));
}

class MujocoRendererTest : public test::MujocoTest {
 protected:
  void SetUp() override {
    MujocoTest::SetUp();
    scene_ = knownScene();
    view_ = fitView(PlanarGeometry(scene_).bounds(), 160, 120);
    std::string why;
    renderer_ = MujocoRenderer::create(scene_, view_, &why);
    if (!renderer_) GTEST_SKIP() << "no OpenGL context: " << why;
  }
  std::shared_ptr<const Scene> scene_;
  View view_;
  std::unique_ptr<MujocoRenderer> renderer_;
};

TEST_F(MujocoRendererTest, ObstaclesAppearWhereTheViewPutsThem) {
  Picture picture;
  picture.poses.push_back({{M_PI, 0.0}, 1.0});
  const Image image = renderer_->render(picture);
  EXPECT_EQ(image.width(), 160);
  EXPECT_EQ(image.height(), 120);
  const Rgb crate = pixelAt(image, view_, {1.2, 0.9});
  EXPECT_GT(crate.b, crate.r + 60) << int(crate.r) << " " << int(crate.g) << " " << int(crate.b);
  EXPECT_GT(crate.b, crate.g + 40);
  const Rgb ball = pixelAt(image, view_, {-1.0, -1.0});
  EXPECT_GT(ball.r, ball.b + 60) << int(ball.r) << " " << int(ball.g) << " " << int(ball.b);
  // Just outside the crate's edge (0.15 from its centre) and in free space: background.
  for (Point free : {Point{1.2, 1.12}, Point{1.0, -1.5}}) {
    const Rgb p = pixelAt(image, view_, free);
    EXPECT_LT(std::max({p.r, p.g, p.b}), 40) << free[0] << ", " << free[1];
  }
  // The arm at q = (pi, 0) lies along -x.
  const Rgb arm = pixelAt(image, view_, {-0.5, 0.0});
  EXPECT_GT(std::min({arm.r, arm.g, arm.b}), 40);  // grey, lit only by the headlight
  EXPECT_LT(std::max({arm.r, arm.g, arm.b}) - std::min({arm.r, arm.g, arm.b}), 10);
  EXPECT_NE(renderer_->name().find("mujoco (EGL"), std::string::npos) << renderer_->name();
}

TEST_F(MujocoRendererTest, SamePictureSameBytes) {
  Picture picture;
  picture.poses.push_back({{0.3, 1.0}, style::kFadedOpacity});
  picture.poses.push_back({{0.0, 0.0}, 1.0});
  picture.trace = {{2.0, 0.0}, {1.5, 1.0}, {1.0, 1.5}};
  picture.goal = GoalMarker{{1.0, 1.5}, 0.05};
  const Image a = renderer_->render(picture);
  const Image b = renderer_->render(picture);
  EXPECT_TRUE(a == b);
  std::string why;
  auto other = MujocoRenderer::create(scene_, view_, &why);
  ASSERT_TRUE(other) << why;
  EXPECT_TRUE(other->render(picture) == a);
}

// Where a world point lands in a width x height image through `camera` (pinhole, the
// model's vertical field of view), by the camera's own pose.
Point projectToPixel(const Camera& camera, double fovy, int width, int height, const Point3& p) {
  const CameraPose c = poseOf(camera);
  const Point3 right = {c.forward[1] * c.up[2] - c.forward[2] * c.up[1],
                        c.forward[2] * c.up[0] - c.forward[0] * c.up[2],
                        c.forward[0] * c.up[1] - c.forward[1] * c.up[0]};
  Point3 d;
  for (int i = 0; i < 3; ++i) d[i] = p[i] - c.position[i];
  auto dot = [](const Point3& a, const Point3& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  };
  const double t = std::tan(0.5 * fovy * M_PI / 180.0);
  const double z = dot(d, c.forward);
  const double aspect = static_cast<double>(width) / height;
  return {0.5 * width * (1.0 + dot(d, right) / (z * t * aspect)),
          0.5 * height * (1.0 - dot(d, c.up) / (z * t))};
}

class PerspectiveRendererTest : public test::MujocoTest {};

TEST_F(PerspectiveRendererTest, ThingsAppearWhereTheCameraProjectsThem) {
#if defined(__SANITIZE_ADDRESS__)
  // Under ctest, LeakSanitizer's exit-time tracer dies in this process alone (SIGSEGV
  // reading the main thread's TLS after llvmpipe's EGL context), whatever the test does;
  // run by hand it passes. The other MuJoCo renderer tests cover the code under ASan, and
  // the release build runs this one.
  GTEST_SKIP() << "LeakSanitizer's tracer crashes at this process's exit under ctest";
#endif
  // A red box on the left of the arm, a blue ball on its right, no floor: black around.
  const auto scene = Scene::load(SceneSource::fromString(test::yawPitchPitchArm(
      "<geom name=\"crate\" type=\"box\" size=\"0.12 0.12 0.12\" pos=\"0.3 0.6 0.3\" "
      "rgba=\"0.9 0.1 0.1 1\"/>"
      "<geom name=\"ball\" type=\"sphere\" size=\"0.1\" pos=\"0.4 -0.6 0.3\" "
      "rgba=\"0.1 0.2 0.9 1\"/>")));
  const int width = 200, height = 150;
  const Camera camera = frameSphere(sceneSphere(*scene), fieldOfView(*scene), 200.0 / 150.0);
  std::string why;
  auto renderer = MujocoRenderer::create(scene, camera, width, height, &why);
  if (!renderer) GTEST_SKIP() << "no OpenGL context: " << why;
  Picture picture;
  picture.poses.push_back({{0.0, -0.6, 1.0}, 1.0});
  const Image image = renderer->render(picture);
  ASSERT_EQ(image.width(), width);
  ASSERT_EQ(image.height(), height);
  auto at = [&](const Point3& p) {
    const Point q = projectToPixel(camera, fieldOfView(*scene), width, height, p);
    EXPECT_TRUE(image.contains(static_cast<int>(q[0]), static_cast<int>(q[1])));
    return image.at(static_cast<int>(q[0]), static_cast<int>(q[1]));
  };
  const Rgb crate = at({0.3, 0.6, 0.3});
  EXPECT_GT(crate.r, crate.b + 60) << int(crate.r) << " " << int(crate.g) << " " << int(crate.b);
  const Rgb ball = at({0.4, -0.6, 0.3});
  EXPECT_GT(ball.b, ball.r + 60) << int(ball.r) << " " << int(ball.g) << " " << int(ball.b);
  const Rgb post = at({0.0, 0.0, 0.15});  // the grey post under the arm
  EXPECT_GT(std::min({post.r, post.g, post.b}), 40);
  const Rgb empty = at({-0.6, 0.0, 1.2});  // above and behind the arm: nothing there
  EXPECT_LT(std::max({empty.r, empty.g, empty.b}), 40);

  // The same picture gives the same bytes; another camera another picture.
  EXPECT_TRUE(renderer->render(picture) == image);
  Camera above = camera;
  above.elevation = -89.0;
  auto other = MujocoRenderer::create(scene, above, width, height, &why);
  ASSERT_TRUE(other) << why;
  EXPECT_FALSE(other->render(picture) == image);
  EXPECT_THROW(MujocoRenderer::create(scene, Camera{0, 95, 1, {}}, width, height, &why),
               std::invalid_argument);
}

}  // namespace
}  // namespace mpm::render
