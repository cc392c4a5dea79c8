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
