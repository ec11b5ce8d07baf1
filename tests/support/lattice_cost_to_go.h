#pragma once
// Exhaustive facts about small lattices for heuristic tests: every configuration, and the
// exact cost to go of each (unit moves, the problem's own vertex and move checks) to a set
// of goal configurations, by breadth-first search backwards from all of them.

#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <utility>
#include <vector>

#include "mpm/lattice/lattice.h"
#include "mpm/lattice/lattice_planner.h"
#include "mpm/lattice/lattice_problem.h"

namespace mpm::test {

inline std::vector<LatticeConfig> allConfigs(const Lattice& lattice) {
  std::vector<LatticeConfig> out;
  LatticeConfig c(lattice.dof());
  std::function<void(std::size_t)> enumerate = [&](std::size_t i) {
    if (i == lattice.dof()) {
      out.push_back(c);
      return;
    }
    for (int v = lattice.minIndex(i); v <= lattice.maxIndex(i); ++v) {
      c[i] = v;
      enumerate(i + 1);
    }
  };
  enumerate(0);
  return out;
}

/// dist[i]: moves from configs[i] to the nearest free configs[j] with goal[j] (the graph is
/// undirected: a move is free both ways); infinity if none is reachable.
inline std::vector<double> exactCostToGo(const Lattice& lattice, LatticeProblem& problem,
                                         const std::vector<LatticeConfig>& configs,
                                         const std::vector<bool>& goal) {
  std::map<LatticeConfig, std::size_t> index;
  for (std::size_t i = 0; i < configs.size(); ++i) index[configs[i]] = i;
  std::vector<double> dist(configs.size(), std::numeric_limits<double>::infinity());
  std::vector<std::size_t> queue;
  for (std::size_t i = 0; i < configs.size(); ++i) {
    if (goal[i] && problem.isFree(configs[i])) {
      dist[i] = 0.0;
      queue.push_back(i);
    }
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const LatticeConfig from = configs[queue[head]];
    for (int a = 0; a < lattice.numActions(); ++a) {
      LatticeConfig to = from;
      if (!lattice.applyAction(to.data(), a)) continue;
      const std::size_t t = index.at(to);
      if (dist[t] < std::numeric_limits<double>::infinity()) continue;
      if (!problem.isFree(to) || !problem.isMoveFree(from.data(), a)) continue;
      dist[t] = dist[queue[head]] + 1.0;
      queue.push_back(t);
    }
  }
  return dist;
}

/// The same task planned with the obstacle-aware heuristics (the default) and without them.
inline std::pair<LatticePlan, LatticePlan> withAndWithoutPrefixHeuristic(const Lattice& lattice,
                                                                         ArmChecker& arm,
                                                                         const ArmReach& reach,
                                                                         const LatticeTask& task) {
  LatticePlannerOptions with, without;
  without.problem.prefix_heuristic = false;
  return {planOnLattice(lattice, arm, reach, task, with),
          planOnLattice(lattice, arm, reach, task, without)};
}

}  // namespace mpm::test
