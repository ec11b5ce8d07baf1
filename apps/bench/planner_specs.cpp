#include "bench/planner_specs.h"

#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/rrt/pRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/stride/STRIDE.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <functional>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <typeinfo>

#include "cli/arguments.h"
#include "mpm/bridge/any_space_path_length.h"
#include "mpm/bridge/lattice_planner.h"

namespace mpm::apps {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Factory = std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr&)>;

template <typename P>
Factory make() {
  return [](const ompl::base::SpaceInformationPtr& si) { return std::make_shared<P>(si); };
}

// P with that objective where the problem has none or OMPL's plain path-length one (which
// P would install itself, and which RRT*, run before P on the same task, leaves there).
template <typename P>
class WithAnySpaceInformedSampling : public P {
 public:
  using P::P;
  void setup() override {
    if (this->pdef_) {
      const ob::OptimizationObjectivePtr& given = this->pdef_->getOptimizationObjective();
      if (!given || typeid(*given) == typeid(ob::PathLengthOptimizationObjective)) {
        auto objective = std::make_shared<bridge::AnySpacePathLength>(this->si_);
        if (given) objective->setCostThreshold(given->getCostThreshold());
        this->pdef_->setOptimizationObjective(objective);
      }
    }
    P::setup();
  }
};

// OMPL's Benchmark samples progress properties from another thread while solve() runs, and
// some of OMPL 1.5.2's read containers that solve() grows or rebuilds:
// - BIT*'s "current free states" and "current graph vertices" walk its nearest-neighbour
//   trees while solve() rebuilds them: the walk reads freed nodes (a segfault under ASan in
//   CI, 2026-12-18). Its other properties read counters.
// - PRM's "milestone count" (PRM*, LazyPRM and LazyPRM* inherit or copy it) is the size of
//   the roadmap's vertex vector, from its begin and end pointers read unsynchronised: torn
//   across a reallocation they give a size whose digits std::to_string writes past its
//   buffer (segfaults of the progress-reading test under load, 2026-12-18, 1 in about 50
//   one-second PRM* solves with both cores busy).
// Those properties go; the rest stay.
template <typename P>
class WithoutProgress : public P {
 public:
  WithoutProgress(const ob::SpaceInformationPtr& si, const std::vector<std::string>& names)
      : P(si) {
    for (const std::string& name : names) this->plannerProgressProperties_.erase(name);
  }
};

template <typename P>
Factory makeWithout(std::vector<std::string> names) {
  return [names](const ob::SpaceInformationPtr& si) {
    return std::make_shared<WithoutProgress<P>>(si, names);
  };
}

const std::vector<std::string> kRoadmapSize = {"milestone count INTEGER"};

// The lattice variants are LatticePlanner with preset parameters; any of them can still be
// overridden from the list ("lattice-wastar:weight=5").
Factory lattice(std::map<std::string, std::string> preset) {
  return [preset](const ompl::base::SpaceInformationPtr& si) {
    auto planner = std::make_shared<bridge::LatticePlanner>(si);
    for (const auto& [key, value] : preset) planner->params().setParam(key, value);
    return ompl::base::PlannerPtr(planner);
  };
}

const std::map<std::string, Factory>& registry() {
  static const std::map<std::string, Factory> planners = {
      {"lattice", lattice({})},
      {"lattice-astar", lattice({{"weight", "1"}, {"lazy", "0"}})},
      {"lattice-wastar", lattice({{"weight", "2"}, {"lazy", "0"}})},
      {"lattice-lazy-astar", lattice({{"weight", "1"}, {"lazy", "1"}})},
      {"lattice-lazy-wastar", lattice({{"weight", "2"}, {"lazy", "1"}})},
      // ARA*: its initial weight and step are the planner's defaults, "lattice-arastar:
      // initial_weight=5" overrides them.
      {"lattice-arastar", lattice({{"anytime", "1"}, {"lazy", "0"}})},
      {"rrtconnect", make<og::RRTConnect>()},
      {"rrt", make<og::RRT>()},
      {"prrt", make<og::pRRT>()},
      {"lazyrrt", make<og::LazyRRT>()},
      {"trrt", make<og::TRRT>()},
      {"rrtstar", make<og::RRTstar>()},
      {"informedrrtstar", make<WithAnySpaceInformedSampling<og::InformedRRTstar>>()},
      {"prm", makeWithout<og::PRM>(kRoadmapSize)},
      {"prmstar", makeWithout<og::PRMstar>(kRoadmapSize)},
      {"lazyprm", makeWithout<og::LazyPRM>(kRoadmapSize)},
      {"lazyprmstar", makeWithout<og::LazyPRMstar>(kRoadmapSize)},
      {"bitstar", makeWithout<WithAnySpaceInformedSampling<og::BITstar>>(
                      {"current free states INTEGER", "current graph vertices INTEGER"})},
      {"fmt", make<og::FMT>()},
      {"kpiece", make<og::KPIECE1>()},
      {"bkpiece", make<og::BKPIECE1>()},
      {"lbkpiece", make<og::LBKPIECE1>()},
      {"est", make<og::EST>()},
      {"biest", make<og::BiEST>()},
      {"sbl", make<og::SBL>()},
      {"stride", make<og::STRIDE>()},
  };
  return planners;
}

// A number as the whole of `text` (strtod's syntax, so "nan" and "inf" count), if it is one.
std::optional<double> numberIn(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return std::nullopt;
  return v;
}

// Whether a parameter given `given` now reads back as that value. OMPL converts with
// std::stoi and friends, which stop at the first character they cannot use ("2.5" is 2,
// "3abc" is 3), wrap negative values of unsigned parameters ("-1" is 2^64 - 1), truncate to
// the parameter's type and take any text but "0" or "false" as true: a value that does not
// survive the round trip was not set as given.
bool readsBackAs(const std::string& given, const std::string& now) {
  if (now.empty() || now == given) return true;  // no getter, or the same text
  const auto a = numberIn(given), b = numberIn(now);
  if (a && b) return std::abs(*a - *b) <= 1e-6 * std::max(1.0, std::abs(*a));  // float params
  static const std::set<std::string> kTrue = {"true", "True", "TRUE"},
                                     kFalse = {"false", "False", "FALSE"};
  return (now == "1" && kTrue.count(given)) || (now == "0" && kFalse.count(given));
}

void setParameter(ompl::base::Planner& planner, const PlannerSpec& spec, const std::string& key,
                  const std::string& value) {
  const std::string what = "--planners: " + spec.name + " rejects " + key + "=" + value;
  if (const auto v = numberIn(value); v && !std::isfinite(*v)) {
    throw cli::UsageError(what + ": '" + value + "' is not a finite number");
  }
  bool set = false;
  std::string why;
  try {
    // False when the planner's setter or OMPL's conversion throws std::invalid_argument
    // (OMPL prints why); other conversion errors (out of range, OMPL's own stod) escape.
    set = planner.params().setParam(key, value);
  } catch (const std::out_of_range&) {
    why = "out of range";
  } catch (const std::exception& e) {
    why = e.what();
  }
  if (!set) {
    throw cli::UsageError(what + (why.empty() ? "" : ": " + why));
  }
  const std::string now = planner.params()[key].getValue();
  if (!readsBackAs(value, now)) {
    throw cli::UsageError(what + ": " + key + " cannot hold '" + value + "' (it became " + now +
                          ")");
  }
}

}  // namespace

std::string knownPlannerNames() {
  std::string out;
  for (const auto& [name, factory] : registry()) out += (out.empty() ? "" : ", ") + name;
  return out;
}

bool isLatticePlanner(const PlannerSpec& spec) { return spec.name.rfind("lattice", 0) == 0; }

std::vector<PlannerSpec> parsePlannerList(const std::string& list) {
  std::vector<PlannerSpec> specs;
  std::stringstream items(list);
  for (std::string item; std::getline(items, item, ',');) {
    PlannerSpec spec;
    spec.text = item;
    std::stringstream parts(item);
    std::getline(parts, spec.name, ':');
    if (!registry().count(spec.name)) {
      throw cli::UsageError("--planners: unknown planner '" + spec.name +
                            "' (known: " + knownPlannerNames() + ")");
    }
    for (std::string kv; std::getline(parts, kv, ':');) {
      const auto eq = kv.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == kv.size()) {
        throw cli::UsageError("--planners: '" + kv + "' in '" + item +
                              "' is not a parameter=value pair");
      }
      spec.params[kv.substr(0, eq)] = kv.substr(eq + 1);
    }
    for (const PlannerSpec& other : specs) {
      if (other.text == spec.text) throw cli::UsageError("--planners: '" + item + "' given twice");
    }
    specs.push_back(spec);
  }
  if (specs.empty() || list.empty() || list.back() == ',') {
    throw cli::UsageError("--planners: '" + list + "' is not a comma-separated planner list");
  }
  return specs;
}

ompl::base::PlannerPtr makePlanner(const PlannerSpec& spec,
                                   const ompl::base::SpaceInformationPtr& si) {
  ompl::base::PlannerPtr planner = registry().at(spec.name)(si);
  for (const auto& [key, value] : spec.params) {
    if (!planner->params().hasParam(key)) {
      std::vector<std::string> names;
      planner->params().getParamNames(names);
      std::string known;
      for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
      throw cli::UsageError("--planners: " + spec.name + " has no parameter '" + key +
                            "' (it has: " + known + ")");
    }
    setParameter(*planner, spec, key, value);
  }
  // Distinct names keep two variants of one planner apart in the logs and the database.
  if (isLatticePlanner(spec) || !spec.params.empty()) planner->setName(spec.text);
  return planner;
}

}  // namespace mpm::apps
