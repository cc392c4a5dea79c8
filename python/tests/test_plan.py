"""qmp.load and qmp.plan on a built-in problem and the default example."""
import numpy as np
import pytest

import qmp


def test_hypercube_solves_and_the_path_runs_from_start_to_goal():
    problem = qmp.load("builtin:hypercube-6")
    assert problem.dimension == 6
    result = qmp.plan(problem, seed=1, time_limit=60)
    assert result.solved, (result.status, result.reason)
    assert result.status == "solved" and result.certified and result.reason == ""
    assert result.path.dtype == np.float64
    assert result.path.ndim == 2 and result.path.shape[1] == 6 and result.path.shape[0] >= 2
    np.testing.assert_allclose(result.path[0], problem.start, atol=1e-9)
    np.testing.assert_allclose(result.path[-1], problem.goal, atol=1e-9)
    np.testing.assert_allclose(result.raw_path[0], problem.start, atol=1e-9)
    assert result.length <= result.raw_length + 1e-9
    assert result.planner == "qmp" and result.seed == 1
    assert len(result.levels) == len(problem.levels)
    assert all(level["vertices"] > 0 for level in result.levels)


def test_double_l_levels_describe_the_nested_robots(root):
    problem = qmp.load(str(root / "examples" / "double_l.yaml"))
    assert problem.name == "double-l"
    assert [level.kind for level in problem.levels] == ["sphere", "full"]
    assert [level.space for level in problem.levels] == ["R3", "SE3"]
    assert [level.dimension for level in problem.levels] == [3, 6]
    assert problem.levels[0].nesting.startswith("nesting:")
    assert problem.levels[-1].nesting == ""
    assert problem.start == [3.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]
    assert len(problem.goal) == 7 and problem.seed == 1 and problem.planner == "qmp"


def test_double_l_with_a_seed_solves_and_the_seed_repeats_the_path(root):
    problem = qmp.load(str(root / "examples" / "double_l.yaml"))
    first = qmp.plan(problem, time_limit=60, seed=3)
    second = qmp.plan(problem, time_limit=60, seed=3)
    assert first.solved, (first.status, first.reason)
    assert first.path.shape[1] == 7
    assert first.certificate_resolution == pytest.approx(0.002)
    np.testing.assert_array_equal(first.path, second.path)
    np.testing.assert_array_equal(first.raw_path, second.raw_path)
    np.testing.assert_allclose(first.path[0], problem.start, atol=1e-9)
    np.testing.assert_allclose(first.path[-1], problem.goal, atol=1e-9)


def test_without_simplification_the_raw_path_is_reported():
    problem = qmp.load("builtin:hypercube-4")
    result = qmp.plan(problem, seed=2, time_limit=60, simplify=False)
    assert result.solved, (result.status, result.reason)
    assert not result.simplified and result.simplify_note == ""
    np.testing.assert_array_equal(result.path, result.raw_path)
    assert result.length == result.raw_length


def test_another_planner_runs_on_the_full_robot():
    # RRTConnect draws from ompl::RNG (unseeded here), and may return a path
    # that the finer certificate rejects: both outcomes are reported.
    problem = qmp.load("builtin:hypercube-4")
    result = qmp.plan(problem, planner="rrtconnect", time_limit=60)
    assert result.planner == "rrtconnect"
    assert result.status in ("solved", "uncertified"), result.reason
    assert result.raw_path.shape[1] == 4
    assert len(result.levels) == 1 and result.levels[0]["edges"] is not None


def test_a_progress_callback_is_accepted():
    lines = []
    problem = qmp.load("builtin:hypercube-4")
    result = qmp.plan(problem, seed=1, time_limit=60, progress=lines.append)
    assert result.solved
    assert all(isinstance(line, str) and line.startswith("qmp, ") for line in lines)


def test_bench_returns_the_summary():
    problem = qmp.load("builtin:hypercube-4")
    summary = qmp.bench(problem, planners=["qmp", "rrtconnect"], runs=2, time_limit=30)
    assert isinstance(summary["seed"], int) and summary["seed"] > 0
    assert summary["time_limit"] == 30
    assert [p["name"] for p in summary["planners"]] == ["qmp", "rrtconnect"]
    for planner in summary["planners"]:
        assert planner["runs"] == 2
        assert len(planner["times"]) == 2
        assert planner["solved"] + planner["uncertified"] <= 2
    # QMP certifies its paths while it plans.
    assert summary["planners"][0]["solved"] == 2
