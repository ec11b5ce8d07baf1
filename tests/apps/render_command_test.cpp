// `mpm render` end to end: pixels where the scene says (from above and in perspective), one
// GIF frame per rendered step, the same bytes on every run, the fallback to the 2D drawer,
// and clear errors.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mpm/render/camera.h"
#include "mpm/render/gif_codec.h"
#include "mpm/render/planar_geometry.h"
#include "mpm/render/png_codec.h"
#include "run_command.h"
#include "yaw_pitch_arm.h"

namespace mpm::test {
namespace {

// A 2-link arm of grey capsules (MuJoCo's default colour), a red box and a blue ball.
const char kObstacles[] =
    "<geom name=\"crate\" type=\"box\" size=\"0.15 0.15 0.3\" pos=\"1.2 0.9 0\" rgba=\"1 0 0 1\"/>"
    "<geom name=\"ball\" type=\"sphere\" size=\"0.25\" pos=\"-1 -1 0\" rgba=\"0 0 1 1\"/>";

class RenderCommand : public SceneFileTest {
 protected:
  RenderCommand() : SceneFileTest(kObstacles) {}
  std::string out(const std::string& name) { return file(name); }
  // The view the command uses: the same library functions, so the test knows where the
  // scene's points land.
  render::View view(int w, int h) const {
    render::PlanarGeometry g(mujoco::Scene::load(mujoco::SceneSource::fromFile(scene_)));
    return render::fitView(g.bounds(), w, h);
  }
  // `mpm render` on `scene` where GLVND finds no EGL vendor library, so no context can be
  // made: with the defaults (which must fall back to the 2D drawer) and with `demanding`
  // options that need MuJoCo's renderer (which must fail without writing).
  void expectFallbackWithoutOpenGl(const std::string& scene, const std::string& demanding,
                                   const std::string& fallback_note, const std::string& refusal) {
    setenv("__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent.json", 1);
    const std::string png = out("fallback.png");
    const auto r = runMpm("render --scene " + scene + " --width 64 --height 64 --out " + png);
    const std::string refused_png = out("none.png");
    const auto m = runMpm("render --scene " + scene + " " + demanding + " --out " + refused_png);
    unsetenv("__EGL_VENDOR_LIBRARY_FILENAMES");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("with the 2d renderer (MuJoCo's renderer is unavailable"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find(fallback_note), std::string::npos) << r.out;
    EXPECT_EQ(m.exit_code, 1);
    EXPECT_NE(m.err.find(refusal), std::string::npos) << m.err;
    EXPECT_FALSE(std::filesystem::exists(refused_png));
  }
  static render::Rgb pixelAt(const render::Image& image, const render::View& v, render::Point p) {
    const render::Point q = v.toPixel(p);
    return image.at(static_cast<int>(q[0]), static_cast<int>(q[1]));
  }
};

TEST_F(RenderCommand, TwoDimensionalPngShowsTheObstaclesWhereTheyAre) {
  const std::string png = out("a.png");
  const auto r = runMpm("render --scene " + scene_ + " --renderer 2d --width 300 --height 200 " +
                        "--config 1.5707963267948966,0 --out " + png);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("with the 2d renderer"), std::string::npos) << r.out;
  const render::Image image = render::decodePng(slurp(png), png);
  ASSERT_EQ(image.width(), 300);
  ASSERT_EQ(image.height(), 200);
  const render::View v = view(300, 200);
  EXPECT_EQ(pixelAt(image, v, {1.2, 0.9}), (render::Rgb{255, 0, 0}));
  EXPECT_EQ(pixelAt(image, v, {-1.0, -1.0}), (render::Rgb{0, 0, 255}));
  EXPECT_EQ(pixelAt(image, v, {1.0, -1.0}), (render::Rgb{255, 255, 255}));  // free space
  EXPECT_EQ(pixelAt(image, v, {0.0, 1.5}), (render::Rgb{128, 128, 128}));   // the arm, up
  EXPECT_EQ(pixelAt(image, v, {1.5, 0.0}), (render::Rgb{255, 255, 255}));

  const std::string again = out("b.png");
  ASSERT_EQ(runMpm("render --scene " + scene_ + " --renderer 2d --width 300 --height 200 " +
                   "--config 1.5707963267948966,0 --out " + again)
                .exit_code,
            0);
  EXPECT_EQ(slurp(png), slurp(again));
}

TEST_F(RenderCommand, MujocoPngWhereAnOpenGlContextCanBeMade) {
  const std::string png = out("m.png");
  const auto r = runMpm("render --scene " + scene_ + " --width 240 --height 160 --out " + png);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  if (r.out.find("mujoco") == std::string::npos) GTEST_SKIP() << r.out;
  const render::Image image = render::decodePng(slurp(png), png);
  ASSERT_EQ(image.width(), 240);
  const render::View v = view(240, 160);
  const render::Rgb crate = pixelAt(image, v, {1.2, 0.9});
  EXPECT_GT(crate.r, crate.b + 60);
  const render::Rgb ball = pixelAt(image, v, {-1.0, -1.0});
  EXPECT_GT(ball.b, ball.r + 60);
  const render::Rgb free = pixelAt(image, v, {1.0, -1.0});
  EXPECT_LT(std::max({free.r, free.g, free.b}), 40);  // no floor in this scene: black
  const std::string again = out("m2.png");
  ASSERT_EQ(
      runMpm("render --scene " + scene_ + " --width 240 --height 160 --out " + again).exit_code, 0);
  EXPECT_EQ(slurp(png), slurp(again));  // llvmpipe is deterministic
}

TEST_F(RenderCommand, WithoutOpenGlTheTwoDimensionalDrawerStepsIn) {
  expectFallbackWithoutOpenGl(scene_, "--renderer mujoco", ")",
                              "--renderer mujoco: no OpenGL context");
}

TEST_F(RenderCommand, GifHasOneFramePerRenderedStep) {
  const std::string plan = out("plan.json");
  const auto p = runMpm("plan --scene " + scene_ + " --units 64 --start 0,0 --goal 1.2,0.6 " +
                        "--path-out " + plan);
  ASSERT_EQ(p.exit_code, 0) << p.out << p.err;
  const std::size_t configurations =
      nlohmann::json::parse(slurp(plan))["path"].size();  // moves + 1
  ASSERT_GT(configurations, 8u);
  const std::string gif = out("a.gif");
  auto r = runMpm("render --scene " + scene_ + " --renderer 2d --width 80 --height 80 --path " +
                  plan + " --out " + gif);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(render::decodeGif(slurp(gif), gif).size(), configurations);
  r = runMpm("render --scene " + scene_ + " --renderer 2d --width 80 --height 80 --path " + plan +
             " --frame-step 4 --out " + gif);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Steps 0, 4, 8, ... and the last one.
  const std::size_t moves = configurations - 1;
  EXPECT_EQ(render::decodeGif(slurp(gif), gif).size(), (moves + 3) / 4 + 1);
  EXPECT_NE(r.out.find("one every 4 steps"), std::string::npos) << r.out;
}

TEST_F(RenderCommand, LongPlansAreSubsampledToAHundredFrames) {
  const std::string plan = out("long.json");
  ASSERT_EQ(
      runMpm("plan --scene " + scene_ + " --start 0,0 --goal 3,-2.5 --path-out " + plan).exit_code,
      0);
  const std::size_t moves = nlohmann::json::parse(slurp(plan))["path"].size() - 1;
  ASSERT_GT(moves, 200u);
  const std::string gif = out("long.gif");
  const auto r = runMpm("render --scene " + scene_ + " --renderer 2d --width 32 --height 32 " +
                        "--path " + plan + " --out " + gif);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::size_t k = (moves + 98) / 99;
  EXPECT_EQ(render::decodeGif(slurp(gif), gif).size(), (moves + k - 1) / k + 1);
  EXPECT_LE((moves + k - 1) / k + 1, 100u);
}

TEST_F(RenderCommand, SvgIsTheVectorDrawing) {
  const std::string svg = out("a.svg");
  const auto r = runMpm("render --scene " + scene_ + " --out " + svg);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("2d renderer"), std::string::npos);
  const std::string text = slurp(svg);
  EXPECT_EQ(text.rfind("<?xml", 0), 0u);
  EXPECT_NE(text.find("fill=\"#ff0000\""), std::string::npos);
  EXPECT_NE(text.find("fill=\"#0000ff\""), std::string::npos);
}

TEST_F(RenderCommand, BadInputFailsClearlyWithoutWriting) {
  const std::string png = out("bad.png");
  struct Case {
    std::string args;
    int code;
    std::string message;
  };
  const std::string wrong_joints = out("three.json");
  std::ofstream(wrong_joints) << R"({"status": "solved", "path": [[0, 0, 0]],
    "path_units": [[0, 0, 0]], "request": {"scene": "x", "units": 256,
    "start_units": [0, 0, 0], "goal_units": [0, 0, 0]}})";
  const std::string broken = out("broken.json");
  std::ofstream(broken) << R"({"status": "solved", "path": [[0, "a"]]})";
  const Case cases[] = {
      {"--out " + tempPath("x.jpg"), 2, "does not end in .png, .gif or .svg"},
      {"--config 0,0,0 --out " + png, 2, "--config: 3 values given, the arm has 2 joints"},
      {"--config 0,4 --out " + png, 2, "outside its range"},
      {"--config 0,0 --path p.json --out " + png, 2, "give --config or --path, not both"},
      {"--renderer opengl --out " + png, 2, "--renderer: expected auto, mujoco or 2d"},
      {"--renderer mujoco --out " + tempPath("m.svg"), 2, "--renderer mujoco draws pixels"},
      {"--frame-step 2 --out " + png, 2, "--frame-step applies to .gif output only"},
      {"--width 5 --out " + png, 2, "--width: 5 is outside [16, 4096]"},
      {"--path " + tempPath("missing.json") + " --out " + png, 1, "cannot be read"},
      {"--path " + wrong_joints + " --out " + png, 1, "is for an arm of 3 joints"},
      {"--path " + broken + " --out " + png, 1, "field 'path[0]'"},
      {"--out", 2, "option --out needs a value"},
  };
  for (const Case& c : cases) {
    const auto r = runMpm("render --scene " + scene_ + " " + c.args);
    EXPECT_EQ(r.exit_code, c.code) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(std::filesystem::exists(png)) << c.args;
  }
  const auto r = runMpm("render --scene " + tempPath("nope.xml") + " --out " + png);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
}

// A spatial arm (yaw, shoulder, elbow) with a red box beside it, no floor: black around.
class RenderSpatial : public RenderCommand {
 protected:
  void SetUp() override {
    RenderCommand::SetUp();
    spatial_ = file("spatial.xml");
    std::ofstream(spatial_) << yawPitchPitchArm(
        "<geom name=\"crate\" type=\"box\" size=\"0.1 0.1 0.1\" pos=\"0.2 0.6 0.3\" "
        "rgba=\"1 0 0 1\"/>");
  }
  // The camera the command reports: "perspective: azimuth A elevation E distance D lookat
  // x,y,z".
  static render::Camera reported(const std::string& out) {
    render::Camera c;
    const std::size_t at = out.find("perspective: ");
    EXPECT_NE(at, std::string::npos) << out;
    if (at == std::string::npos) return c;
    EXPECT_EQ(std::sscanf(out.c_str() + at,
                          "perspective: azimuth %lf elevation %lf distance %lf lookat %lf,%lf,%lf",
                          &c.azimuth, &c.elevation, &c.distance, &c.lookat[0], &c.lookat[1],
                          &c.lookat[2]),
              6)
        << out;
    return c;
  }
  // Where a world point lands through `c` in a w x h image, MuJoCo's default 45 degree fovy.
  static render::Point project(const render::Camera& c, int w, int h, const render::Point3& p) {
    const render::CameraPose pose = render::poseOf(c);
    const auto& f = pose.forward;
    const auto& u = pose.up;
    const render::Point3 r = {f[1] * u[2] - f[2] * u[1], f[2] * u[0] - f[0] * u[2],
                              f[0] * u[1] - f[1] * u[0]};
    const render::Point3 d = {p[0] - pose.position[0], p[1] - pose.position[1],
                              p[2] - pose.position[2]};
    auto dot = [](const render::Point3& a, const render::Point3& b) {
      return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    };
    const double t = std::tan(22.5 * M_PI / 180.0), z = dot(d, f);
    return {0.5 * w * (1.0 + dot(d, r) / (z * t * w / h)), 0.5 * h * (1.0 - dot(d, u) / (z * t))};
  }
  static render::Rgb at(const render::Image& image, render::Point p) {
    return image.at(static_cast<int>(p[0]), static_cast<int>(p[1]));
  }
  std::string spatial_;
};

TEST_F(RenderSpatial, SpatialArmsAreSeenInPerspectiveByDefault) {
  const std::string png = out("s.png");
  const auto r = runMpm("render --scene " + spatial_ + " --width 200 --height 160 --out " + png);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  if (r.out.find("mujoco") == std::string::npos) GTEST_SKIP() << r.out;
  const render::Camera c = reported(r.out);
  EXPECT_EQ(c.azimuth, render::Camera::kDefaultAzimuth);
  EXPECT_EQ(c.elevation, render::Camera::kDefaultElevation);
  const render::Image image = render::decodePng(slurp(png), png);
  const render::Rgb crate = at(image, project(c, 200, 160, {0.2, 0.6, 0.3}));
  EXPECT_GT(crate.r, crate.b + 60) << int(crate.r) << " " << int(crate.g) << " " << int(crate.b);
  const render::Rgb arm = at(image, project(c, 200, 160, {0.6, 0.0, 0.25}));  // the arm at q = 0
  EXPECT_GT(std::min({arm.r, arm.g, arm.b}), 40) << int(arm.r) << " " << int(arm.g);
  const render::Rgb empty = at(image, project(c, 200, 160, {-0.5, -0.5, 1.0}));
  EXPECT_LT(std::max({empty.r, empty.g, empty.b}), 40);

  // The camera options move the picture; giving them all back gives the same bytes.
  const std::string top = out("top.png");
  ASSERT_EQ(
      runMpm("render --scene " + spatial_ + " --width 200 --height 160 --view top --out " + top)
          .exit_code,
      0);
  EXPECT_NE(slurp(top), slurp(png));
  const std::string again = out("again.png");
  const auto a = runMpm("render --scene " + spatial_ + " --width 200 --height 160 --azimuth " +
                        std::to_string(c.azimuth) + " --elevation " + std::to_string(c.elevation) +
                        " --distance 2 --lookat 0.2,0.6,0.3 --out " + again);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const render::Camera given = reported(a.out);
  EXPECT_EQ(given.distance, 2.0);
  EXPECT_EQ(given.lookat, (render::Point3{0.2, 0.6, 0.3}));
  // Looked at, the crate is at the centre.
  const render::Image centred = render::decodePng(slurp(again), again);
  const render::Rgb middle = centred.at(100, 80);
  EXPECT_GT(middle.r, middle.b + 60);
}

TEST_F(RenderSpatial, PlanarArmsKeepTheTopViewUnlessAsked) {
  const std::string top = out("planar.png");
  const auto r = runMpm("render --scene " + scene_ + " --width 120 --height 120 --out " + top);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  if (r.out.find("mujoco") == std::string::npos) GTEST_SKIP() << r.out;
  EXPECT_EQ(r.out.find("perspective"), std::string::npos) << r.out;
  const std::string persp = out("planar_p.png");
  const auto p = runMpm("render --scene " + scene_ +
                        " --width 120 --height 120 --view perspective " + "--out " + persp);
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_NE(p.out.find("perspective: azimuth 135 elevation -30"), std::string::npos) << p.out;
  EXPECT_NE(slurp(top), slurp(persp));
}

TEST_F(RenderSpatial, PlanGifInPerspective) {
  const std::string plan = out("plan.json");
  const auto p = runMpm("plan --scene " + spatial_ +
                        " --units 64 --start 0,0,0 --goal 1.5707963267948966,-0.7853981633974483,"
                        "1.5707963267948966 --path-out " +
                        plan);
  ASSERT_EQ(p.exit_code, 0) << p.out << p.err;
  const std::size_t configurations = nlohmann::json::parse(slurp(plan))["path"].size();
  const std::string gif = out("plan.gif");
  const auto r = runMpm("render --scene " + spatial_ + " --width 64 --height 48 --path " + plan +
                        " --out " + gif);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  if (r.out.find("mujoco") == std::string::npos) GTEST_SKIP() << r.out;
  EXPECT_NE(r.out.find("perspective"), std::string::npos) << r.out;
  const auto frames = render::decodeGif(slurp(gif), gif);
  ASSERT_EQ(frames.size(), configurations);
  EXPECT_FALSE(frames.front() == frames.back());  // the arm moved
}

TEST_F(RenderSpatial, WithoutOpenGlTheDefaultFallsBackToTheTopView) {
  expectFallbackWithoutOpenGl(spatial_, "--azimuth 10", "; the top view)",
                              "the perspective view: no OpenGL context");
}

TEST_F(RenderSpatial, BadCameraOptionsAreNamed) {
  const std::string png = out("bad.png");
  struct Case {
    std::string args;
    std::string message;
  };
  const Case cases[] = {
      {"--elevation 95", "--elevation: 95 is outside [-90, 90]"},
      {"--elevation -90.5", "--elevation: -90.5 is outside [-90, 90]"},
      {"--elevation nan", "--elevation: 'nan' is not a finite number"},
      {"--azimuth nan", "--azimuth: 'nan' is not a finite number"},
      {"--distance 0", "--distance: 0 is not > 0"},
      {"--distance -1", "--distance: -1 is outside"},
      {"--distance inf", "--distance: 'inf' is not a finite number"},
      {"--lookat 1,2", "--lookat: '1,2' is not three numbers x,y,z"},
      {"--lookat 1,nan,2", "--lookat"},
      {"--view side", "--view: expected top or perspective, got 'side'"},
      {"--view top --azimuth 30", "--azimuth sets the perspective camera: not with --view top"},
      {"--renderer 2d --elevation -10", "the perspective view needs MuJoCo's renderer"},
  };
  for (const Case& c : cases) {
    const auto r = runMpm("render --scene " + spatial_ + " " + c.args + " --out " + png);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(std::filesystem::exists(png)) << c.args;
  }
  const auto svg =
      runMpm("render --scene " + spatial_ + " --view perspective --out " + out("p.svg"));
  EXPECT_EQ(svg.exit_code, 2);
  EXPECT_NE(svg.err.find("the 2d drawer and .svg show the top view"), std::string::npos) << svg.err;
}

}  // namespace
}  // namespace mpm::test
