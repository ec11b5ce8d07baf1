"""mpm.bench: the tool's benchmark from Python, its database as the tool writes it."""
import sqlite3

import pytest

import mpm
from conftest import TASKS


def test_bench_writes_the_database_at_the_resolution_and_checker_asked(tmp_path):
    db = mpm.bench(str(TASKS / "arm2_cfg_hard.json"), "lattice-astar,rrtconnect", 5.0,
                   str(tmp_path / "out"), first=2, checks_per_step=2, checker="native")
    assert db == str(tmp_path / "out" / "results.db")
    con = sqlite3.connect(db)
    rows = con.execute("SELECT p.name, r.solved, r.checks_per_step, r.checker FROM runs r "
                       "JOIN plannerConfigs p ON r.plannerid = p.id").fetchall()
    con.close()
    assert len(rows) == 2 * 2
    for name, solved, checks, checker in rows:
        assert solved == 1, name
        assert checks == 2, name
        assert checker == "native", name


def test_bench_logs_only(tmp_path):
    out = mpm.bench(str(TASKS / "arm2_cfg_hard.json"), "lattice-astar", 5.0,
                    str(tmp_path / "logs"), first=1, report=False)
    assert out == str(tmp_path / "logs")
    assert sorted(p.name for p in (tmp_path / "logs").iterdir()) == ["task_0.log"]


def test_bench_bad_options_raise_with_the_tools_message(tmp_path):
    with pytest.raises(ValueError, match="--checker: unknown collision checker 'fcl'"):
        mpm.bench(str(TASKS / "arm2_cfg_hard.json"), "rrtconnect", 1.0, str(tmp_path / "x"),
                  checker="fcl")
    with pytest.raises(ValueError, match="unknown planner 'warp-drive'"):
        mpm.bench(str(TASKS / "arm2_cfg_hard.json"), "warp-drive", 1.0, str(tmp_path / "y"))
