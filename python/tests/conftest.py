"""Shared fixtures: the module as the build made it (PYTHONPATH, set by CTest), the mpm tool
beside it (MPM_CLI), and the repository's scenes and task sets."""
import json
import os
import pathlib
import subprocess

import pytest

import mpm

ROOT = pathlib.Path(__file__).resolve().parents[2]
TASKS = ROOT / "scenes" / "tasks"


def cli_path():
    return os.environ.get("MPM_CLI", str(ROOT / "build" / "bin" / "mpm"))


def run_cli(*args, check=True):
    """Runs `mpm ARGS`; returns the completed process (text)."""
    done = subprocess.run([cli_path(), *map(str, args)], capture_output=True, text=True)
    if check and done.returncode not in (0,):
        raise AssertionError(f"mpm {' '.join(map(str, args))}: exit {done.returncode}\n{done.stderr}")
    return done


def cli_plan(*args):
    """`mpm plan ARGS --json` as a dict (exit codes other than usage errors allowed)."""
    done = subprocess.run([cli_path(), "plan", *map(str, args), "--json"], capture_output=True,
                          text=True)
    assert done.returncode != 2, done.stderr
    return json.loads(done.stdout)


def csv(values):
    return ",".join(repr(float(v)) for v in values)


@pytest.fixture(scope="session")
def scene():
    return mpm.Scene.load()


@pytest.fixture(scope="session")
def hard_tasks():
    return mpm.TaskSet.load(TASKS / "arm2_cfg_hard.json")


@pytest.fixture(scope="session")
def arm4():
    """The 4-link arm and its task set; task 1 takes A* with the L1 heuristic, forward only,
    several seconds (minutes without a limit): the long plan the thread tests need."""
    tasks = mpm.TaskSet.load(TASKS / "arm4_cfg.json")
    return tasks.load_scene(), tasks


LONG_PLAN = dict(heuristic="l1", escalate_after=0, one_way=True)
