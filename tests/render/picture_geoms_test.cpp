#include "mpm/render/picture_geoms.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>

#include "mpm/mujoco/collision_checker.h"
#include "mujoco_fixture.h"
#include "yaw_pitch_arm.h"

namespace mpm::render {
namespace {

using mujoco::Scene;
using mujoco::SceneSource;

class PictureGeomsTest : public test::MujocoTest {
 protected:
  void SetUp() override {
    MujocoTest::SetUp();
    scene_ = Scene::load(SceneSource::fromString(test::yawPitchPitchArm("")));
    mjv_defaultScene(&scn_);
    mjv_makeScene(&scene_->model(), &scn_, 200);
  }
  void TearDown() override {
    mjv_freeScene(&scn_);
    MujocoTest::TearDown();
  }
  std::shared_ptr<const Scene> scene_;
  mjvScene scn_;
};

// A plan's states, as `mpm render` turns them into a trace.
const std::vector<std::vector<double>> kPath = {
    {0.0, 0.0, 0.0}, {0.3, -0.2, 0.4}, {0.8, -0.5, 1.1}, {1.2, -0.9, 1.6}, {1.5, -1.2, 2.0}};

TEST_F(PictureGeomsTest, TraceBeadsSitAtTheSitePositionsOfThePlanStates) {
  mujoco::CollisionChecker checker(scene_);
  Picture picture;
  for (const auto& q : kPath) picture.trace.push_back(checker.endEffector(q.data()));
  picture.trace_done = 2;
  MarkerSizes sizes;
  sizes.bead_radius = 0.01;
  const int added = addPictureGeoms(picture, sizes, &scn_);
  const int n = static_cast<int>(kPath.size());
  ASSERT_EQ(added, (n - 1) + n);  // the lines, then the beads
  ASSERT_LE(added, pictureGeomCount(picture));

  // Straight from MuJoCo: the site of the arm at each state.
  const mjModel* m = &scene_->model();
  mjData* d = mj_makeData(m);
  for (int i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < kPath[i].size(); ++j) {
      d->qpos[scene_->joints()[j].qpos_address] = kPath[i][j];
    }
    mj_kinematics(m, d);
    const mjvGeom& bead = scn_.geoms[n - 1 + i];
    EXPECT_EQ(bead.type, mjGEOM_SPHERE);
    EXPECT_EQ(bead.category, mjCAT_DECOR);
    EXPECT_FLOAT_EQ(bead.size[0], 0.01f);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(bead.pos[k], d->site_xpos[3 * scene_->siteId() + k], 1e-6) << i << " " << k;
    }
    // Beads past trace_done are faded.
    const float alpha = i <= 2 ? 1.0f : static_cast<float>(style::kFadedOpacity);
    EXPECT_FLOAT_EQ(bead.rgba[3], alpha) << i;
    if (i + 1 < n) {  // line i starts at state i
      const mjvGeom& line = scn_.geoms[i];
      EXPECT_EQ(line.type, mjGEOM_LINE);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(line.pos[k], bead.pos[k], 1e-6);
    }
  }
  // The trace's points really move in 3D.
  EXPECT_GT(std::abs(picture.trace.front()[2] - picture.trace.back()[2]), 0.1);
  mj_deleteData(d);
}

TEST_F(PictureGeomsTest, LongTracesGetEvenlySpacedBeads) {
  EXPECT_EQ(beadStride(kMaxBeads), 1u);
  EXPECT_EQ(beadStride(kMaxBeads + 1), 2u);
  Picture picture;
  const int n = 2 * static_cast<int>(kMaxBeads) + 5;  // stride 3
  for (int i = 0; i < n; ++i) picture.trace.push_back({0.01 * i, 0.02 * i, 0.3});
  MarkerSizes sizes;
  sizes.bead_radius = 0.01;
  const int added = addPictureGeoms(picture, sizes, &scn_);
  const int beads = added - (n - 1);
  ASSERT_EQ(beads, (n + 2) / 3 + 1);  // points 0, 3, ..., 99 and the last, 100
  ASSERT_LE(added, pictureGeomCount(picture));
  for (int b = 0; b < beads; ++b) {
    const int point = b + 1 < beads ? 3 * b : n - 1;
    const mjvGeom& bead = scn_.geoms[n - 1 + b];
    EXPECT_EQ(bead.type, mjGEOM_SPHERE);
    EXPECT_FLOAT_EQ(bead.pos[0], static_cast<float>(0.01 * point)) << b;
    EXPECT_FLOAT_EQ(bead.pos[1], static_cast<float>(0.02 * point)) << b;
  }
}

TEST_F(PictureGeomsTest, GoalsAreADotAndTheirToleranceRegion) {
  Picture picture;
  picture.goal = GoalMarker{{0.4, -0.3, 0.7}, 0.05, GoalMarker::Shape::kSphere};
  MarkerSizes sizes;
  sizes.goal_dot_radius = 0.01;
  sizes.disc_thickness = 0.002;
  ASSERT_EQ(addPictureGeoms(picture, sizes, &scn_), 2);
  EXPECT_EQ(scn_.geoms[0].type, mjGEOM_SPHERE);
  EXPECT_FLOAT_EQ(scn_.geoms[0].size[0], 0.05f);
  EXPECT_FLOAT_EQ(scn_.geoms[0].rgba[3], static_cast<float>(style::kGoalRegionAlpha));
  EXPECT_EQ(scn_.geoms[1].type, mjGEOM_SPHERE);
  EXPECT_FLOAT_EQ(scn_.geoms[1].size[0], 0.01f);
  for (int k = 0; k < 3; ++k) {
    EXPECT_FLOAT_EQ(scn_.geoms[0].pos[k], static_cast<float>(picture.goal->point[k]));
    EXPECT_FLOAT_EQ(scn_.geoms[1].pos[k], static_cast<float>(picture.goal->point[k]));
  }

  // An xy goal is a flat disc; a cfg goal's point (no tolerance) only the dot.
  scn_.ngeom = 0;
  picture.goal = GoalMarker{{0.4, -0.3, 0.25}, 0.05, GoalMarker::Shape::kDisc};
  ASSERT_EQ(addPictureGeoms(picture, sizes, &scn_), 2);
  EXPECT_EQ(scn_.geoms[0].type, mjGEOM_CYLINDER);
  EXPECT_FLOAT_EQ(scn_.geoms[0].size[2], 0.002f);
  scn_.ngeom = 0;
  picture.goal = GoalMarker{{0.4, -0.3, 0.25}, 0.0, GoalMarker::Shape::kDisc};
  ASSERT_EQ(addPictureGeoms(picture, sizes, &scn_), 1);
  EXPECT_EQ(scn_.geoms[0].type, mjGEOM_SPHERE);
}

TEST_F(PictureGeomsTest, TopViewHasNoBeadsAndAFullSceneTakesWhatFits) {
  Picture picture;
  for (int i = 0; i < 10; ++i) picture.trace.push_back({0.1 * i, 0.0, 0.1});
  EXPECT_EQ(addPictureGeoms(picture, MarkerSizes{}, &scn_), 9);  // lines only
  scn_.ngeom = scn_.maxgeom - 3;
  MarkerSizes sizes;
  sizes.bead_radius = 0.01;
  EXPECT_EQ(addPictureGeoms(picture, sizes, &scn_), 3);
  EXPECT_EQ(scn_.ngeom, scn_.maxgeom);
}

}  // namespace
}  // namespace mpm::render
