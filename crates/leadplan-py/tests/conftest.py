"""Shared fixtures of the leadplan Python tests."""

import os
from pathlib import Path

import pytest

import leadplan

#: The checkout this test file belongs to (crates/leadplan-py/tests -> root).
REPO = Path(__file__).resolve().parents[3]


@pytest.fixture(scope="session")
def monkey():
    """The shipped scene long-monkey-6 (9 DOF), solved by most tests."""
    return leadplan.Setup("long-monkey-6")


@pytest.fixture(scope="session")
def monkey_plan(monkey):
    """long-monkey-6 solved with the Augmented strategy and seed 1."""
    return monkey.solve(planner="augmented", seed=1)


@pytest.fixture(scope="session")
def leadplan_bin():
    """The `leadplan` command of this checkout: $LEADPLAN_BIN (CI sets it and the test
    fails when it is missing) or target/release/leadplan; skipped when neither exists."""
    given = os.environ.get("LEADPLAN_BIN")
    if given:
        assert Path(given).is_file(), f"LEADPLAN_BIN={given} does not exist"
        return given
    built = REPO / "target" / "release" / "leadplan"
    if not built.is_file():
        pytest.skip("no target/release/leadplan: run `cargo build --release -p leadplan`")
    return str(built)
