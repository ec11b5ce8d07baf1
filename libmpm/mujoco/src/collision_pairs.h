#pragma once
// The geom pairs MuJoCo 2.2.2's mj_collision could test in a model, found once through
// MuJoCo's own rules: dynamic pairs through its default filter (contype and conaffinity,
// same weld body, parent and child, <exclude>), predefined <pair>s, as the collision mode
// says; none when contacts are disabled. Both checkers read it: the native one to know
// which pairs to decide, CollisionChecker to know which capsule-box pairs to test exactly
// after mj_collision (collision_checker.h). A user contact filter (mjcb_contactfilter)
// replaces MuJoCo's default one and is not followed here.

#include <mujoco/mujoco.h>

#include <vector>

namespace mpm::mujoco {

struct GeomPair {
  int g1 = -1, g2 = -1;  ///< in MuJoCo's order: geom_type[g1] <= geom_type[g2]
  /// The margin MuJoCo collides it with (mj_assignMargin's), the largest if it is tested
  /// both as a dynamic and as a predefined pair (a contact either way counts).
  double margin = 0.0;
  bool any_margin = false;  ///< some way of testing it has a nonzero margin
  /// Only through MuJoCo's broadphase, which sorts bounding boxes in single precision (not
  /// with a body paired with every other: the world with geoms, a fixed plane).
  bool sorted = false;
};

/// Every pair once, in the order MuJoCo's body loops meet them (dynamic, then predefined).
/// Pairs of types MuJoCo has no collision function for are left out.
std::vector<GeomPair> collisionPairs(const mjModel* m);

}  // namespace mpm::mujoco
