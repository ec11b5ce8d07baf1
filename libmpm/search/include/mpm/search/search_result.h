#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "mpm/search/search_problem.h"

namespace mpm {

enum class SearchStatus {
  kSolved,
  kNoPath,   ///< the reachable state space was exhausted: no path exists in it
  kTimeout,  ///< the stop callback asked the search to stop
  kExpansionLimit,
  kMemoryLimit,
  kInvalidStart,  ///< set by the domain layer, never by the search itself
  kInvalidGoal,   ///< set by the domain layer, never by the search itself
};

/// "solved", "no_path", "timeout", "expansion_limit", "memory_limit", "invalid_start",
/// "invalid_goal": the spelling used in JSON output and logs.
const char* toString(SearchStatus status);
inline std::ostream& operator<<(std::ostream& out, SearchStatus status) {
  return out << toString(status);
}

struct SearchStats {
  std::uint64_t expansions = 0;        ///< states closed and expanded
  std::uint64_t generated = 0;         ///< entries pushed onto the open list
  std::uint64_t edge_evaluations = 0;  ///< calls of SearchProblem::isEdgeValid
  std::uint64_t collision_checks = 0;  ///< filled by the domain (configurations checked)
  std::uint64_t max_open = 0;          ///< largest open-list size seen
  std::uint64_t max_closed = 0;        ///< closed states at the end
  std::uint64_t memory_bytes = 0;      ///< peak bytes held by the search and the problem
  double time_total_ms = 0.0;          ///< wall clock, whole search
  /// Wall clock inside isEdgeValid, estimated from the first 64 calls and one in 64
  /// after them: timing every call would cost more than many of the calls.
  double time_edge_checks_ms = 0.0;
};

struct SearchResult {
  SearchStatus status = SearchStatus::kNoPath;
  std::vector<StateKey> path;  ///< start first, goal last; empty unless solved
  double cost = 0.0;           ///< sum of edge costs along path
  SearchStats stats;
};

}  // namespace mpm
