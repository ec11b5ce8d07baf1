#pragma once
// Collision of one configuration with MuJoCo: set the joint positions, run kinematics and
// collision detection only (mj_kinematics + mj_collision gives exactly the contacts of
// mj_forward at a fraction of its cost); a configuration collides iff there is a contact.
//
// Stricter than MuJoCo for capsules against boxes: MuJoCo 2.2.2's mjc_CapsuleBox misses
// some capsules that cross a box with both ends outside (docs/RELIABILITY.md, "What MuJoCo
// 2.2.2 does not see"), so a capsule-box pair is also in contact where the exact geometry
// says so: the capsule's axis within its radius (plus the pair's margin) of the box,
// touching included, as MuJoCo counts a contact at distance <= margin. The pairs tested are
// those MuJoCo's filters let through (collision_pairs.h: contype and conaffinity, parent and
// child, same body, <exclude>, <pair>, the collision mode), at the geoms' poses MuJoCo
// computed. Every MuJoCo contact of such a pair is one of the geometry's (its spheres are
// centred on the capsule's axis), so the answer is the geometry's, up to rounding, and
// MuJoCo's for every other pair. The exact test runs only where MuJoCo finds no contact.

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
  /// Penetration depth: minus MuJoCo's contact distance (>= 0 but within a positive
  /// margin). For `exact` contacts, minus the gap: the capsule's radius less its axis'
  /// distance to the box, a lower bound on the depth (the radius where the axis enters it).
  double depth = 0.0;
  /// Found by the exact capsule-box test, where MuJoCo reported no contact for the pair.
  bool exact = false;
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
  /// The site's site_xpos and site_xmat after mj_kinematics (as a unit quaternion).
  EndEffectorPose endEffectorPose(const double* q) override;
  /// Contacts between geoms that only the first `joints` joints move (or none): MuJoCo
  /// places a body from its ancestors' joints alone, so those contacts do not depend on
  /// the later joints' values.
  bool isPrefixColliding(const double* q, std::size_t joints) override;
  bool checksPrefixes() const override { return true; }
  /// Every contact at `q`, for reports (replay, diagnostics): MuJoCo's, then the exact
  /// test's for the capsule-box pairs MuJoCo reported none for.
  std::vector<Contact> contacts(const double* q);

  const Scene& scene() const { return *scene_; }

 private:
  // A capsule-box pair MuJoCo's filters let through, with the margin MuJoCo collides it with.
  struct CapsuleBox {
    int capsule, box;
    double margin;
  };
  void setConfiguration(const double* q);
  // The pair's gap (geometry::capsuleBoxGap) at the last configuration set, or +infinity
  // where their bounding spheres are farther apart than the margin.
  double gap(const CapsuleBox& pair) const;
  // Whether the exact test finds a contact of a pair whose geoms both have levels <= limit.
  bool exactContact(int limit) const;
  std::shared_ptr<const Scene> scene_;
  mjData* data_ = nullptr;
  /// Per geom: 1 + the index of the last arm joint that moves it, 0 for static geoms.
  std::vector<int> geom_level_;
  std::vector<CapsuleBox> capsule_boxes_;
  std::vector<double> prefix_q_;  ///< scratch: the prefix padded with zeros
};

}  // namespace mpm::mujoco
