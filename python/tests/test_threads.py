"""The GIL is released while planning and checking, and Ctrl-C stops a long plan or batch.

No speed thresholds: the GIL tests ask that a pure-Python thread gets work done while a
call runs (it would get none if the call kept the GIL); the Ctrl-C tests that the call ends
with KeyboardInterrupt long before it would have ended by itself."""
import os
import signal
import threading
import time

import numpy as np
import pytest

import mpm
from conftest import LONG_PLAN


class Counter(threading.Thread):
    def __init__(self):
        super().__init__(daemon=True)
        self.count = 0
        self.done = False

    def run(self):
        while not self.done:
            self.count += 1


def test_python_thread_runs_while_planning(arm4):
    scene, tasks = arm4
    counter = Counter()
    counter.start()
    before = counter.count
    p = mpm.plan(scene, task=tasks[1], time_limit=1.0, **LONG_PLAN)
    during = counter.count - before
    counter.done = True
    counter.join()
    assert p.status == "timeout"
    # One second of a pure-Python loop is millions of increments; a plan holding the GIL
    # would leave it none.
    assert during > 1000


def test_plans_in_threads(arm4, hard_tasks, scene):
    """Plans in worker threads (no signal polling there) while the main thread counts."""
    arm4_scene, tasks = arm4
    results = {}

    def work(name, *args, **kwargs):
        results[name] = mpm.plan(*args, **kwargs)

    threads = [threading.Thread(target=work, args=("long", arm4_scene),
                                kwargs=dict(task=tasks[1], time_limit=1.0, **LONG_PLAN)),
               threading.Thread(target=work, args=("short", scene),
                                kwargs=dict(task=hard_tasks[0]))]
    for t in threads:
        t.start()
    count = 0
    while threads[0].is_alive():
        count += 1
    for t in threads:
        t.join()
    assert results["long"].status == "timeout"
    assert results["short"].cost == hard_tasks[0].optimal_cost
    assert count > 1000


def interrupt_after(seconds):
    timer = threading.Timer(seconds, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    return timer


def test_ctrl_c_stops_a_long_plan(arm4):
    scene, tasks = arm4
    limit = 60.0
    timer = interrupt_after(0.3)
    begin = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        mpm.plan(scene, task=tasks[1], time_limit=limit, **LONG_PLAN)
    elapsed = time.monotonic() - begin
    timer.join()
    assert elapsed < limit / 2  # stopped by the signal, not by its own limit
    # The module is fine afterwards.
    assert mpm.plan(scene, task=tasks[0]).solved


def test_signal_handlers_own_exception(arm4):
    class Stop(Exception):
        pass

    def handler(signum, frame):
        raise Stop(signum)

    scene, tasks = arm4
    previous = signal.signal(signal.SIGINT, handler)
    try:
        timer = interrupt_after(0.3)
        with pytest.raises(Stop):
            mpm.plan(scene, task=tasks[1], time_limit=60.0, **LONG_PLAN)
        timer.join()
    finally:
        signal.signal(signal.SIGINT, previous)


def test_python_thread_runs_while_checking(scene):
    q = np.random.default_rng(3).uniform(-np.pi, np.pi, (100000, 2))
    counter = Counter()
    counter.start()
    before = counter.count
    scene.is_colliding(q, checker="mujoco")
    during = counter.count - before
    counter.done = True
    counter.join()
    assert during > 1000


def test_ctrl_c_stops_a_long_batch(scene):
    # MuJoCo's checker: seconds. Random rows: a checker may remember its last one.
    q = np.random.default_rng(4).uniform(-np.pi, np.pi, (1000000, 2))
    timer = interrupt_after(0.3)
    begin = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        scene.is_colliding(q, checker="mujoco")
    elapsed = time.monotonic() - begin
    timer.join()
    full = time.monotonic()
    scene.is_colliding(q[:100000], checker="mujoco")
    tenth = time.monotonic() - full
    assert elapsed < 5 * tenth  # stopped halfway at the latest, not run to the end
