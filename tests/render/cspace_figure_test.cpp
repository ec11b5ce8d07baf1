#include "mpm/render/cspace_figure.h"

#include <gtest/gtest.h>

#include "mjcf.h"
#include "mpm/mujoco/collision_checker.h"
#include "mpm/render/bitmap_font.h"
#include "mujoco_fixture.h"

namespace mpm::render {
namespace {

class CspaceFigureTest : public test::MujocoTest {
 protected:
  void SetUp() override {
    MujocoTest::SetUp();
    scene_ = mujoco::Scene::load(mujoco::SceneSource::fromString(test::planarArm(2, 1.0, "")));
  }
  std::shared_ptr<const mujoco::Scene> scene_;
};

TEST_F(CspaceFigureTest, TicksEveryHalfPiThinnedWhenCellsAreSmall) {
  const Lattice lattice(64, scene_->jointRanges());
  mujoco::CollisionChecker checker(scene_);
  const CspaceSlice slice(lattice, checker, {0, 0}, 0, 1);
  // Joint 1 wraps: [-2 pi, 2 pi) is lattice values [-64, 64); pi/2 is 16 values.
  auto ticks = cspaceTicks(slice, 0, 2, 30);
  ASSERT_EQ(ticks.size(), 8u);
  EXPECT_EQ(ticks[0].label, std::string("-2") + font::kPi);
  EXPECT_EQ(ticks[0].offset, 1);  // the middle of the first cell
  EXPECT_EQ(ticks[1].label, std::string("-3") + font::kPi + "/2");
  EXPECT_EQ(ticks[2].label, std::string("-") + font::kPi);
  EXPECT_EQ(ticks[4].label, "0");
  EXPECT_EQ(ticks[4].offset, 64 * 2 + 1);
  EXPECT_EQ(ticks[5].label, std::string(font::kPi) + "/2");
  EXPECT_EQ(ticks[7].label, std::string("3") + font::kPi + "/2");
  EXPECT_DOUBLE_EQ(ticks[7].radians, 1.5 * M_PI);
  // 32 pixels between ticks do not leave 40 for a label: every second one.
  ticks = cspaceTicks(slice, 0, 2, 40);
  ASSERT_EQ(ticks.size(), 4u);
  EXPECT_EQ(ticks[1].label, std::string("-") + font::kPi);
  // Joint 2 is limited to [-pi, pi]: values [-32, 32], five ticks.
  ticks = cspaceTicks(slice, 1, 1, 10);
  ASSERT_EQ(ticks.size(), 5u);
  EXPECT_EQ(ticks.back().label, font::kPi);
  EXPECT_EQ(ticks.back().offset, 64);
}

TEST_F(CspaceFigureTest, AShortRangeIsLabelledAtItsEnds) {
  const auto scene = mujoco::Scene::load(mujoco::SceneSource::fromString(
      "<mujoco><compiler angle=\"degree\"/><worldbody><body>"
      "<joint name=\"a\" type=\"hinge\" axis=\"0 0 1\" limited=\"true\" range=\"-40 40\"/>"
      "<geom type=\"capsule\" size=\"0.05\" fromto=\"0 0 0 1 0 0\"/><body pos=\"1 0 0\">"
      "<joint name=\"b\" type=\"hinge\" axis=\"0 0 1\" limited=\"true\" range=\"-40 40\"/>"
      "<geom type=\"capsule\" size=\"0.05\" fromto=\"0 0 0 1 0 0\"/><site name=\"ee\" pos=\"1 0 "
      "0\"/>"
      "</body></body></worldbody></mujoco>"));
  const Lattice lattice(64, scene->jointRanges());
  mujoco::CollisionChecker checker(scene);
  const CspaceSlice slice(lattice, checker, {0, 0}, 0, 1);
  const auto ticks = cspaceTicks(slice, 0, 3, 10);
  ASSERT_EQ(ticks.size(), 2u);         // only 0 is a multiple of pi/2 in [-40, 40] degrees
  EXPECT_EQ(ticks[0].label, "-0.69");  // 7 lattice values of 2 pi / 64
  EXPECT_EQ(ticks[1].label, "0.69");
  EXPECT_EQ(ticks[1].offset, 14 * 3 + 1);

  const Image figure = drawCspaceFigure(slice, {}, 3, {{"title"}, "a", "b"});
  EXPECT_EQ(figure.height(), cspace_style::kMarginTop + 15 * 3 + cspace_style::kMarginBottom);
  EXPECT_EQ(figure.at(cspace_style::kMarginLeft, cspace_style::kMarginTop),
            drawCspace(slice, {}, 3).at(0, 0));
  EXPECT_THROW(drawCspaceFigure(slice, {}, 3, {{"1", "2", "3"}, "a", "b"}), std::invalid_argument);
}

}  // namespace
}  // namespace mpm::render
