// mpm_checker_benchmark: what the bridge's validity checker and motion validator cost an
// OMPL planner, for docs/PERFORMANCE.md. Runs one planner (by mpm bench's names) on the
// first tasks of a task file with the same seed under four set-ups of the same scene and
// resolution, and prints the median solve time of each:
//   space     makeSpaceInformation(scene) as every planner gets it (native checker where the
//             model fits, motions certified by clearance)
//   sampled   the same, every state of a motion checked
//   mujoco    MuJoCo's checker, certified (MuJoCo bounds no distance: sampled)
//   bare      a plain StateValidityChecker calling one native checker, no pool, with the
//             motion validator checking every state through si->isValid
// The checkers answer alike, so with one seed every set-up grows the same tree: the times
// compare the checking alone.
#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <set>

#include <ompl/base/StateValidityChecker.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "bench/planner_specs.h"
#include "cli/arguments.h"
#include "cli/exit_codes.h"
#include "cli/scene_options.h"
#include "cli/task_files.h"
#include "cli/tool_main.h"
#include "mpm/bridge/motion_validator.h"
#include "mpm/bridge/spatial_goal_region.h"
#include "mpm/bridge/state_space.h"
#include "mpm/mujoco/arm_checker_factory.h"

namespace {

using namespace mpm;
namespace ob = ompl::base;
namespace og = ompl::geometric;

const char kUsage[] =
    "usage: mpm_checker_benchmark [scene options] --tasks FILE [--first N] [--runs R]\n"
    "                             [--planner P] [--checks-per-step C] [--time-limit S]\n"
    "  --planner P: one of mpm bench's planner names (default rrtconnect)\n"
    "  --runs R: seeds 1..R per task (default 5)\n";

// One native checker, asked directly: what a user would write without the bridge.
class BareChecker : public ob::StateValidityChecker {
 public:
  BareChecker(const ob::SpaceInformationPtr& si, std::shared_ptr<const mujoco::Scene> scene)
      : ob::StateValidityChecker(si), checker_(mujoco::makeArmChecker(std::move(scene))) {}
  bool isValid(const ob::State* state) const override {
    bridge::copyToJoints(*si_->getStateSpace(), state, q_.data());
    return !checker_->isColliding(q_.data());
  }

 private:
  std::unique_ptr<ArmChecker> checker_;
  mutable std::vector<double> q_ = std::vector<double>(64);
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int run(const std::vector<std::string>& argv) {
  std::set<std::string> valued = {"tasks",   "first",           "runs",
                                  "planner", "checks-per-step", "time-limit"};
  for (const auto& n : cli::sceneOptionNames()) valued.insert(n);
  const cli::Arguments args(argv, valued, {});
  if (!args.has("tasks")) throw cli::UsageError("--tasks is required");
  const int runs = static_cast<int>(args.integer("runs", 5, 1, 100000));
  const int checks =
      static_cast<int>(args.integer("checks-per-step", Lattice::kDefaultChecksPerStep, 1, 1024));
  const double time_limit = args.number("time-limit", 10.0, 1e-3, 1e6);
  const auto specs = apps::parsePlannerList(args.text("planner").value_or("rrtconnect"));
  const std::string file = *args.text("tasks");
  TaskSet set = cli::loadTasks(file);
  const auto scene = mujoco::Scene::load(cli::sceneSource(args));
  requireCompatible(set, scene->dof(), set.scene.units, file);
  const int units = set.scene.units;
  const Lattice lattice(units, scene->jointRanges());
  if (args.has("first")) {
    set.tasks.resize(std::min<std::size_t>(set.tasks.size(), args.integer("first", 1, 1, 1 << 30)));
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // reseeding complains at every run

  struct Setup {
    std::string name;
    ob::SpaceInformationPtr si;
    std::vector<double> times;
    int solved = 0;
  };
  auto space = [&](mujoco::CheckerKind kind, bridge::MotionCheck mode) {
    bridge::SpaceOptions o;
    o.checks_per_step = checks;
    o.units = units;
    o.checker = kind;
    o.motion_check = mode;
    return bridge::makeSpaceInformation(scene, o);
  };
  auto bare = std::make_shared<ob::SpaceInformation>(bridge::makeStateSpace(*scene));
  bare->setStateValidityChecker(std::make_shared<BareChecker>(bare, scene));
  auto validator = std::make_shared<bridge::MujocoMotionValidator>(bare);
  validator->setChecksPerStep(checks, units);
  bare->setMotionValidator(validator);
  bare->setup();
  std::vector<Setup> setups = {
      {"space", space(mujoco::CheckerKind::kNative, bridge::MotionCheck::kCertified), {}, 0},
      {"sampled", space(mujoco::CheckerKind::kNative, bridge::MotionCheck::kSampled), {}, 0},
      {"mujoco", space(mujoco::CheckerKind::kMujoco, bridge::MotionCheck::kCertified), {}, 0},
      {"bare", bare, {}, 0}};

  for (const TaskRecord& task : set.tasks) {
    for (int r = 1; r <= runs; ++r) {
      for (Setup& s : setups) {
        ompl::RNG::setSeed(r);
        og::SimpleSetup ss(s.si);
        ob::ScopedState<> start(s.si);
        bridge::copyFromJoints(*s.si->getStateSpace(), lattice.toRadians(task.task.start),
                               start.get());
        if (const auto* cfg = std::get_if<ConfigurationGoal>(&task.task.goal)) {
          ob::ScopedState<> goal(s.si);
          bridge::copyFromJoints(*s.si->getStateSpace(), lattice.toRadians(cfg->config),
                                 goal.get());
          ss.setStartAndGoalStates(start, goal);
        } else {
          ss.setStartState(start);
          ss.setGoal(bridge::makeEndEffectorGoal(s.si, scene, task.task.goal));
        }
        ss.setPlanner(apps::makePlanner(specs.front(), s.si));
        ss.setup();
        const auto begin = std::chrono::steady_clock::now();
        const bool solved = ss.solve(time_limit) == ob::PlannerStatus::EXACT_SOLUTION;
        s.times.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin)
                .count());
        s.solved += solved;
      }
    }
  }
  std::cout << "scene: " << scene->source().describe() << "\ntasks: " << file << ", "
            << set.tasks.size() << " x " << runs << " seeds; " << specs.front().text << ", "
            << checks << " checks per step at " << units << " units\n";
  const double bare_median = median(setups.back().times);
  for (const Setup& s : setups) {
    std::cout << std::left << std::setw(8) << s.name << " median " << std::fixed
              << std::setprecision(2) << median(s.times) << " ms  (x" << std::setprecision(2)
              << median(s.times) / bare_median << " of bare), solved " << s.solved << "/"
              << s.times.size() << "\n";
  }
  return cli::kExitSolved;
}

}  // namespace

int main(int argc, char** argv) {
  return mpm::cli::toolMain("mpm_checker_benchmark", kUsage, argc, argv, run);
}
