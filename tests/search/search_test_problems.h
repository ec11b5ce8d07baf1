#pragma once
// The search core's test problems and their reference answers, written independently of
// the searches: grids, random multigraphs and hand-built graphs that count how a search uses
// them, a textbook Dijkstra, and the random instances every search is checked on
// (best_first_search_test.cpp, anytime_search_test.cpp).

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <queue>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "mpm/search/search_problem.h"
#include "mpm/search/search_result.h"

namespace mpm::test {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

inline std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// A deterministic uniform number in [0, 1) per (a, b, salt): lets a problem decide edge
/// validity and cost without storing anything per edge.
inline double unit(std::uint64_t a, std::uint64_t b, std::uint64_t salt) {
  return static_cast<double>(mix(mix(a ^ salt) ^ (b * 0x2545f4914f6cdd1dULL)) >> 11) * 0x1.0p-53;
}

/// A SearchProblem that records how the search uses it. Subclasses implement the const
/// "truth" functions, which the reference Dijkstra and the path checks call directly, so
/// the counters only ever see the search's calls.
class CountingProblem : public SearchProblem {
 public:
  virtual void listSuccessors(StateKey state, std::vector<Successor>& out) const = 0;
  virtual bool edgeValid(StateKey from, StateKey to) const = 0;
  virtual bool goal(StateKey state) const = 0;
  virtual double h(StateKey state) const = 0;
  /// Whether h is finite everywhere (then a failed search closes every reachable state).
  virtual bool finiteHeuristic() const { return true; }

  void successors(StateKey state, std::vector<Successor>& out) final {
    EXPECT_TRUE(out.empty());
    ++successor_calls[state];
    listSuccessors(state, out);
  }
  bool isEdgeValid(StateKey from, StateKey to) final {
    ++edge_checks[{from, to}];
    const bool valid = edgeValid(from, to);
    if (valid) ++valid_checks;
    return valid;
  }
  bool isGoal(StateKey state) final { return goal(state); }
  double heuristic(StateKey state) final {
    ++heuristic_calls[state];
    return h(state);
  }

  void resetCounters() {
    successor_calls.clear();
    edge_checks.clear();
    valid_checks = 0;
    heuristic_calls.clear();
  }

  std::map<StateKey, int> successor_calls;
  std::map<std::pair<StateKey, StateKey>, int> edge_checks;
  std::uint64_t valid_checks = 0;
  std::map<StateKey, int> heuristic_calls;
};

// ---------------------------------------------------------------------------------------
// Test problems

/// A 2D (nz = 1) or 3D box of cells, 4- or 6-connected. Edges into blocked cells are
/// invalid, and so is a random fraction of the others (directed: a->b may be invalid while
/// b->a is not). Each step costs 1 or, with random costs, one of {1, 1.25, 1.5, 2, 3}, so
/// the Manhattan distance (times h_scale in [0, 1]) stays consistent.
class GridProblem : public CountingProblem {
 public:
  struct Config {
    int nx = 10, ny = 10, nz = 1;
    double blocked_fraction = 0.0;
    double invalid_edge_fraction = 0.0;
    bool random_costs = false;
    double h_scale = 1.0;
    std::uint64_t seed = 1;
  };

  GridProblem(const Config& config, std::array<int, 3> start, std::array<int, 3> goal)
      : config_(config), goal_(goal) {
    std::mt19937 rng(static_cast<std::uint32_t>(config.seed));
    std::bernoulli_distribution blocked(config.blocked_fraction);
    blocked_.resize(static_cast<std::size_t>(config.nx * config.ny * config.nz));
    for (std::size_t i = 0; i < blocked_.size(); ++i) blocked_[i] = blocked(rng);
    blocked_[index(start)] = false;  // the search assumes a valid start
    start_ = key(start);
  }

  static StateKey key(std::array<int, 3> c) {
    // Sparse 64-bit keys, as a lattice packs them: the search must not assume density.
    return (static_cast<StateKey>(c[0]) << 42) | (static_cast<StateKey>(c[1]) << 21) |
           static_cast<StateKey>(c[2]);
  }
  static std::array<int, 3> cell(StateKey k) {
    return {static_cast<int>(k >> 42), static_cast<int>((k >> 21) & 0x1fffff),
            static_cast<int>(k & 0x1fffff)};
  }

  StateKey start() const { return start_; }
  void block(std::array<int, 3> c) { blocked_[index(c)] = true; }

  void listSuccessors(StateKey state, std::vector<Successor>& out) const override {
    static constexpr int kSteps[6][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                         {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
    const std::array<int, 3> c = cell(state);
    for (const auto& step : kSteps) {
      const std::array<int, 3> n = {c[0] + step[0], c[1] + step[1], c[2] + step[2]};
      if (n[0] < 0 || n[1] < 0 || n[2] < 0 || n[0] >= config_.nx || n[1] >= config_.ny ||
          n[2] >= config_.nz) {
        continue;
      }
      const StateKey to = key(n);
      double cost = 1.0;
      if (config_.random_costs) {
        static constexpr double kCosts[5] = {1.0, 1.25, 1.5, 2.0, 3.0};
        cost = kCosts[static_cast<int>(unit(state, to, config_.seed + 7) * 5)];
      }
      out.push_back({to, cost});
    }
  }
  bool edgeValid(StateKey from, StateKey to) const override {
    return !blocked_[index(cell(to))] &&
           unit(from, to, config_.seed) >= config_.invalid_edge_fraction;
  }
  bool goal(StateKey state) const override { return cell(state) == goal_; }
  double h(StateKey state) const override {
    const std::array<int, 3> c = cell(state);
    return config_.h_scale *
           (std::abs(c[0] - goal_[0]) + std::abs(c[1] - goal_[1]) + std::abs(c[2] - goal_[2]));
  }

 private:
  std::size_t index(std::array<int, 3> c) const {
    return static_cast<std::size_t>((c[2] * config_.ny + c[1]) * config_.nx + c[0]);
  }

  Config config_;
  std::array<int, 3> goal_;
  StateKey start_ = 0;
  std::vector<bool> blocked_;
};

/// A random directed multigraph (self-loops and parallel edges included) with real costs
/// in (0.05, 10], a random set of invalid edges, 1 to 3 goal states, and as heuristic
/// alpha times the distance to the nearest goal over all edges, valid or not (consistent;
/// infinite where even the full graph has no path: admissible, and prunable).
class RandomGraphProblem : public CountingProblem {
 public:
  RandomGraphProblem(int nodes, double invalid_edge_fraction, double alpha, std::uint64_t seed)
      : alpha_(alpha), seed_(seed), invalid_fraction_(invalid_edge_fraction) {
    std::mt19937 rng(static_cast<std::uint32_t>(seed));
    std::uniform_int_distribution<int> degree(0, 6);
    std::uniform_int_distribution<int> node(0, nodes - 1);
    std::uniform_real_distribution<double> cost(0.05, 10.0);
    edges_.resize(static_cast<std::size_t>(nodes));
    for (int u = 0; u < nodes; ++u) {
      const int d = degree(rng);
      for (int e = 0; e < d; ++e) edges_[u].push_back({node(rng), cost(rng)});
    }
    const int goals = std::uniform_int_distribution<int>(1, 3)(rng);
    for (int i = 0; i < goals; ++i) goals_.insert(node(rng));
    start_ = node(rng);

    // Multi-source Dijkstra from the goals over reversed edges.
    std::vector<std::vector<std::pair<int, double>>> reverse(edges_.size());
    for (int u = 0; u < nodes; ++u) {
      for (const auto& [v, c] : edges_[u]) reverse[v].push_back({u, c});
    }
    distance_.assign(edges_.size(), kInf);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    for (int g : goals_) {
      distance_[g] = 0.0;
      queue.push({0.0, g});
    }
    while (!queue.empty()) {
      const auto [d, v] = queue.top();
      queue.pop();
      if (d > distance_[v]) continue;
      for (const auto& [u, c] : reverse[v]) {
        if (d + c < distance_[u]) {
          distance_[u] = d + c;
          queue.push({distance_[u], u});
        }
      }
    }
  }

  /// Node i's key: scattered over 64 bits.
  static StateKey key(int i) { return static_cast<StateKey>(i) * 0x9e3779b97f4a7c15ULL + 12345; }
  static int node(StateKey k) {
    // 0x9e37... is odd, hence invertible mod 2^64; its inverse undoes key().
    return static_cast<int>((k - 12345) * 0xf1de83e19937733dULL);
  }
  StateKey start() const { return key(start_); }

  void listSuccessors(StateKey state, std::vector<Successor>& out) const override {
    for (const auto& [v, c] : edges_[node(state)]) out.push_back({key(v), c});
  }
  bool edgeValid(StateKey from, StateKey to) const override {
    return unit(from, to, seed_) >= invalid_fraction_;
  }
  bool goal(StateKey state) const override { return goals_.count(node(state)) > 0; }
  double h(StateKey state) const override {
    if (alpha_ == 0.0) return 0.0;
    return alpha_ * distance_[node(state)];
  }
  bool finiteHeuristic() const override { return alpha_ == 0.0; }

 private:
  double alpha_;
  std::uint64_t seed_;
  double invalid_fraction_;
  std::vector<std::vector<std::pair<int, double>>> edges_;
  std::set<int> goals_;
  std::vector<double> distance_;
  int start_ = 0;
};

/// A graph written out edge by edge, for the hand-built cases.
class ExplicitGraph : public CountingProblem {
 public:
  void edge(StateKey from, StateKey to, double cost, bool valid = true) {
    edges_[from].push_back({to, cost});
    if (!valid) invalid_.insert({from, to});
  }
  void setH(StateKey state, double value) { h_[state] = value; }
  void setGoal(StateKey state) { goals_.insert(state); }

  void listSuccessors(StateKey state, std::vector<Successor>& out) const override {
    const auto it = edges_.find(state);
    if (it != edges_.end()) out.insert(out.end(), it->second.begin(), it->second.end());
  }
  bool edgeValid(StateKey from, StateKey to) const override {
    return invalid_.count({from, to}) == 0;
  }
  bool goal(StateKey state) const override { return goals_.count(state) > 0; }
  double h(StateKey state) const override {
    const auto it = h_.find(state);
    return it == h_.end() ? 0.0 : it->second;
  }
  bool finiteHeuristic() const override {
    return std::all_of(h_.begin(), h_.end(), [](const auto& kv) { return kv.second < kInf; });
  }

 private:
  std::map<StateKey, std::vector<Successor>> edges_;
  std::set<std::pair<StateKey, StateKey>> invalid_;
  std::map<StateKey, double> h_;
  std::set<StateKey> goals_;
};

// ---------------------------------------------------------------------------------------
// Reference and checks

struct Reference {
  bool found = false;
  double cost = kInf;
  std::size_t reachable = 0;  ///< states reachable from the start through valid edges
};

/// Textbook Dijkstra over the valid edges, exploring everything reachable.
inline Reference dijkstra(const CountingProblem& problem, StateKey start) {
  Reference ref;
  std::map<StateKey, double> dist{{start, 0.0}};
  std::set<StateKey> done;
  using Item = std::pair<double, StateKey>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  queue.push({0.0, start});
  std::vector<Successor> successors;
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (!done.insert(u).second) continue;
    if (!ref.found && problem.goal(u)) {
      ref.found = true;
      ref.cost = d;
    }
    successors.clear();
    problem.listSuccessors(u, successors);
    for (const Successor& s : successors) {
      if (!problem.edgeValid(u, s.state)) continue;
      const auto it = dist.find(s.state);
      if (it == dist.end() || d + s.cost < it->second) {
        dist[s.state] = d + s.cost;
        queue.push({d + s.cost, s.state});
      }
    }
  }
  ref.reachable = done.size();
  return ref;
}

inline double tolerance(double cost) { return 1e-9 * std::max(1.0, std::abs(cost)); }

/// The path is a chain of valid edges from the start to its first goal, and its cost the
/// sum of their costs (the cheapest of parallel edges), accumulated in path order exactly
/// as the search accumulates g.
inline void expectValidPath(const CountingProblem& problem, StateKey start, const SearchResult& r) {
  ASSERT_FALSE(r.path.empty());
  EXPECT_EQ(r.path.front(), start);
  EXPECT_TRUE(problem.goal(r.path.back()));
  double sum = 0.0;
  std::vector<Successor> successors;
  for (std::size_t i = 1; i < r.path.size(); ++i) {
    EXPECT_FALSE(problem.goal(r.path[i - 1])) << "the search stops at the first goal";
    successors.clear();
    problem.listSuccessors(r.path[i - 1], successors);
    double cost = kInf;
    for (const Successor& s : successors) {
      if (s.state == r.path[i]) cost = std::min(cost, s.cost);
    }
    ASSERT_LT(cost, kInf) << "path step " << i << " is not a successor";
    EXPECT_TRUE(problem.edgeValid(r.path[i - 1], r.path[i])) << "path step " << i;
    sum += cost;
  }
  EXPECT_EQ(sum, r.cost);
}

/// The random instances: grids (2D and 3D, obstacles, invalid edges, random costs, h from
/// Manhattan to 0) and graphs. Some have no path; some start on the goal.
struct Instance {
  std::unique_ptr<CountingProblem> problem;
  StateKey start;
  std::string description;
};

inline Instance makeInstance(int i) {
  std::mt19937 rng(static_cast<std::uint32_t>(1000 + i));
  auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  auto integer = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  Instance instance;
  if (i % 3 != 2) {
    GridProblem::Config config;
    const bool three_d = i % 3 == 1;
    config.nx = integer(1, three_d ? 12 : 40);
    config.ny = integer(1, three_d ? 12 : 40);
    config.nz = three_d ? integer(1, 12) : 1;
    config.blocked_fraction = uniform(0.0, 0.4);
    config.invalid_edge_fraction = uniform(0.0, 0.3);
    config.random_costs = i % 4 < 2;
    config.h_scale = i % 5 == 0 ? 0.0 : (i % 5 == 1 ? 0.5 : 1.0);
    config.seed = static_cast<std::uint64_t>(i);
    auto random_cell = [&] {
      return std::array<int, 3>{integer(0, config.nx - 1), integer(0, config.ny - 1),
                                integer(0, config.nz - 1)};
    };
    const auto start = random_cell();
    const auto goal = random_cell();
    auto grid = std::make_unique<GridProblem>(config, start, goal);
    instance.start = grid->start();
    instance.problem = std::move(grid);
    instance.description = "grid " + std::to_string(config.nx) + "x" + std::to_string(config.ny) +
                           "x" + std::to_string(config.nz);
  } else {
    const double alpha = i % 4 == 0 ? 0.0 : (i % 4 == 1 ? 0.5 : 1.0);
    auto graph = std::make_unique<RandomGraphProblem>(integer(1, 400), uniform(0.0, 0.4), alpha,
                                                      static_cast<std::uint64_t>(i));
    instance.start = graph->start();
    instance.problem = std::move(graph);
    instance.description = "graph, alpha " + std::to_string(alpha);
  }
  instance.description += " (instance " + std::to_string(i) + ")";
  return instance;
}

inline constexpr int kInstances = 200;

}  // namespace mpm::test
