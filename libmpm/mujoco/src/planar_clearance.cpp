// The planar checker's distances to contact: clearance(), and jointClearance() with its memo
// and its anchor (the last computed query, which bounds later ones nearby).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "geometry_3d.h"
#include "mpm/mujoco/planar_arm_checker.h"
#include "planar_model.h"
#include "planar_pose.h"

namespace mpm::mujoco {

using geometry::norm2;
using planar::bitsOf;
using planar::kInfinity;

double PlanarArmChecker::clearance(const double* q) {
  ++clearance_queries_;
  computePoses(q);
  double c = kInfinity;
  for (const Model::Pair& p : model_->pairs) {
    c = std::min(c, model_->distance(*pose_, p) - p.tol.band);
    if (std::isnan(c)) return kUnknownClearance;
  }
  return c;
}

double PlanarArmChecker::distance(const double* q) {
  computePoses(q);
  double d = kInfinity;
  for (const Model::Pair& p : model_->pairs) d = std::min(d, model_->distance(*pose_, p));
  return d;
}

void PlanarArmChecker::jointClearance(const double* q, double horizon, double* radians) {
  const std::size_t n = dof();
  Pose& pose = *pose_;
  // The lattice asks once per edge out of a configuration, and those come in a row. Element
  // by element, as isPrefixColliding: memcmp and assign() of four doubles were library
  // calls (perf: memcmp alone 1.3 % of a long 4-link search).
  bool same = pose.last_horizon == horizon && pose.last_q.size() == n;
  for (std::size_t j = 0; same && j < n; ++j) same = bitsOf(pose.last_q[j]) == bitsOf(q[j]);
  if (same) {
    for (std::size_t j = 0; j < n; ++j) radians[j] = pose.last_radians[j];
    return;
  }
  if (anchorCertifies(q, horizon)) {
    // Every joint may turn past the horizon, which is all the caller asks.
    std::fill(radians, radians + n, horizon);
  } else {
    computeJointClearance(q, horizon, radians);
  }
  pose.last_q.resize(n);
  for (std::size_t j = 0; j < n; ++j) pose.last_q[j] = q[j];
  pose.last_horizon = horizon;
  for (std::size_t j = 0; j < n; ++j) pose.last_radians[j] = radians[j];
}

bool PlanarArmChecker::anchorCertifies(const double* q, double horizon) {
  // A joint turned by theta moves no point of a geom farther than reach x theta, so each
  // pair's distance at q is at least its distance at the anchor less the sum over joints of
  // reach x |q - anchor|; the pair then lets every joint turn past the horizon if that is
  // at least horizon x max_reach. A lattice search often expands neighbours one after
  // another, so many of its queries are a step or two from the last computed one (half of
  // a 4-link A* search's were answered so, a twentieth of a WA* w = 5 search's), and away
  // from the obstacles this answers them for a loop over the pairs instead of distances.
  Pose& pose = *pose_;
  if (pose.anchor_q.empty() || !(pose.anchor_horizon == horizon)) return false;
  const std::size_t n = dof();
  std::array<double, 32> moved{};  // at most 32 joints (Model::build)
  for (std::size_t j = 0; j < n; ++j) moved[j] = std::abs(q[j] - pose.anchor_q[j]);
  const std::vector<Model::Pair>& pairs = model_->pairs;
  const auto holds = [&](std::size_t k) {
    const Model::Pair& p = pairs[k];
    if (p.joints == 0) return true;  // nothing moves it: constant_clear_ has its answer
    double shift = 0.0;
    for (std::size_t j = 0; j < n; ++j) shift += moved[j] * p.reach[j];
    const double enough = horizon * p.max_reach;
    if (pose.anchor_far[k]) {
      // The centres were this far apart: the geoms, within their bounding spheres, at least
      // that less the radii, the band and the shift.
      const double apart = enough + p.tol.band + p.rbound_sum + shift;
      return pose.anchor_d[k] >= apart * apart;
    }
    return pose.anchor_d[k] - shift >= enough;
  };
  // The pair that failed last is tried first: a failure is usually the same near pair
  // again, and then costs one pair instead of a walk to it (the answer is the same).
  const std::size_t first = pose.anchor_failed < pairs.size() ? pose.anchor_failed : 0;
  if (!holds(first)) return false;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (k != first && !holds(k)) {
      pose.anchor_failed = k;
      return false;
    }
  }
  return true;
}

void PlanarArmChecker::computeJointClearance(const double* q, double horizon, double* radians) {
  const std::size_t n = dof();
  Pose& pose = *pose_;
  ++clearance_queries_;
  computePoses(q);
  const std::vector<Model::Pair>& pairs = model_->pairs;
  pose.anchor_d.resize(pairs.size());
  pose.anchor_far.resize(pairs.size());
  if (!(pose.far_horizon == horizon)) {
    pose.far2.resize(pairs.size());
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const Model::Pair& p = pairs[k];
      // Pairs nothing moves never limit a joint (-inf: always far).
      const double apart = horizon * p.max_reach + p.tol.band + p.rbound_sum;
      pose.far2[k] = p.joints == 0 ? -kInfinity : p.sphere_filter ? apart * apart : kInfinity;
    }
    pose.far_horizon = horizon;
  }
  std::fill(radians, radians + n, kInfinity);
  bool clear = constant_clear_;
  std::uint32_t capped = 0;  // joints some far pair limits to (at least) the horizon
  // In locals: the char stores to anchor_far may alias anything, and made the compiler
  // reload every vector's data pointer at each pair (perf: a third of this function).
  const Pose::Placed* placed = pose.geoms.data();
  const double* far2 = pose.far2.data();
  double* anchor_d = pose.anchor_d.data();
  char* anchor_far = pose.anchor_far.data();
  // First every pair's centres, without a branch: a pair this far apart (by its bounding
  // spheres) lets every joint turn past the horizon, how much farther does not matter.
  // Most pairs are, and which ones is a branch that predictors often guess wrong.
  const std::size_t count = pairs.size();
  const Model::Pair* pair = pairs.data();
  for (std::size_t k = 0; k < count; ++k) {
    const Model::Pair& p = pair[k];
    const double centres2 = norm2(placed[p.a].center - placed[p.b].center);
    const bool far = centres2 >= far2[k];
    capped |= far ? p.joints : 0;
    anchor_far[k] = far;
    anchor_d[k] = centres2;
  }
  // Then the near ones' distances (if a pair is not clear nothing below is used: no anchor).
  for (std::size_t k = 0; k < count; ++k) {
    if (anchor_far[k]) continue;
    const Model::Pair& p = pair[k];
    const double enough = horizon * p.max_reach + p.tol.band;
    // At least the distance (Model::distance's answers never exceed it), less the band.
    const double d = model_->distance(pose, p, enough) - p.tol.band;
    if (!(d > 0.0)) {
      clear = false;
      break;
    }
    anchor_d[k] = d;
    for (std::size_t j = 0; j < n; ++j) {
      if (p.inv_reach[j] > 0.0) radians[j] = std::min(radians[j], d * p.inv_reach[j]);
    }
  }
  for (std::size_t j = 0; j < n; ++j) {
    if (!clear) {
      radians[j] = 0.0;
    } else if (capped & (std::uint32_t{1} << j)) {
      radians[j] = std::min(radians[j], horizon);
    }
  }
  // Where a pair is not clear, no later query can be bounded from here.
  if (clear) {
    pose.anchor_q.assign(q, q + n);
    pose.anchor_horizon = horizon;
  } else {
    pose.anchor_q.clear();
  }
}

}  // namespace mpm::mujoco
