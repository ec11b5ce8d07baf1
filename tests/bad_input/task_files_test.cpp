// Bad task files, JSON task sets and the paper's .scen files, for every command that reads
// them (bench, cspace). A task file is the command's input as much as its options: code 2.
#include "bad_input.h"

namespace mpm::test {
namespace {

BadInput bench(std::string name, const std::string& file, std::vector<std::string> says) {
  return {std::move(name),
          "bench --scene {scenes}/default.xml --tasks {dir}/" + file +
              " --planners lattice-astar --time-limit 1 --no-report --out {out}",
          2, std::move(says)};
}

INSTANTIATE_TEST_SUITE_P(
    TaskFiles, BadInputTest,
    ::testing::Values(
        bench("missing", "none.json", {"task file '{dir}/none.json' cannot be read"}),
        bench("folder", "", {"task file '{dir}/' is not a regular file"}),
        bench("empty", "tasks_empty.json", {"task file '{dir}/tasks_empty.json' is empty"}),
        bench("truncated", "tasks_truncated.json", {"{dir}/tasks_truncated.json: not valid JSON"}),
        bench("malformed", "tasks_malformed.json", {"{dir}/tasks_malformed.json: not valid JSON"}),
        bench("not_an_object", "tasks_not_object.json",
              {"{dir}/tasks_not_object.json: top level: expected an object"}),
        bench("wrong_version", "tasks_version3.json",
              {"{dir}/tasks_version3.json: version: this mpm reads versions 1 to 2, got 3"}),
        bench("wrong_robot", "tasks_3_joints.json",
              {"{dir}/tasks_3_joints.json: scene.joints: the tasks are for an arm of 3 joints",
               "this scene's arm has 2"}),
        bench("short_start", "tasks_short_start.json",
              {"{dir}/tasks_short_start.json: tasks[0].start: expected 2 integers, got [0]"}),
        bench("off_lattice", "tasks_off_lattice.json",
              {"{dir}/tasks_off_lattice.json: tasks[0].goal (task 7): joint 2 value 100000 is "
               "outside [-128, 128]"}),
        bench("unknown_kind", "tasks_bad_kind.json",
              {"{dir}/tasks_bad_kind.json: tasks[0].kind: expected \"cfg\", \"xy\", \"xyz\" or "
               "\"pose\", got \"joint\""}),
        bench("xyz_in_version_1", "tasks_xyz_version1.json",
              {"{dir}/tasks_xyz_version1.json: tasks[0].kind: \"xyz\" tasks need version 2 of "
               "the format, the file is version 1"}),
        bench("zero_quaternion", "tasks_zero_quat.json",
              {"{dir}/tasks_zero_quat.json: tasks[0].goal_quat: is zero, not an orientation: "
               "[0,0,0,0]"}),
        bench("text_goal", "tasks_nan_goal.json",
              {"{dir}/tasks_nan_goal.json: tasks[0].goal_xy: expected a finite number, got "
               "\"nan\""}),
        bench("scen_truncated", "truncated.scen",
              {"{dir}/truncated.scen: line 2: expected 5 (cfg) or 5 (xy) fields, got 3"}),
        bench("scen_malformed", "malformed.scen",
              {"{dir}/malformed.scen: line 2: field 3: 'x' is not a number"}),
        bench("scen_no_count", "no_count.scen",
              {"{dir}/no_count.scen: line 1: expected the joint count, got 'two'"}),
        bench("scen_empty", "empty.scen", {"task file '{dir}/empty.scen' is empty"}),
        bench("scen_wrong_robot", "3_joints.scen",
              {"{dir}/3_joints.scen: scene.joints: the tasks are for an arm of 3 joints"}),
        BadInput{"cspace_wrong_robot",
                 "cspace --tasks {dir}/tasks_3_joints.json --out {out}.png",
                 2,
                 {"{dir}/tasks_3_joints.json: scene.joints: the tasks are for an arm of 3 joints"}},
        BadInput{"cspace_off_lattice",
                 "cspace --tasks {dir}/tasks_off_lattice.json --out {out}.png",
                 2,
                 {"{dir}/tasks_off_lattice.json: tasks[0].goal (task 7): joint 2 value 100000"}}),
    caseName);

}  // namespace
}  // namespace mpm::test
