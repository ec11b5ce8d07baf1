// Bad command lines: unknown commands and options, missing values, unknown planners and
// planner parameters, outputs that cannot be written.
#include <nlohmann/json.hpp>

#include "bad_input.h"

namespace mpm::test {
namespace {

const char kBench[] =
    "bench --tasks {scenes}/tasks/arm2_cfg_hard.json --time-limit 1 --no-report --out {out} "
    "--planners ";

BadInput planners(std::string name, const std::string& list, std::vector<std::string> says) {
  return {std::move(name), kBench + ("'" + list + "'"), 2, std::move(says)};
}

INSTANTIATE_TEST_SUITE_P(
    Planners, BadInputTest,
    ::testing::Values(
        planners("unknown_planner", "lattice-dstar",
                 {"--planners: unknown planner 'lattice-dstar'"}),
        planners("unknown_parameter", "lattice-astar:speed=2",
                 {"--planners: lattice-astar has no parameter 'speed'"}),
        planners("text_for_number", "lattice-astar:weight=abc",
                 {"--planners: lattice-astar rejects weight=abc"}),
        planners("weight_below_one", "lattice-wastar:weight=0.5",
                 {"--planners: lattice-wastar rejects weight=0.5",
                  "weight must be a finite number >= 1, got 0.5"}),
        planners(
            "nan_parameter", "lattice-astar:max_memory_mb=nan",
            {"--planners: lattice-astar rejects max_memory_mb=nan: 'nan' is not a finite number"}),
        planners("negative_count", "lattice-astar:max_expansions=-1",
                 {"--planners: lattice-astar rejects max_expansions=-1: max_expansions cannot hold "
                  "'-1'"}),
        planners("count_out_of_range", "lattice-astar:max_expansions=99999999999999999999999",
                 {"rejects max_expansions=99999999999999999999999: out of range"}),
        planners(
            "truncated_integer", "prm:max_nearest_neighbors=99999999999",
            {"prm rejects max_nearest_neighbors=99999999999: max_nearest_neighbors cannot hold"}),
        planners("bad_flag", "lattice-astar:lazy=2",
                 {"lattice-astar rejects lazy=2: lazy cannot hold '2'"}),
        planners("ompl_text_for_number", "rrtconnect:range=far",
                 {"--planners: rrtconnect rejects range=far"}),
        planners("no_value", "lattice-astar:weight",
                 {"--planners: 'weight' in 'lattice-astar:weight' is not a parameter=value pair"}),
        planners("trailing_comma", "lattice-astar,", {"'lattice-astar,' is not a comma-separated"}),
        planners("twice", "rrt,rrt", {"--planners: 'rrt' given twice"}),
        planners("fixed_parameter", "lattice-astar:units=64",
                 {"lattice-astar:units=64: units is set for every planner at once"})),
    caseName);

INSTANTIATE_TEST_SUITE_P(
    Options, BadInputTest,
    ::testing::Values(
        BadInput{"unknown_command", "fly", 2, {"unknown command 'fly'"}},
        BadInput{"unknown_option",
                 "plan --start 0,0 --goal 1,1 --speed 3",
                 2,
                 {"unknown option '--speed'"}},
        BadInput{
            "missing_value", "tasks --kind cfg --count 2 --out", 2, {"option --out needs a value"}},
        BadInput{"option_twice",
                 "render --out {out}.png --width 20 --width 30",
                 2,
                 {"option --width given twice"}},
        BadInput{
            "stray_argument", "cspace --out {out}.png extra", 2, {"unexpected argument 'extra'"}},
        BadInput{"unknown_planner",
                 "plan --start 0,0 --goal 1,1 --planner rrt",
                 2,
                 {"--planner: unknown planner 'rrt'"}},
        BadInput{"unknown_heuristic",
                 "plan --start 0,0 --goal 1,1 --heuristic manhattan",
                 2,
                 {"--heuristic: 'manhattan' is not prefix or l1"}},
        BadInput{"unknown_renderer",
                 "render --renderer opengl --out {out}.png",
                 2,
                 {"--renderer: expected auto, mujoco or 2d, got 'opengl'"}},
        BadInput{"unknown_format",
                 "render --out {out}.jpg",
                 2,
                 {"--out: '{out}.jpg' does not end in .png, .gif or .svg"}},
        BadInput{"units_too_few",
                 "plan --scene {scenes}/arm4_experiment.xml --units 2 --start 0,0,0,0 "
                 "--goal 0,0,0,0",
                 2,
                 {"--units: 2 is outside [4, 65536]"}},
        BadInput{"xy_tasks_never_solvable",
                 "tasks --kind xy --count 1 --solvable --goal-tolerance 0 --out {out}.json",
                 2,
                 {"--goal-tolerance: 0 with --kind xy --solvable"}}),
    caseName);

// Folders that do not exist, and a path below a regular file, which no one can write even as
// root (tests may run as root, for whom a read-only folder is writable).
INSTANTIATE_TEST_SUITE_P(
    Outputs, BadInputTest,
    ::testing::Values(
        BadInput{"plan_no_folder",
                 "plan --start 0,0 --goal-xy -1,1.2 --path-out {dir}/none/p.json",
                 1,
                 {"cannot write '{dir}/none/p.json': No such file or directory"}},
        BadInput{"plan_below_a_file",
                 "plan --start 0,0 --goal-xy -1,1.2 --path-out {dir}/plan_good.json/p.json",
                 1,
                 {"cannot write '{dir}/plan_good.json/p.json': Not a directory"}},
        BadInput{"plan_onto_a_folder",
                 "plan --start 0,0 --goal-xy -1,1.2 --path-out {dir}",
                 1,
                 {"cannot write '{dir}': Is a directory"}},
        BadInput{"tasks_below_a_file",
                 "tasks --kind cfg --count 2 --out {dir}/plan_good.json/t.json",
                 1,
                 {"cannot write '{dir}/plan_good.json/t.json': Not a directory"}},
        BadInput{"bench_below_a_file",
                 "bench --tasks {scenes}/tasks/arm2_cfg_hard.json --planners lattice-astar "
                 "--time-limit 1 --first 1 --out {dir}/plan_good.json/b",
                 1,
                 {"cannot create the output folder '{dir}/plan_good.json/b'"}},
        BadInput{"render_no_folder",
                 "render --out {dir}/none/r.png",
                 1,
                 {"cannot write '{dir}/none/r.png': No such file or directory"}},
        BadInput{"render_below_a_file",
                 "render --out {dir}/plan_good.json/r.svg",
                 1,
                 {"cannot write '{dir}/plan_good.json/r.svg': Not a directory"}},
        BadInput{"cspace_below_a_file",
                 "cspace --out {dir}/plan_good.json/c.png",
                 1,
                 {"cannot write '{dir}/plan_good.json/c.png': Not a directory"}}),
    caseName);

// An unsolved plan's file is written, and says so: no path, the status, the reason.
TEST(BadInputOutcome, PlanFileOfAStartInCollisionHoldsNoPath) {
  BadInputFiles::writeAll();
  const std::string out = BadInputFiles::dir() + "/invalid_start.json";
  const auto r = runMpm(expand(
      "plan --scene {dir}/blocked.xml --start 0,0 --goal -1.5707963267948966,0 --path-out " + out,
      ""));
  EXPECT_EQ(r.exit_code, 7) << r.err;
  const auto j = nlohmann::json::parse(slurp(out));
  EXPECT_EQ(j["status"], "invalid_start");
  EXPECT_TRUE(j["cost"].is_null());
  EXPECT_TRUE(j["path"].empty());
  EXPECT_EQ(j["message"], "start (0, 0) is in collision");
  // And replay refuses it rather than reporting a clean run.
  const auto replay =
      runMpm("replay --scene " + BadInputFiles::dir() + "/blocked.xml --path " + out);
  EXPECT_EQ(replay.exit_code, 9);
  EXPECT_NE(replay.err.find("has no path (status invalid_start)"), std::string::npos) << replay.err;
  BadInputFiles::removeAll();
}

}  // namespace
}  // namespace mpm::test
