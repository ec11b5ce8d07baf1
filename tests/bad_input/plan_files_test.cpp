// Bad plan files (what `mpm plan --path-out` writes) for the commands that read them:
// replay (its own input-error code 9, since its 1 means "collides"), render and cspace (1).
#include "bad_input.h"

namespace mpm::test {
namespace {

BadInput replay(std::string name, const std::string& file, std::vector<std::string> says) {
  return {std::move(name), "replay --path {dir}/" + file, 9, std::move(says)};
}

INSTANTIATE_TEST_SUITE_P(
    PlanFiles, BadInputTest,
    ::testing::Values(
        replay("missing", "none.json", {"plan file '{dir}/none.json' cannot be read"}),
        replay("empty", "empty.xml", {"plan file '{dir}/empty.xml' is empty"}),
        replay("truncated", "plan_truncated.json",
               {"plan file '{dir}/plan_truncated.json' is not JSON"}),
        replay("not_an_object", "plan_not_object.json",
               {"plan file '{dir}/plan_not_object.json' is not a JSON object"}),
        replay("wrong_robot", "plan_3_joints.json",
               {"plan file '{dir}/plan_3_joints.json' is for an arm of 3 joints", "has 2"}),
        replay("ragged", "plan_ragged.json",
               {"plan file '{dir}/plan_ragged.json': field 'path[1]' has 1 values"}),
        replay("text_angle", "plan_text_angle.json",
               {"field 'path[1]' holds a value that is not a finite number"}),
        replay("angle_off_range", "plan_out_of_range.json",
               {"plan file '{dir}/plan_out_of_range.json': field 'path[1]': joint 2 ('joint2') "
                "value 4 rad is outside its range"}),
        replay("huge_angle", "plan_huge_angle.json",
               {"field 'path[1]': joint 1 ('joint1') value 1e+300 rad is beyond"}),
        // No double holds 1e400: nlohmann's out_of_range, not its parse_error.
        replay("overflowing_number", "plan_overflow.json",
               {"plan file '{dir}/plan_overflow.json' is not JSON", "number overflow"}),
        replay("huge_lattice_value", "plan_huge_units.json",
               {"field 'path_units[1]' holds 99999999999, too large"}),
        replay("no_path", "plan_no_path.json",
               {"plan file '{dir}/plan_no_path.json' has no path (status timeout)"}),
        BadInput{"render_wrong_robot",
                 "render --path {dir}/plan_3_joints.json --out {out}.gif",
                 1,
                 {"plan file '{dir}/plan_3_joints.json' is for an arm of 3 joints"}},
        BadInput{"render_huge_angle",
                 "render --path {dir}/plan_huge_angle.json --out {out}.svg",
                 1,
                 {"value 1e+300 rad is beyond"}},
        BadInput{"cspace_ragged",
                 "cspace --path {dir}/plan_ragged.json --out {out}.png",
                 1,
                 {"plan file '{dir}/plan_ragged.json': field 'path[1]' has 1 values"}},
        BadInput{"cspace_no_folder",
                 "cspace --paths {dir}/none --out {out}.png",
                 1,
                 {"--paths: '{dir}/none' is not a directory"}}),
    caseName);

}  // namespace
}  // namespace mpm::test
