"""Bad input raises qmp.InputError (a ValueError) with the C++ one-line message."""
import pytest

import qmp


def test_input_error_is_a_value_error():
    assert issubclass(qmp.InputError, ValueError)


def test_a_missing_file_names_the_file():
    with pytest.raises(qmp.InputError, match="no/such/problem.yaml"):
        qmp.load("no/such/problem.yaml")


def test_a_bad_file_names_the_file_and_the_field(tmp_path, root):
    bad = tmp_path / "typo.yaml"
    urdf = root / "examples" / "double_l.urdf"
    bad.write_text(
        f"robot: {{urdf: {urdf}, base: floating}}\n"
        "start: {base: {xyz: [0, 0, 0]}}\n"
        "goal: {base: {xyz: [1, 0, 0]}}\n"
        "planner: {time_limt: 3}\n"
    )
    with pytest.raises(qmp.InputError) as error:
        qmp.load(str(bad))
    message = str(error.value)
    assert "typo.yaml" in message and "time_limt" in message
    assert "\n" not in message


def test_an_unknown_builtin_planner_or_parameter_raises():
    with pytest.raises(qmp.InputError, match="builtin:nosuch"):
        qmp.load("builtin:nosuch")
    problem = qmp.load("builtin:hypercube-4")
    with pytest.raises(qmp.InputError, match="rrtsharp"):
        qmp.plan(problem, planner="rrtsharp")
    with pytest.raises(qmp.InputError, match="nosuch"):
        qmp.plan(problem, params={"nosuch": 1})
    with pytest.raises(qmp.InputError):
        qmp.plan(problem, time_limit=0)
