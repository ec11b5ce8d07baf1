// Checks the spatial arms, the 3D maps and their scenes under scenes/ against the
// conventions in scenes/README.md ("Spatial arms and 3D maps"), with MuJoCo alone. The
// kinematics are checked against the makers' DH tables in tests/mujoco/spatial_arm_test.cpp.

#include <cmath>
#include <iterator>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "scene_files.h"

namespace {

using namespace mpm::scene_files;

constexpr double kTol = 1e-9;
constexpr double kBaseClearance = 0.3;
constexpr int kLinkContype = 1, kFirstLinkConaffinity = 1, kLinkConaffinity = 3;
constexpr int kBaseContype = 2, kBaseConaffinity = 0;

std::vector<double> homeOf(const mjModel* m) {
  const int key = mj_name2id(m, mjOBJ_KEY, "home");
  if (key < 0) {
    ADD_FAILURE() << "no keyframe 'home'";
    return std::vector<double>(m->nq, 0.0);
  }
  return std::vector<double>(m->key_qpos + key * m->nq, m->key_qpos + (key + 1) * m->nq);
}

// ---------------------------------------------------------------------------------------
// Robots and scenes: a chain of limited hinges, capsule links, the base, the site.

class SpatialArmFileTest : public MujocoTest, public ::testing::WithParamInterface<SceneFile> {};

TEST_P(SpatialArmFileTest, FollowsTheSpatialArmConventions) {
  ModelPtr m = load(GetParam().path);
  ASSERT_NE(m, nullptr);
  const bool panda = fs::path(GetParam().rel).stem().string().rfind("panda", 0) == 0;
  const int n = panda ? 7 : 6;
  ASSERT_EQ(m->njnt, n);
  ASSERT_EQ(m->nq, n);
  EXPECT_EQ(m->nbody, n + 1) << "one body per joint";
  for (int j = 0; j < n; ++j) {
    SCOPED_TRACE(name(m.get(), mjOBJ_JOINT, j));
    EXPECT_EQ(m->jnt_type[j], mjJNT_HINGE);
    EXPECT_EQ(m->jnt_bodyid[j], j + 1) << "joint j moves body j + 1, a child of body j";
    EXPECT_EQ(m->body_parentid[j + 1], j);
    EXPECT_EQ(m->jnt_limited[j], 1);
    EXPECT_EQ(m->jnt_qposadr[j], j);
    // The hinge is the body's z axis through its origin (the DH convention).
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(m->jnt_axis[3 * j + i], i == 2 ? 1.0 : 0.0, kTol);
      EXPECT_NEAR(m->jnt_pos[3 * j + i], 0.0, kTol);
    }
  }
  const int ee = mj_name2id(m.get(), mjOBJ_SITE, "ee");
  ASSERT_GE(ee, 0);
  EXPECT_EQ(m->site_bodyid[ee], n);

  for (int g = 0; g < m->ngeom; ++g) {
    const std::string geom = name(m.get(), mjOBJ_GEOM, g);
    SCOPED_TRACE(geom);
    const int body = m->geom_bodyid[g];
    if (body > 0) {
      EXPECT_EQ(m->geom_type[g], mjGEOM_CAPSULE);
      EXPECT_EQ(m->geom_contype[g], kLinkContype);
      EXPECT_EQ(m->geom_conaffinity[g], body == 1 ? kFirstLinkConaffinity : kLinkConaffinity);
    } else if (geom == "base") {
      EXPECT_EQ(m->geom_contype[g], kBaseContype);
      EXPECT_EQ(m->geom_conaffinity[g], kBaseConaffinity);
    } else if (geom.rfind("obstacle_", 0) != 0) {
      EXPECT_EQ(m->geom_contype[g], 0) << "visual only";
      EXPECT_EQ(m->geom_conaffinity[g], 0) << "visual only";
    }
  }

  const std::vector<double> home = homeOf(m.get());
  for (int j = 0; j < n; ++j) {
    EXPECT_GE(home[j], m->jnt_range[2 * j]) << "joint " << j;
    EXPECT_LE(home[j], m->jnt_range[2 * j + 1]) << "joint " << j;
  }
  const Contacts c = contactsAt(m.get(), home);
  EXPECT_EQ(c.count, 0) << "home: " << describe(c);
}

std::vector<SceneFile> spatialRobotsAndScenes() {
  std::vector<SceneFile> out = filesOfKind(Kind::kRobot, true);
  for (const SceneFile& f : filesOfKind(Kind::kScene, true)) out.push_back(f);
  return out;
}

INSTANTIATE_TEST_SUITE_P(SpatialRobotsAndScenes, SpatialArmFileTest,
                         ::testing::ValuesIn(spatialRobotsAndScenes()), testName);

// ---------------------------------------------------------------------------------------
// Robots alone: what the collision filters let through.

class SpatialRobotTest : public MujocoTest, public ::testing::WithParamInterface<SceneFile> {};

// Random configurations within the limits: no pair of the arm's own geoms is in contact in
// nearly all of them (a pair that overlaps at every angle would be a modelling error
// the filters must remove, as Franka's own model removes link5-link7).
TEST_P(SpatialRobotTest, NoPairOfTheArmCollidesAlmostEverywhere) {
  ModelPtr m = load(GetParam().path);
  ASSERT_NE(m, nullptr);
  std::mt19937 rng(3);
  std::map<std::pair<std::string, std::string>, int> hits;
  const int samples = 2000;
  for (int k = 0; k < samples; ++k) {
    std::vector<double> q(m->nq);
    for (int j = 0; j < m->njnt; ++j) {
      q[j] =
          std::uniform_real_distribution<double>(m->jnt_range[2 * j], m->jnt_range[2 * j + 1])(rng);
    }
    for (const auto& pair : contactsAt(m.get(), q).pairs) ++hits[pair];
  }
  for (const auto& [pair, count] : hits) {
    EXPECT_LT(count, samples / 4) << pair.first << " - " << pair.second;
  }
}

INSTANTIATE_TEST_SUITE_P(SpatialRobots, SpatialRobotTest,
                         ::testing::ValuesIn(filesOfKind(Kind::kRobot, true)), testName);

// ---------------------------------------------------------------------------------------
// 3D maps: named axis-aligned boxes in the worldbody, away from the base's axis.

class SpatialMapTest : public MujocoTest, public ::testing::WithParamInterface<SceneFile> {};

TEST_P(SpatialMapTest, HoldsOnlyNamedBoxesAwayFromTheBase) {
  ModelPtr m = load(GetParam().path);
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(std::string(m->names), fs::path(GetParam().rel).stem().string()) << "model name";
  EXPECT_EQ(m->nbody, 1);
  EXPECT_EQ(m->njnt, 0);
  EXPECT_EQ(m->nsite, 0);
  EXPECT_GT(m->ngeom, 0);
  for (int g = 0; g < m->ngeom; ++g) {
    const std::string n = name(m.get(), mjOBJ_GEOM, g);
    SCOPED_TRACE(n);
    EXPECT_EQ(n, "obstacle_" + std::to_string(g));
    EXPECT_EQ(m->geom_type[g], mjGEOM_BOX);
    EXPECT_EQ(m->geom_bodyid[g], 0);
    const double identity[4] = {1, 0, 0, 0};
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(m->geom_quat[4 * g + i], identity[i], kTol);
    EXPECT_NE(m->geom_contype[g], 0);
    EXPECT_NE(m->geom_conaffinity[g], 0);
    const double* p = m->geom_pos + 3 * g;
    const double* s = m->geom_size + 3 * g;
    const double nearest =
        std::hypot(std::max(0.0, std::abs(p[0]) - s[0]), std::max(0.0, std::abs(p[1]) - s[1]));
    EXPECT_GE(nearest, kBaseClearance);
  }
}

INSTANTIATE_TEST_SUITE_P(SpatialMaps, SpatialMapTest,
                         ::testing::ValuesIn(filesOfKind(Kind::kMap, true)), testName);

// Every spatial robot is composed with every 3D map by a scene file.
TEST(SpatialSceneFiles, EveryArmMeetsEveryMap) {
  const auto robots = filesOfKind(Kind::kRobot, true), maps = filesOfKind(Kind::kMap, true);
  EXPECT_EQ(robots.size(), 2u);
  EXPECT_EQ(maps.size(), 4u);
  for (const SceneFile& r : robots) {
    for (const SceneFile& map : maps) {
      const std::string family = fs::path(map.rel).stem().string().substr(4);  // after mbm_
      const fs::path scene =
          scenesDir() / (fs::path(r.rel).stem().string() + "_" + family + ".xml");
      std::ifstream in(scene);
      ASSERT_TRUE(in) << scene;
      const std::string text((std::istreambuf_iterator<char>(in)), {});
      EXPECT_NE(text.find("<include file=\"" + r.rel + "\"/>"), std::string::npos) << scene;
      EXPECT_NE(text.find("<include file=\"" + map.rel + "\"/>"), std::string::npos) << scene;
    }
  }
}

}  // namespace
