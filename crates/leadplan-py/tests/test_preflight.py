"""Preflight warnings from Python: the same typed warnings as `leadplan info` prints."""

import pytest

import leadplan

from conftest import REPO


def test_an_impossible_edge_is_named_with_a_fix():
    scene = REPO / "crates/leadplan/tests/scenes/out-of-reach.toml"
    warnings = leadplan.Setup(str(scene)).preflight()
    edges = sorted(tuple(w["families"]) for w in warnings if w["warning"] == "impossible_edge")
    assert edges == [
        ("Left_Bar1", "Right_Bar2"),
        ("Left_Bar2", "Right_Bar1"),
        ("Right_Bar1", "Left_Bar2"),
        ("Right_Bar2", "Left_Bar1"),
    ]
    first = warnings[0]
    assert "no transition" in first["message"] and "remove the edge" in first["fix"]


def test_a_clean_scene_has_none():
    assert leadplan.Setup("simple-monkey").preflight() == []


def test_the_probe_takes_as_many_tries_as_asked():
    setup = leadplan.Setup("tall-handoff")
    default = setup.preflight()
    assert len(default) == 4
    # One try per edge misses transitions that 512 find: false alarms, for this call only.
    assert len(setup.preflight(tries=1)) > len(default)
    assert setup.preflight() == default
    with pytest.raises(ValueError, match="at least one try"):
        setup.preflight(tries=0)
