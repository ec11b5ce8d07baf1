// `mpm cspace` end to end on a hand-made scene: known colliding and free configurations in
// their colours, and the Table 1 share equal to a direct count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mpm/mujoco/collision_checker.h"
#include "mpm/render/bitmap_font.h"
#include "mpm/render/cspace.h"
#include "mpm/render/cspace_figure.h"
#include "mpm/render/png_codec.h"
#include "run_command.h"
#include "yaw_pitch_arm.h"

namespace mpm::test {
namespace {

// Two unit links; a ball on the stretched arm's line at (1.5, 0): q = (0, 0) collides,
// q = (pi/2, 0) does not.
const char kObstacles[] = "<geom name=\"ball\" type=\"sphere\" size=\"0.2\" pos=\"1.5 0 0\"/>";

// The figure's cells start after its margins.
constexpr int kLeft = render::cspace_style::kMarginLeft;
constexpr int kTop = render::cspace_style::kMarginTop;

// Pixels in [x0, x1) x [y0, y1) of the labels' ink.
int inkIn(const render::Image& image, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) n += image.at(x, y) == render::cspace_style::kInk;
  }
  return n;
}

class CspaceCommand : public SceneFileTest {
 protected:
  CspaceCommand() : SceneFileTest(kObstacles) {}
};

TEST_F(CspaceCommand, KnownConfigurationsInTheirColours) {
  const std::string png = file("cs.png");
  const auto r = runMpm("cspace --scene " + scene_ + " --units 16 --cell 3 --out " + png);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("joint 1 across [-2 pi, 2 pi), joint 2 down [-3.142, 3.142]"),
            std::string::npos)
      << r.out;
  const render::Image image = render::decodePng(slurp(png), png);
  ASSERT_GE(image.width(), kLeft + 2 * 16 * 3 + render::cspace_style::kMarginRight);
  ASSERT_EQ(image.height(), kTop + 17 * 3 + render::cspace_style::kMarginBottom);
  // Cell (a, d): joint 1 from -16 (-2 pi) across, joint 2 from -8 (-pi) down.
  auto cell = [&](int a, int d) {
    return image.at(kLeft + (a + 16) * 3 + 1, kTop + (d + 8) * 3 + 1);
  };
  EXPECT_EQ(cell(0, 0), render::cspace_style::kColliding);
  EXPECT_EQ(cell(-16, 0), render::cspace_style::kColliding);  // the same, a period back
  EXPECT_EQ(cell(4, 0), render::cspace_style::kFree);
  EXPECT_EQ(cell(-12, 0), render::cspace_style::kFree);
  EXPECT_EQ(cell(0, 8), render::cspace_style::kFree);  // folded back over link 1
  // Every colliding cell is counted.
  std::size_t dark = 0;
  for (int a = -8; a < 8; ++a) {
    for (int d = -8; d <= 8; ++d) dark += cell(a, d) == render::cspace_style::kColliding;
  }
  EXPECT_NE(r.out.find(std::to_string(dark) + " of 272 configurations collide"), std::string::npos)
      << r.out;
}

TEST_F(CspaceCommand, TableOneShareIsTheDirectCount) {
  // The paper's .scen format at 256 units a turn: start, goal, cost.
  const std::string scen = file("tasks.scen");
  std::ofstream(scen) << "2\n"
                         "64 0 -64 0 0\n"      // half a turn: the positive way, round the back
                         "32 0 -32 0 0\n"      // through the ball
                         "64 0 64 64 0\n"      // joint 2 only, far from the ball
                         "0 64 0 100 0\n"      // link 2 up and away
                         "-10 0 10 0 0\n"      // through the ball
                         "-120 30 100 -20 0";  // the short way across pi
  const std::string png = file("tasks.png");
  const auto r = runMpm("cspace --scene " + scene_ + " --tasks " + scen + " --out " + png);
  ASSERT_EQ(r.exit_code, 0) << r.err;

  // The direct count: every configuration an elementary solution passes at 8 checks a step.
  mujoco::CollisionChecker checker(mujoco::Scene::load(mujoco::SceneSource::fromFile(scene_)));
  const double delta = 2.0 * M_PI / 256;
  const int tasks[6][4] = {{64, 0, -64, 0}, {32, 0, -32, 0}, {64, 0, 64, 64},
                           {0, 64, 0, 100}, {-10, 0, 10, 0}, {-120, 30, 100, -20}};
  int colliding = 0;
  for (const auto& t : tasks) {
    int turn = ((t[2] - t[0]) % 256 + 256) % 256;  // joint 1: the short way, + at a tie
    if (turn > 128) turn -= 256;
    bool hit = false;
    for (int k = 0; k <= 8 * std::abs(turn) && !hit; ++k) {
      const double q[2] = {t[0] * delta + (turn < 0 ? -1 : 1) * k * delta / 8, t[1] * delta};
      hit = checker.isColliding(q);
    }
    for (int k = 0; k <= 8 * std::abs(t[3] - t[1]) && !hit; ++k) {
      const double q[2] = {t[2] * delta, t[1] * delta + (t[3] < t[1] ? -1 : 1) * k * delta / 8};
      hit = checker.isColliding(q);
    }
    colliding += hit;
  }
  EXPECT_EQ(colliding, 2);  // the two through the ball
  const std::size_t at = r.out.find("elementary solutions: ");
  ASSERT_NE(at, std::string::npos) << r.out;
  int reported = -1, total = -1;
  char share[16] = "";
  ASSERT_EQ(std::sscanf(r.out.c_str() + at,
                        "elementary solutions: %d of %d cfg tasks collide (%15[0-9.] %%) at 8 "
                        "checks per step",
                        &reported, &total, share),
            3)
      << r.out;
  EXPECT_EQ(reported, colliding);
  EXPECT_EQ(total, 6);
  EXPECT_STREQ(share, "33.3");

  // The colliding solutions are drawn orange, the free ones green.
  const render::Image image = render::decodePng(slurp(png), png);
  auto cell = [&](int a, int d) { return image.at(kLeft + (a + 256) * 2, kTop + (d + 128) * 2); };
  EXPECT_EQ(cell(0, 0), render::cspace_style::kElementaryColliding);
  EXPECT_EQ(cell(-128, 0), render::cspace_style::kElementaryFree);
  EXPECT_EQ(cell(64, 32), render::cspace_style::kElementaryFree);
}

TEST_F(CspaceCommand, PlansAreDrawnAndCheckedAgainstTheLattice) {
  const std::string plan = file("plan.json");
  ASSERT_EQ(runMpm("plan --scene " + scene_ +
                   " --units 16 --start 1.5707963267948966,0 "
                   "--goal -1.5707963267948966,0 --path-out " +
                   plan)
                .exit_code,
            0);
  const std::string png = file("plan.png");
  auto r = runMpm("cspace --scene " + scene_ + " --units 16 --path " + plan + " --out " + png);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("plans: 1 of 1 drawn"), std::string::npos) << r.out;
  const render::Image image = render::decodePng(slurp(png), png);
  EXPECT_EQ(image.at(kLeft + (4 + 16) * 2, kTop + (0 + 8) * 2),
            render::cspace_style::kPlan);  // the start
  r = runMpm("cspace --scene " + scene_ + " --units 32 --path " + plan + " --out " + png);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("was planned at 16 units per turn, the picture is at 32"), std::string::npos)
      << r.err;
}

TEST_F(CspaceCommand, AxesHaveTicksNamesAndATitle) {
  const std::string png = file("axes.png");
  const auto r = runMpm("cspace --scene " + scene_ + " --units 64 --cell 3 --out " + png);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("the cells from pixel (" + std::to_string(kLeft) + ", " +
                       std::to_string(kTop) + ")"),
            std::string::npos)
      << r.out;
  const render::Image image = render::decodePng(slurp(png), png);
  const int gw = 2 * 64 * 3, gh = 65 * 3;  // joint 1 wraps: two periods; joint 2 [-pi, pi]
  const int bottom = kTop + gh + 1;        // the frame's lower edge
  // A frame round the cells.
  EXPECT_EQ(image.at(kLeft - 1, kTop + gh / 2), render::cspace_style::kInk);
  EXPECT_EQ(image.at(kLeft + gw / 2, kTop - 1), render::cspace_style::kInk);
  // Joint 1's ticks every pi/2 (16 lattice values, 48 pixels), -2 pi to 3 pi/2, each a
  // label under it; nothing between two ticks right under the frame.
  for (int k = -4; k <= 3; ++k) {
    const int x = kLeft + (16 * k + 64) * 3 + 1;
    EXPECT_EQ(image.at(x, bottom + 1), render::cspace_style::kInk) << k;
    EXPECT_GT(inkIn(image, x - 12, bottom + 6, x + 13, bottom + 15), 0) << k;
    EXPECT_EQ(inkIn(image, x + 8, bottom, x + 24, bottom + 4), 0) << k;
  }
  // Joint 2's ticks and labels in the left margin, the names under and beside the cells,
  // the title above.
  EXPECT_GT(inkIn(image, 14, kTop, kLeft - 6, kTop + gh), 0);
  EXPECT_GT(inkIn(image, kLeft, bottom + 16, kLeft + gw, image.height()), 0);
  EXPECT_GT(inkIn(image, 0, kTop, 12, kTop + gh), 0);
  EXPECT_GT(inkIn(image, 0, 0, image.width(), kTop - 2), 0);
  // The cells themselves hold no ink.
  EXPECT_EQ(inkIn(image, kLeft, kTop, kLeft + gw, kTop + gh), 0);
}

// Text drawn alone, to compare with the figure's pixels.
render::Image textAlone(int width, const std::string& text) {
  render::Image image(width, render::font::kGlyphHeight, render::cspace_style::kFree);
  render::font::drawText(image, 0, 0, text, render::cspace_style::kInk);
  return image;
}

bool sameRegion(const render::Image& image, int x, int y, const render::Image& text) {
  for (int v = 0; v < text.height(); ++v) {
    for (int u = 0; u < text.width(); ++u) {
      if (image.at(x + u, y + v) != text.at(u, v)) return false;
    }
  }
  return true;
}

TEST_F(CspaceCommand, ASliceOfALongerArmSaysWhereTheOtherJointsAre) {
  const std::string scene = file("spatial.xml");
  std::ofstream(scene) << yawPitchPitchArm("");
  const std::string png = file("slice.png");
  const auto r = runMpm("cspace --scene " + scene +
                        " --units 64 --joints 2,3 --slice 0.5890486225480862,0,0 --out " + png);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const render::Image image = render::decodePng(slurp(png), png);
  // The title lines, pixel for pixel (6 lattice units of 2 pi / 64 are 0.589 rad).
  const int w = image.width() - 4;
  EXPECT_TRUE(sameRegion(image, 4, 4,
                         textAlone(w, "a 2-joint slice of the 3-joint arm's configuration space")));
  EXPECT_TRUE(
      sameRegion(image, 4, 14, textAlone(w, "other joints held at: joint 1 yaw = 0.589 rad")));
  EXPECT_FALSE(
      sameRegion(image, 4, 14, textAlone(w, "other joints held at: joint 1 yaw = 0.000 rad")));
  // The across axis's name, centred under the cells.
  const std::string name = "joint 2 shoulder (rad)";
  const int gw = (2 * 16 + 1) * 2;  // the shoulder's [-pi/2, pi/2]: 33 values
  const int x = kLeft + (gw - render::font::textWidth(name)) / 2;
  int found = 0;
  for (int row = kTop; row + render::font::kGlyphHeight <= image.height(); ++row) {
    found += sameRegion(image, x, row, textAlone(render::font::textWidth(name), name));
  }
  EXPECT_EQ(found, 1);
}

TEST_F(CspaceCommand, BadInputFailsClearly) {
  constexpr int kAnyFailure = -1;
  const std::string png = file("bad.png");
  struct Case {
    std::string args;
    int code;
    std::string message;
  };
  const Case cases[] = {
      {"--out " + tempPath("x.gif"), 2, "does not end in .png"},
      {"--joints 1,3 --out " + png, 2, "joint numbers run from 1 to 2"},
      {"--joints 2,2 --out " + png, 2, "the two joints must differ"},
      {"--units 15 --out " + png, 2, "--units: 15 is not even"},
      {"--slice 0 --out " + png, 2, "--slice: 1 values given"},
      // Task-file errors take the code main() gives every command's task files.
      {"--tasks " + tempPath("none.json") + " --out " + png, kAnyFailure, "none.json"},
      {"--paths " + tempPath("nodir") + " --out " + png, 1, "is not a directory"},
  };
  for (const Case& c : cases) {
    const auto r = runMpm("cspace --scene " + scene_ + " " + c.args);
    if (c.code == kAnyFailure) {
      EXPECT_NE(r.exit_code, 0) << c.args;
    } else {
      EXPECT_EQ(r.exit_code, c.code) << c.args << "\n" << r.err;
    }
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(std::filesystem::exists(png)) << c.args;
  }
}

}  // namespace
}  // namespace mpm::test
