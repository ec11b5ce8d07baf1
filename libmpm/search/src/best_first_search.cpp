#include "mpm/search/best_first_search.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "open_list.h"
#include "state_table.h"

// Memory per stored search node (the figure the docs quote), from state_table.h and
// open_list.h, counted by capacity as the limit and stats.memory_bytes count it:
//   - per state seen: by the problem's index, a 16-byte node (in 2-MiB chunks); else a
//     24-byte one (the key too) plus either 4 bytes of dense index (problems with a key
//     bound up to 2^36, in the pages reached) or 16..32 bytes of hash slots (load <= 1/2):
//     about 28 bytes dense, 40..56 hashed.
//   - per open-list entry: 32 bytes (f, g, seq, state, parent) in the heap, up to 64 after a
//     doubling; 16 (parent, link, the state below) in the buckets, plus 264 bytes per f value
//     and 520 per run of 64 g values open at once (bucket_queue.h).
// Eager keeps about one entry per open state (plus one per improvement of g); lazy up to one
// per generated edge, its price for checking far fewer edges.

namespace mpm {
namespace {

using detail::kClosedMark;
using detail::kNoNode;
using detail::OpenEntry;
using detail::OpenList;
using detail::SearchNode;
using detail::StateTable;
using Clock = std::chrono::steady_clock;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint64_t kNoMemoryLimit = std::numeric_limits<std::uint64_t>::max();

/// One edge check in this many is timed (SearchStats::time_edge_checks_ms): a clock read
/// costs 25-50 ns in a VM, and 2-link edges are checked in about 100.
constexpr std::uint64_t kEdgeTimingSample = 64;

/// Enough that small searches never reallocate, small enough (~80 KB) to be free to zero.
constexpr std::size_t kInitialStates = 1024;

/// Expansions whose growth bound reaches this many bytes are timed against the deadline:
/// smaller reallocations take well under a millisecond.
constexpr std::uint64_t kTimedGrowthBytes = std::uint64_t{4} << 20;
void validateOptions(const SearchOptions& options) {
  if (!std::isfinite(options.weight) || !(options.weight >= 1.0)) {
    std::ostringstream message;
    message << "SearchOptions::weight must be a finite number >= 1, got " << options.weight;
    throw std::invalid_argument(message.str());
  }
}

/// The options' deadline read every `interval`-th call; empty without one.
std::function<bool()> pollDeadline(const SearchOptions& options, unsigned interval) {
  if (!options.deadline) return {};
  return pollEvery(interval, [d = *options.deadline] { return Clock::now() >= d; });
}

}  // namespace

/// The search's state between calls of ResumableSearch::run, and the hot loop's in members
/// instead of a dozen parameters.
class ResumableSearch::Search {
  /// The containers whose growth is predicted apart (see calibrate()).
  enum Part { kStates, kOpen, kProblem, kParts };
  using Parts = std::array<std::uint64_t, kParts>;
  /// The least a reallocation is taken to cost, per byte of its part's growth bound (twice
  /// what it adds), whatever was timed. Measured on 4-link searches whose memory came fresh
  /// from the kernel (the first search in a process; later ones reuse freed memory and ran up
  /// to 5x faster): the state table's re-hash took up to 5 ns per byte it added, the open
  /// list's doubling 2.4. Floors rather than starting values, so that a fast re-hash timed in
  /// reused memory cannot talk the prediction down before one into fresh memory. The
  /// problem's caches are not known here: they get the state table's rate.
  static constexpr std::array<double, kParts> kLeastSecondsPerBoundByte = {3e-9, 1.5e-9, 3e-9};

 public:
  Search(SearchProblem& problem, StateKey start, const SearchOptions& options)
      : problem_(problem),
        options_(options),
        table_(kInitialStates, problem.keyBound(), problem.indexesStates()),
        start_(start) {
    open_.reserve(kInitialStates);
    successors_.reserve(64);
    successor_nodes_.reserve(64);
  }

  SearchResult run(std::uint64_t max_expansions, std::uint64_t max_memory_bytes) {
    const Clock::time_point begin = Clock::now();
    options_.max_expansions = max_expansions;
    options_.max_memory_bytes = max_memory_bytes;
    // A search that has ended stays ended: its open list may be empty, or its goal closed.
    if (!ended_) {
      status_ = loop();
      ended_ = status_ == SearchStatus::kSolved || status_ == SearchStatus::kNoPath;
    }
    SearchResult result;
    result.status = status_;
    if (result.status == SearchStatus::kSolved) {
      for (std::uint32_t n = goal_; n != kNoNode; n = table_[n].parent) {
        result.path.push_back(keyOf(n));
      }
      std::reverse(result.path.begin(), result.path.end());
      result.cost = table_[goal_].g;
    }
    stats_.max_closed = closed_;
    stats_.memory_bytes = std::max<std::uint64_t>(stats_.memory_bytes, bytesHeld());
    stats_.time_total_ms += std::chrono::duration<double, std::milli>(Clock::now() - begin).count();
    const double timed_ms = std::chrono::duration<double, std::milli>(edge_check_time_).count();
    const double scale = timed_edges_ == 0 ? 0.0
                                           : static_cast<double>(stats_.edge_evaluations) /
                                                 static_cast<double>(timed_edges_);
    stats_.time_edge_checks_ms = std::min(timed_ms * scale, stats_.time_total_ms);
    result.stats = stats_;
    return result;
  }

  double lastF() const { return last_f_; }
  std::uint64_t bytes() const { return started_ ? bytesHeld() : 0; }

 private:
  SearchStatus loop() {
    if (!started_) {
      const std::uint32_t s = table_.findOrInsert(
          start_, table_.byIndex() ? problem_.stateIndex(start_) : kNoStateIndex);
      // The first heuristic is often the costliest: a table built towards the start.
      const double h = problem_.heuristic(start_);
      if (std::isnan(h)) return SearchStatus::kTimeout;  // kHeuristicStopped: start again
      started_ = true;
      table_[s].g = 0.0;
      push(OpenEntry{options_.weight * h, 0.0, 0, s, kNoNode});
      stats_.max_open = 1;  // later sizes are sampled after each expansion, the only growth
    }

    while (true) {
      // A state closed by the last call, which stopped before expanding it, comes first.
      std::uint32_t state = pending_;
      StateKey key;  // asked once: by index each ask is the problem's (indexedState)
      if (state == kNoNode) {
        if (!closeNext(state, key)) return SearchStatus::kNoPath;
        // The goal test comes before the limits: a goal reached with exactly the allowed
        // expansions (or memory) is a solution, and a start that is a goal needs none.
        if (problem_.isGoal(key)) {
          goal_ = state;
          return SearchStatus::kSolved;
        }
        pending_ = state;
      } else {
        key = keyOf(state);
      }
      // Cheap deterministic checks first, the user's callback (typically a clock) last.
      if (stats_.expansions >= options_.max_expansions) return SearchStatus::kExpansionLimit;
      // Without a limit or a deadline nothing below needs the sizes (the peak is the final
      // size: no container shrinks), and asking the problem costs two virtual calls.
      const bool limited = options_.max_memory_bytes != kNoMemoryLimit;
      const Parts growth_parts = limited || options_.deadline ? partGrowth() : Parts{};
      const std::uint64_t growth =
          growth_parts[kStates] + growth_parts[kOpen] + growth_parts[kProblem];
      if (limited) {
        const std::uint64_t held = bytesHeld();
        stats_.memory_bytes = std::max(stats_.memory_bytes, held);
        // Also stop if the expansion could grow a container past the limit: the limit then
        // bounds what the search ever holds, not only what it held at the last check.
        if (held > options_.max_memory_bytes || held + growth > options_.max_memory_bytes) {
          return SearchStatus::kMemoryLimit;
        }
      }
      if (options_.stop && options_.stop()) return SearchStatus::kTimeout;
      if (pastDeadline()) return SearchStatus::kTimeout;
      if (growth < kTimedGrowthBytes || !options_.deadline) {
        if (const Expansion e = expand(state, key); e != Expansion::kDone) return statusOf(e);
        pending_ = kNoNode;
        continue;
      }
      // This expansion may reallocate a large container, which no poll can interrupt. Each
      // bound counts the old and the new buffer of a container that could double, twice
      // what a reallocation adds, so rate x bound carries a margin of 2 on the rate.
      const Clock::time_point before = Clock::now();
      double seconds = 0.0;
      for (int part = 0; part < kParts; ++part) {
        const double rate = std::max(seconds_per_byte_[part], kLeastSecondsPerBoundByte[part]);
        seconds += rate * static_cast<double>(growth_parts[part]);
      }
      const auto predicted = std::chrono::duration<double>(seconds);
      if (before + std::chrono::duration_cast<Clock::duration>(predicted) >= *options_.deadline) {
        return SearchStatus::kTimeout;
      }
      const Parts held_parts = partBytes();
      if (const Expansion e = expand(state, key); e != Expansion::kDone) return statusOf(e);
      pending_ = kNoNode;
      calibrate(held_parts, Clock::now() - before);
    }
  }

  /// Learns a part's cost per byte from a timed expansion that grew it alone (the bound is
  /// reached only now and then, so most timed expansions grew nothing). Per part, because the
  /// costs differ: the open list doubles by one memmove, a hash table re-places its slots. One
  /// rate for all, the smallest seen, learnt from the open list, once predicted 17 ms for a
  /// 136-ms re-hash of 4 M states and overran a 10-s limit by 117 ms. The largest rate seen is
  /// kept: a part may mix both kinds (the OMPL bridge's problem holds a vertex table and a
  /// tree vector), and a prediction too high only ends the search a reallocation early, where
  /// one too low overruns the limit. Growths from 4 MiB on count: measured, they cost as much
  /// per byte as the large ones (4-8 MiB re-hashes 5 ns a byte), and learning from them
  /// means the first large one is predicted from this search's own figures.
  void calibrate(const Parts& held_before, Clock::duration took) {
    const Parts after = partBytes();
    int grown = -1;
    std::uint64_t others = 0;
    for (int part = 0; part < kParts; ++part) {
      const std::uint64_t grew =
          after[part] > held_before[part] ? after[part] - held_before[part] : 0;
      if (grew >= kTimedGrowthBytes && grown < 0) {
        grown = part;
      } else {
        others += grew;
      }
    }
    if (grown < 0 || others >= kTimedGrowthBytes / 8) return;
    const double rate = std::chrono::duration<double>(took).count() /
                        static_cast<double>(after[grown] - held_before[grown]);
    double& known = seconds_per_byte_[grown];
    known = std::max(known, rate);
  }

  /// Pops entries until one closes a state, which it sets with its key; false once the
  /// open list is exhausted.
  bool closeNext(std::uint32_t& state, StateKey& key) {
    while (!open_.empty()) {
      const OpenEntry entry = open_.pop();
      SearchNode& node = table_[entry.state];
      if (node.closed()) continue;  // a stale duplicate: the state was closed through another
      if (options_.lazy && entry.parent != kNoNode) {
        // The candidate's edge is checked only now that it is the best open one. If it is
        // invalid the state stays open: another parent's candidate may still reach it.
        // The state's key is asked last: the problem may keep what it named last for the
        // expansion (LatticeProblem::indexedState).
        const StateKey from = keyOf(entry.parent);
        key = keyOf(entry.state);
        if (!edgeValid(from, key)) continue;
      } else {
        key = keyOf(entry.state);
      }
      if (options_.lazy) {
        node.g = entry.g;
        node.parent = entry.parent;
      }
      // Eager: the node already holds the best g and parent. Usually that is this entry's,
      // but when w h dwarfs g, rounding can tie f of an older entry with the best one, and
      // the larger-g rule then pops the older one first; the node's values are still right.
      node.mark = kClosedMark;
      ++closed_;
      last_f_ = entry.f;
      state = entry.state;
      return true;
    }
    return false;
  }

  /// How an expansion ended: done, or not (the state stays pending_, and the next run
  /// expands it first: again if the table was full, on from resume_at_ if stopped).
  enum class Expansion { kDone, kTableFull, kStopped };
  static SearchStatus statusOf(Expansion e) {
    return e == Expansion::kTableFull ? SearchStatus::kMemoryLimit : SearchStatus::kTimeout;
  }

  /// Generates the successors of the closed `state`, whose key is `key`.
  Expansion expand(std::uint32_t state, StateKey key) {
    const double g = table_[state].g;
    // The node popped next, unless a successor takes its place (one time in five on a
    // 4-link lattice), is loaded meanwhile: the nodes there far outgrow the cache, and the
    // pop waited for its node (perf: 8 % of a long 4-link search on that one load).
    if (!open_.empty()) table_.prefetchNode(open_.topState());
    successors_.clear();
    problem_.successors(key, successors_);
    if (successors_.size() > StateTable::kMaxRecords - table_.size()) return Expansion::kTableFull;
    ++stats_.expansions;

    for (const Successor& s : successors_) table_.prefetch(s.state, s.index);
    // Pass 1: resolve keys to nodes (this may grow the table, so no node reference is held
    // across it), drop closed ones and detect a state listed twice by stamping each node
    // with this expansion's number.
    const auto stamp = static_cast<std::uint32_t>(stats_.expansions);  // < kClosedMark
    successor_nodes_.resize(successors_.size());
    bool duplicates = false;
    for (std::size_t i = 0; i < successors_.size(); ++i) {
      assert(successors_[i].cost > 0.0 && std::isfinite(successors_[i].cost));
      const std::uint32_t n = table_.findOrInsert(successors_[i].state, successors_[i].index);
      SearchNode& node = table_[n];
      if (node.closed()) {
        successor_nodes_[i] = kNoNode;
        continue;
      }
      duplicates |= node.mark == stamp;
      node.mark = stamp;
      successor_nodes_[i] = n;
    }
    // Two edges to one state are one edge to the search (isEdgeValid is keyed by the two
    // states): keep the cheaper, so the edge is checked at most once.
    if (duplicates) mergeDuplicates();

    // Pass 2: push, from where a stopped heuristic interrupted this expansion last time, if
    // it did: successors() lists the same edges in the same order again, and those before
    // that one were pushed (and checked) then, so the expansion goes on as if never stopped.
    const std::size_t from = resume_at_;
    resume_at_ = 0;
    for (std::size_t i = from; i < successors_.size(); ++i) {
      const std::uint32_t n = successor_nodes_[i];
      if (n == kNoNode) continue;
      SearchNode& node = table_[n];
      const double g_new = g + successors_[i].cost;
      // Lazy: every candidate is kept: a more expensive one is the fallback if a cheaper
      // one's edge turns out invalid, so none can be pruned before its edge is known. Eager:
      // improvement is tested before validity: an edge that cannot lower g(succ) would not be
      // pushed whatever its validity, so checking it would only waste a collision check.
      if (!options_.lazy && !(g_new < node.g)) continue;
      const double h = problem_.heuristic(successors_[i].state);
      if (!(h < kInf)) {
        if (h == kInf) continue;  // admissible h = inf: the goal is unreachable from there
        // kHeuristicStopped: nothing of this edge is done yet; the next run goes on here.
        resume_at_ = i;
        --stats_.expansions;  // counted once, when the expansion is made whole
        return Expansion::kStopped;
      }
      if (!options_.lazy) {
        if (!edgeValid(key, successors_[i].state)) continue;
        node.g = g_new;
        node.parent = state;
      }
      push(OpenEntry{g_new + options_.weight * h, g_new, 0, n, state});
    }
    stats_.max_open = std::max<std::uint64_t>(stats_.max_open, open_.size());
    return Expansion::kDone;
  }

  void mergeDuplicates() {
    for (std::size_t i = 0; i < successors_.size(); ++i) {
      if (successor_nodes_[i] == kNoNode) continue;
      for (std::size_t j = i + 1; j < successors_.size(); ++j) {
        if (successor_nodes_[j] != successor_nodes_[i]) continue;
        successors_[i].cost = std::min(successors_[i].cost, successors_[j].cost);
        successor_nodes_[j] = kNoNode;
      }
    }
  }

  /// The deadline, read every kStopPollInterval expansions (pollEvery's rule, inlined: a
  /// std::function called at every expansion was 1 % of a 2-link search).
  bool pastDeadline() {
    if (!options_.deadline || deadline_polls_++ % kStopPollInterval != 0) return false;
    return Clock::now() >= *options_.deadline;
  }

  /// The state of node `n`: by index the problem keeps the keys (SearchProblem::indexedState).
  StateKey keyOf(std::uint32_t n) {
    return table_.byIndex() ? problem_.indexedState(n) : table_.key(n);
  }

  bool edgeValid(StateKey from, StateKey to) {
    // The first calls all timed, then one in kEdgeTimingSample, scaled up at the end.
    if (stats_.edge_evaluations++ % kEdgeTimingSample != 0 &&
        stats_.edge_evaluations > kEdgeTimingSample) {
      return problem_.isEdgeValid(from, to);
    }
    const Clock::time_point begin = Clock::now();
    const bool valid = problem_.isEdgeValid(from, to);
    edge_check_time_ += Clock::now() - begin;
    ++timed_edges_;
    return valid;
  }

  void push(OpenEntry entry) {
    entry.seq = stats_.generated++;
    open_.push(entry);
  }

  /// At most how much each part grows in one expansion: as many new states and open entries
  /// as the largest successor list so far allows (the successor buffer's capacity).
  Parts partGrowth() const {
    const std::size_t k = std::max<std::size_t>(successors_.capacity(), 1);
    return {table_.growthBytes(k, problem_.indexedStates() + 2 * k), open_.growthBytes(k),
            problem_.memoryGrowthBound()};
  }
  Parts partBytes() const { return {table_.bytes(), open_.bytes(), problem_.memoryBytes()}; }

  /// The search's containers plus whatever the problem holds for it (its caches), so that a
  /// memory limit bounds the whole planning query.
  std::uint64_t bytesHeld() const {
    const Parts parts = partBytes();
    return parts[kStates] + parts[kOpen] + parts[kProblem] +
           successors_.capacity() * sizeof(Successor) +
           successor_nodes_.capacity() * sizeof(std::uint32_t);
  }

  SearchProblem& problem_;
  SearchOptions options_;  // max_expansions and max_memory_bytes: the current call's
  StateTable table_;
  StateKey start_;
  bool started_ = false;
  bool ended_ = false;  ///< solved or exhausted
  SearchStatus status_ = SearchStatus::kNoPath;
  std::uint32_t pending_ = kNoNode;  ///< closed, not yet expanded when the last call stopped
  double last_f_ = 0.0;
  OpenList open_;
  std::vector<Successor> successors_;  // reused by every expansion
  std::vector<std::uint32_t> successor_nodes_;
  /// The successor pending_'s expansion goes on from, if a stopped heuristic ended it.
  std::size_t resume_at_ = 0;
  std::uint64_t closed_ = 0;
  std::uint32_t goal_ = kNoNode;
  unsigned deadline_polls_ = 0;
  std::array<double, kParts> seconds_per_byte_{};  // per part, largest timed; 0 before one
  Clock::duration edge_check_time_{0};
  std::uint64_t timed_edges_ = 0;
  SearchStats stats_;
};

std::function<bool()> pollEvery(unsigned interval, std::function<bool()> stop) {
  if (interval == 0) throw std::invalid_argument("pollEvery: the interval must be >= 1");
  return [interval, stop = std::move(stop), polls = 0u, stopped = false]() mutable {
    if (stopped) return true;
    if (polls++ % interval == 0) stopped = stop && stop();
    return stopped;
  };
}

std::chrono::steady_clock::time_point deadlineIn(double seconds,
                                                 std::chrono::steady_clock::time_point from) {
  return from + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

std::function<bool()> stopOrDeadline(const SearchOptions& options, unsigned interval) {
  std::function<bool()> past = pollDeadline(options, interval);
  return [stop = options.stop, past]() mutable { return (stop && stop()) || (past && past()); };
}

ResumableSearch::ResumableSearch(SearchProblem& problem, StateKey start,
                                 const SearchOptions& options) {
  validateOptions(options);
  search_ = std::make_unique<Search>(problem, start, options);
}

ResumableSearch::~ResumableSearch() = default;

SearchResult ResumableSearch::run(std::uint64_t max_expansions, std::uint64_t max_memory_bytes) {
  return search_->run(max_expansions, max_memory_bytes);
}

double ResumableSearch::lastF() const { return search_->lastF(); }

std::uint64_t ResumableSearch::bytes() const { return search_->bytes(); }

SearchResult bestFirstSearch(SearchProblem& problem, StateKey start, const SearchOptions& options) {
  return ResumableSearch(problem, start, options)
      .run(options.max_expansions, options.max_memory_bytes);
}

}  // namespace mpm
