"""mpm.render: pictures as numpy arrays."""
import numpy as np
import pytest

import mpm


@pytest.mark.parametrize("renderer", ["2d", "auto"])
def test_pose_and_plan(scene, renderer):
    image = mpm.render(scene, [0.0, 0.0], width=64, height=48, renderer=renderer)
    assert image.shape == (48, 64, 3) and image.dtype == np.uint8
    assert image.min() < image.max()  # something is drawn
    plan = mpm.plan(scene, [0, 0], goal_xy=(-1, 1.2))
    with_plan = mpm.render(scene, plan, width=64, height=48, renderer=renderer)
    assert with_plan.shape == (48, 64, 3)
    assert not np.array_equal(image, with_plan)  # the goal pose, the trace, the goal


def test_same_picture_twice(scene):
    a = mpm.render(scene, np.array([[0.0, 0.0], [0.5, 0.5]]), width=32, height=32, renderer="2d")
    b = mpm.render(scene, np.array([[0.0, 0.0], [0.5, 0.5]]), width=32, height=32, renderer="2d")
    assert np.array_equal(a, b)


def test_bad_render_arguments(scene):
    with pytest.raises(ValueError, match="renderer: expected auto, mujoco or 2d"):
        mpm.render(scene, renderer="vulkan")
    with pytest.raises(ValueError, match="width: 8 is outside"):
        mpm.render(scene, width=8)
    with pytest.raises(ValueError, match="q: expected 2 joint values"):
        mpm.render(scene, [0.0, 0.0, 0.0])
