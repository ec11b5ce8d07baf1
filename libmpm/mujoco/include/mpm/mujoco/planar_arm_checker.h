#pragma once
// A native collision checker for planar arms that gives MuJoCo's answers without running
// MuJoCo per query. The model is read once: the collision geoms of the arm's bodies with
// their poses in the body frames, the geoms that never move (obstacles), and every geom
// pair MuJoCo 2.2.2's mj_collision could test, through its own filters (contype and
// conaffinity, same weld body, parent-child, <exclude>, <pair>, the collision mode). All
// of it is expressed in the plane frame, the world turned so that the hinges' common axis
// n is z, with each moving body represented by a frame that turns about z only (its
// MuJoCo orientation at qpos0 folded into the poses of what it carries). A query then
// runs planar forward kinematics (every hinge turns about z there) and, for each
// pair, MuJoCo's bounding-sphere filter and the contact condition of MuJoCo's own pair
// function (see primitive_contacts.h); for a capsule and a box, CollisionChecker's
// condition, the exact geometry's (mjc_CapsuleBox misses some capsules that pass through a
// box, and CollisionChecker adds what it misses; collision_checker.h). Most pairs are
// decided before either: every such function answers "no contact" for geoms farther apart
// than the band, and so are any two whose boxes in the plane are. Consecutive lattice
// queries repeat joint values bit for bit, so a query recomputes only the bodies whose
// joints changed (with the sines and cosines of angles seen before), and the answer of the
// pairs that a single joint moves (the first link's) is memoised by its value. Where
// rounding could tip MuJoCo's answer (a pair within a small band of touching, a threshold
// MuJoCo decides on), it asks MuJoCo through an owned CollisionChecker instead, so
// isColliding() equals CollisionChecker::isColliding() on every configuration;
// tests/mujoco/planar_arm_checker_test.cpp checks that.
//
// Supported (supports() says why not): chains of hinges whose axes are all parallel at
// qpos0 (to any one world direction n, each about +n or -n; then in every configuration),
// whatever the body frames, joint anchors and geom poses; moving collision geoms that are spheres,
// capsules or cylinders, fixed ones that are spheres, capsules, boxes (any orientation),
// planes or cylinders, zero contact margins, no user contact-filter callback. MuJoCo
// collides cylinders (except with planes) through its general convex solver (libccd MPR),
// which cannot be reproduced bit for bit, but whose answer is the geometry's except within
// opt.mpr_tolerance of touching (primitive_contacts.h): for those pairs the checker
// decides on the exact geometry outside a band that covers that, and asks MuJoCo inside
// it. It covers the cylinder pairs of planar arms: cylinders against spheres and planes;
// a cylinder whose axis is perpendicular to n against a box with an axis along n that
// spans its height along n, and against another such cylinder at the same height (both
// exactly reduced to rectangles in the plane). ("Horizontal", "height" and "z" elsewhere
// in this checker are in the plane frame.) Others (a cylinder against a capsule, a tilted box, a
// tilted cylinder; ellipsoids, meshes) are not supported: the scene uses CollisionChecker (see
// arm_checker_factory.h).
//
// It also bounds distances to contact (clearance(), jointClearance()): exact distances
// between the pairs' geometries, less the same band. One instance per thread.

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mpm/lattice/arm_checker.h"
#include "mpm/mujoco/collision_checker.h"
#include "mpm/mujoco/scene.h"

namespace mpm::mujoco {

class PlanarArmChecker : public ArmChecker {
 public:
  /// The answer of the native tests alone.
  enum class Verdict { kFree, kColliding, kUncertain };

  /// Whether the scene's model fits this checker; if not and `why` is given, why not (naming
  /// the geom, joint or setting).
  static bool supports(const Scene& scene, std::string* why = nullptr);

  /// Throws SceneError with supports()'s reason if the scene does not fit.
  explicit PlanarArmChecker(std::shared_ptr<const Scene> scene);
  ~PlanarArmChecker() override;
  PlanarArmChecker(const PlanarArmChecker&) = delete;
  PlanarArmChecker& operator=(const PlanarArmChecker&) = delete;

  std::size_t dof() const override;
  bool isColliding(const double* q) override;
  std::array<double, 3> endEffector(const double* q) override;
  /// MuJoCo's (CollisionChecker::endEffectorPose): pose goals are rare on planar arms, and
  /// the native frames keep no site orientation. Not counted as a fallback.
  EndEffectorPose endEffectorPose(const double* q) override;
  double clearance(const double* q) override;
  double sweepBound(std::size_t joint) const override;
  void jointClearance(const double* q, double horizon, double* radians) override;
  /// The pairs whose geoms only the first `joints` joints move, decided as isColliding()
  /// decides (natively, MuJoCo within the band): CollisionChecker's answer.
  bool isPrefixColliding(const double* q, std::size_t joints) override;
  bool checksPrefixes() const override { return true; }

  /// The native answer at `q` without asking MuJoCo: kUncertain where isColliding() would.
  Verdict classify(const double* q);
  /// The same answer the long way, for tests: every pair's own test, none skipped by the
  /// boxes around the geoms or answered from the memo of earlier queries.
  Verdict classifyUnscreened(const double* q);

  /// The smallest signed distance between the pairs' geometries at `q`, without the band:
  /// exact up to rounding where apart; in penetration minus the depth for sphere, capsule
  /// and sphere-cylinder pairs (for two cylinders, of their sections), only a sign for
  /// the others.
  double distance(const double* q);

  /// How many isColliding() calls were answered by MuJoCo.
  std::uint64_t fallbacks() const { return fallbacks_; }
  /// Calls of clearance() and jointClearance() that computed distances (not memoised, nor
  /// bounded from the last computed query).
  std::uint64_t clearanceQueries() const { return clearance_queries_; }
  /// The largest band, in metres: answers this close to touching are left to MuJoCo, and
  /// clearances are this much smaller than the distances. It is 1e-6 of the model's extent
  /// for pairs MuJoCo's single-precision broadphase finds (links with links, or with fixed
  /// bodies other than the world); world obstacles use 1e-11 of it; pairs MuJoCo tests
  /// with libccd (cylinders) at least twice opt.mpr_tolerance.
  double band() const;
  /// Collision pairs tested per query.
  std::size_t pairCount() const;
  const Scene& scene() const { return *scene_; }

 private:
  struct Model;
  struct Pose;
  // The frames at q of the moving bodies that none of the `skipped` joints moves; a body's
  // geoms placed in its frame; all of both.
  void computeFrames(const double* q, std::uint32_t skipped);
  void place(std::size_t body);
  void computePoses(const double* q);
  // The pairs of the groups that move none of the `skipped` joints; the pairs of one group.
  Verdict classifyAt(const double* q, std::uint32_t skipped);
  Verdict classifyGroup(std::size_t group);
  CollisionChecker& fallback();  // counts the call, makes the checker when first needed
  // jointClearance(): whether the last computed query (the anchor) alone shows that every
  // joint may turn past `horizon` at q; the query computed, which becomes the anchor.
  bool anchorCertifies(const double* q, double horizon);
  void computeJointClearance(const double* q, double horizon, double* radians);

  std::shared_ptr<const Scene> scene_;
  std::unique_ptr<Model> model_;
  std::unique_ptr<Pose> pose_;
  std::unique_ptr<CollisionChecker> fallback_;  // made when first needed
  bool constant_clear_ = true;  // pairs that nothing moves apart (else q never is free)
  std::uint64_t fallbacks_ = 0;
  std::uint64_t clearance_queries_ = 0;
  std::vector<double> prefix_q_;  // isPrefixColliding's scratch: the prefix padded with zeros
};

}  // namespace mpm::mujoco
