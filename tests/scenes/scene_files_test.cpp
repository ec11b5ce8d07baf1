// Checks the MJCF files shipped under scenes/ against the conventions in scenes/README.md.
//
// Every .xml under scenes/ is found with std::filesystem when the test binary starts, so a
// new file is covered without editing this test. Files are classified by folder: robots/
// holds standalone arms, maps/ holds obstacle-only maps, and top-level files are combined
// scenes (a robot and a map joined with <include>). The expected values are worked out by
// hand in the comments, not read back from the generator, so the test is an independent
// check of scripts/generate_maps.py. These are the planar arms' and maps' conventions; the
// spatial ones (ur5e, panda, mbm_*) have theirs in spatial_scene_files_test.cpp.

#include <cmath>
#include <optional>
#include <regex>

#include "scene_files.h"

namespace {

using namespace mpm::scene_files;

constexpr double kPi = 3.14159265358979323846;
constexpr double kTol = 1e-9;
constexpr double kReach = 2.0;
constexpr double kLinkRadius = 0.05;
constexpr double kArmPlaneZ = 0.1;
constexpr double kBaseClearance = 0.3;

double deg(double degrees) { return degrees * kPi / 180.0; }

// Which arm a robot or combined scene holds, from its file name: armN[_cylinder][...].xml,
// and default.xml is the 2-link capsule arm. The "_paper" variants have the link lengths of
// the paper's implementation (3 x 0.66 rather than 3 x 2/3).
struct ArmSpec {
  int links;
  bool cylinder;
  double reach = kReach;
};

std::optional<ArmSpec> armSpecOf(const SceneFile& f) {
  const std::string stem = fs::path(f.rel).stem().string();
  if (stem == "default") return ArmSpec{2, false};
  std::smatch match;
  static const std::regex kArm("^arm([0-9]+)(_cylinder)?(_.*)?$");
  if (!std::regex_match(stem, match, kArm)) return std::nullopt;
  const int n = std::stoi(match[1].str());
  const std::string suffix = "_paper";
  const bool paper = stem.size() > suffix.size() &&
                     stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0;
  return ArmSpec{n, match[2].matched, paper && n == 3 ? 3 * 0.66 : kReach};
}

// ---------------------------------------------------------------------------------------
// Every file loads, without errors or warnings, and every geom has a name.

class LoadsTest : public MujocoTest, public ::testing::WithParamInterface<SceneFile> {};

TEST_P(LoadsTest, LoadsWithoutWarningsAndNamesEveryGeom) {
  ModelPtr m = load(GetParam().path);
  ASSERT_NE(m, nullptr);
  for (int g = 0; g < m->ngeom; ++g) EXPECT_NE(name(m.get(), mjOBJ_GEOM, g), "") << "geom " << g;
}

INSTANTIATE_TEST_SUITE_P(AllSceneFiles, LoadsTest, ::testing::ValuesIn(allSceneFiles()), testName);

// ---------------------------------------------------------------------------------------
// Robots and combined scenes: the arm conventions.

// Checks the chain link1 > ... > linkN; callers stop on a fatal failure, because the
// kinematics checks index the model by these names.
void expectArm(const mjModel* m, const ArmSpec& spec) {
  const int n = spec.links;
  const double length = spec.reach / n;
  ASSERT_EQ(m->njnt, n);
  ASSERT_EQ(m->nq, n);
  ASSERT_EQ(m->nv, n);
  // Positions and axes in world coordinates at q = 0: a robot may write them in rotated
  // body frames (the *_rotated files).
  DataPtr d(mj_makeData(m));
  mj_kinematics(m, d.get());
  int parent = 0;  // the world body
  for (int k = 1; k <= n; ++k) {
    const std::string link = "link" + std::to_string(k);
    SCOPED_TRACE(link);
    const int body = mj_name2id(m, mjOBJ_BODY, link.c_str());
    ASSERT_GE(body, 0);
    EXPECT_EQ(m->body_parentid[body], parent);
    const double expected_pos[3] = {(k - 1) * length, 0.0, kArmPlaneZ};
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(d->xpos[3 * body + i], expected_pos[i], kTol);

    const int joint = mj_name2id(m, mjOBJ_JOINT, ("joint" + std::to_string(k)).c_str());
    ASSERT_GE(joint, 0);
    EXPECT_EQ(joint, k - 1) << "qpos[k-1] must be joint k";
    EXPECT_EQ(m->jnt_type[joint], mjJNT_HINGE);
    EXPECT_EQ(m->jnt_bodyid[joint], body);
    EXPECT_EQ(m->jnt_qposadr[joint], k - 1);
    const double expected_axis[3] = {0, 0, 1};
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(d->xaxis[3 * joint + i], expected_axis[i], kTol);
      EXPECT_NEAR(d->xanchor[3 * joint + i], expected_pos[i], kTol);  // at the body origin
    }
    if (k == 1) {
      EXPECT_EQ(m->jnt_limited[joint], 0) << "joint 1 wraps around";
    } else {
      EXPECT_EQ(m->jnt_limited[joint], 1);
      EXPECT_NEAR(m->jnt_range[2 * joint], -kPi, kTol);
      EXPECT_NEAR(m->jnt_range[2 * joint + 1], kPi, kTol);
    }

    const int geom = mj_name2id(m, mjOBJ_GEOM, (link + "_geom").c_str());
    ASSERT_GE(geom, 0);
    EXPECT_EQ(m->geom_bodyid[geom], body);
    EXPECT_EQ(m->geom_type[geom], spec.cylinder ? mjGEOM_CYLINDER : mjGEOM_CAPSULE);
    EXPECT_NEAR(m->geom_size[3 * geom], kLinkRadius, kTol);
    EXPECT_NEAR(m->geom_size[3 * geom + 1], length / 2, kTol);  // fromto gives half-length
    // The link runs from its joint along world x at q = 0.
    const double center[3] = {expected_pos[0] + length / 2, 0.0, kArmPlaneZ};
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(d->geom_xpos[3 * geom + i], center[i], kTol);
      // The geom's z axis along x (either sense: fromto points it from the end to the start).
      EXPECT_NEAR(std::abs(d->geom_xmat[9 * geom + 3 * i + 2]), i == 0 ? 1.0 : 0.0, kTol);
    }
    EXPECT_NE(m->geom_contype[geom], 0);
    EXPECT_NE(m->geom_conaffinity[geom], 0);
    parent = body;
  }
  EXPECT_EQ(m->nbody, n + 1) << "no bodies besides the links";
  const int ee = mj_name2id(m, mjOBJ_SITE, "ee");
  ASSERT_GE(ee, 0);
  EXPECT_EQ(m->site_bodyid[ee], parent);

  // Only the links and the obstacles may take part in collisions: any other world geom
  // (floor, base marker) must be visual only.
  for (int g = 0; g < m->ngeom; ++g) {
    const std::string n_g = name(m, mjOBJ_GEOM, g);
    if (m->geom_bodyid[g] != 0 || n_g.rfind("obstacle_", 0) == 0) continue;
    EXPECT_EQ(m->geom_contype[g], 0) << n_g;
    EXPECT_EQ(m->geom_conaffinity[g], 0) << n_g;
  }
}

// Site ee at q, after mj_kinematics.
std::array<double, 3> endEffector(const mjModel* m, const std::vector<double>& q) {
  DataPtr d(mj_makeData(m));
  std::copy(q.begin(), q.end(), d->qpos);
  mj_kinematics(m, d.get());
  const int ee = mj_name2id(m, mjOBJ_SITE, "ee");
  return {d->site_xpos[3 * ee], d->site_xpos[3 * ee + 1], d->site_xpos[3 * ee + 2]};
}

void expectArmKinematics(const mjModel* m, int n, double reach) {
  const std::vector<double> zero(n, 0.0);
  const auto tip = endEffector(m, zero);
  // "Reach 2.0" is the distance from the base axis in the arm's plane.
  EXPECT_NEAR(std::hypot(tip[0], tip[1]), reach, kTol);
  EXPECT_NEAR(tip[0], reach, kTol);
  EXPECT_NEAR(tip[1], 0.0, kTol);
  EXPECT_NEAR(tip[2], kArmPlaneZ, kTol);

  // Positive angles turn counter-clockwise seen from +z, the paper's convention.
  std::vector<double> up = zero;
  up[0] = kPi / 2;
  const auto tip_up = endEffector(m, up);
  EXPECT_NEAR(tip_up[0], 0.0, kTol);
  EXPECT_NEAR(tip_up[1], reach, kTol);

  // Joints 2..n are relative: bending the last joint by +90 deg moves the tip to
  // (2 - L, L).
  std::vector<double> bent = zero;
  bent[n - 1] = kPi / 2;
  const auto tip_bent = endEffector(m, bent);
  EXPECT_NEAR(tip_bent[0], reach - reach / n, kTol);
  EXPECT_NEAR(tip_bent[1], reach / n, kTol);
}

class ArmFileTest : public MujocoTest, public ::testing::WithParamInterface<SceneFile> {};

TEST_P(ArmFileTest, FollowsTheArmConventions) {
  const auto spec = armSpecOf(GetParam());
  ASSERT_TRUE(spec) << "robot and scene files are named armN[_cylinder][_map].xml or default.xml";
  ModelPtr m = load(GetParam().path);
  ASSERT_NE(m, nullptr);
  expectArm(m.get(), *spec);
  if (HasFatalFailure()) return;
  expectArmKinematics(m.get(), spec->links, spec->reach);
}

std::vector<SceneFile> robotsAndScenes() {
  std::vector<SceneFile> out = filesOfKind(Kind::kRobot, false);
  for (const SceneFile& f : filesOfKind(Kind::kScene, false)) out.push_back(f);
  return out;
}

INSTANTIATE_TEST_SUITE_P(RobotsAndScenes, ArmFileTest, ::testing::ValuesIn(robotsAndScenes()),
                         testName);

// ---------------------------------------------------------------------------------------
// Robots: collisions of the arm alone and with the first link.

class RobotTest : public MujocoTest, public ::testing::WithParamInterface<SceneFile> {
 protected:
  void SetUp() override {
    const auto spec = armSpecOf(GetParam());
    ASSERT_TRUE(spec);
    spec_ = *spec;
    robot_ = fs::path(GetParam().rel).stem().string();
  }
  ArmSpec spec_{};
  std::string robot_;
};

TEST_P(RobotTest, StraightArmIsFreeOnTheEmptyMap) {
  TempScene scene(robot_, "empty");
  ModelPtr m = load(scene.path());
  ASSERT_NE(m, nullptr);
  const Contacts c = contactsAt(m.get(), std::vector<double>(spec_.links, 0.0));
  EXPECT_EQ(c.count, 0) << describe(c);
}

TEST_P(RobotTest, FirstLinkCollidesWithWorldGeoms) {
  // MuJoCo's parent-child filter must not hide world geoms from link 1 (the world is its
  // parent). A ball of radius 0.1 at (L/2, 0, 0) reaches z = 0.1, the link's axis.
  const double half = spec_.reach / spec_.links / 2;
  TempScene scene(robot_, "empty",
                  "<geom name=\"probe\" type=\"sphere\" size=\"0.1\" pos=\"" +
                      std::to_string(half) + " 0 0\"/>");
  ModelPtr m = load(scene.path());
  ASSERT_NE(m, nullptr);
  const Contacts c = contactsAt(m.get(), std::vector<double>(spec_.links, 0.0));
  EXPECT_EQ(c.pairs, (std::set<std::pair<std::string, std::string>>{{"link1_geom", "probe"}}))
      << describe(c);
}

TEST_P(RobotTest, AdjacentLinksNeverCollideEvenFullyFolded) {
  ModelPtr m = load(GetParam().path);
  ASSERT_NE(m, nullptr);
  const int n = spec_.links;
  // A fold of joint k by +-150 deg, all others straight, leaves every non-adjacent pair
  // apart (the nearest, link k+1 to the end of link k-1, is 2 L sin(15 deg) >= 0.26 for
  // L >= 0.5, beyond the 0.1 of two radii), so any contact would come from the adjacent
  // links k-1, k that overlap around joint k.
  for (int k = 2; k <= n; ++k) {
    for (double fold : {deg(150), deg(-150)}) {
      std::vector<double> q(n, 0.0);
      q[k - 1] = fold;
      const Contacts c = contactsAt(m.get(), q);
      EXPECT_EQ(c.count, 0) << "joint" << k << " = " << fold << ": " << describe(c);
    }
  }
  if (n == 2) {
    // With only two links the fold can go all the way: link 2 lies on link 1.
    for (double fold : {kPi, -kPi, deg(170)}) {
      const Contacts c = contactsAt(m.get(), {0.0, fold});
      EXPECT_EQ(c.count, 0) << "joint2 = " << fold << ": " << describe(c);
    }
  }
}

TEST_P(RobotTest, NonAdjacentLinksCollide) {
  const int n = spec_.links;
  if (n < 3) GTEST_SKIP() << "a 2-link arm has no non-adjacent links";
  ModelPtr m = load(GetParam().path);
  ASSERT_NE(m, nullptr);
  const std::pair<std::string, std::string> link1_link3{"link1_geom", "link3_geom"};

  // Folded onto itself: joint2 = pi lays link 2 back over link 1, joint3 = pi lays link 3
  // forward over link 1 again, from (0, 0) to (L, 0).
  std::vector<double> folded(n, 0.0);
  folded[1] = kPi;
  folded[2] = kPi;
  const Contacts c_folded = contactsAt(m.get(), folded);
  EXPECT_EQ(c_folded.pairs.count(link1_link3), 1u) << describe(c_folded);

  // A clean crossing: joint2 = 150 deg puts joint 3 at L (1 - cos 30 deg, sin 30 deg) =
  // (0.134 L, 0.5 L); joint3 = 120 deg turns link 3 to -90 deg absolute, straight down
  // across link 1 at x = 0.134 L.
  std::vector<double> crossing(n, 0.0);
  crossing[1] = deg(150);
  crossing[2] = deg(120);
  const Contacts c_crossing = contactsAt(m.get(), crossing);
  EXPECT_EQ(c_crossing.pairs.count(link1_link3), 1u) << describe(c_crossing);
}

INSTANTIATE_TEST_SUITE_P(Robots, RobotTest, ::testing::ValuesIn(filesOfKind(Kind::kRobot, false)),
                         testName);

// ---------------------------------------------------------------------------------------
// Maps.

class MapTest : public MujocoTest, public ::testing::WithParamInterface<SceneFile> {};

// Distance in the xy plane from the base axis to the nearest point of a sphere or box.
double nearestPointDistance(const mjModel* m, int g) {
  const double* p = m->geom_pos + 3 * g;
  const double* s = m->geom_size + 3 * g;
  if (m->geom_type[g] == mjGEOM_SPHERE) return std::max(0.0, std::hypot(p[0], p[1]) - s[0]);
  return std::hypot(std::max(0.0, std::abs(p[0]) - s[0]), std::max(0.0, std::abs(p[1]) - s[1]));
}

TEST_P(MapTest, HoldsOnlyNamedPlanarObstaclesAwayFromTheBase) {
  ModelPtr m = load(GetParam().path);
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(std::string(m->names), fs::path(GetParam().rel).stem().string()) << "model name";
  EXPECT_EQ(m->nbody, 1) << "obstacles sit in the worldbody, so they never collide";
  EXPECT_EQ(m->njnt, 0);
  EXPECT_EQ(m->nsite, 0);
  for (int g = 0; g < m->ngeom; ++g) {
    const std::string n = name(m.get(), mjOBJ_GEOM, g);
    SCOPED_TRACE(n);
    EXPECT_EQ(n, "obstacle_" + std::to_string(g));
    EXPECT_TRUE(m->geom_type[g] == mjGEOM_SPHERE || m->geom_type[g] == mjGEOM_BOX);
    EXPECT_EQ(m->geom_bodyid[g], 0);
    EXPECT_NEAR(m->geom_pos[3 * g + 2], 0.0, kTol);
    if (m->geom_type[g] == mjGEOM_BOX) {
      EXPECT_NEAR(m->geom_size[3 * g + 2], 0.3, kTol);
    }
    const double identity[4] = {1, 0, 0, 0};
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(m->geom_quat[4 * g + i], identity[i], kTol);
    EXPECT_NE(m->geom_contype[g], 0);
    EXPECT_NE(m->geom_conaffinity[g], 0);
    EXPECT_GT(nearestPointDistance(m.get(), g), kBaseClearance);
  }
}

INSTANTIATE_TEST_SUITE_P(Maps, MapTest, ::testing::ValuesIn(filesOfKind(Kind::kMap, false)),
                         testName);

struct Obstacle {
  int type;
  double size[3];  // box: half extents; sphere: radius, 0, 0
  double pos[2];
};

// The experiment map table of the paper (docs/PAPER.md), typed in again on purpose.
const std::vector<Obstacle>& paperTable() {
  static const std::vector<Obstacle> table = {
      {mjGEOM_BOX, {0.1, 0.2, 0.3}, {1.5, 0.9}},  {mjGEOM_SPHERE, {0.2, 0, 0}, {0, -1.5}},
      {mjGEOM_SPHERE, {0.4, 0, 0}, {-1.5, 0}},    {mjGEOM_BOX, {0.2, 0.1, 0.3}, {1.5, 0.9}},
      {mjGEOM_BOX, {0.1, 0.2, 0.3}, {1.3, 0.7}},  {mjGEOM_SPHERE, {0.2, 0, 0}, {0, -1.4}},
      {mjGEOM_SPHERE, {0.4, 0, 0}, {-1.4, 0}},    {mjGEOM_BOX, {0.2, 0.1, 0.3}, {1.4, 0.6}},
      {mjGEOM_BOX, {0.1, 0.2, 0.3}, {0.6, -0.6}}, {mjGEOM_SPHERE, {0.2, 0, 0}, {-1, -1}},
      {mjGEOM_SPHERE, {0.4, 0, 0}, {-1.5, 1}},    {mjGEOM_BOX, {0.2, 0.1, 0.3}, {1.5, 0.5}},
      {mjGEOM_BOX, {0.1, 0.2, 0.3}, {1.4, 0.6}},  {mjGEOM_SPHERE, {0.2, 0, 0}, {0.6, -0.6}},
      {mjGEOM_SPHERE, {0.4, 0, 0}, {-1.4, 0}},    {mjGEOM_BOX, {0.2, 0.1, 0.3}, {1.4, 0.6}},
      {mjGEOM_SPHERE, {0.2, 0, 0}, {0, 1.6}},
  };
  return table;
}

class ExperimentMapTest : public MujocoTest {
 protected:
  void expectFirstObstaclesOfTheTable(const char* map, size_t count) {
    ModelPtr m = load(scenesDir() / "maps" / map);
    ASSERT_NE(m, nullptr);
    ASSERT_EQ(static_cast<size_t>(m->ngeom), count);
    for (size_t i = 0; i < count; ++i) {
      SCOPED_TRACE("obstacle_" + std::to_string(i));
      const Obstacle& o = paperTable()[i];
      const int g = static_cast<int>(i);
      EXPECT_EQ(m->geom_type[g], o.type);
      const int sizes = o.type == mjGEOM_BOX ? 3 : 1;
      for (int k = 0; k < sizes; ++k) EXPECT_NEAR(m->geom_size[3 * g + k], o.size[k], kTol);
      EXPECT_NEAR(m->geom_pos[3 * g], o.pos[0], kTol);
      EXPECT_NEAR(m->geom_pos[3 * g + 1], o.pos[1], kTol);
    }
  }
};

TEST_F(ExperimentMapTest, ExperimentIsTheWholeTable) {
  expectFirstObstaclesOfTheTable("experiment.xml", 17);
}

TEST_F(ExperimentMapTest, FirstMapIsTheTableWithoutBall16) {
  expectFirstObstaclesOfTheTable("experiment_first.xml", 16);
}

// ---------------------------------------------------------------------------------------
// Combined scenes on the experiment map: hand-computed configurations.

struct Probe {
  const char* what;
  std::vector<double> q;            // joint1..jointn, radians
  std::set<std::string> obstacles;  // expected obstacles in contact; empty = free
};

struct ExperimentScene {
  const char* file;
  const char* robot;
  std::vector<Probe> probes;
};

// Straight arms (all joints but joint 1 zero) reach 2.0 along angle joint1; their links
// are 0.05 thick. Obstacle centres and sizes are those of the table above.
std::vector<Probe> straightProbes(int n) {
  auto straight = [n](double joint1) {
    std::vector<double> q(n, 0.0);
    q[0] = joint1;
    return q;
  };
  return {
      // Along +x: the nearest obstacles are box 11 (y >= 0.4) and box 8 / ball 13
      // (y <= -0.4).
      {"straight along +x", straight(0), {}},
      // Along -y through the centres of balls 1 (0, -1.5) and 5 (0, -1.4); ball 9 at
      // (-1, -1) is 1.0 away from the line.
      {"straight along -y", straight(-kPi / 2), {"obstacle_1", "obstacle_5"}},
      // Along +y through the centre of ball 16 (0, 1.6); ball 10 at (-1.5, 1) is 1.5 away.
      {"straight along +y", straight(kPi / 2), {"obstacle_16"}},
      // Along -x through balls 2 (-1.5, 0), 6 and 14 (-1.4, 0); ball 10 at (-1.5, 1) is 1.0
      // away, 0.55 more than its radius plus the link's.
      {"straight along -x", straight(kPi), {"obstacle_2", "obstacle_6", "obstacle_14"}},
      // Along -45 deg through the centres of box 8 and ball 13 at (0.6, -0.6); balls 1 and
      // 5 are 1.06 and 0.99 from that line.
      {"straight along -45 deg", straight(-kPi / 4), {"obstacle_8", "obstacle_13"}},
  };
}

std::vector<ExperimentScene> experimentScenes() {
  std::vector<ExperimentScene> scenes = {
      {"default.xml", "arm2", straightProbes(2)},
      {"arm3_experiment.xml", "arm3", straightProbes(3)},
      {"arm4_experiment.xml", "arm4", straightProbes(4)},
  };
  // Bent free configurations. arm2: link 1 up the y axis to (0, 1), link 2 along +x to
  // (1, 1): box 4 (x >= 1.2, y <= 0.9) is 0.22 from the tip, ball 16 0.6 above link 2.
  scenes[0].probes.push_back({"up then right", {kPi / 2, -kPi / 2}, {}});
  // arm3, L = 2/3: up to (0, 2/3), right to (2/3, 2/3), up to (2/3, 4/3); box 4 starts at
  // x = 1.2, ball 16 is 0.67 + from link 3.
  scenes[1].probes.push_back({"up right up", {kPi / 2, -kPi / 2, kPi / 2}, {}});
  // arm4, L = 0.5: a staircase to (1, 1); box 4's corner (1.2, 0.9) is 0.22 from the tip,
  // and the non-adjacent links are 0.5 apart.
  scenes[2].probes.push_back({"staircase", {kPi / 2, -kPi / 2, kPi / 2, -kPi / 2}, {}});
  return scenes;
}

void PrintTo(const ExperimentScene& s, std::ostream* out) { *out << s.file; }

class ExperimentSceneTest : public MujocoTest,
                            public ::testing::WithParamInterface<ExperimentScene> {};

TEST_P(ExperimentSceneTest, HandComputedConfigurations) {
  ModelPtr m = load(scenesDir() / GetParam().file);
  ASSERT_NE(m, nullptr);
  for (const Probe& p : GetParam().probes) {
    const Contacts c = contactsAt(m.get(), p.q);
    EXPECT_EQ(c.obstacles, p.obstacles) << p.what << ": " << describe(c);
    if (p.obstacles.empty()) {
      EXPECT_EQ(c.count, 0) << p.what << ": " << describe(c);
    }
  }
}

TEST_P(ExperimentSceneTest, Ball16IsTheOnlyDifferenceToTheFirstMap) {
  // The arm straight along +y hits only ball 16, which the first map does not have.
  TempScene scene(GetParam().robot, "experiment_first");
  ModelPtr m = load(scene.path());
  ASSERT_NE(m, nullptr);
  std::vector<double> up(m->nq, 0.0);
  up[0] = kPi / 2;
  const Contacts c = contactsAt(m.get(), up);
  EXPECT_EQ(c.count, 0) << describe(c);
}

std::string robotName(const ::testing::TestParamInfo<ExperimentScene>& param_info) {
  return param_info.param.robot;
}

INSTANTIATE_TEST_SUITE_P(Experiment, ExperimentSceneTest, ::testing::ValuesIn(experimentScenes()),
                         robotName);

// ---------------------------------------------------------------------------------------
// The shipped set itself, so that a file deleted by mistake fails a test rather than
// silently dropping out of the parameterised ones.

TEST(SceneFiles, ShipsTheDocumentedFiles) {
  std::set<std::string> found;
  for (const SceneFile& f : allSceneFiles()) found.insert(f.rel);
  for (const char* rel : {"default.xml",
                          "arm3_experiment.xml",
                          "arm4_experiment.xml",
                          "robots/arm2.xml",
                          "robots/arm3.xml",
                          "robots/arm4.xml",
                          "robots/arm2_cylinder.xml",
                          "robots/arm3_cylinder.xml",
                          "robots/arm4_cylinder.xml",
                          "robots/arm3_cylinder_paper.xml",
                          "robots/arm2_cylinder_rotated.xml",
                          "maps/experiment.xml",
                          "maps/experiment_first.xml",
                          "maps/empty.xml",
                          "maps/table.xml",
                          "maps/balls_near.xml",
                          "maps/balls_far.xml",
                          "maps/random_balls.xml",
                          "maps/random_boxes.xml",
                          "robots/ur5e.xml",
                          "robots/panda.xml",
                          "maps/mbm_table.xml",
                          "maps/mbm_shelf.xml",
                          "maps/mbm_cage.xml",
                          "maps/mbm_box.xml",
                          "ur5e_table.xml",
                          "ur5e_shelf.xml",
                          "ur5e_cage.xml",
                          "ur5e_box.xml",
                          "panda_table.xml",
                          "panda_shelf.xml",
                          "panda_cage.xml",
                          "panda_box.xml"}) {
    EXPECT_EQ(found.count(rel), 1u) << rel;
  }
  for (int n : {5, 10, 15, 20}) {
    EXPECT_EQ(found.count("horn/horn" + std::to_string(n) + ".xml"), 1u) << n;
  }
  for (const SceneFile& f : allSceneFiles()) {
    EXPECT_NE(f.kind, Kind::kOther)
        << f.rel << " is outside robots/, maps/, horn/ and the top level";
  }
}

}  // namespace
