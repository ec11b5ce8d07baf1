#pragma once
// Collision of one configuration with MuJoCo: set the joint positions, run kinematics and
// collision detection only (mj_kinematics + mj_collision gives exactly the contacts of
// mj_forward at a fraction of its cost); a configuration collides iff there is a contact.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "mpm/lattice/arm_checker.h"
#include "mpm/mujoco/scene.h"

struct mjData_;
typedef struct mjData_ mjData;

namespace mpm::mujoco {

struct Contact {
  std::string geom1, geom2;
  double depth = 0.0;  ///< penetration depth (>= 0)
};

/// Owns one mjData: cheap to create, one per thread, not thread-safe itself.
class CollisionChecker : public ArmChecker {
 public:
  explicit CollisionChecker(std::shared_ptr<const Scene> scene);
  ~CollisionChecker() override;
  CollisionChecker(const CollisionChecker&) = delete;
  CollisionChecker& operator=(const CollisionChecker&) = delete;

  std::size_t dof() const override { return scene_->dof(); }
  bool isColliding(const double* q) override;
  std::array<double, 3> endEffector(const double* q) override;
  /// Contacts between geoms that only the first `joints` joints move (or none): MuJoCo
  /// places a body from its ancestors' joints alone, so those contacts do not depend on
  /// the later joints' values.
  bool isPrefixColliding(const double* q, std::size_t joints) override;
  bool checksPrefixes() const override { return true; }
  /// Every contact at `q`, for reports (replay, diagnostics).
  std::vector<Contact> contacts(const double* q);

  const Scene& scene() const { return *scene_; }

 private:
  void setConfiguration(const double* q);
  std::shared_ptr<const Scene> scene_;
  mjData* data_ = nullptr;
  /// Per geom: 1 + the index of the last arm joint that moves it, 0 for static geoms.
  std::vector<int> geom_level_;
  std::vector<double> prefix_q_;  ///< scratch: the prefix padded with zeros
};

}  // namespace mpm::mujoco
