"""Bad input raises Python exceptions (never a crash): SceneError with the file and line,
InvalidPlan with the violation, ValueError for bad arguments, OSError for files."""

import json

import pytest

import leadplan
from conftest import REPO


def broken_scene_text(line_number, replacement):
    lines = (REPO / "domains" / "long-monkey-6.toml").read_text().splitlines()
    lines[line_number - 1] = replacement
    return "\n".join(lines) + "\n"


def test_a_broken_scene_text_names_its_line():
    text = broken_scene_text(27, 'name = = "base"')
    with pytest.raises(leadplan.SceneError, match=r"broken\.toml:27:\d+:"):
        leadplan.Setup.from_toml(text, file="broken.toml")


def test_a_broken_scene_file_names_its_path_and_line(tmp_path):
    path = tmp_path / "broken.toml"
    path.write_text(broken_scene_text(31, "shapes = 3"))  # a number, not a list
    with pytest.raises(leadplan.SceneError) as caught:
        leadplan.Setup(path)
    assert f"{path}:31:" in str(caught.value)
    assert isinstance(caught.value, ValueError)


def test_an_impossible_item_is_named():
    # tall-handoff writes its bodies out (the monkey scenes include theirs).
    text = (REPO / "domains" / "tall-handoff.toml").read_text()
    assert 'joint = { type = "planar"' in text
    text = text.replace('joint = { type = "planar"', 'joint = { type = "screw"', 1)
    with pytest.raises(leadplan.SceneError, match="screw"):
        leadplan.Setup.from_toml(text, file="screw.toml")


def test_an_unknown_scene_lists_the_shipped_ones():
    with pytest.raises(leadplan.SceneError, match="long-monkey-6"):
        leadplan.Setup("no-such-scene")


@pytest.mark.parametrize(
    "arguments, message",
    [
        (dict(planner="astar"), "unknown lead strategy"),
        (dict(seed=-1), "seed"),
        (dict(seed=2**64), "seed"),
        (dict(time_limit=0), "time_limit"),
        (dict(time_limit=float("nan")), "time_limit"),
    ],
)
def test_bad_arguments_raise_value_error(monkey, arguments, message):
    with pytest.raises(ValueError, match=message):
        monkey.solve(**arguments)


def test_a_corrupted_plan_is_invalid(tmp_path, monkey, monkey_plan):
    record = json.loads(monkey_plan.to_json())
    segment = record["path"][2]["configurations"]
    segment[len(segment) // 2][0] += 0.5  # a jump no motion makes
    path = tmp_path / "corrupt.json"
    path.write_text(json.dumps(record))
    corrupt = leadplan.load_plan(path)
    with pytest.raises(leadplan.InvalidPlan, match="segment 2"):
        monkey.validate(corrupt)


def test_an_unsolved_plan_is_invalid():
    hard = leadplan.Setup("lateral-monkey-3")
    plan = hard.solve(planner="uniform", seed=1, time_limit=0.05)
    with pytest.raises(leadplan.InvalidPlan, match="no path"):
        hard.validate(plan)
    with pytest.raises(ValueError, match="no path"):
        hard.render_html(plan, "unused.html")


def test_a_plan_of_another_scene_is_refused(monkey_plan):
    with pytest.raises(ValueError, match="another|not for"):
        leadplan.Setup("simple-monkey").validate(monkey_plan)


def test_plan_files_that_cannot_be_read(tmp_path):
    with pytest.raises(OSError, match="cannot read"):
        leadplan.load_plan(tmp_path / "missing.json")
    bad = tmp_path / "bad.json"
    bad.write_text('{"format_version": 1,\n "scene": }')
    with pytest.raises(ValueError, match=r"bad\.json:2:"):
        leadplan.load_plan(bad)


def test_unwritable_outputs_raise_os_error(tmp_path, monkey, monkey_plan):
    missing = tmp_path / "no" / "such" / "dir"
    with pytest.raises(OSError):
        monkey_plan.save(missing / "plan.json")
    with pytest.raises(OSError):
        monkey.render_svg(monkey_plan, missing / "plan.svg")
