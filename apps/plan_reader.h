#pragma once
// Reads back the PLAN.json that `mpm plan --path-out` writes (plan_json.h), for the commands
// that draw or replay a plan. Every error names the file and the field.

#include <optional>
#include <string>
#include <vector>

#include "mpm/lattice/lattice.h"
#include "mpm/lattice/task.h"

namespace mpm::apps {

struct PlanFile {
  std::string name;                       ///< the file, as given
  std::string status;                     ///< "solved", "no_path", ...
  std::vector<std::vector<double>> path;  ///< radians, start first; empty unless solved
  std::vector<LatticeConfig> path_units;  ///< lattice values at `units` per turn
  int units = 0;                          ///< request.units
  std::string scene;                      ///< request.scene: where it was planned
  LatticeConfig start_units;              ///< request.start_units
  std::optional<LatticeConfig> goal_units;
  std::optional<EndEffectorGoal> goal_xy;
  std::optional<PositionGoal> goal_xyz;
  std::optional<PoseGoal> goal_pose;  ///< its quaternion normalised
};

/// Throws std::runtime_error naming the file and the field on an unreadable file, bad JSON,
/// a missing or malformed field, or rows of different lengths.
PlanFile readPlanFile(const std::string& path);

/// Throws std::runtime_error unless the plan fits the arm of `joints`: as many joints (the
/// scene is named in the message), every configuration of 'path' within the joints' ranges
/// (cli/joint_values.h), every lattice value on the lattice of the plan's units.
void requireFits(const PlanFile& plan, const std::vector<JointRange>& joints,
                 const std::string& scene);

/// A note for stderr when the plan records another scene than `scene` (a description as
/// SceneSource::describe() gives it), else empty: a plan drawn or replayed on the wrong
/// obstacles is misleading. (Paths written differently for one file also differ here.)
std::string otherSceneNote(const PlanFile& plan, const std::string& scene);

}  // namespace mpm::apps
