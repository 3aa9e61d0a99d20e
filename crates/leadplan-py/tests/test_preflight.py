"""Preflight warnings from Python: the same typed warnings as `leadplan info` prints."""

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
