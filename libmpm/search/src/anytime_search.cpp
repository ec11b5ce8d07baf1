#include "mpm/search/anytime_search.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "open_list.h"
#include "state_table.h"

namespace mpm {
namespace {

using detail::kNoNode;
using detail::OpenEntry;
using detail::popsBefore;
using detail::StateTable;
using Clock = std::chrono::steady_clock;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint64_t kNoMemoryLimit = std::numeric_limits<std::uint64_t>::max();
/// As bestFirstSearch: small searches never reallocate.
constexpr std::size_t kInitialStates = 1024;
/// A heuristic not asked yet (heuristics are >= 0).
constexpr double kUnknownH = -1.0;

void validate(const AnytimeOptions& options) {
  auto fail = [](const char* field, double value, const char* what) {
    std::ostringstream message;
    message << "AnytimeOptions::" << field << " must be " << what << ", got " << value;
    throw std::invalid_argument(message.str());
  };
  if (!std::isfinite(options.initial_weight) || !(options.initial_weight >= 1.0)) {
    fail("initial_weight", options.initial_weight, "a finite number >= 1");
  }
  if (!std::isfinite(options.weight_step) || !(options.weight_step > 0.0)) {
    fail("weight_step", options.weight_step, "a finite number > 0");
  }
}

/// An open entry and the cost of its edge (a lazy candidate's edge is taken only when it pops).
struct Entry {
  OpenEntry e;
  double step;
};
static_assert(sizeof(Entry) == 40, "docs/DESIGN.md quotes 40 bytes");
/// std::*_heap keeps the largest first: "largest" is the one that pops last. A type, not a
/// function: std::*_heap then inlines the comparison instead of calling through a pointer.
struct PopsAfter {
  bool operator()(const Entry& a, const Entry& b) const { return popsBefore(b.e, a.e); }
};

/// OPEN. Eager, the best-first search's own open list (detail::OpenList: buckets for whole
/// f and g, a front slot, a branch-free heap), whose entries carry no edge cost and whose
/// bucket entries come back without their parent: eager ARA* needs neither, the table
/// holds both. Lazy, a binary heap of Entries: a candidate's parent and edge cost are its
/// own until it is checked.
class Open {
 public:
  explicit Open(bool lazy) : lazy_(lazy) {}
  void reserve(std::size_t n) { lazy_ ? heap_.reserve(n) : list_.reserve(n); }
  bool empty() const { return lazy_ ? heap_.empty() : list_.empty(); }
  std::size_t size() const { return lazy_ ? heap_.size() : list_.size(); }
  Entry top() const { return lazy_ ? heap_.front() : Entry{list_.top(), 0.0}; }
  void pop() {
    if (!lazy_) {
      list_.pop();
      return;
    }
    std::pop_heap(heap_.begin(), heap_.end(), PopsAfter{});
    heap_.pop_back();
  }
  /// `entry.e.seq` must exceed every waiting entry's.
  void push(const Entry& entry) {
    if (!lazy_) {
      list_.push(entry.e);
      return;
    }
    heap_.push_back(entry);
    std::push_heap(heap_.begin(), heap_.end(), PopsAfter{});
  }
  /// Appends every entry to `out` and empties OPEN: eager in the order they would pop.
  void drainInto(std::vector<Entry>& out) {
    if (lazy_) {
      out.insert(out.end(), heap_.begin(), heap_.end());
      heap_.clear();
      return;
    }
    while (!list_.empty()) out.push_back(Entry{list_.pop(), 0.0});
  }
  /// OPEN becomes `entries` (emptied), f already the new weight's. Eager, they are pushed
  /// again with new sequence numbers from `seq`, last to pop first, so that entries of equal
  /// f and g keep the order they had in `entries`.
  void refill(std::vector<Entry>& entries, std::uint64_t& seq) {
    if (lazy_) {
      heap_.swap(entries);
      std::make_heap(heap_.begin(), heap_.end(), PopsAfter{});
      entries.clear();
      return;
    }
    for (std::size_t i = 0; i < entries.size(); ++i) entries[i].e.seq = entries.size() - i;
    std::sort(entries.begin(), entries.end(), PopsAfter{});
    for (Entry& entry : entries) {
      entry.e.seq = seq++;
      list_.push(entry.e);
    }
    entries.clear();
  }
  std::size_t bytes() const { return lazy_ ? heap_.capacity() * sizeof(Entry) : list_.bytes(); }
  /// At most how much `extra` more entries add at the peak of a doubling.
  std::size_t growthBytes(std::size_t extra) const {
    if (!lazy_) return list_.growthBytes(extra);
    return heap_.size() + extra > heap_.capacity()
               ? 2 * std::max(heap_.capacity(), extra) * sizeof(Entry)
               : 0;
  }

 private:
  bool lazy_;
  detail::OpenList list_;
  std::vector<Entry> heap_;
};

/// What ARA* keeps per state besides the table's g and parent.
struct Extra {
  double h = kUnknownH;
  double step = 0.0;            ///< cost of the edge from the parent
  std::uint32_t closed_in = 0;  ///< the iteration that expanded it last (0: none)
  bool incons = false;          ///< eager: waiting in INCONS
};
static_assert(sizeof(Extra) == 24, "docs/DESIGN.md quotes 24 bytes");

class Anytime {
 public:
  Anytime(SearchProblem& problem, StateKey start, const AnytimeOptions& options,
          const AnytimeCallback& on_solution)
      : problem_(problem),
        options_(options),
        lazy_(options.search.lazy),
        on_solution_(on_solution),
        stop_(stopOrDeadline(options.search)),
        table_(kInitialStates, problem.keyBound(), problem.indexesStates()),
        start_(start),
        open_(options.search.lazy) {
    open_.reserve(kInitialStates);
    extras_.reserve(kInitialStates);
  }

  AnytimeResult run() {
    begin_ = Clock::now();
    AnytimeResult result;
    weight_ = options_.initial_weight;
    const SearchStatus status = search(result);
    result.weight = weight_;
    result.ended = status;
    result.search.status = status;
    if (!result.solutions.empty()) {
      const AnytimeSolution& best = result.solutions.back();
      result.search.status = SearchStatus::kSolved;
      result.search.path = best.path;
      result.search.cost = best.cost;
      result.proven_optimal = best.proven_optimal;
    }
    stats_.max_closed = closed_;
    stats_.memory_bytes = std::max(stats_.memory_bytes, bytesHeld());
    stats_.time_total_ms = msSinceBegin();
    const double scale = timed_edges_ == 0 ? 0.0
                                           : static_cast<double>(stats_.edge_evaluations) /
                                                 static_cast<double>(timed_edges_);
    stats_.time_edge_checks_ms =
        std::min(std::chrono::duration<double, std::milli>(edge_check_time_).count() * scale,
                 stats_.time_total_ms);
    result.search.stats = stats_;
    return result;
  }

 private:
  enum class Iteration { kEnded, kStopped };

  SearchStatus search(AnytimeResult& result) {
    const std::uint32_t s =
        node(start_, table_.byIndex() ? problem_.stateIndex(start_) : kNoStateIndex);
    const double h = heuristic(s, start_);
    if (std::isnan(h)) return SearchStatus::kTimeout;
    if (!(h < kInf)) return SearchStatus::kNoPath;
    iteration_ = 1;
    if (!lazy_) table_[s].g = 0.0;
    push(Entry{{weight_ * h, 0.0, 0, s, kNoNode}, 0.0});
    while (true) {
      if (improvePath() == Iteration::kStopped) return stopped_;
      if (goal_ == kNoNode) return SearchStatus::kNoPath;  // OPEN exhausted, no goal
      // OPEN and INCONS, kept for the next iteration, bound the optimum from below.
      collectOpen();
      double lower = table_[goal_].g;
      for (const Entry& entry : next_) {
        lower = std::min(lower, entry.e.g + extras_[entry.e.state].h);
      }
      publish(result, lower);
      if (result.solutions.back().proven_optimal) return SearchStatus::kSolved;
      weight_ = nextAnytimeWeight(result.solutions.back(), options_.weight_step);
      // Between iterations too: a callback that has seen enough (OMPL's objective met)
      // stops the next one before it starts, even one that would expand nothing.
      if (limitReached()) return stopped_;
      ++iteration_;
      for (Entry& entry : next_) entry.e.f = entry.e.g + weight_ * extras_[entry.e.state].h;
      open_.refill(next_, seq_);
    }
  }

  /// One iteration of ARA*'s ImprovePath: until the goal's g is at most every open f.
  Iteration improvePath() {
    while (!open_.empty()) {
      const Entry top = open_.top();
      // The goal's f is its g (h = 0 there).
      if (top.e.f >= (goal_ == kNoNode ? kInf : table_[goal_].g)) return Iteration::kEnded;
      open_.pop();
      const std::uint32_t n = top.e.state;
      Extra& extra = extras_[n];
      if (!lazy_) {
        // Stale: g improved since (a newer entry), or expanded in this iteration already.
        if (top.e.g != table_[n].g || extra.closed_in == iteration_) continue;
      } else {
        if (!(top.e.g < table_[n].g)) continue;  // no better than the state's checked g
        if (extra.closed_in == iteration_) {
          incons_.push_back(top);  // an improvement for the next iteration, unchecked
          continue;
        }
        if (top.e.parent != kNoNode && !edgeValid(keyOf(top.e.parent), keyOf(n))) continue;
        table_[n].g = top.e.g;
        table_[n].parent = top.e.parent;
        extras_[n].step = top.step;
      }
      if (extras_[n].closed_in == 0) ++closed_;
      extras_[n].closed_in = iteration_;
      const StateKey key = keyOf(n);
      // Goals are not expanded: costs are positive, so no cheaper goal lies beyond one.
      if (problem_.isGoal(key)) {
        if (goal_ == kNoNode || table_[n].g < table_[goal_].g) goal_ = n;
        continue;
      }
      if (limitReached()) return Iteration::kStopped;
      if (!expand(n, key)) {
        stopped_ = SearchStatus::kTimeout;  // a heuristic was stopped (kHeuristicStopped)
        return Iteration::kStopped;
      }
    }
    return Iteration::kEnded;
  }

  /// False if a heuristic answered kHeuristicStopped.
  bool expand(std::uint32_t state, StateKey key) {
    ++stats_.expansions;
    successors_.clear();
    problem_.successors(key, successors_);
    const double g = table_[state].g;
    for (const Successor& s : successors_) {
      assert(s.cost > 0.0 && std::isfinite(s.cost));
      const std::uint32_t n = node(s.state, s.index);
      const double g_new = g + s.cost;
      if (!(g_new < table_[n].g)) continue;
      const double h = heuristic(n, s.state);
      if (std::isnan(h)) return false;
      if (!(h < kInf)) continue;  // no way to the goal from there
      if (lazy_) {
        push(Entry{{g_new + weight_ * h, g_new, 0, n, state}, s.cost});
        continue;
      }
      if (!edgeValid(key, s.state)) continue;
      table_[n].g = g_new;
      table_[n].parent = state;
      Extra& extra = extras_[n];
      extra.step = s.cost;
      if (extra.closed_in != iteration_) {
        push(Entry{{g_new + weight_ * h, g_new, 0, n, state}, s.cost});
      } else if (!extra.incons) {
        extra.incons = true;
        incons_.push_back(Entry{{0.0, g_new, 0, n, state}, s.cost});
      }
    }
    stats_.max_open = std::max<std::uint64_t>(stats_.max_open, open_.size() + incons_.size());
    return true;
  }

  /// OPEN's live entries and INCONS into next_ (f still the old weight's), and INCONS emptied.
  void collectOpen() {
    next_.clear();
    auto live = [&](const Entry& entry) {
      const std::uint32_t n = entry.e.state;
      if (lazy_) return entry.e.g < table_[n].g;
      return entry.e.g == table_[n].g && extras_[n].closed_in != iteration_;
    };
    open_.drainInto(next_);
    next_.erase(std::remove_if(next_.begin(), next_.end(),
                               [&](const Entry& entry) { return !live(entry); }),
                next_.end());
    for (Entry& entry : incons_) {
      const std::uint32_t n = entry.e.state;
      if (!lazy_) {
        extras_[n].incons = false;
        entry.e.g = table_[n].g;  // the latest improvement's
        entry.e.parent = table_[n].parent;
        next_.push_back(entry);
      } else if (entry.e.g < table_[n].g) {
        next_.push_back(entry);
      }
    }
    incons_.clear();
  }

  void publish(AnytimeResult& result, double lower) {
    AnytimeSolution solution;
    solution.weight = weight_;
    std::vector<std::uint32_t> chain;
    for (std::uint32_t n = goal_; n != kNoNode; n = table_[n].parent) {
      chain.push_back(n);
      assert(chain.size() <= table_.size());  // parents form a tree: g falls along them
    }
    // The cost summed from the start, as g is: the goal's g itself, unless a state on the
    // way improved after the goal was reached through it.
    for (auto n = chain.rbegin(); n != chain.rend(); ++n) {
      solution.path.push_back(keyOf(*n));
      solution.cost += extras_[*n].step;
    }
    // A path no dearer than the last one, which may have been cheaper than its goal's g.
    if (!result.solutions.empty() && result.solutions.back().cost < solution.cost) {
      solution.path = result.solutions.back().path;
      solution.cost = result.solutions.back().cost;
    }
    // At w = 1 the iteration's end proves it (the goal's g is at most every g + h open);
    // before, the bound must reach 1 (summed in another order, a cost may differ from the
    // goal's g by rounding, which this test never mistakes for a proof).
    solution.proven_optimal = weight_ == 1.0 || solution.cost <= lower;
    solution.bound = solution.proven_optimal
                         ? 1.0
                         : std::min(weight_, lower > 0.0 ? solution.cost / lower : kInf);
    solution.expansions = stats_.expansions;
    solution.time_ms = msSinceBegin();
    result.solutions.push_back(solution);
    if (on_solution_) on_solution_(result.solutions.back());
  }

  /// The expansion limit, the memory limit and the stop (cheap checks first).
  bool limitReached() {
    if (stats_.expansions >= options_.search.max_expansions) {
      stopped_ = SearchStatus::kExpansionLimit;
      return true;
    }
    if (options_.search.max_memory_bytes != kNoMemoryLimit) {
      const std::uint64_t held = bytesHeld();
      stats_.memory_bytes = std::max(stats_.memory_bytes, held);
      if (held + growthBound() > options_.search.max_memory_bytes) {
        stopped_ = SearchStatus::kMemoryLimit;
        return true;
      }
    }
    if (stop_()) {
      stopped_ = SearchStatus::kTimeout;
      return true;
    }
    return false;
  }

  std::uint32_t node(StateKey key, std::uint32_t index) {
    const std::uint32_t n = table_.findOrInsert(key, index);
    if (extras_.size() < table_.size()) extras_.resize(table_.size());
    return n;
  }

  double heuristic(std::uint32_t n, StateKey key) {
    double& h = extras_[n].h;
    if (h == kUnknownH) {
      const double value = problem_.heuristic(key);
      if (std::isnan(value)) return value;  // asked again by a later search, never cached
      h = value;
    }
    return h;
  }

  StateKey keyOf(std::uint32_t n) {
    return table_.byIndex() ? problem_.indexedState(n) : table_.key(n);
  }

  bool edgeValid(StateKey from, StateKey to) {
    // As bestFirstSearch: the first calls timed, then one in 64, scaled up at the end.
    constexpr std::uint64_t kSample = 64;
    if (stats_.edge_evaluations++ % kSample != 0 && stats_.edge_evaluations > kSample) {
      return problem_.isEdgeValid(from, to);
    }
    const Clock::time_point before = Clock::now();
    const bool valid = problem_.isEdgeValid(from, to);
    edge_check_time_ += Clock::now() - before;
    ++timed_edges_;
    return valid;
  }

  void push(Entry entry) {
    ++stats_.generated;
    entry.e.seq = seq_++;
    open_.push(entry);
  }

  std::uint64_t bytesHeld() const {
    return table_.bytes() + open_.bytes() +
           (next_.capacity() + incons_.capacity()) * sizeof(Entry) +
           extras_.capacity() * sizeof(Extra) + successors_.capacity() * sizeof(Successor) +
           problem_.memoryBytes();
  }

  /// At most how much one expansion adds: its successors' states, extras and entries (a
  /// doubling's old and new buffer at once), and the problem's caches.
  std::uint64_t growthBound() const {
    const std::size_t k = std::max<std::size_t>(successors_.capacity(), 1);
    auto doubling = [k](std::size_t size, std::size_t capacity, std::size_t bytes) {
      return size + k > capacity ? 2 * std::max(capacity, k) * bytes : 0;
    };
    // The next iteration's OPEN is gathered beside this one's: as large again.
    return table_.growthBytes(k, problem_.indexedStates() + 2 * k) + open_.growthBytes(k) +
           doubling(incons_.size(), incons_.capacity(), sizeof(Entry)) +
           doubling(extras_.size(), extras_.capacity(), sizeof(Extra)) +
           problem_.memoryGrowthBound();
  }

  double msSinceBegin() const {
    return std::chrono::duration<double, std::milli>(Clock::now() - begin_).count();
  }

  SearchProblem& problem_;
  const AnytimeOptions& options_;
  bool lazy_;
  const AnytimeCallback& on_solution_;
  std::function<bool()> stop_;
  StateTable table_;
  StateKey start_;
  std::vector<Extra> extras_;  ///< by node
  Open open_;
  std::vector<Entry> incons_;  ///< INCONS: eager, states; lazy, candidates
  std::vector<Entry> next_;    ///< the next iteration's OPEN, being gathered
  std::vector<Successor> successors_;
  double weight_ = 1.0;
  std::uint32_t iteration_ = 0;
  std::uint32_t goal_ = kNoNode;
  std::uint64_t closed_ = 0;
  std::uint64_t seq_ = 0;  ///< the next push's sequence number (Open::push)
  SearchStatus stopped_ = SearchStatus::kTimeout;
  SearchStats stats_;
  Clock::time_point begin_;
  Clock::duration edge_check_time_{0};
  std::uint64_t timed_edges_ = 0;
};

}  // namespace

double nextAnytimeWeight(double weight, double step) { return std::max(1.0, weight - step); }

double nextAnytimeWeight(const AnytimeSolution& solution, double step) {
  return nextAnytimeWeight(std::min(solution.weight, solution.bound), step);
}

AnytimeResult anytimeSearch(SearchProblem& problem, StateKey start, const AnytimeOptions& options,
                            const AnytimeCallback& on_solution) {
  validate(options);
  return Anytime(problem, start, options, on_solution).run();
}

}  // namespace mpm
