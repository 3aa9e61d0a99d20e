"""The Python examples of the READMEs run as written (the doctests of this crate)."""

import os
import re

import pytest

from conftest import REPO

READMES = [REPO / "README.md", REPO / "crates" / "leadplan-py" / "README.md"]


def python_blocks(path):
    return re.findall(r"```python\n(.*?)```", path.read_text(), flags=re.S)


@pytest.mark.parametrize("readme", READMES, ids=lambda p: str(p.relative_to(REPO)))
def test_readme_python_examples_run(readme, tmp_path, monkeypatch):
    blocks = python_blocks(readme)
    assert blocks, f"{readme} has no python example"
    monkeypatch.chdir(tmp_path)
    for block in blocks:
        exec(compile(block, str(readme), "exec"), {})
    assert os.path.getsize(tmp_path / "plan.svg") > 0
