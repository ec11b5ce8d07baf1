// isPrefixColliding of both checkers on the shipped arms: a prefix collision is a collision
// whatever the later joints do, the native checker's answer is MuJoCo's,
// and the lattice planner's answers (status and optimal cost) do not change with the
// prefix heuristic that rests on it.

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "mpm/lattice/lattice_planner.h"
#include "mpm/mujoco/collision_checker.h"
#include "mpm/mujoco/planar_arm_checker.h"
#include "mpm/mujoco/scene.h"
#include "mujoco_fixture.h"

namespace mpm::mujoco {
namespace {

std::shared_ptr<const Scene> load(const std::string& robot, const std::string& map) {
  const std::string dir = MPM_SCENES_DIR;
  return Scene::load(SceneSource::fromParts(dir + "/robots/" + robot, dir + "/maps/" + map));
}

class PrefixCollision : public test::MujocoTest {};

TEST_F(PrefixCollision, ImpliesCollisionForEveryLaterPose) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (const char* robot : {"arm2.xml", "arm3.xml", "arm4.xml", "arm3_cylinder_paper.xml"}) {
    const auto scene = load(robot, "experiment.xml");
    CollisionChecker mujoco(scene);
    std::unique_ptr<PlanarArmChecker> native;
    if (PlanarArmChecker::supports(*scene)) native = std::make_unique<PlanarArmChecker>(scene);
    const std::size_t n = scene->dof();
    int prefix_hits = 0;
    for (int trial = 0; trial < 3000; ++trial) {
      std::vector<double> q(n);
      for (double& v : q) v = angle(rng);
      for (std::size_t k = 1; k < n; ++k) {
        const bool hit = mujoco.isPrefixColliding(q.data(), k);
        if (native) {
          const bool native_hit = native->isPrefixColliding(q.data(), k);
          EXPECT_EQ(native_hit, hit) << robot << " k " << k << " trial " << trial;
        }
        if (!hit) continue;
        ++prefix_hits;
        // Whatever the later joints do, the arm collides.
        for (int later = 0; later < 5; ++later) {
          std::vector<double> r = q;
          for (std::size_t j = k; j < n; ++j) r[j] = angle(rng);
          EXPECT_TRUE(mujoco.isColliding(r.data())) << robot << " k " << k;
        }
      }
    }
    EXPECT_GT(prefix_hits, 100) << robot << ": the map never touched the first links";
  }
}

TEST_F(PrefixCollision, PlansKeepTheirOptimalCost) {
  const auto scene = load("arm3.xml", "experiment.xml");
  PlanarArmChecker checker(scene);
  const Lattice lattice(64, scene->jointRanges());
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> value(-31, 31);
  int solved = 0;
  for (int trial = 0; trial < 8; ++trial) {
    auto freeConfig = [&] {
      while (true) {
        LatticeConfig c{value(rng), value(rng), value(rng)};
        const std::vector<double> q = lattice.toRadians(c);
        if (!checker.isColliding(q.data())) return c;
      }
    };
    LatticeTask task;
    task.start = freeConfig();
    task.goal = ConfigurationGoal{freeConfig()};
    LatticePlannerOptions with, without;
    without.problem.prefix_heuristic = false;
    const LatticePlan a = planOnLattice(lattice, checker, scene->reach(), task, with);
    const LatticePlan b = planOnLattice(lattice, checker, scene->reach(), task, without);
    EXPECT_EQ(a.search.status, b.search.status);
    if (a.search.status != SearchStatus::kSolved) continue;
    ++solved;
    EXPECT_DOUBLE_EQ(a.search.cost, b.search.cost);
    EXPECT_LE(a.search.stats.expansions, b.search.stats.expansions);
  }
  EXPECT_GT(solved, 2);
}

}  // namespace
}  // namespace mpm::mujoco
