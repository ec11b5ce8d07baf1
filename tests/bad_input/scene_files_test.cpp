// Bad MJCF and bad poses: scenes mpm cannot load or plan for, starts and goals in collision.
#include "bad_input.h"

namespace mpm::test {
namespace {

const char kTask[] = " --start -1.5707963267948966,0 --goal 0.5,0.5 --path-out {out}.json";

INSTANTIATE_TEST_SUITE_P(
    SceneFiles, BadInputTest,
    ::testing::Values(
        BadInput{"missing", "plan --scene {dir}/none.xml" + std::string(kTask), 1,
                 {"scene file '{dir}/none.xml' does not exist"}},
        BadInput{"folder", "plan --scene {dir}" + std::string(kTask), 1,
                 {"scene file '{dir}' is not a regular file"}},
        BadInput{"empty", "plan --scene {dir}/empty.xml" + std::string(kTask), 1,
                 {"scene file '{dir}/empty.xml' is empty"}},
        BadInput{"truncated", "plan --scene {dir}/truncated.xml" + std::string(kTask), 1,
                 {"cannot load scene '{dir}/truncated.xml'", "XML"}},
        BadInput{"malformed", "tasks --scene {dir}/malformed.xml --kind cfg --count 1 --out {out}.json",
                 1, {"cannot load scene '{dir}/malformed.xml'", "XML"}},
        BadInput{"not_xml", "render --scene {dir}/not_xml.xml --out {out}.png", 1,
                 {"cannot load scene '{dir}/not_xml.xml'", "XML"}},
        BadInput{"no_hinge", "plan --scene {dir}/no_hinge.xml" + std::string(kTask), 1,
                 {"scene '{dir}/no_hinge.xml': the model has no hinge joints"}},
        BadInput{"slide_joint", "plan --scene {dir}/slide.xml" + std::string(kTask), 1,
                 {"scene '{dir}/slide.xml': joint 'joint2' is a slide joint"}},
        BadInput{"ball_joint", "cspace --scene {dir}/ball.xml --out {out}.png", 1,
                 {"scene '{dir}/ball.xml': joint 'joint2' is a ball joint"}},
        BadInput{"free_body", "plan --scene {dir}/free_body.xml" + std::string(kTask), 1,
                 {"joint 'crate_joint' is a free joint (body 'crate' is free-floating)"}},
        BadInput{"tendon", "plan --scene {dir}/tendon.xml" + std::string(kTask), 1,
                 {"scene '{dir}/tendon.xml': tendon 'coupler' couples joint 'joint1', joint "
                  "'joint2'"}},
        BadInput{"equality", "plan --scene {dir}/equality.xml" + std::string(kTask), 1,
                 {"scene '{dir}/equality.xml': equality constraint 'mimic' ties joint "
                  "'joint2' to joint 'joint1'"}},
        BadInput{"eight_hinges", "cspace --scene {dir}/eight_hinges.xml --out {out}.png", 1,
                 {"scene '{dir}/eight_hinges.xml': joint 'joint8' is hinge 8 of 8",
                  "up to 7 joints"}},
        BadInput{"spatial_ball_joint",
                 "plan --scene {dir}/ur5e_ball.xml --start 0,0,0,0,0,0 --goal 0.1,0,0,0,0,0", 1,
                 {"scene '{dir}/ur5e_ball.xml': joint 'wrist_2' is a ball joint"}},
        BadInput{"no_site", "plan --scene {dir}/no_site.xml" + std::string(kTask), 1,
                 {"scene '{dir}/no_site.xml': cannot tell the end-effector site",
                  "the model has no sites"}},
        BadInput{"two_sites", "plan --scene {dir}/two_sites.xml" + std::string(kTask), 1,
                 {"cannot tell the end-effector site", "sites: 'tip', 'mid'"}},
        BadInput{"unknown_site", "plan --scene {dir}/two_sites.xml --site wrist" + std::string(kTask),
                 1, {"scene '{dir}/two_sites.xml': no site named 'wrist' (sites: 'tip', 'mid')"}},
        BadInput{"unknown_joint", "plan --scene {dir}/unknown_joint.xml" + std::string(kTask), 1,
                 {"cannot load scene '{dir}/unknown_joint.xml'", "'shoulder'"}},
        BadInput{"missing_robot",
                 "plan --robot {dir}/none.xml --map {scenes}/maps/empty.xml" + std::string(kTask), 1,
                 {"robot file '{dir}/none.xml' does not exist"}},
        BadInput{"missing_map",
                 "plan --robot {scenes}/robots/arm2.xml --map {dir}/none.xml" + std::string(kTask), 1,
                 {"map file '{dir}/none.xml' does not exist"}},
        BadInput{"clashing_names",
                 "plan --robot {scenes}/robots/arm2.xml --map {dir}/clashing_map.xml" +
                     std::string(kTask),
                 1, {"map '{dir}/clashing_map.xml'", "repeated name", "link1_geom"}},
        BadInput{"map_without_robot", "plan --map {scenes}/maps/empty.xml" + std::string(kTask), 2,
                 {"--map needs --robot"}},
        BadInput{"scene_and_robot",
                 "plan --scene {scenes}/default.xml --robot {scenes}/robots/arm2.xml" +
                     std::string(kTask),
                 2, {"give --scene, or --robot with --map, not both"}},
        BadInput{"replay_missing_scene", "replay --scene {dir}/none.xml --path {dir}/plan_good.json",
                 9, {"scene file '{dir}/none.xml' does not exist"}}),
    caseName);

// A start or goal in collision is an outcome with its own code; the plan file records it.
// These cases check the message on stderr and that no plan file claims a path.
INSTANTIATE_TEST_SUITE_P(
    Poses, BadInputTest,
    ::testing::Values(
        BadInput{"start_in_collision",
                 "plan --scene {dir}/blocked.xml --start 0,0 --goal -1.5707963267948966,0", 7,
                 {"--start 0,0: start (0, 0) is in collision"}},
        BadInput{"goal_in_collision",
                 "plan --scene {dir}/blocked.xml --start -1.5707963267948966,0 --goal "
                 "1.5707963267948966,0",
                 8, {"--goal 1.5707963267948966,0: goal (64, 0) is in collision"}},
        BadInput{"goal_out_of_reach",
                 "plan --scene {dir}/blocked.xml --start -1.5707963267948966,0 --goal-xy 3,0", 8,
                 {"--goal-xy 3,0: goal point (3, 0)", "beyond the arm's reach 2"}},
        BadInput{"start_off_range", "plan --start 0,4 --goal 0,0", 2,
                 {"--start: joint 2 ('joint2') value 4 rad is outside its range"}},
        BadInput{"start_wrong_count", "plan --start 0,0,0 --goal 0,0", 2,
                 {"--start: 3 values given, the arm has 2 joints"}},
        BadInput{"start_huge_angle", "plan --start 1e300,0 --goal 0,0", 2,
                 {"--start: joint 1 ('joint1') value 1e+300 rad is beyond"}},
        BadInput{"render_config_off_range", "render --config 0,-4 --out {out}.png", 2,
                 {"--config: joint 2 ('joint2') value -4 rad is outside its range"}}),
    caseName);

}  // namespace
}  // namespace mpm::test
