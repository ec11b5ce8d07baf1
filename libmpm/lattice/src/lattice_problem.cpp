#include "mpm/lattice/lattice_problem.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "mpm/lattice/spatial_goal.h"

namespace mpm {

LatticeProblem::LatticeProblem(const Lattice& lattice, ArmChecker& checker, Goal goal,
                               LatticeProblemOptions options, double max_ee_step)
    : lattice_(lattice),
      checker_(checker),
      goal_(std::move(goal)),
      options_(options),
      max_ee_step_(max_ee_step),
      keep_action_(options.cost.needsPreviousAction()),
      scratch_(lattice.dof()),
      scratch2_(lattice.dof()),
      expanded_config_(lattice.dof()),
      q_(lattice.dof()),
      vertices_(1 << 12, lattice.keyBound(false)) {
  prefetch_ = !keep_action_ && lattice_.blocked();
  if (options_.checks_per_step < 1) {
    throw std::invalid_argument("checks per step must be >= 1, got " +
                                std::to_string(options_.checks_per_step));
  }
  if (checker_.dof() != lattice_.dof()) {
    throw std::invalid_argument("the arm has " + std::to_string(checker_.dof()) +
                                " joints but the lattice " + std::to_string(lattice_.dof()));
  }
  if (lattice_.numActions() > 30) {  // Vertex's masks
    throw std::invalid_argument("at most 15 joints are supported, the arm has " +
                                std::to_string(lattice_.dof()));
  }
  if (auto* cfg = std::get_if<ConfigurationGoal>(&goal_)) {
    if (!lattice_.contains(cfg->config)) {
      throw std::invalid_argument("the goal configuration is not on the lattice");
    }
    goal_key_ = lattice_.encode(cfg->config, 0);
    widenPrefixHeuristic(options_.prefix_cells);
  } else {
    double tolerance = 0.0;
    if (const auto* xy = std::get_if<EndEffectorGoal>(&goal_)) {
      if (!std::isfinite(xy->x) || !std::isfinite(xy->y)) {
        throw std::invalid_argument("the goal point must be finite");
      }
      if (!std::isfinite(xy->tolerance) || xy->tolerance < 0.0) {
        throw std::invalid_argument("the goal tolerance must be a finite number >= 0, got " +
                                    std::to_string(xy->tolerance));
      }
      tolerance = xy->tolerance;
    } else if (auto* xyz = std::get_if<PositionGoal>(&goal_)) {
      *xyz = validated(*xyz, "position goal");
      tolerance = xyz->tolerance;
    } else {
      auto& pose = std::get<PoseGoal>(goal_);
      pose = validated(pose, "pose goal");
    }
    if (!(max_ee_step_ > 0.0) || !std::isfinite(max_ee_step_)) {
      throw std::invalid_argument("the largest end-effector step must be positive and finite");
    }
    // The goal set tabulates "distance <= tolerance", which is the whole test of xy and
    // position goals; a pose goal's test has an orientation part it does not know.
    if (!std::holds_alternative<PoseGoal>(goal_) && options_.prefix_heuristic &&
        GoalSetDistance::fits(lattice_, options_.prefix_cells)) {
      goal_set_.emplace(
          lattice_, checker_, [this](const int* config) { return goalDistance(config); }, tolerance,
          max_ee_step_, options_.prefix_cells);
    }
  }
}

bool LatticeProblem::widenPrefixHeuristic(std::size_t max_cells) {
  const auto* cfg = std::get_if<ConfigurationGoal>(&goal_);
  if (!cfg || !options_.prefix_heuristic || !checker_.checksPrefixes()) return false;
  const std::size_t joints = PrefixDistance::jointsFor(lattice_, max_cells);
  if (joints == 0 || (prefix_ && prefix_->joints() >= joints)) return false;
  prefix_.emplace(lattice_, checker_, cfg->config, joints);
  return true;
}

bool LatticeProblem::sharePrefixChecks(LatticeProblem& other) {
  if (!prefix_ || !other.prefix_ || !prefix_->canShareChecks(*other.prefix_)) return false;
  prefix_->shareChecks(*other.prefix_);
  return true;
}

StateKey LatticeProblem::startKey(const LatticeConfig& config) const {
  return stateKey(config.data(), lattice_.noAction());
}

std::uint32_t LatticeProblem::vertex(const int* config) {
  return vertices_.findOrInsert(lattice_.encode(config, 0));
}

bool LatticeProblem::checkConfiguration(const double* q) { return !checker_.isColliding(q); }

bool LatticeProblem::isFree(const int* config) { return isFree(vertex(config), config); }

bool LatticeProblem::isFree(std::uint32_t index, const int* config) {
  Vertex& v = vertices_[index];
  if (v.status == kUnknown) {
    loadRadians(config);
    v.status = checkConfiguration(q_.data()) ? kFree : kColliding;
  }
  return v.status == kFree;
}

bool LatticeProblem::isMoveFree(const int* config, int action) {
  return isMoveFree(vertex(config), config, action, kNoVertex);
}

bool LatticeProblem::isMoveFree(std::uint32_t v, const int* config, int action,
                                std::uint32_t end_hint) {
  const std::uint32_t bit = std::uint32_t{1} << action;
  if (vertices_[v].edges_checked & bit) return (vertices_[v].edges_free & bit) != 0;
  const std::size_t dof = lattice_.dof();
  std::copy(config, config + dof, scratch2_.begin());
  bool free = lattice_.applyAction(scratch2_.data(), action);
  if (free) {
    const std::uint32_t end = end_hint != kNoVertex ? end_hint : vertex(scratch2_.data());
    const unsigned end_status = vertices_[end].status;
    const int joint = Lattice::actionJoint(action);
    const double delta = lattice_.delta();
    const int c = options_.checks_per_step;
    // Conservative advancement: the checker may certify that the moving joint can turn some
    // way from the start (free: it was reached by a free move, or is the start) without a
    // contact. Every sample closer than that is free, and so is the whole move if it is
    // shorter; the margin covers the rounding of the sample angles. Beyond one step (and the
    // margin) the answer does not matter: the horizon lets the checker stop there, and pairs
    // farther apart than it need no distance (a horizon of two steps made clearance queries
    // 40 % of a 2-link search at 8 checks per step). Not asked when the end is known to
    // collide.
    constexpr double kMargin = 1.0 + 1e-9;
    constexpr double kHorizon = 1.01;  // steps: certifies a whole move (> kMargin)
    std::array<double, 15> reach{};    // the constructor allows at most 15 joints
    // Nor at one check per step: the only sample is then the end, checked once for all the
    // edges that meet there, and a clearance query costs several checks.
    if (end_status != kColliding && c > 1) {
      for (std::size_t i = 0; i < dof; ++i) q_[i] = lattice_.toRadians(i, config[i]);
      checker_.jointClearance(q_.data(), kHorizon * delta, reach.data());
    }
    const double certified = reach[joint] / kMargin;
    if (end_status == kColliding) {
      free = false;
    } else if (delta < certified) {
      vertices_[end].status = kFree;
    } else {
      // The end first: its result is shared by every edge that meets there.
      free = isFree(end, scratch2_.data());
      // Then the samples between, coarse to fine (t with the largest power of two first):
      // a collision is usually found sooner than from one end, and the answer is the same.
      // Stepped up from the move's lower end (the start of its upward way), never
      // interpolated between the two ends' values: a wrapping joint moves the short way
      // round, and the move and its reverse sample the very same angles, bit for bit, so
      // that recording the answer for both (below) is exact, and so is a path found by a
      // search from the goal (isReversible).
      const bool up = Lattice::actionSign(action) > 0;
      const int* low = up ? config : scratch2_.data();
      for (std::size_t i = 0; i < dof; ++i) q_[i] = lattice_.toRadians(i, low[i]);
      const double base = q_[joint];
      int top = 1;
      while (top * 2 < c) top *= 2;
      for (int stride = top; stride >= 1 && free; stride /= 2) {
        for (int t = stride; t < c && free; t += 2 * stride) {
          if (delta * static_cast<double>(t) / c < certified) continue;
          const int from_low = up ? t : c - t;  // the sample's place from the lower end
          q_[joint] = base + delta * static_cast<double>(from_low) / c;
          free = checkConfiguration(q_.data());
        }
      }
    }
    // The move back from the other end is the same motion: record it there too.
    const std::uint32_t reverse = std::uint32_t{1} << (action ^ 1);
    vertices_[end].edges_checked |= reverse;
    if (free) vertices_[end].edges_free |= reverse;
  }
  vertices_[v].edges_checked |= bit;
  if (free) vertices_[v].edges_free |= bit;
  return free;
}

void LatticeProblem::successors(StateKey state, std::vector<Successor>& out) {
  int* config = expanded_config_.data();
  lattice_.decode(state, config);
  expanded_ = state;
  // Else looked up by the first isEdgeValid from it, if any.
  expanded_vertex_ = state == named_key_ ? named_vertex_ : kNoVertex;
  const int none = lattice_.noAction();
  const int prev = keep_action_ ? lattice_.previousAction(state) : none;
  // Written field by field into room made first: a Successor built on the stack and pushed
  // was stored as two 8-byte halves and reloaded as one 16-byte copy, which the CPU cannot
  // forward from its store buffer (perf: half of this function's time on that stall).
  const std::size_t begin = out.size();
  out.resize(begin + static_cast<std::size_t>(lattice_.numActions()));
  Successor* next = out.data() + begin;
  for (int a = 0; a < lattice_.numActions(); ++a) {
    const int i = Lattice::actionJoint(a);
    const int saved = config[i];
    expanded_successor_[a] = kNoKey;
    if (lattice_.applyAction(config, a)) {
      expanded_successor_[a] = stateKey(config, a);
      next->state = expanded_successor_[a];
      next->cost = options_.cost.cost(a, prev, none);
      if (prefetch_) vertices_.prefetch(next->state);
      ++next;
      config[i] = saved;
    }
  }
  out.resize(static_cast<std::size_t>(next - out.data()));
  if (keep_action_) return;
  // The state is its configuration: its record's index is the search's node index. Looked
  // up after all the keys are known, so that on a lattice too large for the cache (blocked
  // keys) their index entries are on their way meanwhile (prefetch): a 4-link search's
  // look-ups miss the cache, and waited for one miss after another. (Smaller lattices'
  // tables stay cached, and prefetching cost 2-link searches about 2 %.)
  Successor* s = out.data() + begin;
  for (int a = 0; a < lattice_.numActions(); ++a) {
    if (expanded_successor_[a] == kNoKey) continue;  // never matched by isEdgeValid
    expanded_index_[a] = s->index = vertices_.findOrInsert(s->state);
    ++s;
  }
}

bool LatticeProblem::isEdgeValid(StateKey from, StateKey to) {
  // The eager search checks the edges of the state it has just expanded: their actions are
  // known without decoding either end, and their ends' records too if indexesStates().
  int action = -1;
  if (from == expanded_) {
    for (int a = 0; a < lattice_.numActions(); ++a) {
      if (expanded_successor_[a] == to) {
        action = a;
        break;
      }
    }
  }
  const std::uint32_t end_hint = action >= 0 && !keep_action_ ? expanded_index_[action] : kNoVertex;
  // At one check per step a move's only sample is its end (its start is free: the search
  // reached it by a free move, or it is the start), so a move is free iff its end is: one
  // look-up of the end, none of the start and no edge bits (isMoveFree's answer, cheaper).
  if (options_.checks_per_step == 1) {
    const std::uint32_t end =
        end_hint != kNoVertex ? end_hint : vertices_.findOrInsert(lattice_.configurationKey(to));
    if (vertices_[end].status != kUnknown) return vertices_[end].status == kFree;
    lattice_.decode(to, scratch2_.data());
    return isFree(end, scratch2_.data());
  }
  if (action >= 0) {
    if (expanded_vertex_ == kNoVertex) expanded_vertex_ = vertex(expanded_config_.data());
    return isMoveFree(expanded_vertex_, expanded_config_.data(), action, end_hint);
  }
  lattice_.decode(from, scratch_.data());
  lattice_.decode(to, scratch2_.data());
  // `to` is a successor: one joint moved by one (Lattice::actionBetween would also check
  // that, at a cost this hot path need not pay).
  for (std::size_t i = 0; i < lattice_.dof(); ++i) {
    const int d = scratch2_[i] - scratch_[i];
    if (d == 0) continue;
    // +1, or a wrap from the top of the range to its bottom.
    const bool up = d == 1 || d < -1;
    return isMoveFree(scratch_.data(), static_cast<int>(2 * i + (up ? 0 : 1)));
  }
  return true;  // not reached for successors: every move changes one joint
}

void LatticeProblem::loadRadians(const int* config) {
  for (std::size_t i = 0; i < lattice_.dof(); ++i) q_[i] = lattice_.toRadians(i, config[i]);
}

double LatticeProblem::goalDistance(const int* config) {
  if (std::holds_alternative<ConfigurationGoal>(goal_)) return 0.0;
  loadRadians(config);
  if (const auto* xy = std::get_if<EndEffectorGoal>(&goal_)) {
    const auto p = checker_.endEffector(q_.data());
    return std::hypot(p[0] - xy->x, p[1] - xy->y);
  }
  const auto point = *spatialGoalPoint(goal_);
  return pointDistance(checker_.endEffector(q_.data()), point[0], point[1], point[2]);
}

double LatticeProblem::orientationDistance(const int* config) {
  const auto* pose = std::get_if<PoseGoal>(&goal_);
  if (!pose) return 0.0;
  loadRadians(config);
  return rotationAngle(checker_.endEffectorPose(q_.data()).orientation, pose->orientation);
}

double LatticeProblem::goalTolerance() const {
  if (const auto* xy = std::get_if<EndEffectorGoal>(&goal_)) return xy->tolerance;
  if (const auto* xyz = std::get_if<PositionGoal>(&goal_)) return xyz->tolerance;
  if (const auto* pose = std::get_if<PoseGoal>(&goal_)) return pose->tolerance;
  return 0.0;
}

bool LatticeProblem::isGoal(StateKey state) {
  if (std::holds_alternative<ConfigurationGoal>(goal_)) {
    return lattice_.configurationKey(state) == goal_key_;
  }
  lattice_.decode(state, scratch_.data());
  // The same test, tabulated (once the heuristic has built the table).
  if (goal_set_ && goal_set_->built()) return goal_set_->isGoal(scratch_.data());
  if (const auto* pose = std::get_if<PoseGoal>(&goal_)) {
    loadRadians(scratch_.data());
    return isReached(checker_.endEffectorPose(q_.data()), *pose);
  }
  return goalDistance(scratch_.data()) <= goalTolerance();
}

double LatticeProblem::heuristic(StateKey state) {
  lattice_.decode(state, scratch_.data());
  const double unit = options_.cost.minActionCost();
  if (const auto* cfg = std::get_if<ConfigurationGoal>(&goal_)) {
    int sum = 0;
    std::size_t i = 0;
    if (prefix_) {
      sum = prefix_->distance(scratch_.data(), stop_);
      if (sum == PrefixDistance::kUnreachable) return std::numeric_limits<double>::infinity();
      if (sum == PrefixDistance::kStopped) return kHeuristicStopped;
      i = prefix_->joints();
    }
    for (; i < lattice_.dof(); ++i) sum += lattice_.distance(i, scratch_[i], cfg->config[i]);
    return unit * sum;
  }
  if (goal_set_) {
    if (!goal_set_->build(stop_)) return kHeuristicStopped;
    const int d = goal_set_->distance(scratch_.data());
    if (d == GoalSetDistance::kUnreachable) return std::numeric_limits<double>::infinity();
    return unit * d;
  }
  // The straight-line bound: a unit move turns one joint by delta, which moves the site by
  // at most max_ee_step_ (the chord of the largest reach from any joint's axis), so a path
  // makes at least (d - tolerance) / max_ee_step_ moves before the site is within the
  // tolerance of the point, d its distance now (for xy goals the distance in the plane,
  // which a move shortens no more than the distance in space). The same holds of a pose goal's
  // orientation: a move turns the site's frame by delta about one axis, which changes its angle to
  // the goal's orientation by at most delta (rotationAngle is a metric), so (angle - orientation
  // tolerance) / delta moves are needed too, and the larger of the two counts bounds the moves
  // left. Admissible as a count of moves times the cheapest move; consistent because each count
  // changes by at most 1 per move, hence h by at most the cheapest move, which no move undercuts.
  const double moves =
      std::max(0.0, goalDistance(scratch_.data()) - goalTolerance()) / max_ee_step_;
  if (const auto* pose = std::get_if<PoseGoal>(&goal_)) {
    const double turns =
        std::max(0.0, orientationDistance(scratch_.data()) - pose->orientation_tolerance) /
        lattice_.delta();
    return unit * std::max(moves, turns);
  }
  return unit * moves;
}

std::size_t LatticeProblem::memoryBytes() const {
  return vertices_.bytes() + (prefix_ ? prefix_->bytes() : 0) +
         (goal_set_ ? goal_set_->bytes() : 0);
}

double maxEndEffectorStep(const std::vector<double>& reach_from_joint, double delta) {
  double r = 0.0;
  for (double d : reach_from_joint) r = std::max(r, d);
  return 2.0 * r * std::sin(delta / 2.0);
}

}  // namespace mpm
