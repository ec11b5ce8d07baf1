#include "mpm/bridge/lattice_planner.h"

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/SimpleSetup.h>

#include <atomic>
#include <cmath>
#include <sstream>
#include <thread>

#include "bridge_test.h"
#include "brute_force.h"
#include "mjcf.h"
#include "mpm/bridge/end_effector_goal_region.h"
#include "mpm/bridge/lattice_path_cost.h"
#include "mpm/bridge/motion_validator.h"
#include "mpm/bridge/state_validity_checker.h"
#include "mpm/lattice/lattice_planner.h"
#include "mpm/mujoco/arm_checker_factory.h"
#include "mpm/mujoco/collision_checker.h"

namespace mpm::bridge {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using mpm::test::planarArm;
using mpm::test::sphere;

constexpr double kTimeLimit = 60.0;  // generous: the searches here take milliseconds
const double kDelta = 2 * M_PI / 256;

class LatticePlannerTest : public test::BridgeTest {
 protected:
  // SimpleSetup on `si` with our planner and a cfg goal.
  std::unique_ptr<og::SimpleSetup> cfgSetup(const ob::SpaceInformationPtr& si,
                                            const std::vector<double>& start,
                                            const std::vector<double>& goal) {
    auto ss = std::make_unique<og::SimpleSetup>(si);
    ss->setStartAndGoalStates(state(si, start), state(si, goal));
    planner_ = std::make_shared<LatticePlanner>(si);
    ss->setPlanner(planner_);
    return ss;
  }
  std::unique_ptr<og::SimpleSetup> xySetup(const ob::SpaceInformationPtr& si,
                                           std::shared_ptr<const mujoco::Scene> scene,
                                           const std::vector<double>& start, double x, double y,
                                           double tolerance) {
    auto ss = std::make_unique<og::SimpleSetup>(si);
    ss->setStartState(state(si, start));
    ss->setGoal(std::make_shared<EndEffectorGoalRegion>(si, std::move(scene), x, y, tolerance));
    planner_ = std::make_shared<LatticePlanner>(si);
    ss->setPlanner(planner_);
    return ss;
  }

  // The search core's answer through the lattice layer, with MuJoCo directly.
  static LatticePlan searchCore(const std::shared_ptr<const mujoco::Scene>& scene, const Goal& goal,
                                const LatticePlannerOptions& options = {}) {
    const Lattice lattice(256, scene->jointRanges());
    const auto checker = mujoco::makeArmChecker(scene);  // what the planner uses
    LatticeTask task{lattice.nearest(test::kStart), goal};
    return planOnLattice(lattice, *checker, scene->reach(), task, options);
  }
  static Goal cfgGoal(const std::shared_ptr<const mujoco::Scene>& scene) {
    return ConfigurationGoal{Lattice(256, scene->jointRanges()).nearest(test::kCfgGoal)};
  }

  // Every motion of the path passes a fresh validator at 8 checks per lattice step.
  static void expectValidAtEightChecks(const ob::SpaceInformationPtr& si,
                                       const og::PathGeometric& path, int units = 256) {
    MujocoMotionValidator validator(si);
    validator.setChecksPerStep(8, units);
    ASSERT_GE(path.getStateCount(), 2u);
    EXPECT_TRUE(si->isValid(path.getState(0)));
    for (std::size_t k = 1; k < path.getStateCount(); ++k) {
      EXPECT_TRUE(validator.checkMotion(path.getState(k - 1), path.getState(k))) << "motion " << k;
    }
    if (units == 256) {
      EXPECT_TRUE(path.check());  // the space's own validator: 8 at 256
    }
  }

  static std::string param(LatticePlanner& planner, const std::string& name) {
    return planner.params().getParam(name)->getValue();
  }

  std::shared_ptr<LatticePlanner> planner_;
};

TEST_F(LatticePlannerTest, SolvesTheCfgTaskOnTheExperimentMap) {
  const auto si = makeSpaceInformation(defaultScene());
  auto ss = cfgSetup(si, test::kStart, test::kCfgGoal);
  ASSERT_EQ(ss->solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION) << planner_->message();
  EXPECT_TRUE(ss->haveExactSolutionPath());
  const og::PathGeometric& path = ss->getSolutionPath();
  EXPECT_EQ(planner_->latticeCost(), test::kCfgCost);
  EXPECT_NEAR(latticePathCost(path), test::kCfgCost, 1e-9);
  EXPECT_EQ(path.getStateCount(), static_cast<std::size_t>(test::kCfgCost) + 1);
  const LatticePlan core = searchCore(defaultScene(), cfgGoal(defaultScene()));
  ASSERT_EQ(core.search.status, SearchStatus::kSolved);
  EXPECT_EQ(planner_->latticeCost(), core.search.cost);
  EXPECT_EQ(planner_->searchStats().expansions, core.search.stats.expansions);
  EXPECT_EQ(planner_->searchStats().collision_checks, core.search.stats.collision_checks);
  expectValidAtEightChecks(si, path);
  // The path starts and ends at the exact states given.
  EXPECT_EQ(toJoints(*si->getStateSpace(), path.getState(0)), test::kStart);
  EXPECT_EQ(toJoints(*si->getStateSpace(), path.getState(path.getStateCount() - 1)),
            test::kCfgGoal);
}

// Chains of 10 and 20 links (their states are interned: packed keys do not fit 64 bits)
// plan to cfg goals beside a ball: every move keeps the chain nearly straight and clear of
// it, so the L1 distance is the optimum. The path and the recorded tree decode through the
// plan's table of states; a goal tolerance's own test and heuristic decode keys too.
TEST_F(LatticePlannerTest, PlansChainsOfTenAndTwentyLinks) {
  for (int links : {10, 20}) {
    SCOPED_TRACE(std::to_string(links) + " links");
    const auto scene =
        inlineScene(mpm::test::planarChain(links, 1.0, 0.01, sphere("ball", 0.5, 0.6, 0.1)));
    const auto si = makeSpaceInformation(scene);
    std::vector<double> start(links, 0.0), goal(links);
    int l1 = 0;
    for (int i = 0; i < links; ++i) {
      const int units = (i % 2 ? -1 : 1) * (1 + i % 3);
      goal[i] = units * kDelta;
      l1 += std::abs(units);
    }
    auto ss = cfgSetup(si, start, goal);
    ASSERT_EQ(ss->solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION) << planner_->message();
    EXPECT_EQ(planner_->latticeCost(), l1);
    const og::PathGeometric& path = ss->getSolutionPath();
    ASSERT_EQ(path.getStateCount(), static_cast<std::size_t>(l1) + 1);
    expectValidAtEightChecks(si, path);
    EXPECT_EQ(toJoints(*si->getStateSpace(), path.getState(path.getStateCount() - 1)), goal);

    ob::PlannerData data(si);
    planner_->getPlannerData(data);
    ASSERT_EQ(data.numGoalVertices(), 1u);
    EXPECT_GT(data.numVertices(), path.getStateCount());
    std::vector<unsigned int> in;
    unsigned int v = data.getGoalIndex(0);
    for (std::size_t k = path.getStateCount(); k-- > 0;) {
      const auto expected = toJoints(*si->getStateSpace(), path.getState(k));
      const auto got = toJoints(*si->getStateSpace(), data.getVertex(v).getState());
      for (int i = 0; i < links; ++i) EXPECT_NEAR(got[i], expected[i], 1e-12) << k;
      if (k > 0) {
        ASSERT_EQ(data.getIncomingEdges(v, in), 1u) << k;
        v = in.front();
      }
    }
    EXPECT_TRUE(data.isStartVertex(v));

    // Within 2 units (L1) of the goal: 2 moves fewer. (Only at 10 links: the tolerance's
    // heuristic falls short of the optimum by half a unit at every configuration of a
    // shortest path, so A* closes all 27,648 of them at 10 links, over a billion at 20.)
    if (links > 10) continue;
    auto near = cfgSetup(si, start, goal);
    planner_->setGoalTolerance(2.5 * kDelta);
    ASSERT_EQ(near->solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION) << planner_->message();
    EXPECT_EQ(planner_->latticeCost(), l1 - 2);
  }
}

TEST_F(LatticePlannerTest, SolvesTheXyTaskOnTheExperimentMap) {
  const auto si = makeSpaceInformation(defaultScene());
  auto ss =
      xySetup(si, defaultScene(), test::kStart, test::kXyGoalX, test::kXyGoalY, test::kXyTolerance);
  ASSERT_EQ(ss->solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION) << planner_->message();
  const og::PathGeometric& path = ss->getSolutionPath();
  EXPECT_EQ(planner_->latticeCost(), test::kXyCost);
  EXPECT_NEAR(latticePathCost(path), test::kXyCost, 1e-9);
  const LatticePlan core = searchCore(
      defaultScene(), EndEffectorGoal{test::kXyGoalX, test::kXyGoalY, test::kXyTolerance});
  EXPECT_EQ(planner_->latticeCost(), core.search.cost);
  EXPECT_TRUE(ss->getGoal()->isSatisfied(path.getState(path.getStateCount() - 1)));
  expectValidAtEightChecks(si, path);
}

TEST_F(LatticePlannerTest, VariantsMatchTheSearchCore) {
  const auto si = makeSpaceInformation(defaultScene());
  struct Variant {
    bool lazy;
    double weight;
    const char* cost;
  };
  for (const Variant v : {Variant{true, 1.0, "unit"}, Variant{false, 2.0, "unit"},
                          Variant{true, 3.0, "unit"}, Variant{false, 1.0, "smooth"}}) {
    SCOPED_TRACE(std::string(v.lazy ? "lazy" : "eager") + " w " + std::to_string(v.weight) + " " +
                 v.cost);
    auto ss = cfgSetup(si, test::kStart, test::kCfgGoal);
    planner_->setLazy(v.lazy);
    planner_->setWeight(v.weight);
    planner_->setCostModel(v.cost);
    planner_->setSmoothness(0.5);
    ASSERT_EQ(ss->solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION);
    LatticePlannerOptions options;
    options.search.lazy = v.lazy;
    options.search.weight = v.weight;
    options.problem.cost = CostModel::fromName(v.cost, 0.5);
    const LatticePlan core = searchCore(defaultScene(), cfgGoal(defaultScene()), options);
    EXPECT_EQ(planner_->latticeCost(), core.search.cost);
    EXPECT_EQ(planner_->searchStats().edge_evaluations, core.search.stats.edge_evaluations);
    if (v.weight == 1.0 && std::string(v.cost) == "unit") {
      EXPECT_EQ(planner_->latticeCost(), test::kCfgCost);
    }
    expectValidAtEightChecks(si, ss->getSolutionPath());
  }
}

// Any validity checker works: one that wraps ours through a plain function gives the same
// plan as ours, which the planner asks MuJoCo for directly.
TEST_F(LatticePlannerTest, AnyValidityCheckerWorks) {
  const auto ours = makeSpaceInformation(defaultScene());
  auto direct = cfgSetup(ours, test::kStart, test::kCfgGoal);
  planner_->setPrefixHeuristic(false);  // a foreign checker cannot check prefixes: like with like
  ASSERT_EQ(direct->solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION);
  const auto direct_stats = planner_->searchStats();

  const auto si = makeSpaceInformation(defaultScene());
  const auto checker = si->getStateValidityChecker();
  std::atomic<int> calls{0};
  si->setStateValidityChecker([checker, &calls](const ob::State* s) {
    ++calls;
    return checker->isValid(s);
  });
  auto wrapped = cfgSetup(si, test::kStart, test::kCfgGoal);
  planner_->setPrefixHeuristic(false);
  ASSERT_EQ(wrapped->solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_EQ(planner_->latticeCost(), test::kCfgCost);
  // The same search: the same validity of every configuration and edge.
  EXPECT_EQ(planner_->searchStats().expansions, direct_stats.expansions);
  EXPECT_EQ(planner_->searchStats().edge_evaluations, direct_stats.edge_evaluations);
  // Every configuration the lattice checked went through it, and so did the start and the
  // goal state themselves.
  EXPECT_EQ(static_cast<std::uint64_t>(calls.load()), planner_->searchStats().collision_checks + 2);
  const auto& a = direct->getSolutionPath();
  const auto& b = wrapped->getSolutionPath();
  ASSERT_EQ(a.getStateCount(), b.getStateCount());
  for (std::size_t k = 0; k < a.getStateCount(); ++k) {
    EXPECT_EQ(toJoints(*si->getStateSpace(), a.getState(k)),
              toJoints(*si->getStateSpace(), b.getState(k)));
  }
  // A checker with its own opinion: a box of configurations around the middle of the plan
  // is forbidden, and the new plan goes around it.
  const auto middle = toJoints(*si->getStateSpace(), a.getState(a.getStateCount() / 2));
  auto inBox = [middle, si = si.get()](const ob::State* s) {
    const auto q = toJoints(*si->getStateSpace(), s);
    return std::abs(q[0] - middle[0]) < 3 * kDelta && std::abs(q[1] - middle[1]) < 3 * kDelta;
  };
  si->setStateValidityChecker(
      [checker, inBox](const ob::State* s) { return checker->isValid(s) && !inBox(s); });
  auto boxed = cfgSetup(si, test::kStart, test::kCfgGoal);
  ASSERT_EQ(boxed->solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION) << planner_->message();
  EXPECT_GE(planner_->latticeCost(), test::kCfgCost);
  const auto& around = boxed->getSolutionPath();
  for (std::size_t k = 0; k < around.getStateCount(); ++k) EXPECT_FALSE(inBox(around.getState(k)));
  EXPECT_TRUE(around.check());
}

std::vector<double> unitsToRadians(const std::vector<int>& v, int units) {
  std::vector<double> q;
  for (int x : v) q.push_back(x * 2 * M_PI / units);
  return q;
}

/// The lattice layer's plan of a cfg task at 64 units, starting over after `after`.
LatticePlan planAt64Units(const std::shared_ptr<const mujoco::Scene>& scene,
                          const std::vector<int>& start, const std::vector<int>& goal,
                          std::uint64_t after) {
  const Lattice lattice(64, scene->jointRanges());
  const auto checker = mujoco::makeArmChecker(scene);
  LatticePlannerOptions options;
  options.escalation.after = after;
  return planOnLattice(lattice, *checker, scene->reach(), {start, ConfigurationGoal{goal}},
                       options);
}

// A hard 4-link task at 64 units: the search starts over with the prefix over three joints
// and finds the optimum it finds from the start with that prefix, as the lattice layer does
// (the same counts), in fewer expansions than with two joints throughout.
TEST_F(LatticePlannerTest, StartsOverWithAWiderPrefixOnFourLinks) {
  const auto scene =
      mujoco::Scene::load(mujoco::SceneSource::fromFile(scenePath("arm4_experiment.xml")));
  const auto si = makeSpaceInformation(scene);
  const std::vector<int> start{-26, -8, -15, -6}, goal{-2, 1, 4, -3};
  auto radians = [](const std::vector<int>& v) { return unitsToRadians(v, 64); };
  auto solve = [&](std::uint64_t after) {
    auto ss = cfgSetup(si, radians(start), radians(goal));
    planner_->setUnits(64);
    planner_->setEscalateAfter(after);
    EXPECT_EQ(ss->solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION) << planner_->message();
    return std::make_pair(planner_->latticeCost(), planner_->searchStats());
  };
  const auto [never_cost, never] = solve(0);
  EXPECT_FALSE(planner_->escalated());
  const auto [cost, stats] = solve(200);
  EXPECT_TRUE(planner_->escalated());
  EXPECT_EQ(cost, never_cost);
  EXPECT_LT(stats.expansions, never.expansions);

  const LatticePlan core = planAt64Units(scene, start, goal, 200);
  ASSERT_EQ(core.search.status, SearchStatus::kSolved);
  EXPECT_TRUE(core.escalated);
  EXPECT_EQ(core.search.cost, cost);
  EXPECT_EQ(core.search.stats.expansions, stats.expansions);
  EXPECT_EQ(core.search.stats.generated, stats.generated);
}

// A 4-link task whose search from the goal ends first once it starts over both ways: the
// OMPL planner returns that path start first, valid by OMPL's own check at the planner's
// resolution, at the cost the forward search alone finds, as the lattice layer does.
TEST_F(LatticePlannerTest, StartsOverFromBothEnds) {
  const auto scene =
      mujoco::Scene::load(mujoco::SceneSource::fromFile(scenePath("arm4_experiment.xml")));
  const auto si = makeSpaceInformation(scene);
  const std::vector<int> start{17, 12, 20, -3}, goal{11, -29, 3, -12};
  auto radians = [](const std::vector<int>& v) { return unitsToRadians(v, 64); };
  auto solve = [&](bool both_ways) {
    auto ss = cfgSetup(si, radians(start), radians(goal));
    planner_->setUnits(64);
    planner_->setEscalateAfter(200);
    planner_->setBothWays(both_ways);
    EXPECT_EQ(ss->solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION) << planner_->message();
    EXPECT_TRUE(planner_->escalated());
    const auto& path = ss->getSolutionPath();
    EXPECT_TRUE(path.check());
    EXPECT_LT(si->distance(path.getState(0), ss->getProblemDefinition()->getStartState(0)), 1e-9);
    return planner_->latticeCost();
  };
  const double one_way = solve(false);
  EXPECT_FALSE(planner_->foundBackward());
  const double both = solve(true);
  EXPECT_TRUE(planner_->foundBackward()) << "the task no longer tests the backward way";
  EXPECT_EQ(both, one_way);

  // The exported graph holds the solution path, start to goal, although the tree it
  // recorded is the forward search's: walk the path's states along the graph's edges.
  ob::PlannerData data(si);
  planner_->getPlannerData(data);
  ASSERT_EQ(data.numStartVertices(), 1u);
  ASSERT_EQ(data.numGoalVertices(), 1u);
  const auto& path = *planner_->getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>();
  auto vertexAt = [&](const ob::State* s) {
    for (unsigned int v = 0; v < data.numVertices(); ++v) {
      if (si->distance(data.getVertex(v).getState(), s) < 1e-9) return v;
    }
    return ob::PlannerData::INVALID_INDEX;
  };
  unsigned int at = data.getStartIndex(0);
  EXPECT_EQ(vertexAt(path.getState(0)), at);
  for (std::size_t k = 1; k < path.getStateCount(); ++k) {
    const unsigned int next = vertexAt(path.getState(k));
    ASSERT_NE(next, ob::PlannerData::INVALID_INDEX) << "state " << k;
    EXPECT_TRUE(data.edgeExists(at, next)) << "edge " << k - 1 << " -> " << k;
    at = next;
  }
  EXPECT_TRUE(data.isGoalVertex(at));

  const LatticePlan core = planAt64Units(scene, start, goal, 200);
  ASSERT_EQ(core.search.status, SearchStatus::kSolved);
  EXPECT_TRUE(core.backward);
  EXPECT_EQ(core.search.cost, both);
  EXPECT_EQ(core.path.front(), start);
  EXPECT_EQ(core.path.back(), goal);
}

TEST_F(LatticePlannerTest, ParametersRoundTripAsStrings) {
  const auto si = makeSpaceInformation(defaultScene());
  LatticePlanner planner(si);
  const std::vector<std::pair<std::string, std::string>> values = {{"weight", "2.5"},
                                                                   {"lazy", "1"},
                                                                   {"units", "128"},
                                                                   {"checks_per_step", "4"},
                                                                   {"cost_model", "smooth"},
                                                                   {"smoothness", "0.25"},
                                                                   {"goal_tolerance", "0.125"},
                                                                   {"max_expansions", "12345"},
                                                                   {"escalate_after", "1000"},
                                                                   {"both_ways", "0"},
                                                                   {"max_memory_mb", "512"},
                                                                   {"prefix_heuristic", "0"},
                                                                   {"shortcut", "0"},
                                                                   {"time_limit", "2.5"},
                                                                   {"export_tree", "0"},
                                                                   {"anytime", "1"},
                                                                   {"initial_weight", "4.5"},
                                                                   {"weight_step", "0.25"}};
  std::vector<std::string> names;
  planner.params().getParamNames(names);
  EXPECT_EQ(names.size(), values.size());
  for (const auto& [name, value] : values) {
    ASSERT_TRUE(planner.params().hasParam(name)) << name;
    EXPECT_NE(planner.params().getParam(name)->getRangeSuggestion(), "") << name;
    const std::string before = param(planner, name);
    EXPECT_NE(before, value) << name << ": pick a value other than the default";
    EXPECT_TRUE(planner.params().setParam(name, value)) << name;
    EXPECT_EQ(param(planner, name), value) << name;
  }
  EXPECT_EQ(planner.getWeight(), 2.5);
  EXPECT_TRUE(planner.getLazy());
  EXPECT_EQ(planner.getUnits(), 128);
  EXPECT_EQ(planner.getEscalateAfter(), 1000u);
  EXPECT_FALSE(planner.getBothWays());
  EXPECT_EQ(planner.getCostModel(), "smooth");
  EXPECT_EQ(planner.getMaxExpansions(), 12345u);
  EXPECT_FALSE(planner.getExportTree());
  EXPECT_FALSE(planner.getPrefixHeuristic());
  EXPECT_FALSE(planner.getShortcut());
  // Bad values are refused and leave the parameter as it was.
  for (const auto& [name, value] :
       std::vector<std::pair<std::string, std::string>>{{"weight", "0.5"},
                                                        {"units", "7"},
                                                        {"units", "2"},
                                                        {"units", "-2"},
                                                        {"checks_per_step", "-1"},
                                                        {"cost_model", "manhattan"},
                                                        {"smoothness", "-1"},
                                                        {"goal_tolerance", "-0.1"},
                                                        {"max_memory_mb", "-3"},
                                                        {"initial_weight", "0.5"},
                                                        {"weight_step", "0"},
                                                        {"weight_step", "-1"}}) {
    const std::string before = param(planner, name);
    EXPECT_FALSE(planner.params().setParam(name, value)) << name << " = " << value;
    EXPECT_EQ(param(planner, name), before) << name;
  }
}

// Weighted A* paths are shortcut as the lattice layer shortcuts them (the same path), unless
// the parameter says no; the result is still a path of lattice moves valid at the resolution.
// The paper's first 2-link task, whose WA* path the shortcut shortens.
TEST_F(LatticePlannerTest, ShortcutsWeightedAStarPathsLikeTheLatticeLayer) {
  const auto scene = mujoco::Scene::load(mujoco::SceneSource::fromParts(
      scenePath("robots/arm2_cylinder.xml"), scenePath("maps/experiment_first.xml")));
  const auto si = makeSpaceInformation(scene);
  const std::vector<double> start = {0.0, 0.0}, goal = {-57 * kDelta, 21 * kDelta};
  const Lattice lattice(256, scene->jointRanges());
  const auto checker = mujoco::makeArmChecker(scene);
  const LatticeTask task{lattice.nearest(start), ConfigurationGoal{lattice.nearest(goal)}};
  for (const bool shortcut : {true, false}) {
    SCOPED_TRACE(shortcut ? "shortcut" : "as searched");
    auto ss = cfgSetup(si, start, goal);
    planner_->setWeight(2.0);
    planner_->setShortcut(shortcut);
    ASSERT_EQ(ss->solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION) << planner_->message();
    LatticePlannerOptions options;
    options.search.weight = 2.0;
    options.shortcut = shortcut;
    const LatticePlan core = planOnLattice(lattice, *checker, scene->reach(), task, options);
    ASSERT_EQ(core.search.status, SearchStatus::kSolved);
    EXPECT_EQ(planner_->latticeCost(), core.search.cost);
    const og::PathGeometric& path = ss->getSolutionPath();
    ASSERT_EQ(path.getStateCount(), core.path.size());
    for (std::size_t k = 0; k < core.path.size(); ++k) {
      EXPECT_EQ(toJoints(*si->getStateSpace(), path.getState(k)), lattice.toRadians(core.path[k]))
          << k;
    }
    EXPECT_NEAR(latticePathCost(path), core.search.cost, 1e-9);
    expectValidAtEightChecks(si, path);
    ob::PlannerData data(si);
    planner_->getPlannerData(data);
    ASSERT_EQ(planner_->shortcutStats().has_value(), shortcut);
    if (shortcut) {
      const PathShortcutStats& stats = *planner_->shortcutStats();
      EXPECT_LT(stats.cost_after, stats.cost_before);
      EXPECT_EQ(std::stod(data.properties["search_cost REAL"]), stats.cost_before);
      EXPECT_EQ(data.properties["shortcut_edge_checks INTEGER"],
                std::to_string(stats.edges_checked));
      EXPECT_EQ(data.properties["shortcut_collision_checks INTEGER"],
                std::to_string(stats.collision_checks));
      EXPECT_EQ(data.properties.count("shortcut_time REAL"), 1u);
    } else {
      EXPECT_EQ(data.properties["search_cost REAL"], data.properties["lattice_cost REAL"]);
      EXPECT_EQ(data.properties.count("shortcut_edge_checks INTEGER"), 0u);
    }
    EXPECT_EQ(std::stod(data.properties["lattice_cost REAL"]), core.search.cost);
    // The exported tree is the search's: its goal is where the search's path ended.
    EXPECT_EQ(data.numGoalVertices(), 1u);
  }
}

TEST_F(LatticePlannerTest, SpecsAreHonest) {
  LatticePlanner planner(makeSpaceInformation(defaultScene()));
  const ob::PlannerSpecs& specs = planner.getSpecs();
  EXPECT_EQ(specs.recognizedGoal, ob::GOAL_ANY);
  EXPECT_TRUE(specs.directed);
  EXPECT_TRUE(specs.optimizingPaths);  // A*
  EXPECT_FALSE(specs.approximateSolutions);
  EXPECT_FALSE(specs.provingSolutionNonExistence);
  EXPECT_FALSE(specs.multithreaded);
  planner.setWeight(2.0);  // Weighted A*: bounded suboptimal only
  EXPECT_FALSE(planner.getSpecs().optimizingPaths);
  planner.setWeight(1.0);
  EXPECT_TRUE(planner.getSpecs().optimizingPaths);
  EXPECT_FALSE(planner.getSpecs().canReportIntermediateSolutions);
  planner.setWeight(2.0);
  planner.setAnytime(true);  // ARA*: improves its path to the optimum
  EXPECT_TRUE(planner.getSpecs().optimizingPaths);
  EXPECT_TRUE(planner.getSpecs().canReportIntermediateSolutions);
}

TEST_F(LatticePlannerTest, SolveClearSolveAndSolveTwice) {
  const auto si = makeSpaceInformation(defaultScene());
  auto ss = cfgSetup(si, test::kStart, test::kCfgGoal);
  ASSERT_EQ(ss->solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION);
  const auto first = ss->getSolutionPath();
  const auto stats = planner_->searchStats();

  ss->clear();  // SimpleSetup::clear clears the planner and the problem's solutions
  ob::PlannerData empty(si);
  planner_->getPlannerData(empty);
  EXPECT_EQ(empty.numVertices(), 0u);
  EXPECT_EQ(planner_->searchStats().expansions, 0u);
  ASSERT_EQ(ss->solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_EQ(planner_->searchStats().expansions, stats.expansions);
  // Twice in a row without clear(): the same problem planned again.
  ASSERT_EQ(ss->solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION);
  const auto& again = ss->getSolutionPath();
  ASSERT_EQ(again.getStateCount(), first.getStateCount());
  for (std::size_t k = 0; k < first.getStateCount(); ++k) {
    EXPECT_EQ(si->distance(first.getState(k), again.getState(k)), 0.0) << k;
  }
}

TEST_F(LatticePlannerTest, OnePlannerServesSeveralProblems) {
  const auto si = makeSpaceInformation(defaultScene());
  LatticePlanner planner(si);
  auto cfg = std::make_shared<ob::ProblemDefinition>(si);
  cfg->setStartAndGoalStates(state(si, test::kStart), state(si, test::kCfgGoal));
  auto xy = std::make_shared<ob::ProblemDefinition>(si);
  xy->addStartState(state(si, test::kStart));
  xy->setGoal(std::make_shared<EndEffectorGoalRegion>(si, defaultScene(), test::kXyGoalX,
                                                      test::kXyGoalY, test::kXyTolerance));
  for (int round = 0; round < 2; ++round) {
    planner.setProblemDefinition(cfg);
    ASSERT_EQ(planner.solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(planner.latticeCost(), test::kCfgCost);
    planner.setProblemDefinition(xy);
    ASSERT_EQ(planner.solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(planner.latticeCost(), test::kXyCost);
  }
  EXPECT_TRUE(cfg->hasExactSolution());
  EXPECT_TRUE(xy->hasExactSolution());
}

TEST_F(LatticePlannerTest, TerminationConditionAlreadyTrueReturnsAtOnce) {
  const auto si = makeSpaceInformation(defaultScene());
  auto ss = cfgSetup(si, test::kStart, test::kCfgGoal);
  ss->setup();
  EXPECT_EQ(planner_->solve(ob::plannerAlwaysTerminatingCondition()), ob::PlannerStatus::TIMEOUT);
  EXPECT_EQ(planner_->searchStatus(), SearchStatus::kTimeout);
  EXPECT_EQ(planner_->searchStats().expansions, 0u);
  EXPECT_FALSE(ss->getProblemDefinition()->hasSolution());
  // The message of `mpm plan`'s time limit: one pipeline, one message.
  EXPECT_TRUE(console_.has(ompl::msg::LOG_INFO, "stopped by the time limit")) << console_.all();
  // Stopped after ten polls: ten expansions.
  ob::IterationTerminationCondition ten(10);
  EXPECT_EQ(planner_->solve(ten), ob::PlannerStatus::TIMEOUT);
  EXPECT_EQ(planner_->searchStats().expansions, 10u);
}

TEST_F(LatticePlannerTest, StartAtTheGoalIsATwoStatePath) {
  const auto si = makeSpaceInformation(defaultScene());
  auto ss = cfgSetup(si, test::kCfgGoal, test::kCfgGoal);
  ASSERT_EQ(ss->solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_EQ(planner_->latticeCost(), 0.0);
  EXPECT_EQ(planner_->searchStats().expansions, 0u);
  ASSERT_EQ(ss->getSolutionPath().getStateCount(), 2u);
  EXPECT_EQ(toJoints(*si->getStateSpace(), ss->getSolutionPath().getState(0)), test::kCfgGoal);
  EXPECT_EQ(toJoints(*si->getStateSpace(), ss->getSolutionPath().getState(1)), test::kCfgGoal);
}

TEST_F(LatticePlannerTest, InvalidStartAndGoal) {
  const auto si = makeSpaceInformation(defaultScene());
  const std::vector<double> in_ball = {M_PI, 0.0};  // the arm through obstacle_2 at (-1.5, 0)
  ASSERT_FALSE(si->isValid(state(si, in_ball).get()));

  auto bad_start = cfgSetup(si, in_ball, test::kCfgGoal);
  EXPECT_EQ(bad_start->solve(kTimeLimit), ob::PlannerStatus::INVALID_START);
  EXPECT_EQ(planner_->searchStatus(), SearchStatus::kInvalidStart);
  EXPECT_TRUE(console_.has(ompl::msg::LOG_ERROR, "no valid start state")) << console_.all();

  auto bad_goal = cfgSetup(si, test::kStart, in_ball);
  EXPECT_EQ(bad_goal->solve(kTimeLimit), ob::PlannerStatus::INVALID_GOAL);
  EXPECT_EQ(planner_->message(), "the goal state is in collision");

  auto far = xySetup(si, defaultScene(), test::kStart, 3.0, 0.0, 0.05);
  EXPECT_EQ(far->solve(kTimeLimit), ob::PlannerStatus::INVALID_GOAL);
  EXPECT_NE(planner_->message().find("beyond the arm's reach"), std::string::npos);
  ob::PlannerData data(si);
  planner_->getPlannerData(data);
  EXPECT_EQ(data.properties["search_status VARCHAR"], "invalid_goal");
}

TEST_F(LatticePlannerTest, OffLatticeStartAndGoalAreJoinedByCheckedMotions) {
  const auto si = makeSpaceInformation(defaultScene());
  const std::vector<double> start = {0.3 * kDelta, -0.4 * kDelta};
  const std::vector<double> goal = {test::kCfgGoal[0] + 0.45 * kDelta,
                                    test::kCfgGoal[1] - 0.2 * kDelta};
  auto ss = cfgSetup(si, start, goal);
  ASSERT_EQ(ss->solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION) << planner_->message();
  const og::PathGeometric& path = ss->getSolutionPath();
  const auto& space = *si->getStateSpace();
  ASSERT_EQ(path.getStateCount(), static_cast<std::size_t>(test::kCfgCost) + 3);
  EXPECT_EQ(toJoints(space, path.getState(0)), start);
  EXPECT_EQ(toJoints(space, path.getState(path.getStateCount() - 1)), goal);
  // The joins lead to the nearest lattice points.
  const auto first = toJoints(space, path.getState(1));
  EXPECT_NEAR(first[0], 0.0, 1e-12);
  EXPECT_NEAR(first[1], 0.0, 1e-12);
  const auto last = toJoints(space, path.getState(path.getStateCount() - 2));
  EXPECT_NEAR(last[0], test::kCfgGoal[0], 1e-12);
  EXPECT_NEAR(last[1], test::kCfgGoal[1], 1e-12);
  EXPECT_NEAR(latticePathCost(path), test::kCfgCost + 0.3 + 0.4 + 0.45 + 0.2, 1e-9);
  EXPECT_EQ(planner_->latticeCost(), test::kCfgCost);
  expectValidAtEightChecks(si, path);

  ob::PlannerData data(si);
  planner_->getPlannerData(data);
  ASSERT_EQ(data.numStartVertices(), 1u);
  EXPECT_EQ(toJoints(space, data.getStartVertex(0).getState()), start);
  ASSERT_EQ(data.numGoalVertices(), 1u);
  EXPECT_EQ(toJoints(space, data.getGoalVertex(0).getState()), goal);
}

// The start and the goal are valid and so are their lattice points, but a thin pin stands
// between each and its lattice point: the joins fail, and the planner says so.
TEST_F(LatticePlannerTest, InvalidJoinsAreReported) {
  const double delta = 2 * M_PI / 16;
  const double r = 1.9, a = 0.225 * delta;
  const auto scene =
      inlineScene(planarArm(2, 1.0, sphere("pin", r * std::cos(a), r * std::sin(a), 0.1)));
  const auto si = makeSpaceInformation(scene);
  const std::vector<double> off = {0.45 * delta, 0.0};
  ASSERT_TRUE(si->isValid(state(si, off).get()));
  ASSERT_TRUE(si->isValid(state(si, {0.0, 0.0}).get()));
  ASSERT_FALSE(si->checkMotion(state(si, off).get(), state(si, {0.0, 0.0}).get()));

  auto start = cfgSetup(si, off, {-2 * delta, 0.0});
  planner_->setUnits(16);
  EXPECT_EQ(start->solve(kTimeLimit), ob::PlannerStatus::INVALID_START);
  EXPECT_NE(planner_->message().find("straight motion from the start state"), std::string::npos)
      << planner_->message();
  EXPECT_TRUE(console_.has(ompl::msg::LOG_ERROR, "straight motion from the start state"));

  auto goal = cfgSetup(si, {-2 * delta, 0.0}, off);
  planner_->setUnits(16);
  EXPECT_EQ(goal->solve(kTimeLimit), ob::PlannerStatus::INVALID_GOAL);
  EXPECT_NE(planner_->message().find("to the goal state is in collision"), std::string::npos)
      << planner_->message();

  // With a goal tolerance the search looks for a lattice point whose join is valid: the
  // next one up, one step further, joined from the other side of the pin.
  planner_->setGoalTolerance(1.0 * delta);
  ASSERT_EQ(goal->solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION) << planner_->message();
  const auto& path = goal->getSolutionPath();
  const auto last = toJoints(*si->getStateSpace(), path.getState(path.getStateCount() - 2));
  EXPECT_NEAR(last[0], delta, 1e-12);
  expectValidAtEightChecks(si, path);
}

TEST_F(LatticePlannerTest, ExhaustedLatticeIsNotATimeout) {
  // Two posts fence the first link in: it cannot turn more than about 45 degrees either way.
  const auto scene = inlineScene(planarArm(2, 1.0,
                                           mpm::test::box("north", 0.5, 0.5, 0.08, 0.08) +
                                               mpm::test::box("south", 0.5, -0.5, 0.08, 0.08)));
  const auto si = makeSpaceInformation(scene);
  auto ss = cfgSetup(si, {0.0, 0.0}, {M_PI - 0.5, 0.0});
  planner_->setUnits(32);
  planner_->setPrefixHeuristic(false);  // explore the pocket, rather than prove it at once
  const ob::PlannerStatus status = ss->solve(kTimeLimit);
  EXPECT_NE(status, ob::PlannerStatus::TIMEOUT);
  EXPECT_EQ(status, ob::PlannerStatus::ABORT);  // OMPL 1.5.2: no INFEASIBLE
  EXPECT_EQ(planner_->searchStatus(), SearchStatus::kNoPath);
  EXPECT_TRUE(console_.has(ompl::msg::LOG_WARN, "every lattice configuration reachable"));
  ob::PlannerData data(si);
  planner_->getPlannerData(data);
  EXPECT_EQ(data.properties["lattice_exhausted BOOLEAN"], "1");
  EXPECT_EQ(data.properties["search_status VARCHAR"], "no_path");
  EXPECT_EQ(data.properties.count("lattice_cost REAL"), 0u);
  EXPECT_GT(data.numVertices(), 10u);  // the explored pocket
}

TEST_F(LatticePlannerTest, ExpansionLimitIsATimeoutWithItsOwnStatus) {
  const auto si = makeSpaceInformation(defaultScene());
  auto ss = cfgSetup(si, test::kStart, test::kCfgGoal);
  planner_->setMaxExpansions(10);
  EXPECT_EQ(ss->solve(kTimeLimit), ob::PlannerStatus::TIMEOUT);
  EXPECT_EQ(planner_->searchStatus(), SearchStatus::kExpansionLimit);
  EXPECT_EQ(planner_->searchStats().expansions, 10u);
  EXPECT_TRUE(console_.has(ompl::msg::LOG_INFO, "stopped by the expansion limit"));
  ob::PlannerData data(si);
  planner_->getPlannerData(data);
  EXPECT_EQ(data.properties["lattice_exhausted BOOLEAN"], "0");
  EXPECT_EQ(data.properties["search_status VARCHAR"], "expansion_limit");
}

// The planner's own time limit stops the search whatever the termination condition says:
// a limit far below the set-up time stops it at the first check, before any expansion.
TEST_F(LatticePlannerTest, OwnTimeLimitStopsTheSearch) {
  const auto si = makeSpaceInformation(defaultScene());
  auto ss = cfgSetup(si, test::kStart, test::kCfgGoal);
  planner_->setTimeLimit(1e-9);
  EXPECT_EQ(ss->solve(kTimeLimit), ob::PlannerStatus::TIMEOUT);
  EXPECT_EQ(planner_->searchStatus(), SearchStatus::kTimeout);
  EXPECT_EQ(planner_->searchStats().expansions, 0u);
  EXPECT_THROW(planner_->setTimeLimit(-1.0), std::invalid_argument);
  EXPECT_THROW(planner_->setTimeLimit(std::nan("")), std::invalid_argument);
  planner_->setTimeLimit(0.0);  // off: the same task is solved
  EXPECT_EQ(ss->solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION);
}

// The exported tree: one parent edge into every state but the start, and following them
// back from the goal gives the solution path, for eager and lazy search.
TEST_F(LatticePlannerTest, PlannerDataHoldsTheSearchTree) {
  const auto si = makeSpaceInformation(defaultScene());
  for (bool lazy : {false, true}) {
    SCOPED_TRACE(lazy ? "lazy" : "eager");
    auto ss = cfgSetup(si, test::kStart, test::kCfgGoal);
    planner_->setLazy(lazy);
    ASSERT_EQ(ss->solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION);
    ob::PlannerData data(si);
    planner_->getPlannerData(data);
    ASSERT_EQ(data.numStartVertices(), 1u);
    ASSERT_EQ(data.numGoalVertices(), 1u);
    EXPECT_EQ(data.numEdges(), data.numVertices() - 1);
    EXPECT_GT(data.numVertices(), ss->getSolutionPath().getStateCount());
    std::vector<unsigned int> in;
    for (unsigned int v = 0; v < data.numVertices(); ++v) {
      EXPECT_EQ(data.getIncomingEdges(v, in), data.isStartVertex(v) ? 0u : 1u) << v;
    }
    std::vector<std::vector<double>> back;
    unsigned int v = data.getGoalIndex(0);
    while (true) {
      back.push_back(toJoints(*si->getStateSpace(), data.getVertex(v).getState()));
      if (data.getIncomingEdges(v, in) == 0) break;
      v = in.front();
    }
    EXPECT_TRUE(data.isStartVertex(v));
    const auto& path = ss->getSolutionPath();
    ASSERT_EQ(back.size(), path.getStateCount());
    for (std::size_t k = 0; k < back.size(); ++k) {
      const auto expected =
          toJoints(*si->getStateSpace(), path.getState(path.getStateCount() - 1 - k));
      EXPECT_NEAR(back[k][0], expected[0], 1e-12) << k;
      EXPECT_NEAR(back[k][1], expected[1], 1e-12) << k;
    }
    const SearchStats& stats = planner_->searchStats();
    EXPECT_EQ(data.properties["expansions INTEGER"], std::to_string(stats.expansions));
    EXPECT_EQ(data.properties["generated INTEGER"], std::to_string(stats.generated));
    EXPECT_EQ(data.properties["edge_evaluations INTEGER"], std::to_string(stats.edge_evaluations));
    EXPECT_EQ(data.properties["collision_checks INTEGER"], std::to_string(stats.collision_checks));
    EXPECT_EQ(std::stod(data.properties["lattice_cost REAL"]), test::kCfgCost);
    EXPECT_EQ(data.properties["lattice_exhausted BOOLEAN"], "0");
    EXPECT_EQ(data.properties["search_status VARCHAR"], "solved");
    EXPECT_EQ(std::stod(data.properties["best cost REAL"]), test::kCfgCost);
  }
}

TEST_F(LatticePlannerTest, WithoutTheTreePlannerDataIsThePath) {
  const auto si = makeSpaceInformation(defaultScene());
  auto ss = cfgSetup(si, test::kStart, test::kCfgGoal);
  planner_->setExportTree(false);
  ASSERT_EQ(ss->solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION);
  ob::PlannerData data(si);
  planner_->getPlannerData(data);
  EXPECT_EQ(data.numVertices(), ss->getSolutionPath().getStateCount());
  EXPECT_EQ(data.numEdges(), data.numVertices() - 1);
}

// Benchmark samples progress properties from another thread while solve() runs.
TEST_F(LatticePlannerTest, ProgressPropertiesCanBeReadWhileSolving) {
  const auto si = makeSpaceInformation(defaultScene());
  auto ss = cfgSetup(si, test::kStart, test::kCfgGoal);
  ss->setup();
  const auto& properties = planner_->getPlannerProgressProperties();
  ASSERT_EQ(properties.count("expansions INTEGER"), 1u);
  ASSERT_EQ(properties.count("best cost REAL"), 1u);
  EXPECT_EQ(properties.at("expansions INTEGER")(), "0");
  std::atomic<bool> done{false};
  std::uint64_t last_seen = 0;
  bool monotone = true;
  std::thread reader([&] {
    while (!done) {
      for (const auto& [name, read] : properties) {
        const std::string value = read();
        if (name == "expansions INTEGER") {
          const std::uint64_t n = std::stoull(value);
          monotone &= n >= last_seen;
          last_seen = n;
        }
      }
    }
  });
  const auto status = planner_->solve(kTimeLimit);
  done = true;
  reader.join();
  ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(monotone);
  EXPECT_EQ(properties.at("expansions INTEGER")(),
            std::to_string(planner_->searchStats().expansions));
  EXPECT_EQ(std::stod(properties.at("best cost REAL")()), test::kCfgCost);
}

// A goal the lattice layer does not know: its isSatisfied() is the goal test, heuristic 0.
class ElbowFoldedGoal : public ob::GoalRegion {
 public:
  explicit ElbowFoldedGoal(const ob::SpaceInformationPtr& si) : ob::GoalRegion(si) {
    setThreshold(0.0);
  }
  double distanceGoal(const ob::State* st) const override {
    const auto q = toJoints(*si_->getStateSpace(), st);
    return std::max(0.0, 2.0 - q[1]);  // reached when the elbow is at 2 rad or more
  }
  bool isSatisfied(const ob::State* st) const override { return distanceGoal(st) <= 0.0; }
};

TEST_F(LatticePlannerTest, OtherGoalRegionsUseTheirOwnTest) {
  const auto si = makeSpaceInformation(defaultScene());
  og::SimpleSetup ss(si);
  ss.setStartState(state(si, test::kStart));
  ss.setGoal(std::make_shared<ElbowFoldedGoal>(si));
  auto planner = std::make_shared<LatticePlanner>(si);
  planner->setUnits(64);  // a small lattice keeps the brute-force reference quick
  ss.setPlanner(planner);
  ASSERT_EQ(ss.solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION) << planner->message();
  const auto& path = ss.getSolutionPath();
  EXPECT_TRUE(ss.getGoal()->isSatisfied(path.getState(path.getStateCount() - 1)));
  expectValidAtEightChecks(si, path, 64);
  // Optimal: the brute-force reference with the same goal test.
  mujoco::CollisionChecker checker(defaultScene());
  const Lattice lattice(64, defaultScene()->jointRanges());
  const auto reference = mpm::test::bruteForceCost(
      checker, mpm::test::worldOf(lattice, 8, CostModel::unit()), {0, 0},
      [&](const LatticeConfig& c) { return lattice.toRadians(1, c[1]) >= 2.0; });
  ASSERT_TRUE(reference.has_value());
  EXPECT_EQ(planner->latticeCost(), *reference);
}

TEST_F(LatticePlannerTest, GoalToleranceAcceptsLatticePointsNearTheGoal) {
  const auto si = makeSpaceInformation(defaultScene());
  auto ss = cfgSetup(si, test::kStart, test::kCfgGoal);
  planner_->setGoalTolerance(5.5 * kDelta);  // L1 of at most 5 units
  ASSERT_EQ(ss->solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION);
  const auto& path = ss->getSolutionPath();
  const auto& space = *si->getStateSpace();
  EXPECT_EQ(toJoints(space, path.getState(path.getStateCount() - 1)), test::kCfgGoal);
  const auto lattice_end = path.getState(path.getStateCount() - 2);
  const double gap = si->distance(lattice_end, path.getState(path.getStateCount() - 1));
  EXPECT_LE(gap, 5.5 * kDelta);
  EXPECT_GT(gap, 0.0);
  expectValidAtEightChecks(si, path);
  mujoco::CollisionChecker checker(defaultScene());
  const Lattice lattice(256, defaultScene()->jointRanges());
  const LatticeConfig goal = lattice.nearest(test::kCfgGoal);
  const auto reference = mpm::test::bruteForceCost(
      checker, mpm::test::worldOf(lattice, 8, CostModel::unit()), {0, 0},
      [&](const LatticeConfig& c) { return lattice.distance(c, goal) <= 5; });
  ASSERT_TRUE(reference.has_value());
  EXPECT_EQ(planner_->latticeCost(), *reference);
  EXPECT_LT(planner_->latticeCost(), test::kCfgCost);
}

//---- Anytime (ARA*) ----------------------------------------------------------------------

class AnytimeLatticePlannerTest : public LatticePlannerTest {
 protected:
  /// The paper's first 2-link task, whose Weighted A* paths detour (see the shortcut test).
  std::unique_ptr<og::SimpleSetup> detourSetup() {
    const auto scene = mujoco::Scene::load(mujoco::SceneSource::fromParts(
        scenePath("robots/arm2_cylinder.xml"), scenePath("maps/experiment_first.xml")));
    si_ = makeSpaceInformation(scene);
    auto ss = cfgSetup(si_, {0.0, 0.0}, {-57 * kDelta, 21 * kDelta});
    planner_->setAnytime(true);
    planner_->setInitialWeight(3.0);
    planner_->setWeightStep(0.5);
    ss->setup();
    return ss;
  }

  struct Reported {
    double cost;     ///< the objective's (path length, radians)
    double lattice;  ///< latticePathCost of the states
    std::size_t states;
  };

  ob::SpaceInformationPtr si_;
};

// Every cheaper path reaches the problem definition and the intermediate-solution callback,
// in the order found; the last one is the optimum, proven, and the solution path.
TEST_F(AnytimeLatticePlannerTest, ReportsEveryCheaperPathInOrder) {
  auto ss = detourSetup();
  std::vector<Reported> reported;
  ss->getProblemDefinition()->setIntermediateSolutionCallback(
      [&](const ob::Planner* planner, const std::vector<const ob::State*>& states, ob::Cost cost) {
        EXPECT_EQ(planner, planner_.get());
        og::PathGeometric path(si_);
        for (const ob::State* state : states) path.append(state);
        reported.push_back({cost.value(), latticePathCost(path), states.size()});
      });
  ASSERT_EQ(ss->solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION) << planner_->message();
  EXPECT_TRUE(planner_->provenOptimal());

  // The solutions ARA*'s iterations found, the strictly cheaper ones published.
  std::vector<double> cheaper;
  for (const AnytimeSolution& s : planner_->anytimeSolutions()) {
    if (cheaper.empty() || s.cost < cheaper.back()) cheaper.push_back(s.cost);
  }
  ASSERT_GE(cheaper.size(), 2u) << "the task must improve at least once";
  ASSERT_EQ(reported.size(), cheaper.size());
  EXPECT_EQ(ss->getProblemDefinition()->getSolutionCount(), cheaper.size());
  for (std::size_t i = 0; i < reported.size(); ++i) {
    SCOPED_TRACE("solution " + std::to_string(i));
    // Start and goal are lattice points: the path length is the lattice cost in radians.
    EXPECT_NEAR(reported[i].lattice, cheaper[i], 1e-9);
    EXPECT_NEAR(reported[i].cost, cheaper[i] * kDelta, 1e-9);
    EXPECT_EQ(reported[i].states, static_cast<std::size_t>(cheaper[i]) + 1);
  }

  // The optimum: A* on the same task.
  LatticePlanner astar(si_);
  astar.setProblemDefinition(ss->getProblemDefinition());
  ASSERT_EQ(astar.solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_EQ(planner_->latticeCost(), astar.latticeCost());
  EXPECT_EQ(cheaper.back(), astar.latticeCost());
  EXPECT_NEAR(latticePathCost(ss->getSolutionPath()), astar.latticeCost(), 1e-9);
  expectValidAtEightChecks(si_, ss->getSolutionPath());

  ob::PlannerData data(si_);
  planner_->getPlannerData(data);
  EXPECT_EQ(data.properties["proven_optimal BOOLEAN"], "1");
  EXPECT_EQ(data.properties["final_weight REAL"],
            ompl::toString(planner_->anytimeSolutions().back().weight));
  EXPECT_EQ(data.properties["solutions INTEGER"],
            std::to_string(planner_->anytimeSolutions().size()));
  const auto& progress = planner_->getPlannerProgressProperties();
  ASSERT_EQ(progress.count("current weight REAL"), 1u);
  EXPECT_EQ(std::stod(progress.at("current weight REAL")()),
            planner_->anytimeSolutions().back().weight);

  // Every published path's time and cost, in order, also as the run property.
  const auto& published = planner_->publishedSolutions();
  ASSERT_EQ(published.size(), cheaper.size());
  std::ostringstream expected;
  expected.precision(17);
  for (std::size_t i = 0; i < published.size(); ++i) {
    EXPECT_EQ(published[i].second, cheaper[i]);
    EXPECT_GT(published[i].first, i > 0 ? published[i - 1].first : 0.0);
    expected << (i > 0 ? ";" : "") << published[i].first << ":" << published[i].second;
  }
  EXPECT_EQ(data.properties["published_solutions VARCHAR"], expected.str());
}

// A published path that satisfies the objective's cost threshold ends the search: the
// lattice cost in units maps exactly onto the path length in radians (x 2 pi / units).
TEST_F(AnytimeLatticePlannerTest, StopsOnceTheObjectiveIsSatisfied) {
  auto ss = detourSetup();
  ASSERT_EQ(ss->solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION);
  const double first = planner_->anytimeSolutions().front().cost;
  const double optimum = planner_->latticeCost();
  ASSERT_GT(first, optimum);

  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si_);
  objective->setCostThreshold(ob::Cost(first * kDelta + 1e-6));
  ss->getProblemDefinition()->setOptimizationObjective(objective);
  ss->getProblemDefinition()->clearSolutionPaths();
  ASSERT_EQ(ss->solve(kTimeLimit), ob::PlannerStatus::EXACT_SOLUTION);
  ASSERT_EQ(planner_->anytimeSolutions().size(), 1u);
  EXPECT_EQ(planner_->latticeCost(), first);
  EXPECT_FALSE(planner_->provenOptimal());
  EXPECT_EQ(planner_->searchStatus(), SearchStatus::kSolved);
}

// Stopped between iterations: the best path so far, EXACT_SOLUTION, not proven optimal.
TEST_F(AnytimeLatticePlannerTest, StoppedBetweenIterationsKeepsTheBestSoFar) {
  auto ss = detourSetup();
  bool reported = false;
  ss->getProblemDefinition()->setIntermediateSolutionCallback(
      [&](const ob::Planner*, const std::vector<const ob::State*>&, ob::Cost) { reported = true; });
  const ob::PlannerTerminationCondition once_reported([&] { return reported; });
  ASSERT_EQ(planner_->solve(once_reported), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_FALSE(planner_->provenOptimal());
  ASSERT_EQ(planner_->anytimeSolutions().size(), 1u);
  EXPECT_EQ(planner_->latticeCost(), planner_->anytimeSolutions().front().cost);
  EXPECT_EQ(ss->getProblemDefinition()->getSolutionCount(), 1u);
  EXPECT_EQ(planner_->currentWeight(), 2.5);  // the iteration it stopped in
  ob::PlannerData data(si_);
  planner_->getPlannerData(data);
  EXPECT_EQ(data.properties["proven_optimal BOOLEAN"], "0");
}

// Stopped before any path: TIMEOUT, as the other searches.
TEST_F(AnytimeLatticePlannerTest, StoppedBeforeAnyPathIsATimeout) {
  auto ss = detourSetup();
  EXPECT_EQ(planner_->solve(ob::PlannerTerminationCondition([] { return true; })),
            ob::PlannerStatus::TIMEOUT);
  EXPECT_TRUE(planner_->anytimeSolutions().empty());
  EXPECT_EQ(ss->getProblemDefinition()->getSolutionCount(), 0u);
}

}  // namespace
}  // namespace mpm::bridge
