"""Task sets: loaded, generated from a seed and saved as `mpm tasks` does."""
import numpy as np

import mpm
from conftest import TASKS, run_cli


def test_load(hard_tasks):
    assert len(hard_tasks) == 200
    assert hard_tasks.units == 256 and hard_tasks.joints == 2
    assert hard_tasks.scene["scene"] == "scenes/default.xml"
    assert hard_tasks.generator["hardest_of"] == 5000
    t = hard_tasks[0]
    assert (t.id, t.kind, t.optimal_cost) == (0, "cfg", 365.0)
    assert t.start.tolist() == [25, -120] and t.goal.tolist() == [111, 77]
    assert t.start.dtype == np.int64
    assert t.goal_xy is None and t.tolerance is None
    assert [x.id for x in hard_tasks[:3]] == [0, 1, 2]
    assert hard_tasks[-1].id == hard_tasks.tasks[-1].id
    assert sum(1 for _ in hard_tasks) == 200


def test_xy_tasks():
    tasks = mpm.TaskSet.load(TASKS / "arm2_xy_hard.json")
    t = tasks[0]
    assert t.kind == "xy" and t.goal is None and len(t.goal_xy) == 2
    p = mpm.plan(tasks.load_scene(), task=t)
    assert p.solved


def test_round_trip(hard_tasks, tmp_path):
    out = tmp_path / "copy.json"
    hard_tasks.save(out)
    assert out.read_text() == (TASKS / "arm2_cfg_hard.json").read_text()
    assert mpm.TaskSet.load(out).to_json() == hard_tasks.to_json()


def test_generate_as_cli(scene, tmp_path):
    out = tmp_path / "cli.json"
    run_cli("tasks", "--kind", "cfg", "--count", 6, "--seed", 3, "--solvable", "--out", out)
    made = mpm.generate_tasks(scene, kind="cfg", count=6, seed=3, solvable=True)
    assert made.to_json() == out.read_text()
    for t in made:
        assert mpm.plan(scene, task=t).cost == t.optimal_cost


def test_generate_xy_is_reproducible(scene):
    a = mpm.generate_tasks(scene, kind="xy", count=5, seed=11)
    b = mpm.generate_tasks(scene, kind="xy", count=5, seed=11)
    assert a.to_json() == b.to_json()
    assert all(t.kind == "xy" and t.tolerance == 0.05 for t in a)
    assert not scene.is_colliding(np.array([t.start_radians for t in a])).any()
