// The fixture files of the bad-input suite, and its one test, which every case file
// instantiates with its cases.
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "bad_input.h"
#include "mjcf.h"

namespace mpm::test {
namespace {

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("'" + from + "' not in the text");
  return text.replace(at, from.size(), to);
}

const char kElbow[] = R"(type="hinge" axis="0 0 1" limited="true" range="-180 180")";

// A plan as `mpm plan --path-out` writes it: two moves of joint 1 at 256 units a turn.
std::string plan(const std::string& path_units, const std::string& path,
                 const std::string& start = "[0,0]", const std::string& goal = "[2,0]") {
  return R"({"status": "solved", "cost": 2.0, "path_units": )" + path_units + R"(, "path": )" +
         path + R"(, "stats": {}, "request": {"scene": "inline", "units": 256, )" +
         R"("start_units": )" + start + R"(, "goal_units": )" + goal + "}}";
}
const char kUnits[] = "[[0,0],[1,0],[2,0]]";
const char kRadians[] = "[[0.0,0.0],[0.02454369260617026,0.0],[0.04908738521234052,0.0]]";

std::string taskSet(int joints, const std::string& tasks, int version = 1) {
  return R"({"format": "mpm-task-set", "version": )" + std::to_string(version) +
         R"(, "scene": {"description": "test", "joints": )" + std::to_string(joints) +
         R"(, "units": 256}, "generator": {}, "tasks": [)" + tasks + "]}";
}

}  // namespace

TEST_P(BadInputTest, FailsCleanly) { expectRejected(GetParam()); }

void BadInputFiles::writeAll() {
  std::filesystem::create_directories(dir());
  const std::string arm = planarArm(2, 1.0, "");
  // MJCF.
  write("empty.xml", "");
  write("truncated.xml", arm.substr(0, arm.size() / 2));
  write("malformed.xml", "<mujoco><worldbody><body name=\"b\"></worldbody></mujoco>");
  write("not_xml.xml", "this is not MJCF\n");
  write("no_hinge.xml",
        "<mujoco><worldbody><geom name=\"ball\" type=\"sphere\" size=\"0.1\"/>"
        "</worldbody></mujoco>");
  write("slide.xml", replaced(arm, kElbow, R"(type="slide" axis="1 0 0")"));
  write("ball.xml", replaced(arm, kElbow, R"(type="ball")"));
  write("free_body.xml",
        replaced(arm, "</worldbody>",
                 R"(<body name="crate" pos="1.5 1.5 0.1"><freejoint name="crate_joint"/>)"
                 R"(<geom type="box" size="0.1 0.1 0.1"/></body></worldbody>)"));
  write("tendon.xml", replaced(arm, "</mujoco>",
                               R"(<tendon><fixed name="coupler"><joint joint="joint1" coef="1"/>)"
                               R"(<joint joint="joint2" coef="1"/></fixed></tendon></mujoco>)"));
  write("equality.xml",
        replaced(arm, "</mujoco>",
                 R"(<equality><joint name="mimic" joint1="joint2" joint2="joint1"/></equality>)"
                 R"(</mujoco>)"));
  write("eight_hinges.xml", planarArm(8, 0.25, ""));
  std::ifstream ur5e_file(std::string(MPM_SCENES_DIR) + "/robots/ur5e.xml");
  std::string ur5e((std::istreambuf_iterator<char>(ur5e_file)), {});
  // A ball joint has 4 qpos values: the home keyframe would no longer fit.
  const auto keyframe = ur5e.find("<keyframe>");
  ur5e.erase(keyframe, ur5e.find("</keyframe>") + std::strlen("</keyframe>") - keyframe);
  const char kWrist2[] = R"(name="wrist_2" type="hinge" axis="0 0 1" limited="true")";
  write("ur5e_ball.xml", replaced(ur5e, kWrist2, R"(name="wrist_2" type="ball" limited="false")"));
  write("no_site.xml", replaced(arm, R"(<site name="ee" pos="1 0 0"/>)", ""));
  write("two_sites.xml",
        replaced(arm, R"(<site name="ee" pos="1 0 0"/>)",
                 R"(<site name="tip" pos="1 0 0"/><site name="mid" pos="0.5 0 0"/>)"));
  write("unknown_joint.xml",
        replaced(arm, "</mujoco>",
                 R"(<actuator><motor name="m" joint="shoulder"/></actuator></mujoco>)"));
  // A map with a geom named like one of the robot's.
  write("clashing_map.xml",
        "<mujoco><worldbody><geom name=\"link1_geom\" type=\"sphere\" "
        "size=\"0.1\" pos=\"1.5 1.5 0\"/></worldbody></mujoco>");
  // An obstacle on the arm at q = 0 and one where joint 1 = 90 degrees puts it.
  write("blocked.xml",
        planarArm(2, 1.0, sphere("on_start", 1.5, 0, 0.2) + sphere("up", 0, 1.5, 0.2)));

  // Task sets.
  const std::string cfg = R"({"id": 0, "kind": "cfg", "start": [0, 0], "goal": [10, 10]})";
  const std::string good = taskSet(2, cfg);
  write("tasks_truncated.json", good.substr(0, good.size() / 2));
  write("tasks_malformed.json", R"({"format": "mpm-task-set", "version": 1, "scene": })");
  write("tasks_not_object.json", "[1, 2, 3]");
  write("tasks_empty.json", "");
  write("tasks_version3.json", taskSet(2, cfg, 3));
  write("tasks_xyz_version1.json",
        taskSet(2, R"({"id": 0, "kind": "xyz", "start": [0, 0], "goal_xyz": [1, 0, 0.1]})"));
  write("tasks_zero_quat.json",
        taskSet(2,
                R"({"id": 0, "kind": "pose", "start": [0, 0], "goal_xyz": [1, 0, 0.1], )"
                R"("goal_quat": [0, 0, 0, 0]})",
                2));
  write("tasks_3_joints.json",
        taskSet(3, R"({"id": 0, "kind": "cfg", "start": [0, 0, 0], "goal": [1, 1, 1]})"));
  write("tasks_short_start.json",
        taskSet(2, R"({"id": 0, "kind": "cfg", "start": [0], "goal": [1, 1]})"));
  write("tasks_off_lattice.json",
        taskSet(2, R"({"id": 7, "kind": "cfg", "start": [0, 0], "goal": [0, 100000]})"));
  write("tasks_bad_kind.json",
        taskSet(2, R"({"id": 0, "kind": "joint", "start": [0, 0], "goal": [1, 1]})"));
  write("tasks_nan_goal.json",
        taskSet(2, R"({"id": 0, "kind": "xy", "start": [0, 0], "goal_xy": [1, "nan"]})"));
  write("truncated.scen", "2\n0 0 -57\n");
  write("malformed.scen", "2\n0 0 x 21 570\n");
  write("no_count.scen", "two\n0 0 1 1 5\n");
  write("empty.scen", "");
  write("3_joints.scen", "3\n0 0 0 1 1 1 5\n");

  // Plans.
  write("plan_good.json", plan(kUnits, kRadians));
  write("plan_truncated.json", plan(kUnits, kRadians).substr(0, 60));
  write("plan_not_object.json", "[]");
  write("plan_3_joints.json",
        plan("[[0,0,0],[1,0,0]]", "[[0.0,0.0,0.0],[0.0245,0.0,0.0]]", "[0,0,0]", "[1,0,0]"));
  write("plan_ragged.json", plan("[[0,0],[1]]", "[[0.0,0.0],[0.0245]]"));
  write("plan_text_angle.json", plan(kUnits, R"([[0.0,0.0],["x",0.0],[0.05,0.0]])"));
  write("plan_out_of_range.json", plan(kUnits, "[[0.0,0.0],[0.0245,4.0],[0.05,0.0]]"));
  write("plan_huge_angle.json", plan(kUnits, "[[0.0,0.0],[1e300,0.0],[0.05,0.0]]"));
  write("plan_overflow.json", plan(kUnits, "[[0.0,0.0],[1e400,0.0],[0.05,0.0]]"));
  write("plan_huge_units.json", plan("[[0,0],[99999999999,0],[2,0]]", kRadians));
  write("plan_no_path.json",
        R"({"status": "timeout", "cost": null, "path_units": [], "path": [], )"
        R"("request": {"scene": "inline", "units": 256, "start_units": [0,0], )"
        R"("goal_units": [2,0]}})");
}

}  // namespace mpm::test
