"""Solving from Python: shapes, validity, determinism, and the same plan as the command."""

import json
import subprocess
import threading
import time
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import leadplan


def test_scenes_lists_the_shipped_scenes():
    names = leadplan.scenes()
    assert "long-monkey-6" in names and "simple-monkey" in names
    assert len(names) == len(set(names)) >= 8


def test_setup_describes_its_scene(monkey):
    assert monkey.name == "long-monkey-6"
    assert monkey.dof == 9
    assert "Base_Goal" in monkey.families and "Right_B0" in monkey.families
    assert monkey.digest.startswith("scene-fnv1a64:")
    assert "7 short bars" in monkey.description


def test_long_monkey_6_seed_1_solves_with_a_valid_plan(monkey, monkey_plan):
    plan = monkey_plan
    assert plan.solved and plan.failure is None
    q = plan.configurations
    assert q.dtype == np.float64 and q.ndim == 2 and q.shape[1] == monkey.dof
    assert q.shape[0] > 10 and np.isfinite(q).all()
    # Segments tile the array in order; one mode per segment, families of the scene.
    ranges = plan.segments
    assert ranges[0][0] == 0 and ranges[-1][1] == q.shape[0]
    assert all(a[1] == b[0] and a[0] < a[1] for a, b in zip(ranges, ranges[1:]))
    assert len(plan.modes) == len(ranges) >= 8  # the scene needs 7 transitions
    for family, theta in plan.modes:
        assert family in monkey.families
        assert isinstance(theta, tuple) and all(0.0 <= t <= 1.0 for t in theta)
    assert plan.modes[-1][0] == "Base_Goal"
    # Consecutive segments meet at the transition configuration.
    for (_, stop), (start, _) in zip(ranges, ranges[1:]):
        np.testing.assert_allclose(q[stop - 1], q[start], atol=1e-6)
    stats = plan.stats
    assert stats["mode_changes"] == len(ranges) - 1
    assert stats["iterations"] >= 1 and isinstance(stats["iterations"], int)
    assert stats["total_time"] > 0.0 and isinstance(stats["total_time"], float)
    assert monkey.validate(plan) is None


def test_the_array_is_a_copy(monkey_plan):
    q = monkey_plan.configurations
    q[:] = 0.0
    assert monkey_plan.configurations.any()


def test_the_same_seed_gives_an_identical_plan(monkey, monkey_plan):
    again = monkey.solve(planner="augmented", seed=1)
    assert np.array_equal(again.configurations, monkey_plan.configurations)
    assert again.to_json() == monkey_plan.to_json()
    counts = {k: v for k, v in again.stats.items() if not k.endswith("_time")}
    assert counts == {k: v for k, v in monkey_plan.stats.items() if not k.endswith("_time")}


def test_another_seed_gives_another_plan(monkey, monkey_plan):
    other = monkey.solve(planner="augmented", seed=2)
    assert other.solved
    a, b = other.configurations, monkey_plan.configurations
    assert a.shape != b.shape or not np.array_equal(a, b)
    monkey.validate(other)


def test_every_strategy_solves(monkey):
    for planner in ["augmented", "dijkstra", "uniform"]:
        plan = monkey.solve(planner=planner, seed=3, time_limit=60)
        assert plan.solved, (planner, plan.failure)
        assert plan.planner == planner and plan.seed == 3
        monkey.validate(plan)


def test_python_sees_exactly_what_the_command_writes(tmp_path, monkey_plan, leadplan_bin):
    out = tmp_path / "cli.json"
    subprocess.run(
        [leadplan_bin, "solve", "long-monkey-6", "--seed", "1", "--plan", str(out)],
        check=True,
        capture_output=True,
    )
    record = json.loads(out.read_text())
    rows = [q for seg in record["path"] for q in seg["configurations"]]
    assert np.array_equal(np.array(rows, dtype=np.float64), monkey_plan.configurations)
    assert [(s["family"], tuple(s["theta"])) for s in record["path"]] == monkey_plan.modes
    # Byte for byte: the command and Python write the same plan file for the same seed.
    assert out.read_text() == monkey_plan.to_json()
    assert np.array_equal(leadplan.load_plan(out).configurations, monkey_plan.configurations)


def test_a_saved_plan_reads_back_and_validates(tmp_path, monkey, monkey_plan):
    path = tmp_path / "plan.json"
    monkey_plan.save(path)
    back = leadplan.load_plan(str(path))
    assert back.solved and back.scene == "long-monkey-6"
    assert np.array_equal(back.configurations, monkey_plan.configurations)
    assert back.segments == monkey_plan.segments and back.modes == monkey_plan.modes
    assert back.stats["iterations"] == monkey_plan.stats["iterations"]
    assert "total_time" not in back.stats  # files record no times
    monkey.validate(back)


def test_an_unsolved_plan_says_why(monkey):
    hard = leadplan.Setup("lateral-monkey-3")
    plan = hard.solve(planner="uniform", seed=1, time_limit=0.05)
    assert not plan.solved and "time limit" in plan.failure
    assert plan.configurations.shape == (0, hard.dof)
    assert plan.segments == [] and plan.modes == []


def test_pictures_are_written(tmp_path, monkey, monkey_plan):
    svg, html, scene = tmp_path / "plan.svg", tmp_path / "plan.html", tmp_path / "scene.svg"
    monkey.render_svg(monkey_plan, svg)
    monkey.render_html(monkey_plan, str(html))
    monkey.render_svg(None, scene)
    for picture in (svg, scene):
        assert ET.parse(picture).getroot().tag.endswith("svg")
    page = html.read_text()
    assert "<svg" in page and "<script" in page


def test_a_3d_scene_solves_and_draws_its_three_views_and_page(tmp_path):
    arm = leadplan.Setup("monkey-3d")
    plan = arm.solve(seed=1)
    assert plan.solved and plan.configurations.shape[1] == arm.dof == 15
    svg, html = tmp_path / "plan.svg", tmp_path / "plan.html"
    arm.render_svg(plan, svg)
    arm.render_html(plan, html)
    texts = [t.text for t in ET.parse(svg).getroot().iter() if t.tag.endswith("text")]
    assert texts == ["top (x, y)", "front (x, z)", "side (y, z)"]
    assert "Three.js Authors" in html.read_text()


def test_solving_releases_the_interpreter():
    hard = leadplan.Setup("lateral-monkey-3")
    worker = threading.Thread(target=hard.solve, kwargs=dict(planner="uniform", time_limit=1.0))
    ticks = 0
    worker.start()
    while worker.is_alive():
        ticks += 1
        time.sleep(0.001)
    worker.join()
    # Holding the lock for the whole second would leave this thread a handful of ticks.
    assert ticks > 100, ticks


def test_one_setup_solves_one_query_at_a_time_and_setups_run_in_parallel():
    busy = leadplan.Setup("lateral-monkey-3")
    worker = threading.Thread(target=busy.solve, kwargs=dict(planner="uniform", time_limit=1.0))
    worker.start()
    time.sleep(0.2)
    try:
        with pytest.raises(RuntimeError):
            busy.solve(seed=2, time_limit=0.1)
        # Another setup solves meanwhile, to the same plan as alone.
        other = leadplan.Setup("long-monkey-6").solve(seed=1)
    finally:
        worker.join()
    assert np.array_equal(other.configurations, leadplan.Setup("long-monkey-6").solve(seed=1).configurations)
    assert busy.name == "lateral-monkey-3"  # usable again once its solve is over


def test_simplify_false_returns_the_first_solution(monkey, monkey_plan):
    first = monkey.solve(seed=1, simplify=False)
    monkey.validate(first)
    assert first.solved
    # The default plan is the simplified one: never more mode changes, and the counts in
    # stats are those of the returned path.
    assert len(monkey_plan.modes) <= len(first.modes)
    assert monkey_plan.stats["mode_changes"] == len(monkey_plan.modes) - 1
    assert first.stats["mode_changes"] == len(first.modes) - 1
    # The planner's own work is the same: simplification comes after the first solution.
    assert first.stats["iterations"] == monkey_plan.stats["iterations"]
