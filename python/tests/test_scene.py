"""mpm.Scene: loading, the arm's joints, batched collision and end-effector queries."""
import math

import numpy as np
import pytest

import mpm
from conftest import ROOT

TWO_LINK = """
<mujoco>
  <worldbody>
    <geom name="wall" type="box" pos="1.5 0 0" size="0.1 2 0.1"/>
    <body name="l1">
      <joint name="shoulder" type="hinge" axis="0 0 1"/>
      <geom type="capsule" fromto="0 0 0 1 0 0" size="0.05"/>
      <body name="l2" pos="1 0 0">
        <joint name="elbow" type="hinge" axis="0 0 1" limited="true" range="-90 90"/>
        <geom type="capsule" fromto="0 0 0 1 0 0" size="0.05"/>
        <site name="ee" pos="1 0 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
"""


def test_default_scene(scene):
    assert scene.dof == 2
    assert scene.joint_names == ["joint1", "joint2"]
    assert len(scene.joint_ranges) == 2
    assert scene.site == "ee"
    assert "default.xml" in scene.description
    assert scene.checker() == "native"
    assert scene.checker("mujoco") == "mujoco"


def test_load_paths_and_parts():
    whole = mpm.Scene.load(ROOT / "scenes" / "default.xml")
    parts = mpm.Scene.load(robot=ROOT / "scenes/robots/arm3.xml",
                           map=ROOT / "scenes/maps/random_boxes.xml")
    assert whole.dof == 2
    assert parts.dof == 3
    assert "robot" in parts.description and "map" in parts.description


def test_from_string_joints():
    s = mpm.Scene.from_string(TWO_LINK)
    assert s.joint_names == ["shoulder", "elbow"]
    assert s.joint_wraps == [True, False]
    lo, hi = s.joint_ranges[1]
    assert lo == pytest.approx(-math.pi / 2) and hi == pytest.approx(math.pi / 2)
    assert s.reach == pytest.approx(2.0, abs=0.1)


def test_is_colliding_known_answers():
    s = mpm.Scene.from_string(TWO_LINK)
    q = np.array([[0.0, 0.0], [math.pi, 0.0], [math.pi / 2, 0.0]])
    for checker in ("native", "mujoco"):
        hit = s.is_colliding(q, checker=checker)
        assert hit.dtype == np.bool_ and hit.shape == (3,)
        assert hit.tolist() == [True, False, False]
    assert s.is_colliding([0.0, 0.0]) is True
    assert s.is_colliding((math.pi, 0)) is False


def test_checkers_agree(scene):
    q = np.random.default_rng(1).uniform(-math.pi, math.pi, (2000, 2))
    native = scene.is_colliding(q)
    assert native.any() and not native.all()
    assert (native == scene.is_colliding(q, checker="mujoco")).all()


def test_empty_batch(scene):
    hit = scene.is_colliding(np.zeros((0, 2)))
    assert hit.shape == (0,) and hit.dtype == np.bool_


def test_end_effector_shapes():
    s = mpm.Scene.from_string(TWO_LINK)
    p = s.end_effector([0.0, 0.0])
    assert p.shape == (3,) and p.dtype == np.float64
    assert p[:2] == pytest.approx([2.0, 0.0])
    batch = s.end_effector(np.array([[0.0, 0.0], [math.pi / 2, 0.0]]))
    assert batch.shape == (2, 3)
    assert batch[1, :2] == pytest.approx([0.0, 2.0], abs=1e-12)
    assert (s.end_effector(batch[:, :2] * 0, checker="mujoco")[:, :2] ==
            pytest.approx(np.array([[2.0, 0.0], [2.0, 0.0]])))
