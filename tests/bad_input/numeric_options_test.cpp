// Every numeric option of plan, tasks, bench, render, replay and cspace given NaN, infinity,
// a negative, zero, a huge value, text and nothing: a usage error (code 2) naming the option
// and the value, before any work or output. Values an option accepts (zero for a time
// limit, a smoothness, a tolerance or a seed; -1 rad for an angle) are left out.
#include <algorithm>
#include <cctype>

#include "bad_input.h"

namespace mpm::test {
namespace {

struct NumericOption {
  std::string command;  ///< the rest of a valid command line, with {out}
  std::string option;
  std::vector<std::string> values;  ///< the values it rejects
  std::string format = "{}";        ///< how the value is given: "{},0" for a list
};

const std::vector<std::string> kReal = {"nan", "inf", "-1", "0", "1e300", "abc", ""};
const std::vector<std::string> kInteger = {"nan", "inf", "-1",  "0", "1e300",
                                           "99999999999999999999", "abc", ""};
std::vector<std::string> without(std::vector<std::string> values, const std::string& accepted) {
  values.erase(std::remove(values.begin(), values.end(), accepted), values.end());
  return values;
}

const char kPlan[] = "plan --start 0,0 --goal 0.5,0.5 --path-out {out}.json";
const char kPlanXy[] = "plan --start 0,0 --goal-xy -1,1.2 --path-out {out}.json";
const char kTasks[] = "tasks --kind cfg --count 2 --out {out}.json";
const char kBench[] =
    "bench --tasks {scenes}/tasks/arm2_cfg_hard.json --planners lattice-astar --time-limit 1 "
    "--no-report --out {out}";
const char kRender[] = "render --out {out}.png";
const char kCspace[] = "cspace --out {out}.png";

std::vector<NumericOption> options() {
  const std::vector<std::string> angle = {"nan", "inf", "1e300", "abc", ""};
  return {
      {kPlan + std::string(" --planner wastar"), "weight", kReal},
      {kPlan, "units", kInteger},
      {kPlan, "checks-per-step", kInteger},
      {kPlan + std::string(" --cost smooth"), "smoothness", without(kReal, "0")},
      {kPlanXy, "goal-tolerance", without(kReal, "0")},
      {kPlan, "time-limit", without(kReal, "0")},
      {kPlan, "max-expansions", kInteger},
      {kPlan, "memory-limit", kReal},
      {"plan --goal 0,0 --path-out {out}.json", "start", angle, "{},0"},
      {"plan --start 0,0 --path-out {out}.json", "goal", angle, "0,{}"},
      {"plan --start 0,0 --path-out {out}.json", "goal-xy", {"nan", "inf", "abc", ""}, "{},1"},
      {"tasks --kind cfg --out {out}.json", "count", kInteger},
      {kTasks, "seed", without(kInteger, "0")},
      {kTasks, "hardest-of", kInteger},
      {kTasks, "units", kInteger},
      {kTasks, "checks-per-step", kInteger},
      {"tasks --kind xy --count 2 --out {out}.json", "goal-tolerance", without(kReal, "0")},
      {kTasks, "search-weight", kReal},
      {"bench --tasks {scenes}/tasks/arm2_cfg_hard.json --planners lattice-astar --no-report "
       "--out {out}",
       "time-limit", kReal},
      {kBench, "runs", kInteger},
      {kBench, "memory-limit", kReal},
      {kBench, "checks-per-step", kInteger},
      {kBench, "seed", kInteger},
      {kBench, "first", kInteger},
      {kBench, "shard", kReal},
      {kRender, "width", kInteger},
      {kRender, "height", kInteger},
      {"render --out {out}.gif", "frame-step", kInteger},
      {kRender, "config", angle, "{},0"},
      {"replay --path {dir}/plan_good.json", "substeps", kInteger},
      {kCspace, "units", kInteger},
      {kCspace, "checks-per-step", kInteger},
      {kCspace, "cell", kInteger},
      {kCspace, "slice", angle, "0,{}"},
      {kCspace, "joints", kReal, "{},2"},
  };
}

std::string tag(const std::string& value) {
  if (value.empty()) return "empty";
  if (value == "-1") return "negative";
  if (value == "0") return "zero";
  if (value == "1e300") return "huge";
  if (value == "99999999999999999999") return "beyond_long";
  if (value == "abc") return "text";
  return value;
}

std::vector<BadInput> cases() {
  std::vector<BadInput> out;
  for (const NumericOption& o : options()) {
    for (const std::string& v : o.values) {
      std::string given = o.format;
      given.replace(given.find("{}"), 2, v);
      std::string name = o.command.substr(0, o.command.find(' ')) + "_" + o.option + "_" + tag(v);
      for (char& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      }
      // The message names the option and quotes the value, or prints it as a number
      // (1e300 as 1e+300).
      // (1e300 as 1e+300 when it is checked as an angle; an empty list item shows the list).
      const bool list = o.format != "{}";
      const bool angle = list && o.option != "joints" && o.option != "goal-xy";
      std::string shown = v;
      const bool last = o.format.size() > 2 && o.format.compare(o.format.size() - 2, 2, "{}") == 0;
      if (v.empty()) shown = last ? "'" + given + "'" : "''";
      if (v == "1e300" && angle) shown = "1e+300";
      out.push_back({name, o.command + " --" + o.option + " '" + given + "'", 2,
                     {"--" + o.option, shown}});
    }
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(NumericOptions, BadInputTest, ::testing::ValuesIn(cases()), caseName);

}  // namespace
}  // namespace mpm::test
