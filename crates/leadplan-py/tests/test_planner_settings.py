"""A scene's `[planner]` table is the base of its settings, in Python as in the command:
the solve follows it, its errors name their line, and `read_config` merges on top of it
key by key."""

import pytest

import leadplan
from conftest import REPO


def monkey_text(planner_table):
    text = (REPO / "domains" / "long-monkey-6.toml").read_text()
    return text + "\n[planner]\n" + planner_table + "\n"


def test_the_scene_table_sets_the_solve():
    bounded = leadplan.Setup.from_toml(monkey_text("max_iterations = 3"), file="bounded.toml")
    plan = bounded.solve(planner="augmented", seed=1, simplify=False)
    assert not plan.solved and "iteration" in plan.failure
    free = leadplan.Setup.from_toml(monkey_text("goal_bias = 0.05"), file="free.toml")
    assert free.solve(planner="augmented", seed=1, simplify=False).solved


def test_the_table_does_not_change_the_digest(monkey):
    tabled = leadplan.Setup.from_toml(monkey_text("max_iterations = 3"), file="tabled.toml")
    assert tabled.digest == monkey.digest


def test_a_bad_key_in_the_table_names_its_line():
    text = monkey_text("goal_bais = 0.1")
    line = text.splitlines().index("goal_bais = 0.1") + 1
    with pytest.raises(leadplan.SceneError, match=rf"typo\.toml:{line}:\d+:"):
        leadplan.Setup.from_toml(text, file="typo.toml")


def test_read_config_keeps_the_scene_keys_it_does_not_name(tmp_path):
    bounded = leadplan.Setup.from_toml(monkey_text("max_iterations = 3"), file="bounded.toml")
    config = tmp_path / "bias.toml"
    config.write_text("goal_bias = 0.2\n")
    bounded.read_config(config)
    plan = bounded.solve(planner="augmented", seed=1, simplify=False)
    assert not plan.solved and "iteration" in plan.failure
    config.write_text("max_iterations = 100000\n")
    bounded.read_config(config)
    assert bounded.solve(planner="augmented", seed=1, simplify=False).solved
