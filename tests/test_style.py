"""The project's Python is formatted and linted with ruff (ruff.toml)."""

from __future__ import annotations

import subprocess

from conftest import TOP

RUFF = TOP / ".venv/bin/ruff"


def test_ruff_format() -> None:
    proc = subprocess.run(
        [RUFF, "format", "--check", "."], cwd=TOP, capture_output=True, text=True
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_ruff_check() -> None:
    proc = subprocess.run(
        [RUFF, "check", "--output-format", "concise", "."],
        cwd=TOP,
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
