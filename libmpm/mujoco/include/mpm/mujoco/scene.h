#pragma once
// A MuJoCo model of an arm, loaded once and shared read-only (one const mjModel, one mjData
// per thread): where its hinge joints are, their ranges, the end-effector site, and how far
// the end effector can be from each joint axis.

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "mpm/lattice/lattice.h"
#include "mpm/lattice/lattice_planner.h"

struct mjModel_;
typedef struct mjModel_ mjModel;

namespace mpm::mujoco {

/// Bad input: unreadable or malformed files, a model that is not an arm mpm can plan for.
/// The message names the file and the problem.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where a scene comes from: a complete MJCF file, a robot file plus a map file composed at
/// load time (no file is edited or copied), or an MJCF string (tests).
struct SceneSource {
  std::string scene_file;
  std::string robot_file;
  std::string map_file;
  std::string xml;   ///< inline MJCF, used when no file is named
  std::string site;  ///< end-effector site; empty: the site named "ee", else the only site

  static SceneSource fromFile(std::string path) { return {std::move(path), {}, {}, {}, {}}; }
  static SceneSource fromParts(std::string robot, std::string map) {
    return {{}, std::move(robot), std::move(map), {}, {}};
  }
  static SceneSource fromString(std::string xml) { return {{}, {}, {}, std::move(xml), {}}; }
  /// "robot R + map M", "scene F" or "inline MJCF": how the source appears in messages.
  std::string describe() const;
};

struct ArmJoint {
  std::string name;
  int joint_id = -1;
  int qpos_address = -1;
  bool wraps = false;
  double lower = 0.0, upper = 0.0;  ///< radians; only when !wraps
};

class Scene {
 public:
  /// The most joints an arm may have: seven joints of a full turn at
  /// Lattice::kDefaultUnits and the previous action fill 60 bits of the lattice's 64-bit
  /// state key; eight would need 69. (Wider ranges or finer lattices may fit fewer: the
  /// lattice checks its own key.)
  static constexpr std::size_t kMaxJoints = 7;

  /// Throws SceneError with a message naming the file and the problem.
  static std::shared_ptr<const Scene> load(const SceneSource& source);
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  const mjModel& model() const { return *model_; }
  const SceneSource& source() const { return source_; }
  const std::vector<ArmJoint>& joints() const { return joints_; }
  std::size_t dof() const { return joints_.size(); }
  int siteId() const { return site_id_; }
  const std::string& siteName() const { return site_name_; }
  /// Bounds on the end effector's distance to each joint axis, and the base position.
  const ArmReach& reach() const { return reach_; }
  /// The joints as a lattice sees them.
  std::vector<JointRange> jointRanges() const;
  /// Name of geom `id`, or "geom <id>" if it has none.
  std::string geomName(int id) const;

 private:
  Scene() = default;
  void findArm();
  mjModel* model_ = nullptr;
  SceneSource source_;
  std::vector<ArmJoint> joints_;
  int site_id_ = -1;
  std::string site_name_;
  ArmReach reach_;
};

}  // namespace mpm::mujoco
