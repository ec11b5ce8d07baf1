"""Bad input raises with the message the mpm tool prints, never crashes."""
import math

import numpy as np
import pytest

import mpm
from conftest import run_cli


def test_malformed_mjcf():
    with pytest.raises(mpm.SceneError, match="inline MJCF"):
        mpm.Scene.from_string("<mujoco><worldbody>")
    assert issubclass(mpm.SceneError, RuntimeError)


def test_not_an_arm():
    with pytest.raises(mpm.SceneError):
        mpm.Scene.from_string("<mujoco><worldbody><geom size='1'/></worldbody></mujoco>")


def test_scene_file_messages_match_cli(tmp_path):
    bad = tmp_path / "bad.xml"
    bad.write_text("<mujoco><worldbody><body></mujoco>")
    for path in (bad, tmp_path / "missing.xml"):
        with pytest.raises(mpm.SceneError) as error:
            mpm.Scene.load(path)
        done = run_cli("plan", "--scene", path, "--start", "0,0", "--goal", "0,0", check=False)
        assert done.returncode != 0
        assert str(error.value) in done.stderr


def test_scene_argument_rules():
    with pytest.raises(ValueError, match="not both"):
        mpm.Scene.load("a.xml", robot="r.xml", map="m.xml")
    with pytest.raises(ValueError, match="map needs robot"):
        mpm.Scene.load(map="m.xml")


def test_wrong_joint_count(scene):
    with pytest.raises(ValueError, match="start: 3 values given, the arm has 2 joints"):
        mpm.plan(scene, [0, 0, 0], [0, 0])
    with pytest.raises(ValueError, match=r"q: expected 2 joint values or an N x 2 array, "
                                         r"got shape \(4, 3\)"):
        scene.is_colliding(np.zeros((4, 3)))
    with pytest.raises(ValueError, match="got shape"):
        scene.end_effector(np.zeros((2, 2, 2)))


def test_not_finite(scene):
    with pytest.raises(ValueError, match=r"goal: joint 2 \('joint2'\) value nan is not a "
                                         r"finite angle"):
        mpm.plan(scene, [0, 0], [0, math.nan])
    q = np.zeros((3, 2))
    q[1, 0] = math.inf
    with pytest.raises(ValueError, match=r"q: row 1: joint 1 \('joint1'\) value inf"):
        scene.is_colliding(q)
    with pytest.raises(ValueError, match="goal_xy: expected two finite numbers"):
        mpm.plan(scene, [0, 0], goal_xy=(math.nan, 0))


def test_not_numbers(scene):
    with pytest.raises(ValueError, match="q: expected an array of numbers, got str"):
        scene.is_colliding("abc")
    with pytest.raises(ValueError, match="q: expected numbers, got None"):
        scene.is_colliding(None)
    with pytest.raises(ValueError, match="start: expected an array of numbers, got str"):
        mpm.plan(scene, "ab", [0, 0])


def test_out_of_range():
    s = mpm.Scene.from_string("""<mujoco><worldbody><body>
        <joint name="j" type="hinge" axis="0 0 1" limited="true" range="-45 45"/>
        <geom type="capsule" fromto="0 0 0 1 0 0" size="0.05"/><site name="ee" pos="1 0 0"/>
        </body></worldbody></mujoco>""")
    with pytest.raises(ValueError, match=r"joint 1 \('j'\) value 2 rad is outside its range"):
        mpm.plan(s, [2.0], [0.0])
    with pytest.raises(ValueError, match="outside its range"):
        s.is_colliding([[0.0], [2.0]])


@pytest.mark.parametrize("kwargs,message", [
    (dict(planner="dijkstra"), "planner: unknown planner 'dijkstra'"),
    (dict(weight=2), "planner 'astar' is w = 1"),
    (dict(planner="wastar", weight=0.5), r"weight: 0.5 is outside \[1, 1e\+09\]"),
    (dict(planner="wastar", weight=math.nan), "weight: nan is outside"),
    (dict(units=255), "units: 255 is not even"),
    (dict(units=2), r"units: 2 is outside \[4, 65536\]"),
    (dict(checks_per_step=0), "checks_per_step: 0 is outside"),
    (dict(checker="fcl"), "checker: "),
    (dict(cost="jerk"), "cost: "),
    (dict(smoothness=1), "smoothness applies to cost='smooth' only"),
    (dict(heuristic="h2"), "heuristic: 'h2' is not prefix or l1"),
    (dict(time_limit=-1), "time_limit: -1 is outside"),
    (dict(max_expansions=0), "max_expansions: 0 is outside"),
    (dict(goal_tolerance=0.1), "goal_tolerance applies to goal_xy, goal_xyz and goal_pose only"),
    (dict(goal_xy=(1, 1)), "give exactly one of goal, goal_xy, goal_xyz and goal_pose"),
])
def test_bad_options(scene, kwargs, message):
    with pytest.raises(ValueError, match=message):
        mpm.plan(scene, [0, 0], [4 * 2 * math.pi / 256, 0], **kwargs)


def test_task_and_configurations(scene, hard_tasks):
    with pytest.raises(ValueError, match="give task, or start with goal, goal_xy, goal_xyz or goal_pose, not both"):
        mpm.plan(scene, [0, 0], task=hard_tasks[0])
    with pytest.raises(ValueError, match="start is required"):
        mpm.plan(scene, goal=[0, 0])
    with pytest.raises(ValueError, match="but the task's values are at 256"):
        mpm.plan(scene, task=hard_tasks[0], units=128)


def test_bad_task_files(tmp_path):
    with pytest.raises(mpm.TaskFileError, match="missing.json"):
        mpm.TaskSet.load(tmp_path / "missing.json")
    with pytest.raises(mpm.TaskFileError, match="inline"):
        mpm.TaskSet.from_string("{", "inline")
    with pytest.raises(mpm.TaskFileError):
        mpm.TaskSet.from_string('{"format": "mpm-task-set", "version": 99}')


def test_task_set_for_another_arm(hard_tasks):
    arm3 = mpm.Scene.load(robot=mpm.scenes_dir + "/robots/arm3.xml",
                          map=mpm.scenes_dir + "/maps/empty.xml")
    with pytest.raises(mpm.TaskFileError):
        hard_tasks.require_compatible(arm3)
    with pytest.raises(ValueError):
        mpm.plan(arm3, task=hard_tasks[0])
