"""qmp.plan_queries (several queries on one planner) and qmp.plan(threads=2)."""
import numpy as np
import pytest

import qmp


@pytest.fixture
def double_l(root):
    return qmp.load(str(root / "examples" / "double_l.yaml"))


def test_each_query_is_certified_and_runs_from_its_start_to_its_goal(double_l):
    p = double_l
    queries = [(p.start, p.goal), {"name": "back", "start": p.goal, "goal": p.start}]
    results = qmp.plan_queries(p, queries, seed=4, time_limit=120)
    assert len(results) == 2
    for (start, goal), result in zip([(p.start, p.goal), (p.goal, p.start)], results):
        assert result.solved and result.certified, (result.status, result.reason)
        np.testing.assert_allclose(result.path[0], start, atol=1e-9)
        np.testing.assert_allclose(result.path[-1], goal, atol=1e-9)
    # The roadmap kept from the first query only grows.
    assert results[1].levels[0]["vertices"] >= results[0].levels[0]["vertices"]
    again = qmp.plan_queries(p, queries, seed=4, time_limit=120)
    for a, b in zip(results, again):
        np.testing.assert_array_equal(a.path, b.path)


def test_the_first_query_and_a_fresh_planner_repeat_plan(double_l):
    p = double_l
    alone = qmp.plan(p, seed=4, time_limit=120)
    results = qmp.plan_queries(p, [(p.goal, p.start), (p.start, p.goal)], seed=4,
                               time_limit=120, fresh_planner=True)
    np.testing.assert_array_equal(results[1].path, alone.path)


def test_an_invalid_goal_is_that_querys_status(double_l):
    p = double_l
    outside = list(p.start)
    outside[2] = 1e6
    results = qmp.plan_queries(p, [(p.start, outside), (p.start, p.goal)], seed=4,
                               time_limit=120)
    assert results[0].status == "invalid goal" and not results[0].solved
    assert results[1].solved, results[1].reason


def test_a_query_of_the_wrong_size_is_an_input_error(double_l):
    p = double_l
    with pytest.raises(qmp.InputError, match="3 start"):
        qmp.plan_queries(p, [([0, 0, 0], p.goal)])
    with pytest.raises(qmp.InputError, match=r"queries\[0\]"):
        qmp.plan_queries(p, [("a", "b", "c")])


def test_two_racers_solve_and_report_the_winning_seed(double_l, root):
    result = qmp.plan(double_l, seed=9, time_limit=120, threads=2)
    assert result.solved, (result.status, result.reason)
    assert result.threads == 2 and result.winner in (0, 1)
    assert result.seed == 9 + result.winner
    np.testing.assert_allclose(result.path[0], double_l.start, atol=1e-9)
    np.testing.assert_allclose(result.path[-1], double_l.goal, atol=1e-9)
    alone = qmp.plan(double_l, seed=result.seed, time_limit=120)
    np.testing.assert_array_equal(alone.path, result.path)


def test_a_built_in_problem_races_on_loaded_copies():
    cube = qmp.load("builtin:hypercube-4")
    result = qmp.plan(cube, seed=1, time_limit=60, threads=2)
    assert result.solved and result.threads == 2


def test_a_problem_built_from_a_dict_races_on_rebuilt_copies(root):
    problem = qmp.build({
        "robot": {"urdf": "examples/double_l.urdf", "base": "floating",
                  "bounds": {"min": [-8, -8, -4], "max": [8, 8, 4]}},
        "levels": "auto",
        "world": [{"name": "post", "box": [0.2, 0.2, 3], "pose": {"xyz": [0, 2, 0]}}],
        "start": {"base": {"xyz": [3, 0, 0]}},
        "goal": {"base": {"xyz": [-3, -1, 0.45], "rpy": [0, 0, 1.57]}},
    }, base_dir=str(root))
    result = qmp.plan(problem, seed=3, time_limit=60, threads=2)
    assert result.solved and result.threads == 2, (result.status, result.reason)
    assert result.seed == 3 + result.winner


def _cli():
    """The qmp CLI beside the module (build/qmp for build/python/qmp*.so)."""
    import pathlib
    cli = pathlib.Path(qmp.__file__).resolve().parents[1] / "qmp"
    if not cli.exists():
        pytest.skip("no qmp CLI beside the module")
    return str(cli)


def test_qmp_plan_queries_writes_one_result_per_query_and_rejects_a_bad_file(root, tmp_path):
    import json
    import subprocess
    problem_file = str(root / "examples" / "double_l.yaml")
    p = qmp.load(problem_file)
    queries = tmp_path / "queries.yaml"
    queries.write_text(f"- {{name: there, start: {p.start}, goal: {p.goal}}}\n"
                       f"- {{start: {p.goal}, goal: {p.start}}}\n")
    out = tmp_path / "paths.json"
    run = subprocess.run([_cli(), "plan", problem_file, "--queries", str(queries), "--quiet",
                          "--seed", "2", "--time-limit", "60", "--output", str(out)],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    doc = json.loads(out.read_text())
    assert doc["count"] == 2 and doc["solved"] == 2 and doc["time_limit_per_query"] == 60
    assert [q["name"] for q in doc["queries"]] == ["there", "query 2"]
    for q in doc["queries"]:
        assert q["status"] == "solved" and q["certified"]
        np.testing.assert_allclose(q["waypoints"][0], q["start"], atol=1e-9)
        np.testing.assert_allclose(q["waypoints"][-1], q["goal"], atol=1e-9)
    queries.write_text("- {start: [1, 2], goal: [3]}\n")
    bad = subprocess.run([_cli(), "plan", problem_file, "--queries", str(queries), "--quiet",
                          "--output", str(out)], capture_output=True, text=True)
    assert bad.returncode == 2
    assert f"{queries}: queries[0]: field 'start' has 2 values" in bad.stderr
    assert len(bad.stderr.strip().splitlines()) == 1
