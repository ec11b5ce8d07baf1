// mpm replay: the source paper's simulator check of a plan, headless: drive the arm along
// the plan at K sub-steps per step in MuJoCo and report every contact (CollisionChecker's:
// MuJoCo's and those of the exact capsule-box test).
#include <algorithm>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/arguments.h"
#include "cli/exit_codes.h"
#include "cli/scene_options.h"
#include "commands.h"
#include "mpm/mujoco/plan_replay.h"
#include "plan_json.h"
#include "plan_reader.h"

namespace mpm::apps {
namespace {

// Replay's 1 means "the plan collides" (so `mpm replay ... && deploy` reads naturally); its
// input errors, 1 for every other command, take a code of their own.
constexpr int kExitContact = 1;
constexpr int kExitReplayInputError = 9;

const char kUsage[] =
    "usage: mpm replay [scene options] --path PLAN.json [--substeps K] [--json]\n"
    "Drives the arm along a plan that `mpm plan --path-out` wrote, at K configurations per\n"
    "step (joint angles set, MuJoCo kinematics and collision detection, no dynamics), and\n"
    "reports every contact: step, sub-step, the two geoms, the penetration depth. A capsule\n"
    "crossing a box is a contact too where MuJoCo 2.2.2 misses it (found by mpm's exact\n"
    "capsule-box test, and marked so).\n"
    "Exit code 0: no contact; 1: contacts; 9: a file is missing or invalid; 2: usage.\n"
    "Give the scene options the plan was made with.\n\n"
    "  --substeps K   configurations checked per step (default 64)\n"
    "  --json         print one JSON object instead of the report\n"
    "scene options:\n";

int replay(const std::vector<std::string>& argv) {
  std::set<std::string> valued = {"path", "substeps"};
  for (const auto& n : cli::sceneOptionNames()) valued.insert(n);
  const cli::Arguments args(argv, valued, {"json"});
  if (!args.has("path")) throw cli::UsageError("--path is required");
  const int substeps = static_cast<int>(args.integer("substeps", 64, 1, 1 << 20));

  const auto scene = mujoco::Scene::load(cli::sceneSource(args));
  const PlanFile plan = readPlanFile(*args.text("path"));
  requireFits(plan, scene->jointRanges(), scene->source().describe());
  if (const std::string note = otherSceneNote(plan, scene->source().describe()); !note.empty()) {
    std::cerr << "mpm replay: " << note << "\n";
  }
  if (plan.path.empty()) {
    throw std::runtime_error("plan file '" + plan.name + "' has no path (status " + plan.status +
                             "): nothing to replay");
  }
  mujoco::CollisionChecker checker(scene);
  const mujoco::ReplayReport report = mujoco::replayPlan(checker, plan.path, substeps);
  const std::size_t steps = plan.path.size() - 1;

  if (args.flag("json")) {
    nlohmann::ordered_json contacts = nlohmann::ordered_json::array();
    for (const auto& c : report.contacts) {
      contacts.push_back({{"step", c.step},
                          {"substep", c.substep},
                          {"geom1", c.contact.geom1},
                          {"geom2", c.contact.geom2},
                          {"depth", c.contact.depth},
                          {"exact", c.contact.exact}});
    }
    nlohmann::ordered_json j = {{"clean", report.clean()},
                                {"plan", plan.name},
                                {"scene", scene->source().describe()},
                                {"steps", steps},
                                {"substeps", substeps},
                                {"configurations", report.configurations},
                                {"contacts", contacts}};
    std::cout << formatJson(j);
  } else {
    std::size_t touching = 0;  // configurations with at least one contact
    const mujoco::ReplayContact* deepest = nullptr;
    for (std::size_t i = 0; i < report.contacts.size(); ++i) {
      const auto& c = report.contacts[i];
      std::cout << "contact at step " << c.step << " sub-step " << c.substep << ": "
                << c.contact.geom1 << " - " << c.contact.geom2 << ", depth " << c.contact.depth
                << " m" << (c.contact.exact ? " (exact capsule-box test)" : "") << "\n";
      if (i == 0 || c.step != report.contacts[i - 1].step ||
          c.substep != report.contacts[i - 1].substep) {
        ++touching;
      }
      if (!deepest || c.contact.depth > deepest->contact.depth) deepest = &c;
    }
    const std::string checked = std::to_string(report.configurations) + " configurations (" +
                                std::to_string(steps) + " steps x " + std::to_string(substeps) +
                                " sub-steps, and the goal)";
    if (report.clean()) {
      std::cout << "clean: no contact in " << checked << "\n";
    } else {
      std::cout << "collides: " << report.contacts.size() << " contacts in " << touching << " of "
                << checked << "; deepest " << deepest->contact.depth << " m at step "
                << deepest->step << " sub-step " << deepest->substep << "\n";
    }
  }
  return report.clean() ? cli::kExitSolved : kExitContact;
}

int runReplay(const std::vector<std::string>& argv) {
  try {
    return replay(argv);
  } catch (const cli::UsageError&) {
    throw;
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const std::exception& e) {
    std::cerr << "mpm replay: " << e.what() << "\n";
    return kExitReplayInputError;
  }
}

std::string usage() { return std::string(kUsage) + cli::sceneOptionsUsage(); }

}  // namespace

const Command kReplayCommand{"replay", "check a plan in MuJoCo at fine sub-steps, report contacts",
                             &usage, &runReplay};

}  // namespace mpm::apps
