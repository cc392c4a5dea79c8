"""qmp.write_view: the viewer's page for a plan of the default example."""
import json

import pytest

import qmp


def write_or_skip(problem, result, path, **kwargs):
    try:
        qmp.write_view(problem, result, str(path), **kwargs)
    except qmp.InputError as e:
        if "built without the viewer" in str(e):
            pytest.skip("this qmp was built without the viewer")
        raise


def test_page_of_a_seeded_plan_is_html_naming_the_problem(root, tmp_path):
    problem = qmp.load(str(root / "examples" / "double_l.yaml"))
    result = qmp.plan(problem, seed=1)
    assert result.solved, (result.status, result.reason)
    page = tmp_path / "double_l.html"
    write_or_skip(problem, result, page)
    text = page.read_text(encoding="utf-8")
    assert text.startswith("<!DOCTYPE html>")
    assert "<title>qmp: double-l (qmp)</title>" in text
    assert '"problem":"double-l"' in text
    assert "@QMP_DATA@" not in text


def test_a_result_dict_is_drawn_and_one_of_another_robot_refused(root, tmp_path):
    problem = qmp.load(str(root / "examples" / "double_l.yaml"))
    doc = {"planner": "qmp", "waypoints": [list(problem.start), list(problem.goal)],
           "levels": [{"name": level.name} for level in problem.levels]}
    page = tmp_path / "dict.html"
    write_or_skip(problem, json.loads(json.dumps(doc)), page)
    assert "double-l" in page.read_text(encoding="utf-8")
    doc["waypoints"] = [[1.0, 2.0]]
    with pytest.raises(qmp.InputError, match="waypoints"):
        qmp.write_view(problem, doc, str(tmp_path / "bad.html"))
    assert not (tmp_path / "bad.html").exists()


def test_builtin_problem_and_roadmap_of_a_plan_result_are_refused(tmp_path):
    problem = qmp.load("builtin:hypercube-6")
    result = qmp.plan(problem, seed=1, time_limit=60)
    with pytest.raises(qmp.InputError):
        qmp.write_view(problem, result, str(tmp_path / "cube.html"))
    with pytest.raises(qmp.InputError, match="roadmap"):
        qmp.write_view(problem, result, str(tmp_path / "cube.html"), roadmap=True)
    assert not (tmp_path / "cube.html").exists()
