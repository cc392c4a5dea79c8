"""A problem built in Python, without a problem file."""
import numpy as np
import pytest

import qmp

# The double L's wall with its square hole (examples/double_l.yaml), as boxes.
WALL = [
    {"name": "below", "box": [0.2, 24, 11.204], "pose": {"xyz": [-0.1, 1, -6.398]}},
    {"name": "above", "box": [0.2, 24, 11.242], "pose": {"xyz": [-0.1, 1, 6.379]}},
    {"name": "left", "box": [0.2, 11.231, 1.554], "pose": {"xyz": [-0.1, -5.3845, -0.019]}},
    {"name": "right", "box": [0.2, 11.215, 1.554], "pose": {"xyz": [-0.1, 7.3925, -0.019]}},
]


def double_l(root):
    return {
        "name": "double-l-from-python",
        "robot": {
            "urdf": str(root / "examples" / "double_l.urdf"),
            "base": "floating",
            "bounds": {"min": [-8, -8, -4], "max": [8, 8, 4]},
        },
        "levels": "auto",
        "world": WALL
        + [
            {
                "name": "cube",
                "mesh": "tests/collision/data/cube.stl",
                "scale": 0.5,
                "pose": {"xyz": [5, -5, 3]},
            },
            {"name": "ball", "sphere": 0.5, "pose": {"xyz": [5, 5, -3]}},
        ],
        "start": {"base": {"xyz": [3, 0, 0], "rpy": [0, 0, 0]}},
        "goal": {"base": {"xyz": [-3, -1, 0.45], "rpy": [0, 0, 1.5707963267948966]}},
    }


def test_a_dict_is_checked_into_a_spec(root):
    spec = qmp.spec_from_dict(double_l(root), base_dir=str(root))
    assert spec.name == "double-l-from-python"
    assert spec.base == "floating"
    assert spec.obstacles == 6
    assert spec.levels is None


def test_a_problem_built_from_a_dict_solves(root):
    problem = qmp.build(double_l(root), base_dir=str(root))
    assert problem.name == "double-l-from-python"
    assert [level.space for level in problem.levels] == ["R3", "SE3"]
    result = qmp.plan(problem, seed=1, time_limit=60)
    assert result.solved, (result.status, result.reason)
    assert result.path.shape[1] == 7
    np.testing.assert_allclose(result.path[0], problem.start, atol=1e-9)
    np.testing.assert_allclose(result.path[-1], problem.goal, atol=1e-9)


def test_a_spec_builds_too(root):
    spec = qmp.spec_from_dict(double_l(root), base_dir=str(root))
    problem = qmp.build(spec)
    assert len(problem.levels) == 2


def test_a_bad_dict_names_the_field(root):
    document = double_l(root)
    document["world"] = [{"boxx": [1, 1, 1]}]
    with pytest.raises(qmp.InputError, match=r"world\[0\]") as error:
        qmp.build(document, base_dir=str(root))
    assert "boxx" in str(error.value)
    document = double_l(root)
    document["start"] = {"base": {"xyz": [-0.1, -5, 0]}}  # inside the wall
    with pytest.raises(qmp.InputError, match="start: in collision"):
        qmp.build(document, base_dir=str(root))
    with pytest.raises(qmp.InputError, match="plain data"):
        qmp.build({"robot": object()})
