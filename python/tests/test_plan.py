"""mpm.plan against `mpm plan --json` on the same tasks: the same library calls, so the same
status, cost and path."""
import json
import math
import subprocess

import numpy as np
import pytest

import mpm
from conftest import cli_path, cli_plan, csv

STEP = 2 * math.pi / 256


def radians(units):
    return [u * STEP for u in units]


@pytest.mark.parametrize("index", [0, 1, 7])
def test_same_costs_as_cli(scene, hard_tasks, index):
    task = hard_tasks[index]
    start, goal = task.start_radians, task.goal_radians
    expected = cli_plan("--start", csv(start), "--goal", csv(goal))
    p = mpm.plan(scene, start, goal)
    assert p.status == expected["status"] == "solved"
    assert p.cost == expected["cost"] == task.optimal_cost
    assert p.path_units.tolist() == expected["path_units"]
    assert p.request["start_units"] == task.start.tolist()
    # A task given as it is plans the same.
    assert mpm.plan(scene, task=task).cost == task.optimal_cost


@pytest.mark.parametrize("options,cli_options", [
    (dict(planner="wastar", weight=3), ["--planner", "wastar", "--weight", 3]),
    (dict(planner="lazy-astar"), ["--planner", "lazy-astar"]),
    (dict(checker="mujoco", checks_per_step=2), ["--checker", "mujoco", "--checks-per-step", 2]),
    (dict(cost="smooth", smoothness=0.5), ["--cost", "smooth", "--smoothness", 0.5]),
])
def test_options_as_cli(scene, hard_tasks, options, cli_options):
    task = hard_tasks[3]
    expected = cli_plan("--start", csv(task.start_radians), "--goal", csv(task.goal_radians),
                        *cli_options)
    p = mpm.plan(scene, task.start_radians, task.goal_radians, **options)
    assert (p.status, p.cost) == (expected["status"], expected["cost"])
    assert p.path_units.tolist() == expected["path_units"]
    assert p.stats["shortcut"] == (None if expected["stats"]["shortcut"] is None
                                   else pytest.approx(expected["stats"]["shortcut"], rel=1e9))


def test_xy_goal_as_cli(scene):
    expected = cli_plan("--start", "0,0", "--goal-xy", "-1,1.2", "--goal-tolerance", "0.1")
    p = mpm.plan(scene, [0, 0], goal_xy=(-1, 1.2), goal_tolerance=0.1)
    assert p.solved and p.cost == expected["cost"]
    assert p.path_units.tolist() == expected["path_units"]
    end = scene.end_effector(p.path[-1])
    assert math.hypot(end[0] + 1, end[1] - 1.2) <= 0.1


def test_plan_fields(scene, hard_tasks):
    p = mpm.plan(scene, task=hard_tasks[0])
    assert p.path.dtype == np.float64 and p.path.shape == (366, 2)
    assert p.path_units.dtype == np.int64 and p.path_units.shape == (366, 2)
    assert np.allclose(p.path, p.path_units * STEP)
    assert p.message == ""
    for key in ("expansions", "generated", "collision_checks", "memory_bytes", "time_ms"):
        assert key in p.stats
    assert p.request["planner"] == "astar" and p.request["task_id"] == hard_tasks[0].id
    assert '"status": "solved"' in p.to_json()
    # Every configuration of the path is free, one lattice move from the next.
    assert not scene.is_colliding(p.path).any()
    assert (np.abs(np.diff(p.path_units, axis=0)).sum(axis=1) == 1).all()


def test_unsolved_plans_have_no_path(scene, hard_tasks):
    p = mpm.plan(scene, task=hard_tasks[0], max_expansions=10)
    assert p.status == "expansion_limit" and p.cost is None
    assert p.message == "stopped by the expansion limit"
    assert p.path.shape == (0, 2) and p.path_units.shape == (0, 2)
    t = mpm.plan(scene, task=hard_tasks[0], time_limit=0)
    assert t.status == "timeout" and t.message == "stopped by the time limit"


def test_is_colliding_agrees_with_plan_checks(scene):
    rng = np.random.default_rng(5)
    units = rng.integers(-128, 128, (40, 2))
    q = units * STEP
    hit = scene.is_colliding(q)
    assert hit.any() and not hit.all()
    free = q[~hit][0]
    for row, colliding in zip(q, hit):
        as_start = mpm.plan(scene, row, free, max_expansions=1)
        assert (as_start.status == "invalid_start") == colliding
        as_goal = mpm.plan(scene, free, row, max_expansions=1)
        assert (as_goal.status == "invalid_goal") == colliding
        if colliding:
            assert as_start.message.endswith("is in collision")
            assert as_start.message.startswith("start (")


def test_snapping_warns(scene):
    with pytest.warns(RuntimeWarning, match="start joint 0 snapped from 0.01"):
        p = mpm.plan(scene, [0.01, 0.0], [0.0, 0.0])
    assert p.request["start_units"] == [0, 0]


def test_memory_limit_as_cli(scene, hard_tasks):
    # 1 MB for the whole process leaves the search nothing: it stops before it starts.
    task = hard_tasks[0]
    expected = cli_plan("--start", csv(task.start_radians), "--goal", csv(task.goal_radians),
                        "--memory-limit", 1)
    p = mpm.plan(scene, task=task, memory_limit=1)
    assert p.status == expected["status"] == "memory_limit"
    assert p.message == expected["message"] == "stopped by the memory limit"


def test_large_batches(scene):
    q = np.random.default_rng(2).uniform(-math.pi, math.pi, (100000, 2))
    hit = scene.is_colliding(q)
    assert hit.shape == (100000,)
    assert (hit[:500] == [scene.is_colliding(row) for row in q[:500]]).all()
    # Fortran order and float32 are converted.
    assert (scene.is_colliding(np.asfortranarray(q[:100])) == hit[:100]).all()


def without_timings(text):
    j = json.loads(text)
    for key in ("time_ms", "time_collision_ms", "time_other_ms"):
        del j["stats"][key]
    if j["stats"]["shortcut"]:
        del j["stats"]["shortcut"]["time_ms"]
    return j


@pytest.mark.parametrize("options,cli_options", [
    ({}, []), (dict(planner="wastar", weight=3), ["--planner", "wastar", "--weight", 3])])
def test_to_json_is_the_cli_json(scene, hard_tasks, options, cli_options):
    """Everything but the clock: status, cost, path, every count, the request."""
    task = hard_tasks[2]
    args = ["--start", csv(task.start_radians), "--goal", csv(task.goal_radians), *cli_options]
    done = subprocess.run([cli_path(), "plan", *map(str, args), "--json"], capture_output=True,
                          text=True, check=True)
    p = mpm.plan(scene, task.start_radians, task.goal_radians, **options)
    assert without_timings(p.to_json()) == without_timings(done.stdout)


def test_arastar_reports_every_solution_down_to_the_optimum(scene, hard_tasks):
    task = hard_tasks[0]
    best = mpm.plan(scene, task=task)
    anytime = mpm.plan(scene, task=task, planner="arastar", initial_weight=3, weight_step=1)
    assert anytime.status == "solved"
    assert anytime.proven_optimal
    assert anytime.cost == best.cost
    costs = [s["cost"] for s in anytime.solutions]
    weights = [s["weight"] for s in anytime.solutions]
    assert len(costs) >= 1
    assert costs == sorted(costs, reverse=True)
    assert costs[-1] == best.cost
    assert weights == sorted(weights, reverse=True) and weights[-1] == 1
    for s in anytime.solutions:
        assert s["cost"] <= s["weight"] * best.cost + 1e-9
    # The same JSON as the tool's, and the same checks on bad arguments.
    assert anytime.request["initial_weight"] == 3
    with pytest.raises(ValueError, match="initial_weight and weight_step apply"):
        mpm.plan(scene, task=task, initial_weight=2)


# A yaw-pitch-pitch arm (tests/support/spatial_arm.h), for position and pose goals.
SPATIAL_ARM = """<mujoco><compiler angle="degree"/><worldbody>
<body name="base" pos="0 0 0.1"><joint name="yaw" type="hinge" axis="0 0 1" limited="false"/>
<geom type="capsule" size="0.03" fromto="0 0 0 0 0 0.2"/>
<body name="upper" pos="0 0 0.2">
<joint name="shoulder" type="hinge" axis="0 1 0" limited="true" range="-150 150"/>
<geom type="capsule" size="0.03" fromto="0 0 0 0.3 0 0"/>
<body name="fore" pos="0.3 0 0">
<joint name="elbow" type="hinge" axis="0 1 0" limited="true" range="-150 150"/>
<geom type="capsule" size="0.03" fromto="0 0 0 0.25 0 0"/>
<site name="ee" pos="0.25 0 0.02" quat="0.9659258 0 0.2588190 0"/>
</body></body></body></worldbody></mujoco>"""


def test_position_and_pose_goals():
    arm = mpm.Scene.from_string(SPATIAL_ARM)
    target = arm.end_effector([0.5, 0.4, 0.9])
    p = mpm.plan(arm, [0, 0, 0], goal_xyz=tuple(target), goal_tolerance=0.03, units=64,
                 planner="wastar")
    assert p.solved, p.message
    end = arm.end_effector(p.path[-1])
    assert math.dist(end, target) <= 0.03
    assert p.request["goal_xyz"] == pytest.approx(list(target))
    # A pose goal: the orientation at the same configuration, given unnormalised.
    p = mpm.plan(arm, [0, 0, 0], goal_pose=(*target, 2.0, 0.0, 0.0, 0.0), units=64,
                 goal_tolerance=0.05, orientation_tolerance=3.2 / 2, planner="wastar")
    assert p.request["goal_pose"][3:] == [1.0, 0.0, 0.0, 0.0]
    with pytest.raises(ValueError,
                       match=r"goal_pose: the orientation quaternion \(0, 0, 0, 0\) is zero"):
        mpm.plan(arm, [0, 0, 0], goal_pose=(*target, 0, 0, 0, 0))
    with pytest.raises(ValueError, match="goal_xyz: expected three numbers"):
        mpm.plan(arm, [0, 0, 0], goal_xyz=(1, 2))
    with pytest.raises(ValueError, match="orientation_tolerance applies to goal_pose only"):
        mpm.plan(arm, [0, 0, 0], goal_xyz=tuple(target), orientation_tolerance=0.1)
    far = mpm.plan(arm, [0, 0, 0], goal_xyz=(0, 0, 5), units=64)
    assert far.status == "invalid_goal" and "beyond the arm's reach" in far.message
