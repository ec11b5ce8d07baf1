// The lattice planner on MuJoCo scenes: random small worlds of spheres and boxes, with the
// optimal cost of an independent brute-force Dijkstra as the reference; and a plan on the
// `table` map checked by an independent exact geometry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "brute_force.h"
#include "mjcf.h"
#include "mpm/lattice/lattice_planner.h"
#include "mpm/mujoco/arm_checker_factory.h"
#include "mpm/mujoco/collision_checker.h"
#include "mpm/mujoco/plan_replay.h"
#include "mujoco_fixture.h"
#include "raw_mujoco.h"

namespace mpm::mujoco {
namespace {

std::string randomObstacles(std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> pos(-2.0, 2.0), size(0.1, 0.3);
  std::ostringstream out;
  for (int i = 0; i < count;) {
    const double x = pos(rng), y = pos(rng), s = size(rng);
    if (std::hypot(x, y) < s * 1.5 + 0.3) continue;  // keep the base free
    out << (i % 2 ? test::box("o" + std::to_string(i), x, y, s, s * 0.7)
                  : test::sphere("o" + std::to_string(i), x, y, s + 0.1));
    ++i;
  }
  return out.str();
}

struct Case {
  int links, units;
  bool xy;
  double smoothness;  // < 0: unit cost
  int trials;
};

class MujocoPlanning : public test::MujocoTest, public ::testing::WithParamInterface<Case> {};

TEST_P(MujocoPlanning, AStarAndLazyAStarAreOptimal) {
  const Case c = GetParam();
  std::mt19937 rng(77 + c.links * 100 + c.units + (c.xy ? 1 : 0));
  const CostModel cost = c.smoothness < 0 ? CostModel::unit() : CostModel::smooth(c.smoothness);
  int solved = 0;
  for (int trial = 0; trial < c.trials; ++trial) {
    auto scene = Scene::load(
        SceneSource::fromString(test::planarArm(c.links, 2.0 / c.links, randomObstacles(rng, 5))));
    CollisionChecker checker(scene);
    const Lattice lattice(c.units, scene->jointRanges());
    LatticeTask task;
    task.start = test::randomFree(rng, lattice, checker);
    std::function<bool(const LatticeConfig&)> is_goal;
    if (c.xy) {
      std::uniform_real_distribution<double> u(0.0, 1.0);
      const double rad = 1.9 * std::sqrt(u(rng)), phi = 2 * M_PI * u(rng);
      const EndEffectorGoal g{rad * std::cos(phi), rad * std::sin(phi), 0.1};
      task.goal = g;
      is_goal = [&checker, &lattice, g](const LatticeConfig& q) {
        auto r = lattice.toRadians(q);
        auto e = checker.endEffector(r.data());
        return std::hypot(e[0] - g.x, e[1] - g.y) <= g.tolerance;
      };
    } else {
      const LatticeConfig goal = test::randomFree(rng, lattice, checker);
      task.goal = ConfigurationGoal{goal};
      is_goal = [goal](const LatticeConfig& q) { return q == goal; };
    }
    const test::BruteForceWorld w = test::worldOf(lattice, 4, cost);
    const auto optimal = test::bruteForceCost(checker, w, task.start, is_goal);
    for (bool lazy : {false, true}) {
      for (double weight : {1.0, 2.0}) {
        LatticePlannerOptions options;
        options.problem.checks_per_step = 4;
        options.problem.cost = cost;
        options.search.lazy = lazy;
        options.search.weight = weight;
        const LatticePlan plan = planOnLattice(lattice, checker, scene->reach(), task, options);
        SCOPED_TRACE("trial " + std::to_string(trial) + (lazy ? " lazy" : " eager") + " w " +
                     std::to_string(weight));
        if (!optimal) {
          EXPECT_EQ(plan.search.status, SearchStatus::kNoPath);
          continue;
        }
        ASSERT_EQ(plan.search.status, SearchStatus::kSolved) << plan.message;
        EXPECT_NEAR(test::verifiedCost(plan, checker, w, is_goal), plan.search.cost, 1e-9);
        if (weight == 1.0) {
          EXPECT_NEAR(plan.search.cost, *optimal, 1e-9);
        } else {
          EXPECT_LE(plan.search.cost, weight * *optimal + 1e-9);
        }
      }
    }
    solved += optimal.has_value();
  }
  EXPECT_GT(solved, 0);
}

INSTANTIATE_TEST_SUITE_P(Worlds, MujocoPlanning,
                         ::testing::Values(Case{2, 64, false, -1, 6}, Case{2, 64, false, 0.5, 4},
                                           Case{2, 32, true, -1, 6}, Case{2, 32, true, 1.0, 4},
                                           Case{3, 16, false, -1, 3}, Case{3, 16, true, 0.5, 2}));

// ---------------------------------------------------------------------------------------
// A plan on the `table` map with the 2-link capsule arm (scenes/robots/arm2.xml: links of
// length 1 and radius 0.05 on the axes from (0, 0) to p1 = (cos q1, sin q1) and on to p1 +
// (cos(q1 + q2), sin(q1 + q2)), in the plane z = 0.1), replayed at 64 sub-steps a move with
// geometry written here, independent of the checkers': the map's boxes are axis-aligned and
// span z = 0.05 to 0.15, so a link penetrates a box iff its axis (a segment at z = 0.1) is
// less than 0.05 from the box's rectangle in the plane.

struct Rectangle {
  double x0, x1, y0, y1;
};

double pointRectangleDistance(double px, double py, const Rectangle& r) {
  const double dx = std::max({r.x0 - px, 0.0, px - r.x1});
  const double dy = std::max({r.y0 - py, 0.0, py - r.y1});
  return std::hypot(dx, dy);
}

double pointSegmentDistance(double px, double py, double ax, double ay, double bx, double by) {
  const double ux = bx - ax, uy = by - ay;
  const double t = std::clamp(((px - ax) * ux + (py - ay) * uy) / (ux * ux + uy * uy), 0.0, 1.0);
  return std::hypot(px - ax - t * ux, py - ay - t * uy);
}

// Whether segments ab and cd cross or touch (orientations of each one's ends to the other).
bool segmentsMeet(double ax, double ay, double bx, double by, double cx, double cy, double dx,
                  double dy) {
  auto side = [](double px, double py, double qx, double qy, double rx, double ry) {
    const double cross = (qx - px) * (ry - py) - (qy - py) * (rx - px);
    return (cross > 0) - (cross < 0);
  };
  return side(ax, ay, bx, by, cx, cy) * side(ax, ay, bx, by, dx, dy) <= 0 &&
         side(cx, cy, dx, dy, ax, ay) * side(cx, cy, dx, dy, bx, by) <= 0;
}

// A segment apart from a convex polygon is nearest to it at one of its ends or at one of the
// polygon's corners; otherwise it has an end inside or crosses an edge.
double segmentRectangleDistance(double ax, double ay, double bx, double by, const Rectangle& r) {
  const double corners[4][2] = {{r.x0, r.y0}, {r.x1, r.y0}, {r.x1, r.y1}, {r.x0, r.y1}};
  double d = std::min(pointRectangleDistance(ax, ay, r), pointRectangleDistance(bx, by, r));
  for (int k = 0; k < 4; ++k) {
    const double* c = corners[k];
    const double* e = corners[(k + 1) % 4];
    if (segmentsMeet(ax, ay, bx, by, c[0], c[1], e[0], e[1])) return 0.0;
    d = std::min(d, pointSegmentDistance(c[0], c[1], ax, ay, bx, by));
  }
  return d;
}

class TablePlan : public test::MujocoTest {
 protected:
  void SetUp() override {
    test::MujocoTest::SetUp();
    const std::string dir = MPM_SCENES_DIR;
    scene_ = Scene::load(SceneSource::fromParts(dir + "/robots/arm2.xml", dir + "/maps/table.xml"));
    const mjModel& m = scene_->model();
    for (int g = 0; g < m.ngeom; ++g) {
      if (m.geom_type[g] != mjGEOM_BOX) continue;
      const double* pos = m.geom_pos + 3 * g;
      const double* size = m.geom_size + 3 * g;
      const double* quat = m.geom_quat + 4 * g;
      ASSERT_EQ(m.geom_bodyid[g], 0);
      ASSERT_EQ(quat[0], 1.0);  // not rotated
      ASSERT_LE(pos[2] - size[2], 0.05);
      ASSERT_GE(pos[2] + size[2], 0.15);
      boxes_.push_back({pos[0] - size[0], pos[0] + size[0], pos[1] - size[1], pos[1] + size[1]});
    }
    ASSERT_EQ(boxes_.size(), 4u);
  }

  // The smallest distance between a link's axis and a box, less the radius: < 0 penetrates.
  double gap(const std::vector<double>& q) const {
    const double x1 = std::cos(q[0]), y1 = std::sin(q[0]);
    const double x2 = x1 + std::cos(q[0] + q[1]), y2 = y1 + std::sin(q[0] + q[1]);
    double d = std::numeric_limits<double>::infinity();
    for (const Rectangle& r : boxes_) {
      d = std::min({d, segmentRectangleDistance(0.0, 0.0, x1, y1, r),
                    segmentRectangleDistance(x1, y1, x2, y2, r)});
    }
    return d - 0.05;
  }

  // Configurations of the path, at `substeps` a move (joint 1 the short way round, as
  // replayPlan), that penetrate a box by more than rounding.
  int penetrating(const std::vector<std::vector<double>>& path, int substeps) const {
    int count = 0;
    for (std::size_t s = 0; s + 1 < path.size(); ++s) {
      const double move1 = std::remainder(path[s + 1][0] - path[s][0], 2 * M_PI);
      const double move2 = path[s + 1][1] - path[s][1];
      for (int t = 0; t <= substeps; ++t) {
        const double f = static_cast<double>(t) / substeps;
        count += gap({path[s][0] + f * move1, path[s][1] + f * move2}) < -1e-12;
      }
    }
    return count;
  }

  std::shared_ptr<const Scene> scene_;
  std::vector<Rectangle> boxes_;
};

// From link 2 pointing up past the table's near edge to pointing down past it (q2 = +-62
// units of 256, +-87.2 degrees: the tip at x = 1.049, 0.05 short of the table's edge at
// 1.15 less the radius), the straight move turns link 2 through the table: at q = (0, 0) its
// axis runs from (1, 0) to (2, 0), through the table's [1.15, 1.55] x [-0.8, 0.8] with both
// ends outside, which raw MuJoCo misses. The plan goes round, and no configuration of it
// penetrates a box.
TEST_F(TablePlan, NoConfigurationOfThePathPenetratesABox) {
  const Lattice lattice(Lattice::kDefaultUnits, scene_->jointRanges());
  LatticeTask task;
  task.start = {0, 62};
  task.goal = ConfigurationGoal{LatticeConfig{0, -62}};
  const auto start = lattice.toRadians(task.start);
  const auto goal = lattice.toRadians(std::get<ConfigurationGoal>(task.goal).config);
  EXPECT_GT(gap(start), 0.0);
  EXPECT_GT(gap(goal), 0.0);
  EXPECT_GT(penetrating({start, goal}, 64), 0);
  EXPECT_NEAR(gap({0.0, 0.0}), -0.05, 1e-15);  // the axis crosses the table
  const double straight[2] = {0.0, 0.0};
  EXPECT_FALSE(test::RawMujoco(scene_).isColliding(straight));

  const auto checker = makeArmChecker(scene_);  // the native checker
  const LatticePlan plan = planOnLattice(lattice, *checker, scene_->reach(), task, {});
  ASSERT_EQ(plan.search.status, SearchStatus::kSolved) << plan.message;
  EXPECT_GT(plan.search.cost, 124.0);  // longer than the straight move's 124 steps
  std::vector<std::vector<double>> path;
  for (const LatticeConfig& c : plan.path) path.push_back(lattice.toRadians(c));
  EXPECT_EQ(penetrating(path, 64), 0);
  // mpm replay's check agrees.
  CollisionChecker mujoco(scene_);
  EXPECT_TRUE(replayPlan(mujoco, path, 64).clean());
}

// Where raw MuJoCo misses the table, a whole task can lie inside it: with link 2 through
// the table from q2 = -10 to +10 units (at q1 = 0), planning with raw MuJoCo hands back a
// path every configuration of which penetrates the table. mpm's checker rejects the start.
TEST_F(TablePlan, NoPlanStartsInsideTheTable) {
  const Lattice lattice(Lattice::kDefaultUnits, scene_->jointRanges());
  LatticeTask task;
  task.start = {0, -10};
  task.goal = ConfigurationGoal{LatticeConfig{0, 10}};
  test::RawMujoco raw(scene_);
  const LatticePlan through = planOnLattice(lattice, raw, scene_->reach(), task, {});
  ASSERT_EQ(through.search.status, SearchStatus::kSolved) << through.message;
  std::vector<std::vector<double>> path;
  for (const LatticeConfig& c : through.path) path.push_back(lattice.toRadians(c));
  EXPECT_EQ(penetrating(path, 64), static_cast<int>(65 * (path.size() - 1)));

  const auto checker = makeArmChecker(scene_);
  const LatticePlan plan = planOnLattice(lattice, *checker, scene_->reach(), task, {});
  EXPECT_EQ(plan.search.status, SearchStatus::kInvalidStart);
  EXPECT_TRUE(plan.path.empty());
}

}  // namespace
}  // namespace mpm::mujoco
