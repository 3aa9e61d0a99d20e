"""examples/python/solve_and_plot.py runs end to end and writes what it says."""

import importlib.util
import subprocess
import sys

from conftest import REPO


def test_the_example_solves_validates_and_draws(tmp_path):
    script = REPO / "examples" / "python" / "solve_and_plot.py"
    run = subprocess.run(
        [sys.executable, str(script), "long-monkey-6", "--seed", "1", "--out", str(tmp_path)],
        check=True,
        capture_output=True,
        text=True,
    )
    assert "solved and valid" in run.stdout
    assert "Right_B0" in run.stdout and "Base_Goal" in run.stdout
    for suffix in (".svg", ".html", ".json"):
        assert (tmp_path / f"long-monkey-6-seed1{suffix}").stat().st_size > 0
    plot = tmp_path / "long-monkey-6-seed1-joints.png"
    if importlib.util.find_spec("matplotlib") is None:
        assert "matplotlib is not installed" in run.stdout
    else:
        assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
